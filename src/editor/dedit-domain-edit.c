/* dedit-domain-edit.c - the editing half of the domain view: picking,
 * dragging, inserting and deleting points, drawing new loops, and the
 * overlay that shows the selection and the problems of the geometry.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The view never changes geometry itself: every edit goes to the
 * document's DeditModel, whose notify callback hands the document a new
 * geometry, which retessellates in the worker; the view redraws on the
 * document's "geometry-changed" and "changed" signals.  A drag is framed
 * by begin_drag / end_drag, so it is one undo step however many motion
 * events it had.
 */
#include "config.h"

#include <math.h>

#include <glib/gi18n.h>

#include "dedit-domain-private.h"
#include "model/dedit-model.h"
#include "model/dedit-validate.h"

/* Pick and snap distances, in pixels. */
#define PICK_PX 7.0
#define SNAP_PX 8.0
/* Regular snap grid when the tessellation has none. */
#define SNAP_STEP 0.05

enum { SIGNAL_SELECTION_CHANGED, SIGNAL_EDIT_MESSAGE, N_EDIT_SIGNALS };
static guint edit_signals[N_EDIT_SIGNALS];

void
dedit_domain_edit_class_init(GObjectClass *klass)
{
	/* selection-changed: the selected loop or point, or the tool. */
	edit_signals[SIGNAL_SELECTION_CHANGED]
	    = g_signal_new("selection-changed", G_TYPE_FROM_CLASS(klass),
	        G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
	/* edit-message (text): an edit was refused, or a tool hint. */
	edit_signals[SIGNAL_EDIT_MESSAGE] = g_signal_new("edit-message",
	    G_TYPE_FROM_CLASS(klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
	    G_TYPE_NONE, 1, G_TYPE_STRING);
}

static DeditModel *
model_of(DeditDomainView *view)
{
	return view->doc ? dedit_document_get_model(view->doc) : NULL;
}

static void
report(DeditDomainView *view, GError *error)
{
	if (!error)
		return;
	g_signal_emit(
	    view, edit_signals[SIGNAL_EDIT_MESSAGE], 0, error->message);
	g_error_free(error);
}

static void
selection_changed(DeditDomainView *view)
{
	g_signal_emit(view, edit_signals[SIGNAL_SELECTION_CHANGED], 0);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

/* ------------------------------------------------------------------
 * Coordinates and snapping
 * ---------------------------------------------------------------- */

static point_r2
event_point(DeditDomainView *view, double ex, double ey, Xform *x)
{
	point_r2 p;

	dedit_domain_view_xform(view, x);
	p.x = (ex - x->ox) / x->s;
	p.y = (x->oy - ey) / x->s;
	return p;
}

void
dedit_domain_view_to_widget(
    DeditDomainView *view, double u, double v, double *px, double *py)
{
	Xform x;

	dedit_domain_view_xform(view, &x);
	dedit_domain_to_dev(&x, u, v, px, py);
}

static point_r2
snap(DeditDomainView *view, const Xform *x, point_r2 p)
{
	DeditModel *m = model_of(view);
	const DeditTess *t = dedit_document_get_tess(view->doc);
	DeditSnap s = { 0 };
	point_r2 q;

	if (!view->snap || !m)
		return p;
	s.flags = view->snap;
	s.tol = SNAP_PX / x->s;
	s.step = SNAP_STEP;
	s.grid = t && t->tsurf ? t->tsurf->grid : NULL;
	s.knots_u = dedit_snap_knot_lines(
	    dedit_model_get_surface(m), 0, &s.n_knots_u);
	s.knots_v = dedit_snap_knot_lines(
	    dedit_model_get_surface(m), 1, &s.n_knots_v);
	q = dedit_snap_point(&s, p, NULL);
	g_free((double *)s.knots_u);
	g_free((double *)s.knots_v);
	return q;
}

void
dedit_domain_view_set_snap(DeditDomainView *view, guint snap_flags)
{
	view->snap = snap_flags;
}

/* ------------------------------------------------------------------
 * Selection and the edits behind keys and actions
 * ---------------------------------------------------------------- */

void
dedit_domain_view_get_selection(DeditDomainView *view, guint *loop, int *point)
{
	*loop = view->sel_loop;
	*point = view->sel_loop ? view->sel_point : -1;
}

void
dedit_domain_view_select(DeditDomainView *view, guint loop, int point)
{
	view->sel_loop = loop;
	view->sel_point = loop ? point : -1;
	selection_changed(view);
}

gboolean
dedit_domain_view_delete_selection(DeditDomainView *view)
{
	DeditModel *m = model_of(view);
	GError *e = NULL;
	guint id = view->sel_loop;
	int idx = view->sel_point;

	if (!m || !id)
		return FALSE;
	if (idx >= 0 && dedit_model_delete_points(m, id, &idx, 1, &e)) {
		const DeditLoop *l = dedit_model_loop_by_id(m, id);
		view->sel_point = l && l->npts ? MIN(idx, l->npts - 1) : -1;
	} else if (idx < 0 && dedit_model_delete_loop(m, id, &e)) {
		view->sel_loop = 0;
	}
	report(view, e);
	selection_changed(view);
	return TRUE;
}

gboolean
dedit_domain_view_insert_point(DeditDomainView *view)
{
	DeditModel *m = model_of(view);
	GError *e = NULL;
	int seg = MAX(view->sel_point, 0), idx;

	if (!m || !view->sel_loop)
		return FALSE;
	if (dedit_model_insert_point(m, view->sel_loop, seg, 0.5, &idx, &e))
		view->sel_point = idx;
	report(view, e);
	selection_changed(view);
	return TRUE;
}

GPtrArray *
dedit_domain_view_get_problems(DeditDomainView *view)
{
	return view->problems;
}

void
dedit_domain_edit_model_changed(DeditDomainView *view)
{
	DeditModel *m = model_of(view);
	const DeditLoop *l = m && view->sel_loop
	    ? dedit_model_loop_by_id(m, view->sel_loop)
	    : NULL;
	gboolean lost = view->sel_loop && !l;

	if (lost)
		view->sel_loop = 0, view->sel_point = -1;
	else if (l && view->sel_point >= l->npts)
		view->sel_point = -1, lost = TRUE;
	/* An undo in the middle of a drag closes it in the model. */
	if (view->drag != DRAG_NONE && view->drag != DRAG_PAN
	    && (!m || !dedit_model_in_drag(m)))
		view->drag = DRAG_NONE;
	g_clear_pointer(&view->problems, g_ptr_array_unref);
	if (m)
		view->problems = dedit_model_validate(m);
	if (!m && view->drawing)
		view->drawing = FALSE, lost = TRUE;
	if (lost)
		selection_changed(view);
}

/* ------------------------------------------------------------------
 * Drawing a new loop
 * ---------------------------------------------------------------- */

void
dedit_domain_view_set_drawing(DeditDomainView *view, gboolean on)
{
	gboolean was = view->drawing;

	if (on && !model_of(view))
		on = FALSE;
	view->drawing = on;
	g_array_set_size(view->draw_pts, 0);
	if (on)
		view->sel_loop = 0, view->sel_point = -1;
	if (on)
		g_signal_emit(view, edit_signals[SIGNAL_EDIT_MESSAGE], 0,
		    _("Click to add points; click the first point or press "
		      "Enter to close the loop. Esc drops the points, Esc "
		      "again stops drawing."));
	else if (was) /* the hint no longer holds */
		g_signal_emit(view, edit_signals[SIGNAL_EDIT_MESSAGE], 0, "");
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

gboolean
dedit_domain_view_get_drawing(DeditDomainView *view)
{
	return view->drawing;
}

gboolean
dedit_domain_view_finish_drawing(DeditDomainView *view)
{
	DeditModel *m = model_of(view);
	GError *e = NULL;
	guint id = 0;

	if (!m || !view->drawing)
		return FALSE;
	if (view->draw_pts->len < 3) {
		g_signal_emit(view, edit_signals[SIGNAL_EDIT_MESSAGE], 0,
		    _("A loop needs at least 3 points."));
		return TRUE;
	}
	if (dedit_model_add_polyline(m, (const point_r2 *)view->draw_pts->data,
	        (int)view->draw_pts->len, &id, &e)) {
		view->sel_loop = id;
		view->sel_point = -1;
	}
	report(view, e);
	g_array_set_size(view->draw_pts, 0);
	selection_changed(view);
	return TRUE;
}

static gboolean
near_px(const Xform *x, point_r2 a, point_r2 b)
{
	return hypot(a.x - b.x, a.y - b.y) * x->s <= PICK_PX;
}

static void
draw_click(DeditDomainView *view, point_r2 p, const Xform *x)
{
	GArray *a = view->draw_pts;
	guint n = a->len;

	if (n >= 3 && near_px(x, p, g_array_index(a, point_r2, 0))) {
		dedit_domain_view_finish_drawing(view);
		return;
	}
	/* The second press of a double click lands on the same spot. */
	if (n > 0 && near_px(x, p, g_array_index(a, point_r2, n - 1)))
		return;
	p = snap(view, x, p);
	g_array_append_val(a, p);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

/* ------------------------------------------------------------------
 * Mouse
 * ---------------------------------------------------------------- */

static const char *
drag_label(DragKind k)
{
	switch (k) {
	case DRAG_POINT:
		return _("Move point");
	case DRAG_SCALE:
		return _("Scale loop");
	case DRAG_ROTATE:
		return _("Rotate loop");
	default:
		return _("Move loop");
	}
}

static void
start_drag(DeditDomainView *view, DragKind kind, point_r2 p)
{
	DeditModel *m = model_of(view);
	const DeditLoop *l = dedit_model_loop_by_id(m, view->sel_loop);

	view->drag = kind;
	view->drag_from = p;
	if (l)
		view->drag_centre = dedit_loop_centre(l);
	dedit_model_begin_drag(m, drag_label(kind));
}

/* A double click on a segment puts a point there. */
static gboolean
insert_at(DeditDomainView *view, point_r2 p, double tol)
{
	DeditModel *m = model_of(view);
	GError *e = NULL;
	guint id;
	int seg, idx;
	double f;

	if (!dedit_model_pick_segment(m, p, tol, &id, &seg, &f))
		return FALSE;
	if (dedit_model_in_drag(m))
		dedit_model_end_drag(m);
	view->drag = DRAG_NONE;
	if (dedit_model_insert_point(m, id, seg, f, &idx, &e)) {
		view->sel_loop = id;
		view->sel_point = idx;
	}
	report(view, e);
	selection_changed(view);
	return TRUE;
}

gboolean
dedit_domain_edit_press(DeditDomainView *view, GdkEventButton *ev)
{
	DeditModel *m = model_of(view);
	Xform x;
	point_r2 p = event_point(view, ev->x, ev->y, &x);
	double tol = PICK_PX / x.s;
	guint id;
	int idx;

	if (!m || ev->button != 1)
		return FALSE;
	if (view->drawing) {
		if (ev->type == GDK_BUTTON_PRESS)
			draw_click(view, p, &x);
		return TRUE;
	}
	if (ev->type == GDK_2BUTTON_PRESS)
		return insert_at(view, p, tol);
	if (ev->type != GDK_BUTTON_PRESS)
		return FALSE;
	if (dedit_model_pick_point(m, p, tol, &id, &idx)) {
		dedit_domain_view_select(view, id, idx);
		start_drag(view, DRAG_POINT, p);
		return TRUE;
	}
	id = dedit_model_pick_loop(m, p, tol);
	if (!id) {
		if (view->sel_loop)
			dedit_domain_view_select(view, 0, -1);
		return FALSE;
	}
	dedit_domain_view_select(view, id, -1);
	start_drag(view,
	    ev->state & GDK_SHIFT_MASK         ? DRAG_SCALE
	        : ev->state & GDK_CONTROL_MASK ? DRAG_ROTATE
	                                       : DRAG_MOVE,
	    p);
	return TRUE;
}

static void
drag_to(DeditDomainView *view, point_r2 p, const Xform *x)
{
	DeditModel *m = model_of(view);
	point_r2 c = view->drag_centre, f = view->drag_from;
	double r0 = hypot(f.x - c.x, f.y - c.y);

	switch (view->drag) {
	case DRAG_POINT:
		dedit_model_move_point(
		    m, view->sel_loop, view->sel_point, snap(view, x, p), NULL);
		break;
	case DRAG_MOVE:
		dedit_model_transform_loop(
		    m, view->sel_loop, p.x - f.x, p.y - f.y, 1.0, 0.0, NULL);
		break;
	case DRAG_SCALE:
		if (r0 > 0)
			dedit_model_transform_loop(m, view->sel_loop, 0, 0,
			    MAX(hypot(p.x - c.x, p.y - c.y) / r0, 1e-3), 0.0,
			    NULL);
		break;
	case DRAG_ROTATE:
		dedit_model_transform_loop(m, view->sel_loop, 0, 0, 1.0,
		    atan2(p.y - c.y, p.x - c.x) - atan2(f.y - c.y, f.x - c.x),
		    NULL);
		break;
	default:
		break;
	}
}

gboolean
dedit_domain_edit_motion(DeditDomainView *view, GdkEventMotion *ev)
{
	Xform x;
	point_r2 p = event_point(view, ev->x, ev->y, &x);

	if (view->drawing)
		gtk_widget_queue_draw(GTK_WIDGET(view));
	if (view->drag == DRAG_NONE || view->drag == DRAG_PAN
	    || !model_of(view))
		return FALSE;
	drag_to(view, p, &x);
	return TRUE;
}

gboolean
dedit_domain_edit_release(DeditDomainView *view, GdkEventButton *ev)
{
	DeditModel *m = model_of(view);

	if (view->drag == DRAG_NONE)
		return FALSE;
	view->drag = DRAG_NONE;
	if (m)
		dedit_model_end_drag(m);
	selection_changed(view);
	return TRUE;
}

/* ------------------------------------------------------------------
 * Keys
 * ---------------------------------------------------------------- */

/* Shift+arrows nudge the selection; [ ] rotate, < > scale a loop. */
static gboolean
nudge(DeditDomainView *view, double dx, double dy, double s, double a)
{
	DeditModel *m = model_of(view);
	const DeditLoop *l = dedit_model_loop_by_id(m, view->sel_loop);
	GError *e = NULL;

	if (!l)
		return FALSE;
	if (view->sel_point >= 0 && s == 1.0 && a == 0.0) {
		point_r2 p = l->pts[view->sel_point];
		p.x += dx;
		p.y += dy;
		dedit_model_move_point(m, l->id, view->sel_point, p, &e);
	} else {
		dedit_model_transform_loop(m, l->id, dx, dy, s, a, &e);
	}
	report(view, e);
	return TRUE;
}

static gboolean
escape(DeditDomainView *view)
{
	DeditModel *m = model_of(view);

	if (view->drag != DRAG_NONE && view->drag != DRAG_PAN) {
		view->drag = DRAG_NONE;
		dedit_model_cancel_drag(m);
	} else if (view->drawing && view->draw_pts->len) {
		g_array_set_size(view->draw_pts, 0);
	} else if (view->drawing) {
		dedit_domain_view_set_drawing(view, FALSE);
		selection_changed(view);
	} else if (view->sel_loop) {
		dedit_domain_view_select(view, 0, -1);
	} else {
		return FALSE;
	}
	gtk_widget_queue_draw(GTK_WIDGET(view));
	return TRUE;
}

gboolean
dedit_domain_edit_key(DeditDomainView *view, GdkEventKey *ev)
{
	gboolean shift = (ev->state & GDK_SHIFT_MASK) != 0;
	double step = 0.01 / MAX(view->zoom, 1.0);

	if (!model_of(view))
		return FALSE;
	switch (ev->keyval) {
	case GDK_KEY_Escape:
		return escape(view);
	case GDK_KEY_Return:
	case GDK_KEY_KP_Enter:
		return dedit_domain_view_finish_drawing(view);
	case GDK_KEY_Delete:
	case GDK_KEY_KP_Delete:
	case GDK_KEY_BackSpace:
		if (view->drawing && view->draw_pts->len) {
			g_array_set_size(
			    view->draw_pts, view->draw_pts->len - 1);
			gtk_widget_queue_draw(GTK_WIDGET(view));
			return TRUE;
		}
		return dedit_domain_view_delete_selection(view);
	case GDK_KEY_Insert:
	case GDK_KEY_KP_Insert:
	case GDK_KEY_i:
		return dedit_domain_view_insert_point(view);
	case GDK_KEY_bracketleft:
		return nudge(view, 0, 0, 1.0, G_PI / 36);
	case GDK_KEY_bracketright:
		return nudge(view, 0, 0, 1.0, -G_PI / 36);
	case GDK_KEY_less:
	case GDK_KEY_comma:
		return nudge(view, 0, 0, 1 / 1.05, 0.0);
	case GDK_KEY_greater:
	case GDK_KEY_period:
		return nudge(view, 0, 0, 1.05, 0.0);
	case GDK_KEY_Left:
		return shift && nudge(view, -step, 0, 1.0, 0.0);
	case GDK_KEY_Right:
		return shift && nudge(view, step, 0, 1.0, 0.0);
	case GDK_KEY_Up:
		return shift && nudge(view, 0, step, 1.0, 0.0);
	case GDK_KEY_Down:
		return shift && nudge(view, 0, -step, 1.0, 0.0);
	default:
		return FALSE;
	}
}

/* ------------------------------------------------------------------
 * Overlay
 * ---------------------------------------------------------------- */

static void
points_path(
    cairo_t *cr, const Xform *x, const point_r2 *p, int n, gboolean close)
{
	double dx, dy;

	for (int i = 0; i < n; i++) {
		dedit_domain_to_dev(x, p[i].x, p[i].y, &dx, &dy);
		if (i == 0)
			cairo_move_to(cr, dx, dy);
		else
			cairo_line_to(cr, dx, dy);
	}
	if (close && n > 0)
		cairo_close_path(cr);
}

static void
paint_handle(cairo_t *cr, const Xform *x, point_r2 p, double r, gboolean on)
{
	double dx, dy;

	dedit_domain_to_dev(x, p.x, p.y, &dx, &dy);
	cairo_rectangle(cr, dx - r, dy - r, 2 * r, 2 * r);
	if (on)
		cairo_set_source_rgb(cr, 1.0, 0.55, 0.0);
	else
		cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
	cairo_fill_preserve(cr);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	cairo_set_line_width(cr, 1.0 * x->px);
	cairo_stroke(cr);
}

/* Control polygons of NURBS loops, faint, so their points can be found. */
static void
paint_control_polygons(cairo_t *cr, const Xform *x, DeditModel *m)
{
	double dash[2] = { 3 * x->px, 3 * x->px };

	cairo_save(cr);
	cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 0.6);
	cairo_set_line_width(cr, 1.0 * x->px);
	cairo_set_dash(cr, dash, 2, 0);
	for (int i = 0; i < dedit_model_n_loops(m); i++) {
		const DeditLoop *l = dedit_model_loop_nth(m, i);
		if (l->kind == DEDIT_LOOP_NURBS)
			points_path(cr, x, l->pts, l->npts, FALSE);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
}

static void
paint_selection(
    cairo_t *cr, const Xform *x, DeditDomainView *view, const DeditLoop *l)
{
	cairo_save(cr);
	points_path(cr, x, l->samp, l->nsamp, TRUE);
	cairo_set_source_rgba(cr, 1.0, 0.55, 0.0, 0.55);
	cairo_set_line_width(cr, 6.0 * x->px);
	cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
	cairo_stroke(cr);
	if (l->kind == DEDIT_LOOP_NURBS) {
		points_path(cr, x, l->pts, l->npts, FALSE);
		cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
		cairo_set_line_width(cr, 1.2 * x->px);
		cairo_stroke(cr);
	}
	for (int i = 0; i < l->npts; i++)
		paint_handle(cr, x, l->pts[i], 3.5 * x->px, FALSE);
	if (view->sel_point >= 0 && view->sel_point < l->npts)
		paint_handle(cr, x, l->pts[view->sel_point], 5.0 * x->px, TRUE);
	cairo_restore(cr);
}

/* Loops with problems in red, a ring where each problem is. */
static void
paint_problems(cairo_t *cr, const Xform *x, DeditModel *m, GPtrArray *pr)
{
	double dx, dy;

	cairo_save(cr);
	cairo_set_source_rgba(cr, 0.85, 0.0, 0.0, 0.8);
	cairo_set_line_width(cr, 3.0 * x->px);
	for (guint i = 0; pr && i < pr->len; i++) {
		const DeditProblem *p = g_ptr_array_index(pr, i);
		const DeditLoop *l = dedit_model_loop_by_id(m, p->loop);
		if (l) {
			points_path(cr, x, l->samp, l->nsamp, TRUE);
			cairo_stroke(cr);
		}
		dedit_domain_to_dev(x, p->where.x, p->where.y, &dx, &dy);
		cairo_new_sub_path(cr);
		cairo_arc(cr, dx, dy, 9 * x->px, 0, 2 * G_PI);
		cairo_stroke(cr);
	}
	cairo_restore(cr);
}

static void
paint_drawing(cairo_t *cr, const Xform *x, DeditDomainView *view)
{
	const point_r2 *p = (const point_r2 *)view->draw_pts->data;
	int n = (int)view->draw_pts->len;
	double dx, dy;

	if (n == 0)
		return;
	cairo_save(cr);
	points_path(cr, x, p, n, FALSE);
	if (view->hover) {
		dedit_domain_to_dev(x, view->hover_u, view->hover_v, &dx, &dy);
		cairo_line_to(cr, dx, dy);
	}
	cairo_set_source_rgb(cr, 0.0, 0.45, 0.1);
	cairo_set_line_width(cr, 2.0 * x->px);
	cairo_stroke(cr);
	for (int i = 0; i < n; i++)
		paint_handle(cr, x, p[i], (i ? 3.5 : 6.0) * x->px, i == 0);
	cairo_restore(cr);
}

void
dedit_domain_edit_paint(DeditDomainView *view, cairo_t *cr, const Xform *x)
{
	DeditModel *m = model_of(view);
	const DeditLoop *l;

	if (!m)
		return;
	paint_control_polygons(cr, x, m);
	paint_problems(cr, x, m, view->problems);
	l = view->sel_loop ? dedit_model_loop_by_id(m, view->sel_loop) : NULL;
	if (l)
		paint_selection(cr, x, view, l);
	if (view->drawing)
		paint_drawing(cr, x, view);
}

void
dedit_domain_edit_finalize(DeditDomainView *view)
{
	g_clear_pointer(&view->problems, g_ptr_array_unref);
	g_array_unref(view->draw_pts);
}
