/* test-edit-gui.c - editing in the window under its own Xvfb: drag a
 * point with synthetic events and see the tessellation change, undo it,
 * save and read the file back, the unsaved-changes mark in the title,
 * the Save / Discard / Cancel question, drawing and deleting, invalid
 * geometry shown, autosave and recovery.  GTest, TAP output.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <locale.h>
#include <math.h>
#include <string.h>

#include <glib/gstdio.h>
#include <trim/trim-ext.h>

#include "gui-harness.h"
#include "model/dedit-file.h"
#include "model/dedit-validate.h"

static DeditWindow *win;
static char *tmpdir, *doc_path;

static DeditDocument *
doc(void)
{
	return dedit_window_get_document(win);
}

static DeditModel *
model(void)
{
	return dedit_document_get_model(doc());
}

static void
settle(void)
{
	harness_settle(win);
}

/* ---- synthetic events sent to the domain pane --------------------- */

static void
send(GdkEvent *ev)
{
	harness_send(GTK_WIDGET(dedit_window_get_domain_view(win)), ev);
}

static GdkEvent *
new_event(GdkEventType type)
{
	return harness_event(
	    GTK_WIDGET(dedit_window_get_domain_view(win)), type);
}

static void
button(GdkEventType type, double u, double v, guint state)
{
	GdkEvent *ev = new_event(type);

	dedit_domain_view_to_widget(dedit_window_get_domain_view(win), u, v,
	    &ev->button.x, &ev->button.y);
	ev->button.button = 1;
	ev->button.state = state;
	send(ev);
}

static void
motion(double u, double v, guint state)
{
	GdkEvent *ev = new_event(GDK_MOTION_NOTIFY);

	dedit_domain_view_to_widget(dedit_window_get_domain_view(win), u, v,
	    &ev->motion.x, &ev->motion.y);
	ev->motion.state = state;
	send(ev);
}

static void
key(guint keyval)
{
	GtkWidget *w = GTK_WIDGET(dedit_window_get_domain_view(win));
	GdkEvent *ev = gdk_event_new(GDK_KEY_PRESS);

	ev->key.window = g_object_ref(gtk_widget_get_window(w));
	ev->key.keyval = keyval;
	gtk_widget_event(w, ev);
	gdk_event_free(ev);
}

/* A press at a, motion in steps to b, release at b. */
static void
drag(point_r2 a, point_r2 b)
{
	button(GDK_BUTTON_PRESS, a.x, a.y, 0);
	for (int i = 1; i <= 5; i++) {
		motion(a.x + (b.x - a.x) * i / 5, a.y + (b.y - a.y) * i / 5,
		    GDK_BUTTON1_MASK);
		g_main_context_iteration(NULL, FALSE);
	}
	button(GDK_BUTTON_RELEASE, b.x, b.y, GDK_BUTTON1_MASK);
}

/* ---- what the panes show ------------------------------------------ */

/* A fingerprint of the tessellation shown: its size and trim points. */
static double
tess_print(int *ntri)
{
	const DeditTess *t = dedit_document_get_tess(doc());
	double s = 0;

	g_assert_nonnull(t);
	*ntri = t->ntriangles;
	for (int i = 0; i < 2 * t->ntrim; i++)
		s += t->trim[i] * (1 + i % 7);
	return s;
}

static gboolean
title_marked(void)
{
	return g_str_has_prefix(dedit_window_get_title_text(win), "•");
}

static void
activate(const char *action)
{
	g_action_group_activate_action(G_ACTION_GROUP(win), action, NULL);
}

/* ---- tests ---------------------------------------------------------- */

static void
test_open(void)
{
	GFile *f = g_file_new_for_path(doc_path);

	g_assert_true(dedit_window_open(win, f));
	settle();
	g_assert_nonnull(model());
	g_assert_cmpint(dedit_model_n_loops(model()), >, 0);
	g_assert_false(title_marked());
	g_object_unref(f);
}

/* The middle of segment 0 of the first loop nudged inwards: a drag of a
 * vertex that keeps the geometry valid. */
static void
first_vertex(guint *id, point_r2 *p)
{
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);

	*id = l->id;
	*p = l->pts[0];
}

