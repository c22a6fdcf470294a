/* dedit-document.c - the editor's document: geometry, parameters, and
 * tessellation in a worker thread.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Why a worker and a one-slot queue: a slider emits value-changed far
 * faster than a big surface tessellates.  Queueing every value would make
 * the panes lag ever further behind; dropping all but the newest keeps
 * them at most one tessellation behind the pointer, and the main loop
 * never waits.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib/gi18n.h>
#include <trim/trim-ext.h>

#include "dedit-document.h"
#include "dedit-domain-raster.h"
#include "model/dedit-file.h"

struct _DeditDocument {
	GObject parent_instance;

	char *path;
	DeditGeometry *geom;
	DeditModel *model; /* NULL for a mesh */
	DeditParams params;

	guint requested; /* generation of the newest request */
	guint shown; /* generation of the tessellation delivered */
	gboolean busy; /* a worker runs */
	gboolean pending; /* a request waits for it */
	gint64 pending_at; /* when that request was made */
	DeditTess *tess; /* the newest result delivered */
	DeditRasterView raster; /* for the worker's masks */

	char err_file[TRIM_ERROR_FILE_MAX];
	int err_line, err_column;
};

enum { SIGNAL_CHANGED, SIGNAL_GEOMETRY_CHANGED, N_SIGNALS };
static guint signals[N_SIGNALS];

G_DEFINE_TYPE(DeditDocument, dedit_document, G_TYPE_OBJECT)

G_DEFINE_QUARK(dedit - error - quark, dedit_error)

/* ------------------------------------------------------------------
 * Geometry
 * ---------------------------------------------------------------- */

Trimmed_nurbs_t *
dedit_tnurbs_copy(const Trimmed_nurbs_t *src)
{
	return Trim_copy_trimmed_nurbs(src);
}

static double
bbox_diag(const Bbox_t *b)
{
	/* hypot: squares of sides of 1e160 would overflow */
	double d = hypot(hypot(b->xmax - b->xmin, b->ymax - b->ymin),
	    b->zmax - b->zmin);

	return d > 0.0 && isfinite(d) ? d : 1.0;
}

DeditGeometry *
dedit_geometry_new_tnurbs(Trimmed_nurbs_t *take)
{
	DeditGeometry *g = g_new0(DeditGeometry, 1);

	g->ref = 1;
	g->tnurbs = take;
	Trim_nurbs_bbox(take->nurbs, &g->bbox);
	g->diag = bbox_diag(&g->bbox);
	return g;
}

DeditGeometry *
dedit_geometry_new_mesh(Trimmed_surface_t *take)
{
	DeditGeometry *g = g_new0(DeditGeometry, 1);

	g->ref = 1;
	g->mesh = take;
	Trim_surface_bbox(take, &g->bbox);
	g->diag = bbox_diag(&g->bbox);
	return g;
}

DeditGeometry *
dedit_geometry_ref(DeditGeometry *geom)
{
	g_atomic_int_inc(&geom->ref);
	return geom;
}

void
dedit_geometry_unref(DeditGeometry *geom)
{
	if (!geom || !g_atomic_int_dec_and_test(&geom->ref))
		return;
	Trim_free_trimmed_nurbs(geom->tnurbs);
	Trim_delete_surface(geom->mesh);
	g_free(geom);
}

/* ------------------------------------------------------------------
 * Tessellation results
 * ---------------------------------------------------------------- */

static void
tess_free(DeditTess *t)
{
	if (!t)
		return;
	if (!t->borrowed)
		Trim_delete_surface(t->tsurf);
	dedit_geometry_unref(t->geom);
	g_free(t->message);
	g_free(t->bad);
	g_free(t->trim);
	g_free(t->edges);
	g_clear_pointer(&t->grid_mask, cairo_surface_destroy);
	g_clear_pointer(&t->mesh_mask, cairo_surface_destroy);
	g_clear_pointer(&t->trim_mask, cairo_surface_destroy);
	g_free(t);
}

static int
count_triangles(const Trimmed_surface_t *ts)
{
	/* A mesh read from a .m file has polygons but no domain. */
	Polvert_t *pol = ts->domain.pol ? ts->domain.pol : ts->surface.pol;
	int n = 0;

	for (int i = 1; pol && i <= ts->npol; i++)
		n += pol[i][3] == 0 ? 1 : 2;
	return n;
}

