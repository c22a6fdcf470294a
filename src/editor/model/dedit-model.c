/* dedit-model.c - the editor's document: loops, edits, drags, undo.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every edit follows one protocol: check the arguments (nothing changes
 * on failure), edit_begin() (keeps a snapshot of the state before, unless
 * a drag already holds one), change the loops, edit_end() (records the
 * step, unless inside a drag, and tells the GUI).  Loops held by a
 * snapshot are shared, so a loop is copied before it is changed unless
 * the document holds the only reference (writable_loop()); the many
 * updates of one drag therefore copy the dragged loop once.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <glib/gi18n-lib.h>

#include "dedit-geom.h"
#include "dedit-history.h"
#include "dedit-model.h"
#include "dedit-tree.h"

#define HISTORY_LIMIT 1000

struct dedit_model {
	nurbs_surface *surface; /* owned, never changes */
	GPtrArray *loops; /* DeditLoop, one reference each */
	gboolean outside_active;
	guint next_id;
	guint64 serial; /* of the current state */
	guint64 last_serial; /* the largest serial handed out */
	guint64 saved_serial;
	guint64 revision;
	DeditHistory *history;

	DeditSnapshot *pending; /* state before the edit or drag going on */
	gboolean in_drag;
	gboolean drag_changed;

	DeditModelNotify notify;
	gpointer notify_data;

	/* The rebuilt tree, valid while tree_revision == revision. */
	guint64 tree_revision;
	int *parent;
	int *depth;
};

/* ==== Construction ================================================== */

static DeditModel *
model_alloc(const nurbs_surface *surface)
{
	DeditModel *m = g_new0(DeditModel, 1);

	m->surface = dedit_surface_copy(surface);
	m->loops
	    = g_ptr_array_new_with_free_func((GDestroyNotify)dedit_loop_unref);
	m->outside_active = TRUE;
	m->next_id = 1;
	m->history = dedit_history_new(HISTORY_LIMIT);
	m->tree_revision = G_MAXUINT64;
	return m;
}

DeditModel *
dedit_model_new_from_surface(const nurbs_surface *surface, GError **error)
{
	if (!dedit_surface_check(surface, error))
		return NULL;
	return model_alloc(surface);
}

static void ensure_tree(DeditModel *m);

DeditModel *
dedit_model_new_from_trimmed_nurbs(
    const Trimmed_nurbs_t *tnurbs, gboolean *tree_differs, GError **error)
{
	if (tree_differs)
		*tree_differs = FALSE;
	if (!tnurbs) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("There is no trimmed surface."));
		return NULL;
	}
	if (!dedit_surface_check(tnurbs->nurbs, error))
		return NULL;
	DeditModel *m = model_alloc(tnurbs->nurbs);
	GArray *file_parent = g_array_new(FALSE, FALSE, sizeof(int));
	if (!dedit_tree_import(
	        &tnurbs->tree, &m->next_id, m->loops, file_parent, error)) {
		g_array_unref(file_parent);
		dedit_model_free(m);
		return NULL;
	}
	m->outside_active = tnurbs->tree.holes ? TRUE : FALSE;
	ensure_tree(m);
	for (guint i = 0; tree_differs && i < file_parent->len; i++)
		if (g_array_index(file_parent, int, i) != m->parent[i])
			*tree_differs = TRUE;
	g_array_unref(file_parent);
	return m;
}

void
dedit_model_free(DeditModel *model)
{
	if (!model)
		return;
	dedit_surface_free(model->surface);
	g_ptr_array_unref(model->loops);
	dedit_history_free(model->history);
	dedit_snapshot_free(model->pending);
	g_free(model->parent);
	g_free(model->depth);
	g_free(model);
}

void
dedit_model_set_notify(
    DeditModel *model, DeditModelNotify notify, gpointer user_data)
{
	model->notify = notify;
	model->notify_data = user_data;
}

guint64
dedit_model_revision(const DeditModel *model)
{
	return model->revision;
}

const nurbs_surface *
dedit_model_get_surface(const DeditModel *model)
{
	return model->surface;
}

/* ==== Reading ======================================================= */

int
dedit_model_n_loops(const DeditModel *model)
{
	return (int)model->loops->len;
}