static void
test_drag_and_undo(void)
{
	int tri0, tri1, tri2;
	double print0 = tess_print(&tri0), print1, print2;
	DeditModel *before = dedit_model_load_tree(doc_path, NULL, NULL);
	guint id, sel;
	int idx;
	point_r2 p, q;
	const DeditLoop *l;

	first_vertex(&id, &p);
	l = dedit_model_loop_by_id(model(), id);
	q.x = p.x + 0.25 * (dedit_loop_centre(l).x - p.x);
	q.y = p.y + 0.25 * (dedit_loop_centre(l).y - p.y);
	drag(p, q);
	dedit_domain_view_get_selection(
	    dedit_window_get_domain_view(win), &sel, &idx);
	g_assert_cmpuint(sel, ==, id);
	g_assert_cmpint(idx, >=, 0);
	settle();
	l = dedit_model_loop_by_id(model(), id);
	g_test_message("moved point %d of loop %u to (%g, %g)", idx, id,
	    l->pts[idx].x, l->pts[idx].y);
	g_assert_cmpfloat(fabs(l->pts[idx].x - q.x), <, 0.02);
	g_assert_cmpfloat(fabs(l->pts[idx].y - q.y), <, 0.02);
	print1 = tess_print(&tri1);
	g_test_message("triangles %d -> %d", tri0, tri1);
	g_assert_true(print1 != print0 || tri1 != tri0);
	g_assert_true(title_marked());
	/* The whole drag is one step. */
	g_assert_true(dedit_model_can_undo(model()));
	activate("undo");
	settle();
	g_assert_false(dedit_model_can_undo(model()));
	g_assert_true(dedit_model_equal(model(), before));
	print2 = tess_print(&tri2);
	g_assert_cmpint(tri2, ==, tri0);
	g_assert_cmpfloat(print2, ==, print0);
	g_assert_false(title_marked());
	activate("redo");
	settle();
	g_assert_true(title_marked());
	g_assert_cmpint(tess_print(&tri2) == print1, ==, TRUE);
	dedit_model_free(before);
}

/* Two trees equal number by number. */
static void
check_tree_equal(const Trimming_tree_t *a, const Trimming_tree_t *b)
{
	g_assert_cmpint(a->ncurves, ==, b->ncurves);
	for (int i = 1; i <= a->ncurves; i++) {
		const Trimming_curve_t *ca = &a->curves[i], *cb = &b->curves[i];
		g_assert_cmpint(!ca->nurbs, ==, !cb->nurbs);
		if (ca->nurbs) {
			g_assert_cmpint(ca->nurbs->ncp, ==, cb->nurbs->ncp);
			for (int k = 1; k <= ca->nurbs->ncp; k++) {
				g_assert_cmpfloat(fabs(ca->nurbs->cp[k].x
				                      - cb->nurbs->cp[k].x),
				    <, 1e-9);
				g_assert_cmpfloat(fabs(ca->nurbs->cp[k].y
				                      - cb->nurbs->cp[k].y),
				    <, 1e-9);
			}
		} else {
			g_assert_cmpint(ca->num_vertices, ==, cb->num_vertices);
			for (int k = 1; k <= ca->num_vertices; k++) {
				g_assert_cmpfloat(
				    fabs(ca->vertices[k].x - cb->vertices[k].x),
				    <, 1e-9);
				g_assert_cmpfloat(
				    fabs(ca->vertices[k].y - cb->vertices[k].y),
				    <, 1e-9);
			}
		}
		check_tree_equal(&ca->sub, &cb->sub);
	}
}

/* Save writes what the panes show: the file read back has the model's
 * loops and tessellates to the same mesh. */
static void
test_save(void)
{
	char *out = g_build_filename(tmpdir, "saved.tree", NULL);
	Trimmed_nurbs_t *read = NULL, *shown;
	Trimmed_surface_t *ts = NULL;
	const DeditParams *p = dedit_document_get_params(doc());
	Trim_par_t par;
	GError *e = NULL;
	DeditModel *back;
	int ntri;

	g_assert_true(title_marked());
	g_assert_true(dedit_window_save(win, out, &e));
	g_assert_no_error(e);
	g_assert_false(title_marked());
	g_assert_cmpstr(dedit_document_get_path(doc()), ==, out);
	g_assert_cmpint(Trim_read_trimmed_nurbs_file(out, &read), ==, 0);
	shown = dedit_model_to_trimmed_nurbs(model());
	g_assert_cmpint(read->tree.holes, ==, shown->tree.holes);
	check_tree_equal(&read->tree, &shown->tree);
	back = dedit_model_new_from_trimmed_nurbs(read, NULL, &e);
	g_assert_no_error(e);
	g_assert_true(dedit_model_equal(back, model()));
	settle();
	tess_print(&ntri);
	Trim_set_params(p->sub, p->nu, p->nv, p->srt, p->crt, &par);
	g_assert_cmpint(Trim_triangulation(read, &par, &ts), ==, 0);
	int n = 0;
	for (int i = 1; i <= ts->npol; i++)
		n += ts->domain.pol[i][3] == 0 ? 1 : 2;
	g_test_message("saved file: %d triangles, shown %d", n, ntri);
	g_assert_cmpint(n, ==, ntri);
	Trim_delete_surface(ts);
	dedit_model_free(back);
	dedit_model_free_trimmed_nurbs(shown);
	Trim_free_trimmed_nurbs(read);
	g_free(out);
}