/* What a worker is given: its own references, nothing shared mutable. */
typedef struct {
	DeditGeometry *geom;
	DeditModel *model; /* NULL for a mesh */
	DeditParams params;
	DeditRasterView raster;
	guint generation;
	gint64 requested_at;
} TessJob;

static void
job_free(gpointer data)
{
	TessJob *job = data;

	dedit_geometry_unref(job->geom);
	g_free(job);
}

/* Directed edges grouped by their first vertex (a counting sort): the
 * points come in spatial order, so the look-ups stay in cache, unlike a
 * hash table of edges.  start[a]..start[a + 1] - 1 index to[]. */
static int *
out_edges(const Trimmed_surface_t *ts, int **start_out)
{
	int n = ts->npt, *start = g_new0(int, (size_t)n + 2), *to, nedge = 0;

	for (int i = 1; i <= ts->npol; i++) {
		const int *p = ts->domain.pol[i];
		int m = p[3] ? 4 : 3;
		for (int k = 0; k < m; k++)
			start[p[k] + 1]++;
		nedge += m;
	}
	for (int v = 1; v <= n + 1; v++)
		start[v] += start[v - 1];
	to = g_new(int, (size_t)nedge + 1);
	for (int i = 1; i <= ts->npol; i++) {
		const int *p = ts->domain.pol[i];
		int m = p[3] ? 4 : 3;
		for (int k = 0; k < m; k++)
			to[start[p[k]]++] = p[(k + 1) % m];
	}
	for (int v = n + 1; v > 0; v--)
		start[v] = start[v - 1];
	start[0] = 0;
	*start_out = start;
	return to;
}

/* The mesh edges, each once, and the trim points: the ends of the
 * boundary edges.  The polygons are consistently oriented, so a directed
 * edge a->b lies on the boundary when no polygon has b->a; an inner edge
 * is kept as its a < b half.  The domain pane strokes half as many edges
 * as the polygons have.  Points on the square's border are left out of
 * the trim points when the whole square is active: they are not trim
 * samples. */
static void
find_edges(DeditTess *t, gboolean skip_border, gboolean list)
{
	const Trimmed_surface_t *ts = t->tsurf;
	int n = ts->npt, *start, *to = out_edges(ts, &start);
	guint8 *on = g_new0(guint8, (size_t)n + 1);

	if (list)
		t->edges = g_new(int, 2 * (size_t)start[n + 1] + 2);
	for (int a = 1; a <= n; a++)
		for (int e = start[a]; e < start[a + 1]; e++) {
			int b = to[e], twin = 0;
			for (int f = start[b]; f < start[b + 1] && !twin; f++)
				twin = to[f] == a;
			if (!twin)
				on[a] = on[b] = 1;
			if (list && (!twin || a < b)) {
				t->edges[2 * t->nedges] = a;
				t->edges[2 * t->nedges + 1] = b;
				t->nedges++;
			}
		}
	t->trim = g_new(double, 2 * (size_t)n + 2);
	for (int i = 1; i <= n; i++) {
		const point_r2 *q = &ts->domain.pt[i];
		if (!on[i]
		    || (skip_border
		        && (q->x <= 0 || q->x >= 1 || q->y <= 0 || q->y >= 1)))
			continue;
		t->trim[2 * t->ntrim] = q->x;
		t->trim[2 * t->ntrim + 1] = q->y;
		t->ntrim++;
	}
	g_free(start);
	g_free(to);
	g_free(on);
}

/* Copy what the library reported into the result the views read. */
static void
tess_fill_report(DeditTess *t, const Trim_tess_report *r)
{
	const Trimmed_surface_t *ts = t->tsurf;

	t->bound = r->bound;
	t->sample_crt = r->sample_crt;
	t->iso_u = r->iso_u;
	t->iso_v = r->iso_v;
	if (ts) {
		t->ntriangles = count_triangles(ts);
		if (ts->grid) {
			t->iso_u = ts->grid->nu;
			t->iso_v = ts->grid->nv;
		}
	}
	if (r->nbad > 0 && r->bad) {
		t->nbad = r->nbad;
		t->bad = g_new(double, 4 * (size_t)r->nbad);
		for (int k = 0; k < r->nbad; k++) {
			t->bad[4 * k] = r->bad[k][0].x;
			t->bad[4 * k + 1] = r->bad[k][0].y;
			t->bad[4 * k + 2] = r->bad[k][1].x;
			t->bad[4 * k + 3] = r->bad[k][1].y;
		}
	}
}