const DeditLoop *
dedit_model_loop_nth(const DeditModel *model, int i)
{
	if (i < 0 || i >= (int)model->loops->len)
		return NULL;
	return g_ptr_array_index(model->loops, i);
}

int
dedit_model_loop_index(const DeditModel *model, guint id)
{
	for (guint i = 0; i < model->loops->len; i++)
		if (((DeditLoop *)g_ptr_array_index(model->loops, i))->id == id)
			return (int)i;
	return -1;
}

const DeditLoop *
dedit_model_loop_by_id(const DeditModel *model, guint id)
{
	return dedit_model_loop_nth(model, dedit_model_loop_index(model, id));
}

gboolean
dedit_model_get_outside_active(const DeditModel *model)
{
	return model->outside_active;
}

static void
ensure_tree(DeditModel *m)
{
	if (m->tree_revision == m->revision && m->parent)
		return;
	int n = (int)m->loops->len;
	g_free(m->parent);
	g_free(m->depth);
	m->parent = g_new(int, MAX(n, 1));
	m->depth = g_new(int, MAX(n, 1));
	dedit_tree_build(
	    (DeditLoop *const *)m->loops->pdata, n, m->parent, m->depth);
	m->tree_revision = m->revision;
}

int
dedit_model_loop_depth(DeditModel *model, guint id)
{
	int i = dedit_model_loop_index(model, id);

	if (i < 0)
		return -1;
	ensure_tree(model);
	return model->depth[i];
}

guint
dedit_model_loop_parent(DeditModel *model, guint id)
{
	int i = dedit_model_loop_index(model, id);

	if (i < 0)
		return 0;
	ensure_tree(model);
	if (model->parent[i] < 0)
		return 0;
	return ((DeditLoop *)g_ptr_array_index(model->loops, model->parent[i]))
	    ->id;
}

gboolean
dedit_model_loop_is_hole(DeditModel *model, guint id)
{
	int d = dedit_model_loop_depth(model, id);

	if (d < 0)
		return FALSE;
	return model->outside_active ? d % 2 == 0 : d % 2 == 1;
}

gboolean
dedit_model_point_active(DeditModel *model, point_r2 p)
{
	int around = 0;

	/* Each loop around p flips active and removed. */
	for (guint i = 0; i < model->loops->len; i++) {
		const DeditLoop *l = g_ptr_array_index(model->loops, i);
		if (l->nsamp >= 3
		    && dedit_geom_point_in_polygon(p, l->samp, l->nsamp) > 0)
			around++;
	}
	return model->outside_active ? around % 2 == 0 : around % 2 == 1;
}

/* ==== Conversion ==================================================== */

Trimmed_nurbs_t *
dedit_model_to_trimmed_nurbs(DeditModel *model)
{
	ensure_tree(model);
	return dedit_tree_export(model->surface,
	    (DeditLoop *const *)model->loops->pdata, (int)model->loops->len,
	    model->parent, model->outside_active);
}

void
dedit_model_free_trimmed_nurbs(Trimmed_nurbs_t *tnurbs)
{
	dedit_tree_free_trimmed(tnurbs);
}

gboolean
dedit_model_equal(const DeditModel *a, const DeditModel *b)
{
	if (a->outside_active != b->outside_active
	    || a->loops->len != b->loops->len
	    || !dedit_surface_equal(a->surface, b->surface))
		return FALSE;
	for (guint i = 0; i < a->loops->len; i++)
		if (!dedit_loop_equal(g_ptr_array_index(a->loops, i),
		        g_ptr_array_index(b->loops, i)))
			return FALSE;
	return TRUE;
}

/* ==== The edit protocol ============================================= */

static DeditSnapshot *
snapshot_of(const DeditModel *m, const char *label)
{
	return dedit_snapshot_new((DeditLoop *const *)m->loops->pdata,
	    (int)m->loops->len, m->outside_active, m->next_id, m->serial,
	    label);
}

/* Put the document in the state snap holds (which stays the caller's). */
static void
restore(DeditModel *m, const DeditSnapshot *snap)
{
	g_ptr_array_set_size(m->loops, 0);
	for (guint i = 0; i < snap->loops->len; i++)
		g_ptr_array_add(m->loops,
		    dedit_loop_ref(g_ptr_array_index(snap->loops, i)));
	m->outside_active = snap->outside_active;
	m->next_id = snap->next_id;
	m->serial = snap->serial;
}