/* The title's mark follows the model, through undo back to the save. */
static void
test_title(void)
{
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0];

	g_assert_false(title_marked());
	p.x += 0.001;
	g_assert_true(dedit_model_move_point(model(), l->id, 0, p, NULL));
	g_assert_true(title_marked());
	g_assert_nonnull(
	    strstr(dedit_window_get_title_text(win), "saved.tree"));
	activate("undo");
	g_assert_false(title_marked());
	activate("redo");
	g_assert_true(title_marked());
	activate("undo");
	settle();
}

static void
test_draw_loop(void)
{
	int n = dedit_model_n_loops(model());
	const point_r2 pts[] = { { 0.02, 0.02 }, { 0.08, 0.02 }, { 0.08, 0.08 },
		{ 0.02, 0.08 } };

	activate("draw-loop");
	g_assert_true(
	    dedit_domain_view_get_drawing(dedit_window_get_domain_view(win)));
	g_assert_nonnull(
	    strstr(dedit_window_get_message_text(win), "Click to add points"));
	/* Enter on two points says why nothing closes. */
	for (int i = 0; i < 2; i++) {
		button(GDK_BUTTON_PRESS, pts[i].x, pts[i].y, 0);
		button(
		    GDK_BUTTON_RELEASE, pts[i].x, pts[i].y, GDK_BUTTON1_MASK);
	}
	key(GDK_KEY_Return);
	g_assert_nonnull(
	    strstr(dedit_window_get_message_text(win), "at least 3 points"));
	g_assert_cmpint(dedit_model_n_loops(model()), ==, n);
	key(GDK_KEY_Escape); /* drops the two points, still drawing */
	g_assert_true(
	    dedit_domain_view_get_drawing(dedit_window_get_domain_view(win)));
	for (int i = 0; i < 4; i++) {
		button(GDK_BUTTON_PRESS, pts[i].x, pts[i].y, 0);
		button(
		    GDK_BUTTON_RELEASE, pts[i].x, pts[i].y, GDK_BUTTON1_MASK);
	}
	key(GDK_KEY_Return);
	settle();
	g_assert_cmpint(dedit_model_n_loops(model()), ==, n + 1);
	/* A 4-vertex polyline; Esc leaves the tool. */
	const DeditLoop *l = dedit_model_loop_nth(model(), n);
	g_assert_cmpint(l->kind, ==, DEDIT_LOOP_POLYLINE);
	g_assert_cmpint(l->npts, ==, 4);
	key(GDK_KEY_Escape);
	g_assert_false(
	    dedit_domain_view_get_drawing(dedit_window_get_domain_view(win)));
	/* The drawing hint went with the tool. */
	g_assert_null(
	    strstr(dedit_window_get_message_text(win), "Click to add points"));
	/* Delete a vertex of it, then the loop itself. */
	button(GDK_BUTTON_PRESS, 0.08, 0.08, 0);
	button(GDK_BUTTON_RELEASE, 0.08, 0.08, GDK_BUTTON1_MASK);
	key(GDK_KEY_Delete);
	l = dedit_model_loop_nth(model(), n);
	g_assert_cmpint(l->npts, ==, 3);
	dedit_domain_view_select(dedit_window_get_domain_view(win), l->id, -1);
	key(GDK_KEY_Delete);
	g_assert_cmpint(dedit_model_n_loops(model()), ==, n);
	/* Three undo steps take it all back. */
	activate("undo");
	activate("undo");
	activate("undo");
	g_assert_cmpint(dedit_model_n_loops(model()), ==, n);
	g_assert_false(title_marked());
	settle();
}

/* Keys on a selected loop: rotate, scale, nudge; each one undo step. */
static void
test_loop_keys(void)
{
	DeditDomainView *dv = dedit_window_get_domain_view(win);
	DeditModel *before
	    = dedit_model_load_tree(dedit_document_get_path(doc()), NULL, NULL);
	const DeditLoop *l = dedit_model_loop_nth(model(), 1);
	guint id = l->id;
	point_r2 p0 = l->pts[0], c = dedit_loop_centre(l);
	const guint keys[] = { GDK_KEY_bracketleft, GDK_KEY_greater };

	g_assert_true(dedit_model_equal(model(), before));
	dedit_domain_view_select(dv, id, -1);
	for (size_t k = 0; k < G_N_ELEMENTS(keys); k++) {
		key(keys[k]);
		l = dedit_model_loop_by_id(model(), id);
		g_assert_true(l->pts[0].x != p0.x || l->pts[0].y != p0.y);
		/* About the centre: it stays where it was. */
		g_assert_cmpfloat(fabs(dedit_loop_centre(l).x - c.x), <, 0.02);
		p0 = l->pts[0];
	}
	activate("undo");
	activate("undo");
	g_assert_true(dedit_model_equal(model(), before));
	settle();
	dedit_model_free(before);
}

