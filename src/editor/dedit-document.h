/* dedit-document.h - the document of the Trim domain editor.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A DeditDocument holds what the user opened (a trimmed NURBS surface, an
 * untrimmed one, or a plain mesh), the tessellation parameters, and the
 * newest tessellation.  Tessellating runs in a worker thread: each request
 * gets a generation number, at most one worker runs and at most one
 * request waits (a newer one replaces it), and every result newer than the
 * one shown is delivered on the main loop with the "changed" signal.
 *
 * The geometry is immutable once handed to the document (a reference
 * counted DeditGeometry), so a worker can tessellate it while the user
 * edits: an edit makes a new geometry and calls
 * dedit_document_set_geometry(), which is also what undo and redo do.
 */
#ifndef DEDIT_DOCUMENT_H
#define DEDIT_DOCUMENT_H

#include <cairo.h>
#include <gio/gio.h>
#include <trim/trim-core.h>

#include "model/dedit-model.h"

G_BEGIN_DECLS

/* Immutable, shared geometry: exactly one of tnurbs and mesh is set. */
typedef struct {
	gint ref;
	Trimmed_nurbs_t *tnurbs; /* owned; a .db gets an empty holes tree */
	Trimmed_surface_t *mesh; /* owned; a .m mesh, already tessellated */
	Bbox_t bbox; /* of the surface or mesh */
	double diag; /* its diagonal, > 0 */
} DeditGeometry;

DeditGeometry *dedit_geometry_new_tnurbs(Trimmed_nurbs_t *take);
DeditGeometry *dedit_geometry_new_mesh(Trimmed_surface_t *take);
DeditGeometry *dedit_geometry_ref(DeditGeometry *geom);
void dedit_geometry_unref(DeditGeometry *geom);
/* A deep copy of a trimmed surface (for edits: copy, change, hand over). */
Trimmed_nurbs_t *dedit_tnurbs_copy(const Trimmed_nurbs_t *src);

/* Tessellation parameters; srt and crt are in surface units. */
typedef struct {
	Sub_type_t sub;
	int nu, nv;
	double srt, crt;
} DeditParams;

/* Where the domain pane draws the unit square, in device pixels: the
 * worker rasterizes the grid and the mesh for it while the library maps
 * the surface, so the pane only composites them.  w == 0: nothing. */
typedef struct {
	int w, h; /* the pane */
	double ox, oy, s; /* (u, v) is at (ox + u s, oy - v s) */
	double grid_width; /* iso-line width */
	double point_size; /* half side of a trim point's square */
} DeditRasterView;

/* One finished tessellation, owned by the document. */
typedef struct {
	guint generation;
	DeditGeometry *geom; /* what was tessellated (a reference) */
	Trimmed_surface_t *tsurf; /* NULL when the tessellation failed */
	gboolean borrowed; /* tsurf is geom->mesh, not ours */
	int error; /* _TRIM_ERR_*, 0 on success */
	char *message; /* the library's message, or NULL */
	double tess_ms; /* triangulation + mapping, in the worker */
	gint64 requested_at; /* g_get_monotonic_time() of the request */
	gint64 delivered_at; /* ... of its arrival on the main loop */
	int ntriangles; /* quads count as two */
	DeditParams params; /* what was asked for */
	int iso_u, iso_v; /* grid lines actually used, 0 for a mesh */
	double bound; /* certified deviation bound, < 0: unknown */
	/* The CRT the trims were sampled at: params.crt, or a quarter of
	 * it or less when NURBS trims came closer to another loop than
	 * their chord error (Trim_tess_report.sample_crt). */
	double sample_crt;
	int nbad; /* offending grid edges (_TRIM_ERR_GRID) */
	double *bad; /* [4 * nbad]: u0 v0 u1 v1 per edge */
	int ntrim; /* mesh points on the trimming loops */
	double *trim; /* [2 * ntrim]: u v per point */
	int nedges; /* mesh edges, each once, when the library listed none */
	int *edges; /* [2 * nedges]: indices into tsurf->domain.pt */
	DeditRasterView raster; /* what the masks were made for */
	cairo_surface_t *grid_mask, *mesh_mask, *trim_mask; /* A8 or NULL */
} DeditTess;

#define DEDIT_TYPE_DOCUMENT (dedit_document_get_type())
G_DECLARE_FINAL_TYPE(DeditDocument, dedit_document, DEDIT, DOCUMENT, GObject)

DeditDocument *dedit_document_new(void);

/* Read path (.tree, .db or .m).  On failure the document is unchanged and
 * error holds the library's message; dedit_document_load_error_position()
 * then gives the file, line and column the reader reported. */
gboolean dedit_document_load(
    DeditDocument *doc, const char *path, GError **error);
void dedit_document_last_error_position(
    DeditDocument *doc, const char **file, int *line, int *column);

const char *dedit_document_get_path(DeditDocument *doc);
DeditGeometry *dedit_document_get_geometry(DeditDocument *doc);
/* Replace the geometry (edits, undo, redo) and retessellate. */
void dedit_document_set_geometry(DeditDocument *doc, DeditGeometry *take);

const DeditParams *dedit_document_get_params(DeditDocument *doc);
/* Change the parameters and ask for a new tessellation. */
void dedit_document_set_params(DeditDocument *doc, const DeditParams *par);
/* The guide's estimates for the current geometry: SRT = r / 200,
 * CRT = diagonal / 30. */
void dedit_document_default_params(DeditDocument *doc, DeditParams *par);

/* The mesh edges of t, each once, as 2 * *n indices into
 * t->tsurf->domain.pt: the library's segments, else t->edges; NULL
 * when neither is there (a .m mesh). */
const int *dedit_tess_edges(const DeditTess *t, int *n);

/* The domain pane's placement for the next tessellations' masks. */
void dedit_document_set_raster_view(
    DeditDocument *doc, const DeditRasterView *rv);

/* The newest tessellation delivered, or NULL before the first one. */
const DeditTess *dedit_document_get_tess(DeditDocument *doc);
/* TRUE while a worker runs or a request waits. */
gboolean dedit_document_is_busy(DeditDocument *doc);
/* Run the main context until no work is left (tests, exports). */
void dedit_document_wait(DeditDocument *doc);
/* Generation of the newest request made. */
guint dedit_document_get_requested(DeditDocument *doc);

/* The editing model: made on load from a .tree or a .db (the whole
 * square active); NULL for a .m mesh, which cannot be edited.  Edits go
 * to the model; its notify callback hands a new geometry to the
 * document, which retessellates.  Borrowed. */
DeditModel *dedit_document_get_model(DeditDocument *doc);
/* Replace the model (a recovered document, a new trimmed surface);
 * path becomes the document's file (NULL: untitled). */
void dedit_document_set_model(
    DeditDocument *doc, DeditModel *take, const char *path);
/* Save the model as .tree at path (atomic); on success path becomes the
 * document's file and the model is marked saved. */
gboolean dedit_document_save(
    DeditDocument *doc, const char *path, GError **error);

/* Errors of the dedit domain: the code is a _TRIM_ERR_* value. */
#define DEDIT_ERROR (dedit_error_quark())
GQuark dedit_error_quark(void);

G_END_DECLS

#endif /* DEDIT_DOCUMENT_H */