static void
changed(DeditModel *m)
{
	m->revision++;
	if (m->notify)
		m->notify(m, m->notify_data);
}

static void
edit_begin(DeditModel *m, const char *label)
{
	if (m->in_drag) {
		if (!m->drag_changed) {
			m->drag_changed = TRUE;
			m->serial = ++m->last_serial;
		}
		return;
	}
	m->pending = snapshot_of(m, label);
	m->serial = ++m->last_serial;
}

static void
edit_end(DeditModel *m)
{
	if (!m->in_drag) {
		dedit_history_push(m->history, m->pending);
		m->pending = NULL;
	}
	changed(m);
}

/* Loop i, safe to change in place. */
static DeditLoop *
writable_loop(DeditModel *m, int i)
{
	DeditLoop *l = g_ptr_array_index(m->loops, i);

	if (g_atomic_int_get(&l->ref) > 1) {
		DeditLoop *c = dedit_loop_copy(l);
		dedit_loop_unref(l);
		g_ptr_array_index(m->loops, i) = c;
		l = c;
	}
	return l;
}

/* Index of loop id, or -1 with *error set. */
static int
find_loop(const DeditModel *m, guint id, GError **error)
{
	int i = dedit_model_loop_index(m, id);

	if (i < 0)
		g_set_error(error, DEDIT_MODEL_ERROR,
		    DEDIT_MODEL_ERROR_NOT_FOUND,
		    _("There is no trimming curve number %u."), id);
	return i;
}

static gboolean
bad_index(const DeditLoop *l, int index, GError **error)
{
	if (index >= 0 && index < l->npts)
		return FALSE;
	g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
	    _("Trimming curve %u has no point %d."), l->id, index);
	return TRUE;
}

static gboolean
bad_point(point_r2 p, GError **error)
{
	if (isfinite(p.x) && isfinite(p.y))
		return FALSE;
	g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
	    _("A point has a coordinate that is not a number."));
	return TRUE;
}

/* ==== Edits ========================================================= */

gboolean
dedit_model_move_point(
    DeditModel *model, guint id, int index, point_r2 p, GError **error)
{
	int i = find_loop(model, id, error);

	if (i < 0 || bad_index(g_ptr_array_index(model->loops, i), index, error)
	    || bad_point(p, error))
		return FALSE;
	const DeditLoop *l = g_ptr_array_index(model->loops, i);
	if (l->pts[index].x == p.x && l->pts[index].y == p.y)
		return TRUE; /* no change, no step */
	edit_begin(model, _("Move point"));
	dedit_loop_set_point(writable_loop(model, i), index, p);
	edit_end(model);
	return TRUE;
}

gboolean
dedit_model_insert_point(DeditModel *model, guint id, int seg, double f,
    int *new_index, GError **error)
{
	int i = find_loop(model, id, error);

	if (i < 0)
		return FALSE;
	const DeditLoop *l = g_ptr_array_index(model->loops, i);
	/* A polyline's last segment closes it; a NURBS control polygon is
	 * open. */
	int nseg = l->kind == DEDIT_LOOP_NURBS ? l->npts - 1 : l->npts;
	if (seg < 0 || seg >= nseg || !isfinite(f)) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("Trimming curve %u has no segment %d."), id, seg);
		return FALSE;
	}
	edit_begin(model, _("Insert point"));
	int k = dedit_loop_insert(writable_loop(model, i), seg, f);
	edit_end(model);
	if (new_index)
		*new_index = k;
	return TRUE;
}

static int
by_index_desc(const void *a, const void *b)
{
	int x = *(const int *)a, y = *(const int *)b;

	return (x < y) - (x > y);
}

/* The distinct indices[0..n-1], largest first, in a new array; *count
 * receives how many.  NULL with *error set on an index out of range. */
static int *
distinct_indices(
    const DeditLoop *l, const int *indices, int n, int *count, GError **error)
{
	int *sorted = g_new(int, MAX(n, 1));
	int k = 0;

	for (int j = 0; j < n; j++) {
		if (bad_index(l, indices[j], error)) {
			g_free(sorted);
			return NULL;
		}
		sorted[j] = indices[j];
	}
	qsort(sorted, (size_t)n, sizeof *sorted, by_index_desc);
	for (int j = 0; j < n; j++)
		if (k == 0 || sorted[k - 1] != sorted[j])
			sorted[k++] = sorted[j];
	*count = k;
	return sorted;
}