/* A point dragged out of the square: shown, said, and undone. */
static void
test_invalid(void)
{
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0], q = { 1.25, p.y };
	GPtrArray *pr;

	drag(p, q);
	settle();
	pr = dedit_domain_view_get_problems(dedit_window_get_domain_view(win));
	g_assert_nonnull(pr);
	g_assert_cmpuint(pr->len, >, 0);
	g_test_message("problem: %s", dedit_window_get_message_text(win));
	g_assert_cmpstr(dedit_window_get_message_text(win), !=, "");
	g_assert_nonnull(strstr(dedit_window_get_message_text(win),
	    ((DeditProblem *)g_ptr_array_index(pr, 0))->message));
	activate("undo");
	settle();
	pr = dedit_domain_view_get_problems(dedit_window_get_domain_view(win));
	g_assert_cmpuint(pr->len, ==, 0);
}

/* Opening another file with unsaved changes asks first. */
static void
test_confirm(void)
{
	const char *path = dedit_document_get_path(doc());
	char *keep = g_strdup(path);
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0];
	GFile *f = g_file_new_for_path(doc_path);
	GtkWidget *d;

	p.x += 0.002;
	dedit_model_move_point(model(), l->id, 0, p, NULL);
	dedit_window_open_confirmed(win, f);
	d = dedit_window_get_confirm_dialog(win);
	g_assert_nonnull(d);
	gtk_dialog_response(GTK_DIALOG(d), GTK_RESPONSE_CANCEL);
	g_assert_null(dedit_window_get_confirm_dialog(win));
	g_assert_cmpstr(dedit_document_get_path(doc()), ==, keep);
	g_assert_true(dedit_model_is_modified(model()));
	dedit_window_open_confirmed(win, f);
	d = dedit_window_get_confirm_dialog(win);
	g_assert_nonnull(d);
	gtk_dialog_response(GTK_DIALOG(d), 2 /* Discard */);
	settle();
	g_assert_cmpstr(dedit_document_get_path(doc()), ==, doc_path);
	g_assert_false(dedit_model_is_modified(model()));
	g_object_unref(f);
	g_free(keep);
}

/* Ctrl+S on a .tree saves in place and says where: the message was
 * printed from the document's old path, which the save had freed (the
 * sanitizer build sees it; the plain one saw garbage in the bar). */
static void
test_save_in_place_message(void)
{
	char *path = g_strdup(dedit_document_get_path(doc()));
	char *want = g_strdup_printf("Saved %s", path);
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0];

	g_assert_true(g_str_has_suffix(path, ".tree"));
	p.x += 0.001;
	g_assert_true(dedit_model_move_point(model(), l->id, 0, p, NULL));
	g_assert_true(dedit_model_is_valid(model()));
	activate("save"); /* synchronous: the message is there at once */
	g_assert_false(dedit_model_is_modified(model()));
	g_assert_cmpstr(dedit_window_get_message_text(win), ==, want);
	settle();
	g_free(want);
	g_free(path);
}

/* Quit (Ctrl+Q, the menu's Quit) asks about unsaved changes as the
 * close button does; Cancel keeps the window and the changes. */
static void
test_quit_confirms(void)
{
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0];
	GtkWidget *d;

	p.x += 0.002;
	dedit_model_move_point(model(), l->id, 0, p, NULL);
	g_action_group_activate_action(
	    G_ACTION_GROUP(harness_app()), "quit", NULL);
	settle(); /* gtk_window_close() asks from an idle */
	d = dedit_window_get_confirm_dialog(win);
	g_assert_nonnull(d);
	gtk_dialog_response(GTK_DIALOG(d), GTK_RESPONSE_CANCEL);
	settle();
	g_assert_null(dedit_window_get_confirm_dialog(win));
	g_assert_true(gtk_widget_get_visible(GTK_WIDGET(win)));
	g_assert_true(dedit_model_is_modified(model()));
	activate("undo");
	g_assert_false(dedit_model_is_modified(model()));
}

/* Autosave writes the recovery file; a window opening the document
 * offers it; restoring gives the edited loops; saving removes it. */