static gboolean
raster_view_ok(const DeditRasterView *rv)
{
	return rv->w >= 1 && rv->h >= 1 && rv->w <= 16384 && rv->h <= 16384;
}

/* The domain pane's side of a tessellation: trim points and the masks.
 * It only reads the domain half of tsurf, which the mapping leaves
 * alone, so it runs on a second thread beside Trim_new_surface(); the
 * mapping's thread then takes the grid and the last part of the mesh
 * edges (into a mask of its own: two threads never write one byte). */
typedef struct {
	DeditTess *t;
	gboolean skip_border;
	int split; /* edges [0, split) here, the rest on the mapping's side */
	cairo_surface_t *rest; /* the mapping side's part of the mesh */
} DomainJob;

/* Part of the mesh edges into a new mask of the pane's size. */
static cairo_surface_t *
mesh_part(const DeditTess *t, int from, int to)
{
	const DeditRasterView *rv = &t->raster;
	struct dedit_raster_xform x = { rv->ox, rv->oy, rv->s };
	cairo_surface_t *m
	    = cairo_image_surface_create(CAIRO_FORMAT_A8, rv->w, rv->h);
	int n;
	const int *e = dedit_tess_edges(t, &n);

	to = MIN(to, n);
	if (from < to)
		dedit_raster_edges(
		    m, &x, t->tsurf->domain.pt, e + 2 * from, to - from);
	return m;
}

static gpointer
domain_run(gpointer data)
{
	DomainJob *d = data;
	DeditTess *t = d->t;
	const DeditRasterView *rv = &t->raster;
	struct dedit_raster_xform x = { rv->ox, rv->oy, rv->s };
	gboolean listed = t->tsurf->domain.seg && t->tsurf->nseg > 0;

	if (!raster_view_ok(rv)) {
		find_edges(t, d->skip_border, !listed);
		return NULL;
	}
	/* The library's segments are the edges, each once: start on them
	 * at once; without them the edges come from the polygons first. */
	if (listed)
		t->mesh_mask = mesh_part(t, 0, d->split);
	find_edges(t, d->skip_border, !listed);
	if (!listed)
		t->mesh_mask = mesh_part(t, 0, G_MAXINT);
	if (t->ntrim) {
		t->trim_mask
		    = cairo_image_surface_create(CAIRO_FORMAT_A8, rv->w, rv->h);
		dedit_raster_boxes(
		    t->trim_mask, &x, t->trim, t->ntrim, rv->point_size);
	}
	return NULL;
}

/* The grid mask, on the mapping's thread. */
static void
grid_run(DeditTess *t)
{
	const Grid_par_t *g = t->tsurf->grid;
	const DeditRasterView *rv = &t->raster;
	struct dedit_raster_xform x = { rv->ox, rv->oy, rv->s };

	if (!g || !raster_view_ok(rv))
		return;
	t->grid_mask
	    = cairo_image_surface_create(CAIRO_FORMAT_A8, rv->w, rv->h);
	dedit_raster_grid(
	    t->grid_mask, &x, g->u, g->nu, g->v, g->nv, rv->grid_width);
}

/* Map the surface; meanwhile a second thread prepares the domain.  The
 * split of the edges balances the two (measured: finding the trim points
 * costs about as much as the mapping). */
static void
map_and_prepare(DeditTess *t, Trimmed_nurbs_t *tn)
{
	gboolean listed = t->tsurf->domain.seg && t->tsurf->nseg > 0;
	DomainJob d
	    = { t, tn->tree.holes, listed ? t->tsurf->nseg * 3 / 5 : 0, NULL };
	GThread *th = g_thread_try_new("dedit-domain", domain_run, &d, NULL);

	Trim_new_surface(tn->nurbs, t->tsurf);
	grid_run(t);
	if (listed && raster_view_ok(&t->raster))
		d.rest = mesh_part(t, d.split, G_MAXINT);
	if (th)
		g_thread_join(th);
	else
		domain_run(&d);
	if (d.rest) {
		dedit_raster_merge(t->mesh_mask, d.rest);
		cairo_surface_destroy(d.rest);
	}
}