static gboolean
nurbs_delete_problem(const DeditLoop *l, const int *del, int k, GError **error)
{
	if (l->npts - k <= l->deg) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("A NURBS curve of degree %d needs more than %d "
		      "control points."),
		    l->deg, l->deg);
		return TRUE;
	}
	for (int j = 0; j < k && dedit_loop_ends_tied(l); j++) {
		if (del[j] == 0 || del[j] == l->npts - 1) {
			g_set_error(error, DEDIT_MODEL_ERROR,
			    DEDIT_MODEL_ERROR_INVALID,
			    _("The end points of a closed NURBS curve "
			      "cannot be deleted."));
			return TRUE;
		}
	}
	return FALSE;
}

gboolean
dedit_model_delete_points(
    DeditModel *model, guint id, const int *indices, int n, GError **error)
{
	int i = find_loop(model, id, error), k = 0;

	if (i < 0)
		return FALSE;
	const DeditLoop *l = g_ptr_array_index(model->loops, i);
	int *del = distinct_indices(l, indices, MAX(n, 0), &k, error);
	if (!del)
		return FALSE;
	if (l->kind == DEDIT_LOOP_NURBS
	    && nurbs_delete_problem(l, del, k, error)) {
		g_free(del);
		return FALSE;
	}
	if (k > 0) {
		edit_begin(model, _("Delete points"));
		if (k == l->npts) {
			g_ptr_array_remove_index(model->loops, (guint)i);
		} else {
			DeditLoop *w = writable_loop(model, i);
			for (int j = 0; j < k; j++) /* largest index first */
				dedit_loop_remove(w, del[j]);
		}
		edit_end(model);
	}
	g_free(del);
	return TRUE;
}

gboolean
dedit_model_delete_loop(DeditModel *model, guint id, GError **error)
{
	int i = find_loop(model, id, error);

	if (i < 0)
		return FALSE;
	edit_begin(model, _("Delete curve"));
	g_ptr_array_remove_index(model->loops, (guint)i);
	edit_end(model);
	return TRUE;
}

static gboolean
bad_points(const point_r2 *pts, int n, GError **error)
{
	if (n < 1 || n > 10000000 || !pts) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("A trimming curve needs at least one point."));
		return TRUE;
	}
	for (int j = 0; j < n; j++)
		if (bad_point(pts[j], error))
			return TRUE;
	return FALSE;
}

static void
add_loop(DeditModel *model, DeditLoop *loop, const char *label, guint *id)
{
	edit_begin(model, label);
	model->next_id++;
	g_ptr_array_add(model->loops, loop);
	edit_end(model);
	if (id)
		*id = loop->id;
}

gboolean
dedit_model_add_polyline(
    DeditModel *model, const point_r2 *pts, int n, guint *id, GError **error)
{
	if (bad_points(pts, n, error))
		return FALSE;
	if (n > 1 && pts[0].x == pts[n - 1].x && pts[0].y == pts[n - 1].y)
		n--;
	add_loop(model, dedit_loop_new_polyline(model->next_id, pts, n),
	    _("Add curve"), id);
	return TRUE;
}

gboolean
dedit_model_add_nurbs(DeditModel *model, int deg, int n, const point_r2 *pts,
    const double *w, int nknots, const double *knots, guint *id, GError **error)
{
	if (bad_points(pts, n, error))
		return FALSE;
	if (!w || !knots || nknots < 1) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("A NURBS curve needs weights and knots."));
		return FALSE;
	}
	DeditLoop *loop = dedit_loop_new_nurbs(
	    model->next_id, deg, n, pts, w, nknots, knots, error);
	if (!loop)
		return FALSE;
	add_loop(model, loop, _("Add curve"), id);
	return TRUE;
}

/* The loop id as it was when the open drag began, or NULL. */
static const DeditLoop *
drag_original(const DeditModel *m, guint id)
{
	if (!m->in_drag || !m->pending)
		return NULL;
	for (guint i = 0; i < m->pending->loops->len; i++) {
		const DeditLoop *l = g_ptr_array_index(m->pending->loops, i);
		if (l->id == id)
			return l;
	}
	return NULL;
}