static void
test_recovery(void)
{
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0];
	char *rec = dedit_recovery_path_for(doc_path);
	GFile *f = g_file_new_for_path(doc_path);
	DeditWindow *w2;
	GError *e = NULL;

	p.x += 0.003;
	dedit_model_move_point(model(), l->id, 0, p, NULL);
	g_assert_true(dedit_window_autosave(win));
	g_assert_true(g_file_test(rec, G_FILE_TEST_EXISTS));
	w2 = dedit_window_new(harness_app());
	gtk_widget_show(GTK_WIDGET(w2));
	g_assert_true(dedit_window_open(w2, f));
	g_assert_cmpstr(dedit_window_get_offered_recovery(w2), ==, rec);
	g_assert_false(dedit_model_equal(
	    dedit_document_get_model(dedit_window_get_document(w2)), model()));
	/* The info bar's Restore button. */
	GtkWidget *label = gtk_test_find_label(GTK_WIDGET(w2), "Restore");
	g_assert_nonnull(label);
	gtk_button_clicked(
	    GTK_BUTTON(gtk_widget_get_ancestor(label, GTK_TYPE_BUTTON)));
	g_assert_null(dedit_window_get_offered_recovery(w2));
	g_test_message("w2: %s", dedit_window_get_message_text(w2));
	DeditModel *m2
	    = dedit_document_get_model(dedit_window_get_document(w2));
	Trimmed_nurbs_t *a = dedit_model_to_trimmed_nurbs(m2);
	Trimmed_nurbs_t *b = dedit_model_to_trimmed_nurbs(model());
	g_assert_cmpint(a->tree.holes, ==, b->tree.holes);
	check_tree_equal(&a->tree, &b->tree);
	dedit_model_free_trimmed_nurbs(a);
	dedit_model_free_trimmed_nurbs(b);
	g_test_message("recovered model equal (ids, surface): %d",
	    dedit_model_equal(m2, model()));
	g_assert_true(dedit_model_is_modified(m2));
	dedit_document_wait(dedit_window_get_document(w2));
	gtk_widget_destroy(GTK_WIDGET(w2));
	g_assert_true(dedit_window_save(win, doc_path, &e));
	g_assert_no_error(e);
	g_assert_false(g_file_test(rec, G_FILE_TEST_EXISTS));
	g_object_unref(f);
	g_free(rec);
}

/* A new trimmed surface from the current one: no loops, untitled. */
static void
test_new_and_clear(void)
{
	int n = dedit_model_n_loops(model());

	g_assert_cmpint(n, >, 0);
	activate("clear-trims");
	settle();
	g_assert_cmpint(dedit_model_n_loops(model()), ==, 0);
	g_assert_true(dedit_model_get_outside_active(model()));
	activate("undo");
	g_assert_cmpint(dedit_model_n_loops(model()), ==, n);
	activate("new-from-surface");
	settle();
	g_assert_null(dedit_document_get_path(doc()));
	g_assert_cmpint(dedit_model_n_loops(model()), ==, 0);
	g_assert_nonnull(strstr(dedit_window_get_title_text(win), "Untitled"));
	g_assert_cmpint(dedit_document_get_tess(doc())->error, ==, 0);
}

/* An untitled document's recovery file is offered at the next start
 * (the application's activate), and restores it untitled. */
static void
test_untitled_recovery(void)
{
	char *rec = dedit_recovery_path_for(NULL);
	const point_r2 pts[] = { { 0.3, 0.3 }, { 0.6, 0.3 }, { 0.45, 0.6 } };
	GtkWidget *label;
	DeditWindow *w2;
	DeditModel *m2;

	g_assert_null(dedit_document_get_path(doc()));
	g_assert_true(dedit_model_add_polyline(model(), pts, 3, NULL, NULL));
	g_assert_true(dedit_window_autosave(win));
	g_assert_true(g_file_test(rec, G_FILE_TEST_EXISTS));
	g_application_activate(G_APPLICATION(harness_app()));
	w2 = DEDIT_WINDOW(
	    harness_find_toplevel(DEDIT_TYPE_WINDOW, GTK_WIDGET(win)));
	g_assert_nonnull(w2);
	g_assert_cmpstr(dedit_window_get_offered_recovery(w2), ==, rec);
	label = gtk_test_find_label(GTK_WIDGET(w2), "An untitled document*");
	g_assert_nonnull(label);
	g_test_message("offered: %s", gtk_label_get_text(GTK_LABEL(label)));
	label = gtk_test_find_label(GTK_WIDGET(w2), "Restore");
	gtk_button_clicked(
	    GTK_BUTTON(gtk_widget_get_ancestor(label, GTK_TYPE_BUTTON)));
	m2 = dedit_document_get_model(dedit_window_get_document(w2));
	g_assert_null(dedit_document_get_path(dedit_window_get_document(w2)));
	g_assert_cmpint(dedit_model_n_loops(m2), ==, 1);
	g_assert_cmpint(dedit_model_loop_nth(m2, 0)->npts, ==, 3);
	g_assert_true(dedit_model_is_modified(m2));
	g_assert_nonnull(strstr(dedit_window_get_title_text(w2), "Untitled"));
	dedit_document_wait(dedit_window_get_document(w2));
	gtk_widget_destroy(GTK_WIDGET(w2));
	dedit_recovery_discard(rec, NULL);
	g_free(rec);
}

static void
open_copy(const char *name)
{
	const char *src = g_getenv("TRIM_SRCDIR");
	char *from
	    = g_build_filename(src ? src : TRIM_SRCDIR, "data", name, NULL);
	char *to = g_build_filename(tmpdir, name, NULL), *data = NULL;
	GFile *f;
	gsize len;

	g_assert_true(g_file_get_contents(from, &data, &len, NULL));
	g_assert_true(g_file_set_contents(to, data, (gssize)len, NULL));
	f = g_file_new_for_path(to);
	g_assert_true(dedit_window_open(win, f));
	settle();
	g_object_unref(f);
	g_free(data);
	g_free(to);
	g_free(from);
}