static DeditTess *
tess_run(const TessJob *job)
{
	DeditTess *t = g_new0(DeditTess, 1);
	Trim_tess_report report;
	Trim_par_t par;
	gint64 t0 = g_get_monotonic_time();
	Trimmed_nurbs_t *tn = job->geom->tnurbs;
	const DeditParams *p = &job->params;

	memset(&report, 0, sizeof(report));
	t->generation = job->generation;
	t->geom = dedit_geometry_ref(job->geom);
	t->requested_at = job->requested_at;
	t->raster = job->raster;
	Trim_error_clear();
	Trim_set_params(p->sub, p->nu, p->nv, p->srt, p->crt, &par);
	t->params = *p;
	t->error = Trim_triangulation_ex(tn, &par, &t->tsurf, &report);
	if (t->error == 0 && t->tsurf && t->tsurf->domain.pt)
		map_and_prepare(t, tn);
	else if (t->error == 0 && t->tsurf)
		Trim_new_surface(tn->nurbs, t->tsurf);
	if (t->error)
		t->message = g_strdup(Trim_error_msg());
	t->tess_ms = (double)(g_get_monotonic_time() - t0) / 1000.0;
	tess_fill_report(t, &report);
	Trim_tess_report_free(&report);
	return t;
}

static void
tess_thread(
    GTask *task, gpointer source, gpointer data, GCancellable *cancellable)
{
	g_task_return_pointer(task, tess_run(data), (GDestroyNotify)tess_free);
}

static void start_worker(DeditDocument *doc, gint64 requested_at);

static void
install(DeditDocument *doc, DeditTess *t)
{
	DeditTess *old = doc->tess;

	/* The views borrow the tessellation: they switch to the new one in
	 * their "changed" handlers, only then is the old one freed. */
	doc->tess = t;
	doc->shown = t->generation;
	t->delivered_at = g_get_monotonic_time();
	g_signal_emit(doc, signals[SIGNAL_CHANGED], 0);
	tess_free(old);
}

static void
tess_done(GObject *source, GAsyncResult *res, gpointer data)
{
	DeditDocument *doc = DEDIT_DOCUMENT(source);
	DeditTess *t = g_task_propagate_pointer(G_TASK(res), NULL);

	doc->busy = FALSE;
	if (t && t->generation > doc->shown)
		install(doc, t);
	else
		tess_free(t);
	if (doc->pending) {
		doc->pending = FALSE;
		start_worker(doc, doc->pending_at);
	}
}

static void
start_worker(DeditDocument *doc, gint64 requested_at)
{
	TessJob *job;
	GTask *task;

	if (!doc->geom)
		return;
	job = g_new0(TessJob, 1);
	job->geom = dedit_geometry_ref(doc->geom);
	job->params = doc->params;
	job->raster = doc->raster;
	job->generation = doc->requested;
	job->requested_at = requested_at;
	doc->busy = TRUE;
	task = g_task_new(doc, NULL, tess_done, NULL);
	g_task_set_task_data(task, job, job_free);
	g_task_run_in_thread(task, tess_thread);
	g_object_unref(task);
}

/* A mesh needs no tessellation: deliver it at once, borrowed. */
static void
install_mesh(DeditDocument *doc, gint64 requested_at)
{
	DeditTess *t = g_new0(DeditTess, 1);
	const Trimmed_surface_t *m = doc->geom->mesh;

	t->generation = doc->requested;
	t->geom = dedit_geometry_ref(doc->geom);
	t->tsurf = (Trimmed_surface_t *)m;
	t->borrowed = TRUE;
	t->requested_at = requested_at;
	t->bound = -1.0;
	t->ntriangles = count_triangles(m);
	install(doc, t);
}

static void
request(DeditDocument *doc)
{
	gint64 now = g_get_monotonic_time();

	doc->requested++;
	if (doc->geom && doc->geom->mesh) {
		install_mesh(doc, now);
		return;
	}
	if (doc->busy) {
		doc->pending = TRUE;
		doc->pending_at = now;
		return;
	}
	start_worker(doc, now);
}

/* ------------------------------------------------------------------
 * The editing model
 * ---------------------------------------------------------------- */