gboolean
dedit_model_transform_loop(DeditModel *model, guint id, double dx, double dy,
    double scale, double angle, GError **error)
{
	int i = find_loop(model, id, error);

	if (i < 0)
		return FALSE;
	if (!isfinite(dx) || !isfinite(dy) || !isfinite(angle) || !(scale > 0.0)
	    || !isfinite(scale)) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("The move, scale or rotation is not valid."));
		return FALSE;
	}
	const DeditLoop *orig = drag_original(model, id);
	edit_begin(model, _("Transform curve"));
	DeditLoop *l;
	if (orig) {
		/* From the drag's start: replace by a transformed original. */
		l = dedit_loop_copy(orig);
		dedit_loop_unref(g_ptr_array_index(model->loops, i));
		g_ptr_array_index(model->loops, i) = l;
	} else
		l = writable_loop(model, i);
	dedit_loop_transform(l, dedit_loop_centre(l), dx, dy, scale, angle);
	edit_end(model);
	return TRUE;
}

gboolean
dedit_model_set_weight(
    DeditModel *model, guint id, int index, double weight, GError **error)
{
	int i = find_loop(model, id, error);

	if (i < 0)
		return FALSE;
	const DeditLoop *l = g_ptr_array_index(model->loops, i);
	if (l->kind != DEDIT_LOOP_NURBS || bad_index(l, index, error)
	    || !(weight > 0.0) || !isfinite(weight)) {
		if (error && !*error)
			g_set_error(error, DEDIT_MODEL_ERROR,
			    DEDIT_MODEL_ERROR_INVALID,
			    _("Weights belong to NURBS curves and must "
			      "be greater than 0."));
		return FALSE;
	}
	if (l->w[index] == weight)
		return TRUE;
	gboolean tied = dedit_loop_ends_tied(l);
	edit_begin(model, _("Change weight"));
	DeditLoop *w = writable_loop(model, i);
	w->w[index] = weight;
	if (tied && (index == 0 || index == w->npts - 1))
		w->w[0] = w->w[w->npts - 1] = weight;
	dedit_loop_update(w);
	edit_end(model);
	return TRUE;
}

void
dedit_model_clear_trims(DeditModel *model)
{
	if (model->loops->len == 0 && model->outside_active)
		return;
	edit_begin(model, _("Remove all trims"));
	g_ptr_array_set_size(model->loops, 0);
	model->outside_active = TRUE;
	edit_end(model);
}

void
dedit_model_set_outside_active(DeditModel *model, gboolean active)
{
	active = active ? TRUE : FALSE;
	if (model->outside_active == active)
		return;
	edit_begin(model,
	    active ? _("Make the outside active")
	           : _("Make the outside removed"));
	model->outside_active = active;
	edit_end(model);
}

/* ==== Drags ========================================================= */

void
dedit_model_begin_drag(DeditModel *model, const char *label)
{
	if (model->in_drag)
		return;
	model->pending = snapshot_of(model, label ? label : _("Drag"));
	model->in_drag = TRUE;
	model->drag_changed = FALSE;
}

void
dedit_model_end_drag(DeditModel *model)
{
	if (!model->in_drag)
		return;
	model->in_drag = FALSE;
	if (model->drag_changed)
		dedit_history_push(model->history, model->pending);
	else
		dedit_snapshot_free(model->pending);
	model->pending = NULL;
}

void
dedit_model_cancel_drag(DeditModel *model)
{
	if (!model->in_drag)
		return;
	model->in_drag = FALSE;
	if (model->drag_changed) {
		restore(model, model->pending);
		changed(model);
	}
	dedit_snapshot_free(model->pending);
	model->pending = NULL;
}

gboolean
dedit_model_in_drag(const DeditModel *model)
{
	return model->in_drag;
}

/* ==== Undo and redo ================================================= */

gboolean
dedit_model_can_undo(const DeditModel *model)
{
	return dedit_history_n_undo(model->history) > 0
	    || (model->in_drag && model->drag_changed);
}

gboolean
dedit_model_can_redo(const DeditModel *model)
{
	return !model->in_drag && dedit_history_n_redo(model->history) > 0;
}