static void
type_into(const char *id, const char *text)
{
	GtkWidget *e = harness_find(GTK_WIDGET(win), id);

	g_assert_nonnull(e);
	g_assert_true(gtk_widget_get_sensitive(e));
	gtk_entry_set_text(GTK_ENTRY(e), text);
	gtk_widget_activate(e);
}

static const char *
entry_text(const char *id)
{
	return gtk_entry_get_text(GTK_ENTRY(harness_find(GTK_WIDGET(win), id)));
}

/* The u, v and weight fields of a selected NURBS control point: shown,
 * typed in (one undo step each), bad input refused. */
static void
test_selection_entries(void)
{
	DeditModel *before;
	const DeditLoop *l;
	char buf[G_ASCII_DTOSTR_BUF_SIZE];
	guint id;

	open_copy("nurbs-trim.tree");
	before
	    = dedit_model_load_tree(dedit_document_get_path(doc()), NULL, NULL);
	l = dedit_model_loop_nth(model(), 0);
	g_assert_cmpint(l->kind, ==, DEDIT_LOOP_NURBS);
	id = l->id;
	dedit_domain_view_select(dedit_window_get_domain_view(win), id, 1);
	/* The entries show the exact values (the weight is 1/sqrt(2), the
	 * point 0.95, 0.95 as the file spells it) ... */
	g_assert_cmpfloat(g_ascii_strtod(entry_text("sel_u_entry"), NULL), ==,
	    l->pts[1].x);
	g_assert_cmpfloat(g_ascii_strtod(entry_text("sel_v_entry"), NULL), ==,
	    l->pts[1].y);
	g_assert_cmpfloat(g_ascii_strtod(entry_text("sel_w_entry"), NULL), ==,
	    l->w[1]);
	g_assert_cmpstr(entry_text("sel_w_entry"), ==,
	    g_ascii_formatd(buf, sizeof(buf), "%.16g", l->w[1]));
	/* ... so Enter on them as they are edits nothing. */
	for (int k = 0; k < 2; k++) {
		const char *id_k = k ? "sel_u_entry" : "sel_w_entry";
		char *same = g_strdup(entry_text(id_k));
		type_into(id_k, same);
		g_free(same);
	}
	g_assert_false(title_marked());
	g_assert_false(dedit_model_can_undo(model()));
	type_into("sel_u_entry", "0.9");
	type_into("sel_v_entry", "0.85");
	type_into("sel_w_entry", "0.5");
	l = dedit_model_loop_by_id(model(), id);
	g_assert_cmpfloat(l->pts[1].x, ==, 0.9);
	g_assert_cmpfloat(l->pts[1].y, ==, 0.85);
	g_assert_cmpfloat(l->w[1], ==, 0.5);
	g_assert_true(title_marked());
	/* Not a number, and a weight that must be > 0: nothing changes. */
	type_into("sel_u_entry", "0.5x");
	g_assert_cmpstr(entry_text("sel_u_entry"), ==, "0.9");
	type_into("sel_w_entry", "-2");
	g_test_message("weight -2: %s", dedit_window_get_message_text(win));
	g_assert_cmpstr(dedit_window_get_message_text(win), !=, "");
	l = dedit_model_loop_by_id(model(), id);
	g_assert_cmpfloat(l->w[1], ==, 0.5);
	g_assert_cmpstr(entry_text("sel_w_entry"), ==, "0.5");
	settle();
	activate("undo");
	activate("undo");
	activate("undo");
	g_assert_true(dedit_model_equal(model(), before));
	g_assert_false(title_marked());
	settle();
	dedit_model_free(before);
}

/* The trimming tree's root flag from the sidebar's check button: the
 * tessellation follows, undo brings the flag and the button back. */
static void
test_outside_active(void)
{
	GtkWidget *check = harness_find(GTK_WIDGET(win), "outside_check");
	gboolean was = dedit_model_get_outside_active(model());
	int tri0, tri1, pts0, pts1;

	g_assert_nonnull(check);
	tess_print(&tri0);
	pts0 = dedit_document_get_tess(doc())->tsurf->npt;
	g_assert_cmpint(
	    gtk_toggle_button_get_active(GTK_TOGGLE_BUTTON(check)), ==, was);
	gtk_button_clicked(GTK_BUTTON(check));
	settle();
	g_assert_cmpint(dedit_model_get_outside_active(model()), ==, !was);
	tess_print(&tri1);
	pts1 = dedit_document_get_tess(doc())->tsurf->npt;
	g_test_message("outside %s: %d points, then %d (root HOLES %d)",
	    was ? "on" : "off", pts0, pts1,
	    dedit_document_get_geometry(doc())->tnurbs->tree.holes);
	g_assert_cmpint(
	    dedit_document_get_geometry(doc())->tnurbs->tree.holes, ==, !was);
	/* The other region: not the same mesh (here the same number of
	 * triangles, but other points). */
	g_assert_true(pts1 != pts0 || tri1 != tri0);
	g_assert_true(title_marked());
	activate("undo");
	settle();
	g_assert_cmpint(dedit_model_get_outside_active(model()), ==, was);
	g_assert_cmpint(
	    gtk_toggle_button_get_active(GTK_TOGGLE_BUTTON(check)), ==, was);
	tess_print(&tri1);
	g_assert_cmpint(tri1, ==, tri0);
	g_assert_cmpint(dedit_document_get_tess(doc())->tsurf->npt, ==, pts0);
	g_assert_false(title_marked());
	activate("redo");
	g_assert_true(
	    gtk_toggle_button_get_active(GTK_TOGGLE_BUTTON(check)) != was);
	activate("undo");
	settle();
}