/* Every change of the model (edit, drag update, undo) becomes a new
 * immutable geometry: the worker may still hold the old one. */
static void
model_notify_cb(DeditModel *model, gpointer data)
{
	DeditDocument *doc = data;
	Trimmed_nurbs_t *tn = dedit_model_to_trimmed_nurbs(model);

	if (tn)
		dedit_document_set_geometry(doc, dedit_geometry_new_tnurbs(tn));
}

static void
install_model(DeditDocument *doc, DeditModel *take)
{
	if (doc->model) {
		dedit_model_set_notify(doc->model, NULL, NULL);
		dedit_model_free(doc->model);
	}
	doc->model = take;
	if (take)
		dedit_model_set_notify(take, model_notify_cb, doc);
}

DeditModel *
dedit_document_get_model(DeditDocument *doc)
{
	return doc->model;
}

void
dedit_document_set_model(DeditDocument *doc, DeditModel *take, const char *path)
{
	char *p = g_strdup(path);

	g_free(doc->path);
	doc->path = p;
	install_model(doc, take);
	if (take)
		model_notify_cb(take, doc);
}

gboolean
dedit_document_save(DeditDocument *doc, const char *path, GError **error)
{
	char *p;

	if (!doc->model) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_FWRITE, "%s",
		    _("A mesh cannot be saved as a trimmed surface."));
		return FALSE;
	}
	if (!dedit_model_save(doc->model, path, error))
		return FALSE;
	p = g_strdup(path);
	g_free(doc->path);
	doc->path = p;
	g_signal_emit(doc, signals[SIGNAL_GEOMETRY_CHANGED], 0);
	return TRUE;
}

/* ------------------------------------------------------------------
 * Loading
 * ---------------------------------------------------------------- */

static void
remember_error(DeditDocument *doc, const char *path)
{
	const Trim_error_t *e = &_trim_error;

	g_strlcpy(
	    doc->err_file, e->file[0] ? e->file : path, sizeof(doc->err_file));
	doc->err_line = e->line;
	doc->err_column = e->column;
}

/* The file as what its content says it is (Trim_file_kind), whatever
 * its name. */
static DeditGeometry *
read_geometry(const char *path, int *rc)
{
	Trim_file_kind_t kind = Trim_file_kind(path);

	if (kind == TRIM_FILE_UNREADABLE) {
		*rc = Trim_error_number();
		return NULL;
	} else if (kind == TRIM_FILE_DB) {
		nurbs_surface *n = NULL;
		Trimmed_nurbs_t *tn;

		*rc = Trim_read_nurbs_file(path, &n);
		if (*rc)
			return NULL;
		/* An untrimmed surface: the whole square active. */
		tn = Trim_new_trimmed_nurbs_from(n);
		Trim_free_nurbs(n);
		return tn ? dedit_geometry_new_tnurbs(tn) : NULL;
	} else if (kind == TRIM_FILE_MESH) {
		Trimmed_surface_t *m = NULL;

		*rc = Trim_read_mesh_file(path, &m);
		return *rc ? NULL : dedit_geometry_new_mesh(m);
	} else {
		Trimmed_nurbs_t *tn = NULL;

		*rc = Trim_read_trimmed_nurbs_file(path, &tn);
		return *rc ? NULL : dedit_geometry_new_tnurbs(tn);
	}
}

gboolean
dedit_document_load(DeditDocument *doc, const char *path, GError **error)
{
	DeditGeometry *g;
	int rc = 0;

	g_return_val_if_fail(DEDIT_IS_DOCUMENT(doc), FALSE);
	Trim_error_clear();
	g = read_geometry(path, &rc);
	if (!g) {
		remember_error(doc, path);
		g_set_error(error, DEDIT_ERROR, rc ? rc : _TRIM_ERR_FREAD, "%s",
		    Trim_error_msg());
		return FALSE;
	}
	if (g->tnurbs) {
		GError *e = NULL;
		DeditModel *m
		    = dedit_model_new_from_trimmed_nurbs(g->tnurbs, NULL, &e);
		if (!m) {
			g_propagate_error(error, e);
			dedit_geometry_unref(g);
			doc->err_line = doc->err_column = 0;
			g_strlcpy(doc->err_file, path, sizeof(doc->err_file));
			return FALSE;
		}
		install_model(doc, m);
	} else {
		install_model(doc, NULL);
	}
	g_free(doc->path);
	doc->path = g_strdup(path);
	dedit_geometry_unref(doc->geom);
	doc->geom = g;
	dedit_document_default_params(doc, &doc->params);
	g_signal_emit(doc, signals[SIGNAL_GEOMETRY_CHANGED], 0);
	request(doc);
	return TRUE;
}

