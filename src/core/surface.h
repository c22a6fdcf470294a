/* surface.h - tessellations the library made, and what it keeps beside
 * the guide's Trimmed_surface_t (internal).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The guide's structure has no room for normals or tessellation facts,
 * and programs such as the guide's xmview build a Trimmed_surface_t
 * themselves with malloc().  So the library never trusts fields beyond
 * the guide's: a surface it made is allocated inside a larger block and
 * recorded in a registry, and trim_surface_ext() finds the extra data only
 * for recorded pointers.  For any other surface it returns NULL and the
 * caller must work from npt, nseg, npol and surface.* alone.
 */
#ifndef TRIM_CORE_SURFACE_H
#define TRIM_CORE_SURFACE_H

#include <trim/trim-types.h>

/* What the library knows of a surface it made. */
typedef struct trim_surface_ext {
	point_r3 *normal;  /* exact unit normals [1..npt], or NULL */
	REAL bound;        /* certified deviation bound, < 0 if unknown */
	int ntrim_points;  /* points that came from the trimming curves */
	REAL sample_crt;   /* the CRT the trims were sampled at: par.crt,
	                      or finer (tess.c, retry_finer); 0 unknown */
	void *tess_data;   /* owned by the tessellator, freed by the hook */
	void (*tess_free)(void *tess_data);
} trim_surface_ext;

/* A zeroed surface, registered as the library's, with ext->bound = -1.
 * NULL (error set) when out of memory. */
Trimmed_surface_t *trim_surface_new(void);

/* The extension of a surface made by trim_surface_new(), or NULL for a
 * surface the library did not make (or NULL).  Thread-safe. */
trim_surface_ext *trim_surface_ext_of(const Trimmed_surface_t *tsurf);

/* Free every array of tsurf (domain.*, surface.*, grid and its arrays,
 * normals, tess_data) and, if the library made it, tsurf itself.  The
 * public Trim_delete_surface() is this. */
void trim_surface_free(Trimmed_surface_t *tsurf);

/* Which points of tsurf's surface side count for its extent: those its
 * polygons and segments use, so that a mesh file's stray vertex (an OBJ
 * export's leftover, say) does not widen the box, and with it the view,
 * until the mesh is a dot.  Returns a mask, 1 at the points that count
 * ([1..npt], malloc()ed, the caller frees it), or NULL when every point
 * counts (no polygons or segments, none of them naming a point, or out
 * of memory); *n is how many count (0 for no points at all). */
unsigned char *trim_surface_used_points(const Trimmed_surface_t *tsurf,
                                        int *n);

#endif /* TRIM_CORE_SURFACE_H */