static gboolean
chooser_shown(gpointer data)
{
	return harness_find_toplevel(GTK_TYPE_FILE_CHOOSER_DIALOG, NULL)
	    != NULL;
}

static gboolean
path_is(gpointer want)
{
	return g_strcmp0(dedit_document_get_path(doc()), want) == 0;
}

static gboolean
folder_is(gpointer chooser)
{
	char *f = gtk_file_chooser_get_current_folder(chooser);
	gboolean in = g_strcmp0(f, tmpdir) == 0;

	g_free(f);
	return in;
}

/* Save As: the chooser proposes the document's name, a name typed
 * without the suffix gets ".tree", the file is written and becomes the
 * document. */
static void
test_save_as(void)
{
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	point_r2 p = l->pts[0];
	char *want = g_build_filename(tmpdir, "saved-as.tree", NULL), *name;
	GtkWidget *d;
	DeditModel *back;

	p.y += 0.01;
	g_assert_true(dedit_model_move_point(model(), l->id, 0, p, NULL));
	activate("save-as");
	g_assert_true(harness_wait(chooser_shown, NULL, HARNESS_TIMEOUT_MS));
	d = harness_find_toplevel(GTK_TYPE_FILE_CHOOSER_DIALOG, NULL);
	name = gtk_file_chooser_get_current_name(GTK_FILE_CHOOSER(d));
	g_assert_cmpstr(name, ==, "nurbs-trim.tree");
	g_free(name);
	/* As a person would: once it is drawn, go to the folder, wait for
	 * the chooser to be there, type the name. */
	gtk_test_widget_wait_for_draw(d);
	g_assert_true(
	    gtk_file_chooser_set_current_folder(GTK_FILE_CHOOSER(d), tmpdir));
	g_assert_true(harness_wait(folder_is, d, HARNESS_TIMEOUT_MS));
	gtk_file_chooser_set_current_name(GTK_FILE_CHOOSER(d), "saved-as");
	harness_shot(d, "save-as.png");
	/* The Save button; the chooser checks the name asynchronously. */
	gtk_button_clicked(GTK_BUTTON(gtk_dialog_get_widget_for_response(
	    GTK_DIALOG(d), GTK_RESPONSE_ACCEPT)));
	if (!harness_wait(path_is, want, HARNESS_TIMEOUT_MS))
		g_test_message("still shown: %d; message: %s",
		    chooser_shown(NULL), dedit_window_get_message_text(win));
	g_assert_cmpstr(dedit_document_get_path(doc()), ==, want);
	g_test_message("after Save As: %s", dedit_window_get_message_text(win));
	g_assert_cmpstr(dedit_document_get_path(doc()), ==, want);
	g_assert_false(title_marked());
	back = dedit_model_load_tree(want, NULL, NULL);
	g_assert_nonnull(back);
	g_assert_true(dedit_model_equal(back, model()));
	g_assert_null(
	    harness_find_toplevel(GTK_TYPE_FILE_CHOOSER_DIALOG, NULL));
	dedit_model_free(back);
	g_free(want);
}

static char *
file_text(const char *path)
{
	char *t = NULL;

	g_assert_true(g_file_get_contents(path, &t, NULL, NULL));
	return t;
}

/* Save, answering the invalid-geometry question with response. */
static void
save_answering(int response)
{
	GtkWidget *d;
	char *text = NULL;

	activate("save");
	d = dedit_window_get_invalid_dialog(win);
	g_assert_nonnull(d);
	g_object_get(d, "secondary-text", &text, NULL);
	g_test_message("question: %s", text);
	g_assert_nonnull(strstr(text, "Save anyway?"));
	harness_shot(d, "invalid-save.png");
	gtk_dialog_response(GTK_DIALOG(d), response);
	g_assert_null(dedit_window_get_invalid_dialog(win));
	g_free(text);
}