const char *
dedit_model_undo_label(const DeditModel *model)
{
	if (model->in_drag && model->drag_changed)
		return model->pending->label;
	return dedit_history_undo_label(model->history);
}

const char *
dedit_model_redo_label(const DeditModel *model)
{
	return model->in_drag ? NULL : dedit_history_redo_label(model->history);
}

/* One step of undo (or redo): the current state goes to the other list. */
static gboolean
travel(DeditModel *model, gboolean back)
{
	dedit_model_end_drag(model);
	DeditSnapshot *cur = snapshot_of(model, NULL);
	DeditSnapshot *to = back ? dedit_history_undo(model->history, cur)
	                         : dedit_history_redo(model->history, cur);
	if (!to)
		return FALSE;
	restore(model, to);
	dedit_snapshot_free(to);
	changed(model);
	return TRUE;
}

gboolean
dedit_model_undo(DeditModel *model)
{
	return travel(model, TRUE);
}

gboolean
dedit_model_redo(DeditModel *model)
{
	return travel(model, FALSE);
}

gboolean
dedit_model_is_modified(const DeditModel *model)
{
	return model->serial != model->saved_serial;
}

void
dedit_model_mark_saved(DeditModel *model)
{
	model->saved_serial = model->serial;
}

void
dedit_model_mark_modified(DeditModel *model)
{
	/* Serials count up from 0; this one is never reached. */
	model->saved_serial = G_MAXUINT64;
}

/* ==== Picking ======================================================= */

gboolean
dedit_model_pick_point(
    const DeditModel *model, point_r2 p, double tol, guint *id, int *index)
{
	double best = tol * tol;
	gboolean found = FALSE;

	for (guint i = 0; i < model->loops->len; i++) {
		const DeditLoop *l = g_ptr_array_index(model->loops, i);
		for (int j = 0; j < l->npts; j++) {
			double dx = l->pts[j].x - p.x, dy = l->pts[j].y - p.y;
			double d = dx * dx + dy * dy;
			if (d <= best && (!found || d < best)) {
				best = d;
				found = TRUE;
				if (id)
					*id = l->id;
				if (index)
					*index = j;
			}
		}
	}
	return found;
}

gboolean
dedit_model_pick_segment(const DeditModel *model, point_r2 p, double tol,
    guint *id, int *seg, double *f)
{
	double best = tol * tol, t;
	gboolean found = FALSE;

	for (guint i = 0; i < model->loops->len; i++) {
		const DeditLoop *l = g_ptr_array_index(model->loops, i);
		int nseg = l->kind == DEDIT_LOOP_NURBS ? l->npts - 1 : l->npts;
		for (int j = 0; j < nseg && l->npts > 1; j++) {
			double d = dedit_geom_dist2_segment(
			    p, l->pts[j], l->pts[(j + 1) % l->npts], &t);
			if (d <= best && (!found || d < best)) {
				best = d;
				found = TRUE;
				if (id)
					*id = l->id;
				if (seg)
					*seg = j;
				if (f)
					*f = t;
			}
		}
	}
	return found;
}

/* Squared distance from p to the curve of loop l (its polygon). */
static double
curve_dist2(const DeditLoop *l, point_r2 p)
{
	double best = INFINITY;

	for (int j = 0; j < l->nsamp; j++)
		best = fmin(best,
		    dedit_geom_dist2_segment(
		        p, l->samp[j], l->samp[(j + 1) % l->nsamp], NULL));
	return best;
}

guint
dedit_model_pick_loop(DeditModel *model, point_r2 p, double tol)
{
	double best = tol * tol;
	guint near = 0, inside = 0;
	int inside_depth = -1;

	ensure_tree(model);
	for (guint i = 0; i < model->loops->len; i++) {
		const DeditLoop *l = g_ptr_array_index(model->loops, i);
		double d = curve_dist2(l, p);
		if (d <= best && (near == 0 || d < best)) {
			best = d;
			near = l->id;
		}
		if (l->nsamp >= 3 && model->depth[i] > inside_depth
		    && dedit_geom_point_in_polygon(p, l->samp, l->nsamp) > 0) {
			inside = l->id;
			inside_depth = model->depth[i];
		}
	}
	return near ? near : inside;
}