void
dedit_document_last_error_position(
    DeditDocument *doc, const char **file, int *line, int *column)
{
	*file = doc->err_file;
	*line = doc->err_line;
	*column = doc->err_column;
}

/* ------------------------------------------------------------------
 * Accessors
 * ---------------------------------------------------------------- */

const char *
dedit_document_get_path(DeditDocument *doc)
{
	return doc->path;
}

DeditGeometry *
dedit_document_get_geometry(DeditDocument *doc)
{
	return doc->geom;
}

void
dedit_document_set_geometry(DeditDocument *doc, DeditGeometry *take)
{
	dedit_geometry_unref(doc->geom);
	doc->geom = take;
	g_signal_emit(doc, signals[SIGNAL_GEOMETRY_CHANGED], 0);
	request(doc);
}

const DeditParams *
dedit_document_get_params(DeditDocument *doc)
{
	return &doc->params;
}

void
dedit_document_set_params(DeditDocument *doc, const DeditParams *par)
{
	if (memcmp(par, &doc->params, sizeof(*par)) == 0 && doc->requested)
		return;
	doc->params = *par;
	request(doc);
}

void
dedit_document_default_params(DeditDocument *doc, DeditParams *par)
{
	double diag = doc->geom ? doc->geom->diag : 1.0;

	par->sub = _TRIM_ADAPTIVE;
	par->nu = par->nv = 20;
	par->srt = 0.5 * diag / 200.0;
	par->crt = diag / 30.0;
}

void
dedit_document_set_raster_view(DeditDocument *doc, const DeditRasterView *rv)
{
	doc->raster = *rv;
}

const int *
dedit_tess_edges(const DeditTess *t, int *n)
{
	const Trimmed_surface_t *ts = t->tsurf;

	if (ts && ts->domain.seg && ts->nseg > 0) {
		*n = ts->nseg;
		return &ts->domain.seg[1][0];
	}
	*n = t->nedges;
	return t->edges;
}

const DeditTess *
dedit_document_get_tess(DeditDocument *doc)
{
	return doc->tess;
}

gboolean
dedit_document_is_busy(DeditDocument *doc)
{
	return doc->busy || doc->pending;
}

guint
dedit_document_get_requested(DeditDocument *doc)
{
	return doc->requested;
}

void
dedit_document_wait(DeditDocument *doc)
{
	while (dedit_document_is_busy(doc))
		g_main_context_iteration(NULL, TRUE);
}

/* ------------------------------------------------------------------
 * GObject
 * ---------------------------------------------------------------- */

static void
dedit_document_finalize(GObject *object)
{
	DeditDocument *doc = DEDIT_DOCUMENT(object);

	g_free(doc->path);
	install_model(doc, NULL);
	dedit_geometry_unref(doc->geom);
	tess_free(doc->tess);
	G_OBJECT_CLASS(dedit_document_parent_class)->finalize(object);
}

static void
dedit_document_class_init(DeditDocumentClass *klass)
{
	GObjectClass *oc = G_OBJECT_CLASS(klass);

	oc->finalize = dedit_document_finalize;
	/* A new tessellation is available (dedit_document_get_tess()). */
	signals[SIGNAL_CHANGED]
	    = g_signal_new("changed", G_TYPE_FROM_CLASS(klass),
	        G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
	/* The geometry or the file changed (load, edit, undo). */
	signals[SIGNAL_GEOMETRY_CHANGED]
	    = g_signal_new("geometry-changed", G_TYPE_FROM_CLASS(klass),
	        G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
}

static void
dedit_document_init(DeditDocument *doc)
{
	doc->params.sub = _TRIM_ADAPTIVE;
	doc->params.nu = doc->params.nv = 20;
	doc->params.srt = 0.01;
	doc->params.crt = 0.03;
}

DeditDocument *
dedit_document_new(void)
{
	return g_object_new(DEDIT_TYPE_DOCUMENT, NULL);
}