/* Save: the window refuses it with a one-button dialog saying why. */
static void
save_refused(void)
{
	GtkWidget *d;
	char *text = NULL, *primary = NULL;

	activate("save");
	d = dedit_window_get_invalid_dialog(win);
	g_assert_nonnull(d);
	g_object_get(d, "text", &primary, "secondary-text", &text, NULL);
	g_test_message("refused: %s / %s", primary, text);
	g_assert_nonnull(strstr(primary, "cannot be saved"));
	g_assert_nonnull(strstr(text, "unit square"));
	g_assert_null(strstr(text, "Save anyway?"));
	g_assert_null(gtk_dialog_get_widget_for_response(
	    GTK_DIALOG(d), GTK_RESPONSE_ACCEPT));
	gtk_dialog_response(GTK_DIALOG(d), GTK_RESPONSE_CLOSE);
	g_assert_null(dedit_window_get_invalid_dialog(win));
	g_free(primary);
	g_free(text);
}

static void
check_file_is(const char *path, const char *want)
{
	char *now = file_text(path);

	g_assert_cmpstr(now, ==, want);
	g_free(now);
}

/* Saving geometry with problems asks first.  Cancel leaves the file as
 * it was; Save Anyway of a point outside the square is refused by the
 * library and the file is still as it was; loops that cross are saved
 * as shown. */
static void
test_invalid_save(void)
{
	char *keep = g_strdup(dedit_document_get_path(doc()));
	char *old = file_text(keep);
	const DeditLoop *l = dedit_model_loop_nth(model(), 0);
	guint id = l->id;
	point_r2 out = { 1.3, l->pts[1].y }, in = { 0.45, 0.45 };
	DeditModel *back;

	/* A point outside the square: the file cannot hold it, so no
	 * Save Anyway is offered, only why. */
	g_assert_true(dedit_model_move_point(model(), id, 1, out, NULL));
	settle();
	g_assert_false(dedit_model_is_valid(model()));
	save_refused();
	check_file_is(keep, old);
	g_assert_true(title_marked());
	activate("undo");
	/* Crossing loops: the file can hold them; the user decides. */
	/* The outer loop dented into the inner one: they cross. */
	g_assert_true(dedit_model_move_point(model(), id, 1, in, NULL));
	settle();
	g_assert_false(dedit_model_is_valid(model()));
	save_answering(GTK_RESPONSE_ACCEPT);
	g_test_message(
	    "after Save Anyway: %s", dedit_window_get_message_text(win));
	g_assert_false(title_marked());
	back = dedit_model_load_tree(keep, NULL, NULL);
	g_assert_nonnull(back);
	g_assert_true(dedit_model_equal(back, model()));
	dedit_model_free(back);
	g_free(old);
	g_free(keep);
}

/* The shortcuts window (with the editing keys) builds. */
static void
test_shortcuts(void)
{
	GtkBuilder *b = gtk_builder_new_from_resource(
	    "/io/github/trim/Editor/gtk/help-overlay.ui");
	GObject *w = gtk_builder_get_object(b, "help_overlay");

	g_assert_true(GTK_IS_SHORTCUTS_WINDOW(w));
	gtk_widget_destroy(GTK_WIDGET(w));
	g_object_unref(b);
}

int
main(int argc, char **argv)
{
	int rc;

	if (!harness_init(&argc, &argv, "1280x800x24"))
		return 1;
	tmpdir = harness_tmpdir("dedit-edit-XXXXXX");
	/* Recovery files and recent files go to the test's own directory. */
	g_setenv("XDG_CACHE_HOME", tmpdir, TRUE);
	g_setenv("XDG_DATA_HOME", tmpdir, TRUE);
	doc_path = harness_copy_fixture(tmpdir, "wave-islands.tree");
	win = harness_window(1100, 650);
	g_test_add_func("/edit/open", test_open);
	g_test_add_func("/edit/drag-and-undo", test_drag_and_undo);
	g_test_add_func("/edit/save", test_save);
	g_test_add_func("/edit/save-in-place", test_save_in_place_message);
	g_test_add_func("/edit/title", test_title);
	g_test_add_func("/edit/draw-loop", test_draw_loop);
	g_test_add_func("/edit/loop-keys", test_loop_keys);
	g_test_add_func("/edit/invalid", test_invalid);
	g_test_add_func("/edit/confirm", test_confirm);
	g_test_add_func("/edit/quit-confirms", test_quit_confirms);
	g_test_add_func("/edit/recovery", test_recovery);
	g_test_add_func("/edit/new-and-clear", test_new_and_clear);
	g_test_add_func("/edit/untitled-recovery", test_untitled_recovery);
	g_test_add_func("/edit/selection-entries", test_selection_entries);
	g_test_add_func("/edit/outside-active", test_outside_active);
	g_test_add_func("/edit/save-as", test_save_as);
	g_test_add_func("/edit/invalid-save", test_invalid_save);
	g_test_add_func("/edit/shortcuts", test_shortcuts);
	rc = g_test_run();
	dedit_document_wait(doc());
	gtk_widget_destroy(GTK_WIDGET(win));
	g_object_unref(harness_app());
	harness_remove_tree(tmpdir);
	g_free(tmpdir);
	g_free(doc_path);
	return rc;
}
