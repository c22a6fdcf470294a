/* test-model.c - the editor's document model: every edit, undo and redo
 * back to identical documents, drags as one step, the modified flag, and
 * the trimming tree rebuilt from containment.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include "testlib.h"
#include "fixtures.h"

/* ==== Documents and the tree ======================================= */

static void
new_document_is_whole_square(void)
{
	DeditModel *m = fx_model();
	CHECK(m != NULL);
	CHECK_INT(dedit_model_n_loops(m), 0);
	CHECK(dedit_model_get_outside_active(m));
	CHECK(dedit_model_point_active(m, (point_r2) { 0.5, 0.5 }));
	CHECK(!dedit_model_is_modified(m));
	CHECK(!dedit_model_can_undo(m));
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	CHECK_INT(t->tree.holes, 1);
	CHECK_INT(t->tree.ncurves, 0);
	CHECK_INT(t->nurbs->ncpu, 2);
	CHECK_STR(t->nurbs->name, "plane.db");
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);
}

static void
bad_surface_is_refused(void)
{
	nurbs_surface *s = fx_plane();
	GError *err = NULL;
	s->nku = 7;
	CHECK(dedit_model_new_from_surface(s, &err) == NULL);
	CHECK(err != NULL && err->domain == DEDIT_MODEL_ERROR);
	g_clear_error(&err);
	fx_free_surface(s);
}

/* Four nested squares added out of order: depth by containment. */
static void
tree_four_levels(void)
{
	DeditModel *m = fx_model();
	guint c = fx_add_square(m, 0.3, 0.3, 0.7, 0.7);
	guint a = fx_add_square(m, 0.1, 0.1, 0.9, 0.9);
	guint d = fx_add_square(m, 0.4, 0.4, 0.6, 0.6);
	guint b = fx_add_square(m, 0.2, 0.2, 0.8, 0.8);

	CHECK_INT(dedit_model_loop_depth(m, a), 0);
	CHECK_INT(dedit_model_loop_depth(m, b), 1);
	CHECK_INT(dedit_model_loop_depth(m, c), 2);
	CHECK_INT(dedit_model_loop_depth(m, d), 3);
	CHECK_INT(dedit_model_loop_parent(m, a), 0);
	CHECK_INT(dedit_model_loop_parent(m, b), a);
	CHECK_INT(dedit_model_loop_parent(m, c), b);
	CHECK_INT(dedit_model_loop_parent(m, d), c);
	/* Outside active: a is a hole, b an island, c a hole, d an island. */
	CHECK(dedit_model_loop_is_hole(m, a));
	CHECK(!dedit_model_loop_is_hole(m, b));
	CHECK(dedit_model_loop_is_hole(m, c));
	CHECK(!dedit_model_loop_is_hole(m, d));
	CHECK(dedit_model_point_active(m, (point_r2) { 0.05, 0.5 }));
	CHECK(!dedit_model_point_active(m, (point_r2) { 0.15, 0.5 }));
	CHECK(dedit_model_point_active(m, (point_r2) { 0.25, 0.5 }));
	CHECK(!dedit_model_point_active(m, (point_r2) { 0.35, 0.5 }));
	CHECK(dedit_model_point_active(m, (point_r2) { 0.5, 0.5 }));

	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	const Trimming_tree_t *lv = &t->tree;
	double lo[4] = { 0.1, 0.2, 0.3, 0.4 };
	for (int depth = 0; depth < 4; depth++) {
		CHECK_INT(lv->holes, depth % 2 == 0);
		CHECK_INT(lv->ncurves, 1);
		if (lv->ncurves != 1)
			break;
		CHECK_INT(lv->curves[1].num_vertices, 4);
		CHECK_NEAR(lv->curves[1].vertices[1].x, lo[depth], 0.0);
		lv = &lv->curves[1].sub;
	}
	CHECK_INT(lv->ncurves, 0);
	CHECK_INT(lv->holes, 1);
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	dedit_model_free_trimmed_nurbs(t);

	/* With the outside removed, the levels flip. */
	dedit_model_set_outside_active(m, FALSE);
	CHECK(!dedit_model_loop_is_hole(m, a));
	CHECK(dedit_model_loop_is_hole(m, b));
	CHECK(!dedit_model_point_active(m, (point_r2) { 0.05, 0.5 }));
	CHECK(dedit_model_point_active(m, (point_r2) { 0.15, 0.5 }));
	t = dedit_model_to_trimmed_nurbs(m);
	CHECK_INT(t->tree.holes, 0);
	CHECK_INT(t->tree.curves[1].sub.holes, 1);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);
}

/* Siblings keep the list order under their parent. */
static void
tree_siblings(void)
{
	DeditModel *m = fx_model();
	guint s1 = fx_add_square(m, 0.6, 0.6, 0.8, 0.8);
	guint big = fx_add_square(m, 0.1, 0.1, 0.9, 0.9);
	guint s2 = fx_add_square(m, 0.2, 0.2, 0.4, 0.4);
	guint lone = fx_add_circle(m, 0.95, 0.05, 0.03);

	CHECK(lone != 0);
	CHECK_INT(dedit_model_loop_parent(m, s1), big);
	CHECK_INT(dedit_model_loop_parent(m, s2), big);
	CHECK_INT(dedit_model_loop_depth(m, lone), 0);
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	CHECK_INT(t->tree.ncurves, 2); /* big, then the circle */
	if (t->tree.ncurves == 2) {
		const Trimming_curve_t *b = &t->tree.curves[1];
		CHECK_INT(b->sub.ncurves, 2);
		CHECK(b->nurbs == NULL);
		CHECK(t->tree.curves[2].nurbs != NULL);
		CHECK_INT(t->tree.curves[2].nurbs->ncp, 9);
		CHECK_INT(t->tree.curves[2].num_vertices, 9);
		if (b->sub.ncurves == 2) {
			CHECK_NEAR(b->sub.curves[1].vertices[1].x, 0.6, 0.0);
			CHECK_NEAR(b->sub.curves[2].vertices[1].x, 0.2, 0.0);
			CHECK_INT(b->sub.holes, 0);
		}
	}
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);
}

/* A loop moved out of its parent changes level, and back with undo. */
static void
tree_follows_moves(void)
{
	DeditModel *m = fx_model();
	guint big = fx_add_square(m, 0.1, 0.1, 0.5, 0.5);
	guint small = fx_add_square(m, 0.2, 0.2, 0.3, 0.3);
	guint inner = fx_add_square(m, 0.22, 0.22, 0.28, 0.28);

	CHECK_INT(dedit_model_loop_depth(m, inner), 2);
	CHECK(dedit_model_transform_loop(m, small, 0.5, 0.5, 1.0, 0.0, NULL));
	CHECK_INT(dedit_model_loop_depth(m, small), 0);
	CHECK_INT(dedit_model_loop_parent(m, small), 0);
	/* inner stayed where it was: now directly inside big. */
	CHECK_INT(dedit_model_loop_parent(m, inner), big);
	CHECK_INT(dedit_model_loop_depth(m, inner), 1);
	CHECK(dedit_model_loop_is_hole(m, small));
	CHECK(dedit_model_undo(m));
	CHECK_INT(dedit_model_loop_parent(m, small), big);
	CHECK_INT(dedit_model_loop_parent(m, inner), small);
	/* Moving the big loop away leaves both smaller ones at the root. */
	CHECK(dedit_model_transform_loop(m, big, 0.45, 0.0, 1.0, 0.0, NULL));
	CHECK_INT(dedit_model_loop_depth(m, small), 0);
	CHECK_INT(dedit_model_loop_depth(m, inner), 1);
	/* A loop scaled up around others becomes their parent. */
	CHECK(dedit_model_transform_loop(m, inner, 0.0, 0.0, 20.0, 0.0, NULL));
	CHECK_INT(dedit_model_loop_depth(m, inner), 0);
	CHECK_INT(dedit_model_loop_parent(m, small), inner);
	dedit_model_free(m);
}

/* A hand-made tree that matches the geometry imports as is, round trips,
 * and one that does not is flagged. */
static void
import_round_trip(void)
{
	DeditModel *m = fx_model();
	fx_add_square(m, 0.1, 0.1, 0.9, 0.9);
	fx_add_square(m, 0.2, 0.2, 0.5, 0.5);
	fx_add_circle(m, 0.7, 0.7, 0.1);
	fx_add_square(m, 0.25, 0.25, 0.3, 0.3);
	dedit_model_set_outside_active(m, FALSE);
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);

	gboolean differs = TRUE;
	GError *err = NULL;
	DeditModel *back
	    = dedit_model_new_from_trimmed_nurbs(t, &differs, &err);
	CHECK(back != NULL && err == NULL);
	CHECK(!differs);
	CHECK_INT(dedit_model_n_loops(back), 4);
	CHECK(!dedit_model_get_outside_active(back));
	Trimmed_nurbs_t *t2 = dedit_model_to_trimmed_nurbs(back);
	CHECK(fx_tree_equal(&t->tree, &t2->tree));
	/* Ids are given depth first; importing again gives an equal model. */
	DeditModel *again = dedit_model_new_from_trimmed_nurbs(t2, NULL, NULL);
	CHECK(dedit_model_equal(back, again));
	CHECK(!dedit_model_equal(back, m) || dedit_model_n_loops(m) == 4);
	dedit_model_free_trimmed_nurbs(t2);
	dedit_model_free(again);
	dedit_model_free(back);

	/* Move the inner square (child of child) up to the root level. */
	Trimming_tree_t *root = &t->tree;
	Trimming_curve_t *first = &root->curves[1];
	CHECK_INT(first->sub.ncurves, 2);
	Trimming_curve_t *mid = &first->sub.curves[1];
	CHECK_INT(mid->sub.ncurves, 1);
	Trimming_curve_t moved = mid->sub.curves[1];
	Trimming_curve_t *grown = g_renew(Trimming_curve_t, root->curves, 3);
	root->curves = grown;
	root->curves[2] = moved;
	root->ncurves = 2;
	mid = &root->curves[1].sub.curves[1];
	g_free(mid->sub.curves);
	mid->sub.curves = NULL;
	mid->sub.ncurves = 0;
	back = dedit_model_new_from_trimmed_nurbs(t, &differs, NULL);
	CHECK(back != NULL);
	CHECK(differs);
	/* The rebuilt tree puts it back where the geometry says. */
	guint last = dedit_model_loop_nth(back, 3)->id;
	CHECK_INT(dedit_model_loop_depth(back, last), 2);
	dedit_model_free(back);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);
}

/* A closing point equal to the first is dropped on import and on add. */
static void
closing_point_dropped(void)
{
	DeditModel *m = fx_model();
	point_r2 p[5];
	fx_square(p, 0.1, 0.1, 0.2, 0.2);
	p[4] = p[0];
	guint id;
	CHECK(dedit_model_add_polyline(m, p, 5, &id, NULL));
	CHECK_INT(dedit_model_loop_by_id(m, id)->npts, 4);
	dedit_model_free(m);
}

/* ==== Edits, each undone and redone ================================= */

/* Apply a list of edits; after each, remember the state; then undo all
 * the way back and redo all the way forward, comparing every state. */
static void
every_edit_undo_redo(void)
{
	DeditModel *m = fx_model();
	FxState st[32];
	int n = 0;
	guint a, b, c, circ;
	int k = -1;
	int del[2] = { 0, 2 };

	st[n++] = fx_state(m);
	a = fx_add_square(m, 0.1, 0.1, 0.9, 0.9);
	st[n++] = fx_state(m);
	b = fx_add_square(m, 0.2, 0.2, 0.4, 0.4);
	st[n++] = fx_state(m);
	circ = fx_add_circle(m, 0.65, 0.65, 0.15);
	st[n++] = fx_state(m);
	CHECK(dedit_model_move_point(m, a, 2, (point_r2) { 0.95, 0.92 }, NULL));
	st[n++] = fx_state(m);
	CHECK(dedit_model_insert_point(m, b, 1, 0.5, &k, NULL));
	CHECK_INT(k, 2);
	st[n++] = fx_state(m);
	CHECK(dedit_model_insert_point(m, circ, 3, 0.25, &k, NULL));
	st[n++] = fx_state(m);
	CHECK(dedit_model_delete_points(m, b, del, 2, NULL));
	st[n++] = fx_state(m);
	CHECK(dedit_model_set_weight(m, circ, 4, 2.0, NULL));
	st[n++] = fx_state(m);
	CHECK(dedit_model_move_point(
	    m, circ, 0, (point_r2) { 0.82, 0.66 }, NULL));
	st[n++] = fx_state(m);
	CHECK(dedit_model_transform_loop(m, circ, -0.02, 0.01, 0.9, 0.3, NULL));
	st[n++] = fx_state(m);
	c = fx_add_square(m, 0.3, 0.6, 0.35, 0.65);
	st[n++] = fx_state(m);
	CHECK(dedit_model_delete_loop(m, c, NULL));
	st[n++] = fx_state(m);
	dedit_model_set_outside_active(m, FALSE);
	st[n++] = fx_state(m);
	dedit_model_clear_trims(m);
	st[n++] = fx_state(m);
	CHECK_INT(dedit_model_n_loops(m), 0);
	CHECK(dedit_model_get_outside_active(m));

	/* Each edit made a change. */
	for (int i = 1; i < n; i++)
		CHECK_MSG(!fx_tree_equal(&st[i].t->tree, &st[i - 1].t->tree)
		        || st[i].ids->len != st[i - 1].ids->len,
		    "edit %d changed nothing", i);
	for (int i = n - 2; i >= 0; i--) {
		CHECK(dedit_model_undo(m));
		CHECK_MSG(fx_state_is(m, &st[i]), "undo to state %d", i);
	}
	CHECK(!dedit_model_undo(m));
	CHECK(fx_state_is(m, &st[0]));
	for (int i = 1; i < n; i++) {
		CHECK(dedit_model_redo(m));
		CHECK_MSG(fx_state_is(m, &st[i]), "redo to state %d", i);
	}
	CHECK(!dedit_model_redo(m));
	/* Undo half-way, and the serialised text is as it was. */
	for (int i = n - 1; i > 5; i--)
		dedit_model_undo(m);
	char *now = fx_tree_text(m);
	DeditModel *ref
	    = dedit_model_new_from_trimmed_nurbs(st[5].t, NULL, NULL);
	char *then = fx_tree_text(ref);
	CHECK(now != NULL && then != NULL);
	CHECK_STR(now, then);
	g_free(now);
	g_free(then);
	dedit_model_free(ref);
	for (int i = 0; i < n; i++)
		fx_state_free(&st[i]);
	dedit_model_free(m);
}

/* A random script of edits and drags (some failing, some cancelled):
 * after every step the state is recorded; undoing walks back through
 * exactly those states and redoing forward again. */
static void
random_script_undo_redo(void)
{
	GRand *r = g_rand_new_with_seed(1234);
	DeditModel *m = fx_model();
	GArray *states = g_array_new(FALSE, FALSE, sizeof(FxState));
	FxState s0 = fx_state(m);
	g_array_append_val(states, s0);

	for (int step = 0; step < 300; step++) {
		int n = dedit_model_n_loops(m);
		const DeditLoop *l = n
		    ? dedit_model_loop_nth(m, g_rand_int_range(r, 0, n))
		    : NULL;
		guint id = l ? l->id : 0;
		int npts = l ? l->npts : 1;
		int idx = g_rand_int_range(r, 0, npts + 1); /* sometimes bad */
		point_r2 p = { g_rand_double(r), g_rand_double(r) };
		guint64 rev = dedit_model_revision(m);
		switch (g_rand_int_range(r, 0, 9)) {
		case 0:
			fx_add_square(m, p.x * 0.5, p.y * 0.5, p.x * 0.5 + 0.2,
			    p.y * 0.5 + 0.1);
			break;
		case 1:
			fx_add_circle(m, 0.3 + 0.4 * p.x, 0.3 + 0.4 * p.y, 0.1);
			break;
		case 2:
			dedit_model_move_point(m, id, idx, p, NULL);
			break;
		case 3:
			dedit_model_insert_point(
			    m, id, idx, g_rand_double(r), NULL, NULL);
			break;
		case 4:
			dedit_model_delete_points(m, id, &idx, 1, NULL);
			break;
		case 5:
			if (g_rand_int_range(r, 0, 4) == 0)
				dedit_model_delete_loop(m, id, NULL);
			break;
		case 6:
			dedit_model_set_weight(m, id, idx, 0.5 + p.x, NULL);
			break;
		case 7: {
			gboolean cancel = g_rand_boolean(r);
			dedit_model_begin_drag(m, "Drag");
			for (int k = 1; k <= 5; k++)
				dedit_model_transform_loop(
				    m, id, 0.01 * k, 0, 1, 0.1 * k, NULL);
			if (cancel)
				dedit_model_cancel_drag(m);
			else
				dedit_model_end_drag(m);
			break;
		}
		default:
			dedit_model_set_outside_active(m, g_rand_boolean(r));
			break;
		}
		/* Record only steps that changed the document. */
		FxState last = g_array_index(states, FxState, states->len - 1);
		if (dedit_model_revision(m) != rev && !fx_state_is(m, &last)) {
			FxState s = fx_state(m);
			g_array_append_val(states, s);
		}
	}
	CHECK(states->len > 100);
	int bad = 0;
	for (int i = (int)states->len - 2; i >= 0; i--) {
		CHECK(dedit_model_undo(m));
		bad += !fx_state_is(m, &g_array_index(states, FxState, i));
	}
	CHECK(!dedit_model_can_undo(m));
	for (guint i = 1; i < states->len; i++) {
		CHECK(dedit_model_redo(m));
		bad += !fx_state_is(m, &g_array_index(states, FxState, i));
	}
	CHECK_INT(bad, 0);
	for (guint i = 0; i < states->len; i++)
		fx_state_free(&g_array_index(states, FxState, i));
	g_array_unref(states);
	dedit_model_free(m);
	g_rand_free(r);
}

/* New loops after an undo get fresh ids?  No: ids come back with the
 * state, so redo and the same edit again agree. */
static void
ids_are_stable(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.1, 0.1, 0.2, 0.2);
	guint b = fx_add_square(m, 0.3, 0.3, 0.4, 0.4);
	CHECK(a != b && a != 0 && b != 0);
	CHECK(dedit_model_move_point(m, a, 0, (point_r2) { 0.05, 0.05 }, NULL));
	CHECK_INT(dedit_model_loop_by_id(m, a)->id, a);
	CHECK_INT(dedit_model_loop_index(m, b), 1);
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_loop_by_id(m, b) == NULL);
	guint again = fx_add_square(m, 0.5, 0.5, 0.6, 0.6);
	CHECK_INT(again, b);
	CHECK(!dedit_model_can_redo(m));
	dedit_model_free(m);
}

static void
failed_edits_change_nothing(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.1, 0.1, 0.2, 0.2);
	guint circ = fx_add_circle(m, 0.5, 0.5, 0.1);
	FxState before = fx_state(m);
	guint64 rev = dedit_model_revision(m);
	GError *err = NULL;
	int too_many[7] = { 1, 2, 3, 4, 5, 6, 7 };
	int ends[1] = { 8 };
	int bad[1] = { 4 };

	CHECK(!dedit_model_move_point(m, 999, 0, (point_r2) { 0, 0 }, &err));
	CHECK(err && err->code == DEDIT_MODEL_ERROR_NOT_FOUND);
	g_clear_error(&err);
	CHECK(!dedit_model_move_point(m, a, 4, (point_r2) { 0, 0 }, &err));
	CHECK(err && err->code == DEDIT_MODEL_ERROR_INVALID);
	g_clear_error(&err);
	CHECK(!dedit_model_move_point(m, a, 0, (point_r2) { NAN, 0 }, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_insert_point(m, a, 4, 0.5, NULL, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_insert_point(m, circ, 8, 0.5, NULL, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_delete_points(m, a, bad, 1, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_delete_points(m, circ, too_many, 7, &err));
	CHECK_CONTAINS(err ? err->message : NULL, "degree 2");
	g_clear_error(&err);
	CHECK(!dedit_model_delete_points(m, circ, ends, 1, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_set_weight(m, circ, 1, 0.0, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_set_weight(m, a, 1, 1.0, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_transform_loop(m, a, 0, 0, -1.0, 0, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_delete_loop(m, 999, &err));
	g_clear_error(&err);
	CHECK(!dedit_model_add_polyline(m, NULL, 0, NULL, &err));
	g_clear_error(&err);
	double w[3] = { 1, 1, 1 }, kn[4] = { 0, 0, 1, 1 };
	point_r2 p3[3] = { { 0.1, 0.1 }, { 0.2, 0.1 }, { 0.1, 0.2 } };
	CHECK(!dedit_model_add_nurbs(m, 1, 3, p3, w, 4, kn, NULL, &err));
	g_clear_error(&err);
	/* A move to where the point already is adds no step. */
	CHECK(dedit_model_move_point(m, a, 0, (point_r2) { 0.1, 0.1 }, NULL));
	CHECK(fx_state_is(m, &before));
	CHECK_INT(dedit_model_revision(m), rev);
	CHECK_STR(dedit_model_undo_label(m), "Add curve");
	fx_state_free(&before);
	dedit_model_free(m);
}

/* Polyline insertion puts the point on the segment; NURBS insertion
 * keeps the curve. */
static void
insert_point_geometry(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.1, 0.1, 0.3, 0.3);
	guint circ = fx_add_circle(m, 0.6, 0.6, 0.2);
	int k;

	CHECK(dedit_model_insert_point(m, a, 3, 0.25, &k, NULL));
	const DeditLoop *l = dedit_model_loop_by_id(m, a);
	CHECK_INT(k, 4);
	CHECK_INT(l->npts, 5);
	CHECK_NEAR(l->pts[4].x, 0.1, 1e-15);
	CHECK_NEAR(l->pts[4].y, 0.25, 1e-15);

	const DeditLoop *before = dedit_model_loop_by_id(m, circ);
	point_r2 ref[50];
	for (int i = 0; i < 50; i++)
		ref[i] = dedit_loop_nurbs_point(before, i / 49.0);
	for (int seg = 0; seg < 8; seg += 3) {
		CHECK(dedit_model_insert_point(m, circ, seg, 0.5, &k, NULL));
		const DeditLoop *after = dedit_model_loop_by_id(m, circ);
		CHECK_INT(after->nknots, after->npts + after->deg + 1);
		double worst = 0.0;
		for (int i = 0; i < 50; i++) {
			point_r2 q = dedit_loop_nurbs_point(after, i / 49.0);
			worst = fmax(
			    worst, hypot(q.x - ref[i].x, q.y - ref[i].y));
		}
		CHECK_NEAR(worst, 0.0, 1e-12);
		CHECK(k >= 0 && k < after->npts);
	}
	CHECK_INT(dedit_model_loop_by_id(m, circ)->npts, 12);
	/* A point on the circle really is at radius 0.2. */
	point_r2 q
	    = dedit_loop_nurbs_point(dedit_model_loop_by_id(m, circ), 0.3);
	CHECK_NEAR(hypot(q.x - 0.6, q.y - 0.6), 0.2, 1e-12);
	dedit_model_free(m);
}

static void
delete_points_and_loops(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.1, 0.1, 0.3, 0.3);
	guint circ = fx_add_circle(m, 0.6, 0.6, 0.2);
	int two[3] = { 3, 1, 3 };
	int all[2] = { 0, 1 };
	int mid[1] = { 4 };

	CHECK(dedit_model_delete_points(m, a, two, 3, NULL));
	const DeditLoop *l = dedit_model_loop_by_id(m, a);
	CHECK_INT(l->npts, 2);
	CHECK_NEAR(l->pts[0].x, 0.1, 0.0);
	CHECK_NEAR(l->pts[1].x, 0.3, 0.0);
	CHECK_NEAR(l->pts[1].y, 0.3, 0.0);
	/* Deleting every point removes the loop. */
	CHECK(dedit_model_delete_points(m, a, all, 2, NULL));
	CHECK(dedit_model_loop_by_id(m, a) == NULL);
	CHECK(dedit_model_delete_points(m, circ, mid, 1, NULL));
	l = dedit_model_loop_by_id(m, circ);
	CHECK_INT(l->npts, 8);
	CHECK_INT(l->nknots, 11);
	for (int i = 0; i + 1 < l->nknots; i++)
		CHECK(l->knots[i] <= l->knots[i + 1]);
	CHECK(dedit_loop_ends_tied(l));
	CHECK(dedit_model_delete_loop(m, circ, NULL));
	CHECK_INT(dedit_model_n_loops(m), 0);
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_undo(m));
	CHECK_INT(dedit_model_loop_by_id(m, a)->npts, 2);
	dedit_model_free(m);
}

/* The tied ends of a closed NURBS curve move together, weights too. */
static void
nurbs_ends_tied(void)
{
	DeditModel *m = fx_model();
	guint circ = fx_add_circle(m, 0.5, 0.5, 0.2);

	CHECK(
	    dedit_model_move_point(m, circ, 8, (point_r2) { 0.75, 0.5 }, NULL));
	const DeditLoop *l = dedit_model_loop_by_id(m, circ);
	CHECK_NEAR(l->pts[0].x, 0.75, 0.0);
	CHECK_NEAR(l->pts[8].x, 0.75, 0.0);
	CHECK(dedit_model_set_weight(m, circ, 0, 3.0, NULL));
	l = dedit_model_loop_by_id(m, circ);
	CHECK_NEAR(l->w[8], 3.0, 0.0);
	CHECK(dedit_model_set_weight(m, circ, 2, 0.5, NULL));
	l = dedit_model_loop_by_id(m, circ);
	CHECK_NEAR(l->w[2], 0.5, 0.0);
	/* A larger weight pulls the curve towards its control point. */
	point_r2 c2 = l->pts[2];
	CHECK(dedit_model_set_weight(m, circ, 2, 5.0, NULL));
	l = dedit_model_loop_by_id(m, circ);
	point_r2 q = dedit_loop_nurbs_point(l, 0.25);
	CHECK(hypot(q.x - c2.x, q.y - c2.y) < 0.05);
	dedit_model_free(m);
}

static void
transform_about_centre(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.2, 0.2, 0.4, 0.4);

	CHECK(dedit_model_transform_loop(m, a, 0.0, 0.0, 2.0, 0.0, NULL));
	const DeditLoop *l = dedit_model_loop_by_id(m, a);
	CHECK_NEAR(l->pts[0].x, 0.1, 1e-15);
	CHECK_NEAR(l->pts[2].y, 0.5, 1e-15);
	CHECK(
	    dedit_model_transform_loop(m, a, 0.1, -0.05, 1.0, G_PI / 2, NULL));
	l = dedit_model_loop_by_id(m, a);
	/* (0.1,0.1) about (0.3,0.3) by 90 degrees: (0.5,0.1), then moved. */
	CHECK_NEAR(l->pts[0].x, 0.6, 1e-15);
	CHECK_NEAR(l->pts[0].y, 0.05, 1e-15);
	point_r2 c = dedit_loop_centre(l);
	CHECK_NEAR(c.x, 0.4, 1e-15);
	CHECK_NEAR(c.y, 0.25, 1e-15);
	dedit_model_free(m);
}

/* A rotation, then its inverse, gives the loop back (but for rounding),
 * and so does a scale: the centre they are about stays put.  (About the
 * middle of the bounding box, an uneven triangle crept at each step.) */
static void
rotate_back_and_forth(void)
{
	static const point_r2 tri[3]
	    = { { 0.45, 0.12 }, { 0.55, 0.12 }, { 0.5, 0.2 } };
	DeditModel *m = fx_model();
	guint id;
	CHECK(dedit_model_add_polyline(m, tri, 3, &id, NULL));
	for (int k = 0; k < 10; k++) {
		CHECK(dedit_model_transform_loop(m, id, 0, 0, 1.0, -G_PI / 36,
		    NULL));
		CHECK(dedit_model_transform_loop(m, id, 0, 0, 1.0, G_PI / 36,
		    NULL));
		CHECK(dedit_model_transform_loop(m, id, 0, 0, 1.05, 0.0, NULL));
		CHECK(dedit_model_transform_loop(m, id, 0, 0, 1 / 1.05, 0.0,
		    NULL));
	}
	const DeditLoop *l = dedit_model_loop_by_id(m, id);
	for (int i = 0; i < 3; i++) {
		CHECK_NEAR(l->pts[i].x, tri[i].x, 1e-14);
		CHECK_NEAR(l->pts[i].y, tri[i].y, 1e-14);
	}
	dedit_model_free(m);
}

/* ==== Drags ========================================================= */

static int notified;

static void
count_notify(DeditModel *m, gpointer data)
{
	(void)m;
	(*(int *)data)++;
}

static void
drag_is_one_step(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.2, 0.2, 0.4, 0.4);
	FxState before = fx_state(m);

	notified = 0;
	dedit_model_set_notify(m, count_notify, &notified);
	dedit_model_begin_drag(m, "Move point");
	CHECK(dedit_model_in_drag(m));
	for (int i = 1; i <= 60; i++)
		CHECK(dedit_model_move_point(
		    m, a, 1, (point_r2) { 0.4 + i * 0.001, 0.2 }, NULL));
	CHECK_INT(notified, 60);
	CHECK(dedit_model_can_undo(m));
	CHECK_STR(dedit_model_undo_label(m), "Move point");
	dedit_model_end_drag(m);
	CHECK(!dedit_model_in_drag(m));
	CHECK_NEAR(dedit_model_loop_by_id(m, a)->pts[1].x, 0.46, 1e-15);
	CHECK(dedit_model_undo(m));
	CHECK(fx_state_is(m, &before));
	CHECK_STR(dedit_model_undo_label(m), "Add curve");
	CHECK(dedit_model_redo(m));
	CHECK_NEAR(dedit_model_loop_by_id(m, a)->pts[1].x, 0.46, 1e-15);

	/* A drag that changes nothing adds no step. */
	dedit_model_begin_drag(m, "Nothing");
	dedit_model_end_drag(m);
	CHECK_STR(dedit_model_undo_label(m), "Move point");

	/* Cancel puts everything back. */
	FxState mid = fx_state(m);
	dedit_model_begin_drag(m, "Move point");
	dedit_model_move_point(m, a, 0, (point_r2) { 0.0, 0.0 }, NULL);
	dedit_model_cancel_drag(m);
	CHECK(fx_state_is(m, &mid));
	CHECK_STR(dedit_model_undo_label(m), "Move point");
	CHECK(dedit_model_is_modified(m));
	fx_state_free(&mid);
	fx_state_free(&before);
	dedit_model_free(m);
}

/* Transforms in a drag are from the start of the drag: the last one
 * counts, not their sum. */
static void
drag_transform_from_start(void)
{
	DeditModel *m1 = fx_model(), *m2 = fx_model();
	guint a1 = fx_add_circle(m1, 0.5, 0.5, 0.2);
	guint a2 = fx_add_circle(m2, 0.5, 0.5, 0.2);

	dedit_model_begin_drag(m1, "Rotate curve");
	for (int i = 1; i <= 10; i++)
		CHECK(dedit_model_transform_loop(
		    m1, a1, 0.01 * i, 0.0, 1.0 + 0.01 * i, 0.05 * i, NULL));
	dedit_model_end_drag(m1);
	CHECK(dedit_model_transform_loop(m2, a2, 0.1, 0.0, 1.1, 0.5, NULL));
	CHECK(dedit_model_equal(m1, m2));
	CHECK(dedit_model_undo(m1));
	CHECK(dedit_model_can_undo(m1));
	CHECK(dedit_model_undo(m1));
	CHECK(!dedit_model_can_undo(m1));
	dedit_model_free(m1);
	dedit_model_free(m2);
}

/* An undo in the middle of a drag ends the drag first. */
static void
undo_during_drag(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.2, 0.2, 0.4, 0.4);
	FxState before = fx_state(m);

	dedit_model_begin_drag(m, "Move point");
	dedit_model_move_point(m, a, 0, (point_r2) { 0.1, 0.1 }, NULL);
	CHECK(dedit_model_undo(m));
	CHECK(!dedit_model_in_drag(m));
	CHECK(fx_state_is(m, &before));
	CHECK(dedit_model_redo(m));
	CHECK_NEAR(dedit_model_loop_by_id(m, a)->pts[0].x, 0.1, 0.0);
	fx_state_free(&before);
	dedit_model_free(m);
}

/* ==== The modified flag ============================================= */

static void
modified_through_undo_redo(void)
{
	DeditModel *m = fx_model();
	CHECK(!dedit_model_is_modified(m));
	guint a = fx_add_square(m, 0.2, 0.2, 0.4, 0.4);
	CHECK(dedit_model_is_modified(m));
	dedit_model_mark_saved(m);
	CHECK(!dedit_model_is_modified(m));
	dedit_model_move_point(m, a, 0, (point_r2) { 0.1, 0.1 }, NULL);
	CHECK(dedit_model_is_modified(m));
	CHECK(dedit_model_undo(m)); /* back at the save */
	CHECK(!dedit_model_is_modified(m));
	CHECK(dedit_model_undo(m)); /* before the save */
	CHECK(dedit_model_is_modified(m));
	CHECK(dedit_model_redo(m));
	CHECK(!dedit_model_is_modified(m));
	CHECK(dedit_model_redo(m));
	CHECK(dedit_model_is_modified(m));
	/* Undo to the save, then branch off: the saved state is gone. */
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_is_modified(m));
	fx_add_square(m, 0.5, 0.5, 0.6, 0.6);
	CHECK(dedit_model_is_modified(m));
	CHECK(dedit_model_undo(m));
	CHECK(dedit_model_is_modified(m)); /* the empty document, never saved */
	CHECK(dedit_model_can_redo(m));
	/* A drag counts once, and undoing it restores "saved". */
	CHECK(dedit_model_redo(m));
	dedit_model_mark_saved(m);
	dedit_model_begin_drag(m, "Move curve");
	dedit_model_transform_loop(
	    m, dedit_model_loop_nth(m, 0)->id, 0.01, 0, 1, 0, NULL);
	CHECK(dedit_model_is_modified(m));
	dedit_model_end_drag(m);
	CHECK(dedit_model_undo(m));
	CHECK(!dedit_model_is_modified(m));
	dedit_model_mark_modified(m);
	CHECK(dedit_model_is_modified(m));
	dedit_model_free(m);
}

/* ==== Picking ======================================================= */

static void
picking(void)
{
	DeditModel *m = fx_model();
	guint big = fx_add_square(m, 0.1, 0.1, 0.9, 0.9);
	guint small = fx_add_square(m, 0.4, 0.4, 0.6, 0.6);
	guint id = 0;
	int idx = -1, seg = -1;
	double f = -1;

	CHECK(dedit_model_pick_point(
	    m, (point_r2) { 0.61, 0.59 }, 0.02, &id, &idx));
	CHECK_INT(id, small);
	CHECK_INT(idx, 2);
	CHECK(!dedit_model_pick_point(
	    m, (point_r2) { 0.5, 0.5 }, 0.02, &id, &idx));
	CHECK(dedit_model_pick_segment(
	    m, (point_r2) { 0.3, 0.905 }, 0.01, &id, &seg, &f));
	CHECK_INT(id, big);
	CHECK_INT(seg, 2);
	CHECK_NEAR(f, 0.75, 1e-12);
	CHECK_INT(
	    dedit_model_pick_loop(m, (point_r2) { 0.5, 0.5 }, 0.01), small);
	CHECK_INT(dedit_model_pick_loop(m, (point_r2) { 0.2, 0.5 }, 0.01), big);
	CHECK_INT(
	    dedit_model_pick_loop(m, (point_r2) { 0.399, 0.5 }, 0.01), small);
	CHECK_INT(dedit_model_pick_loop(m, (point_r2) { 0.05, 0.5 }, 0.01), 0);
	dedit_model_free(m);
}

int
main(void)
{
	TL_RUN(new_document_is_whole_square);
	TL_RUN(bad_surface_is_refused);
	TL_RUN(tree_four_levels);
	TL_RUN(tree_siblings);
	TL_RUN(tree_follows_moves);
	TL_RUN(import_round_trip);
	TL_RUN(closing_point_dropped);
	TL_RUN(every_edit_undo_redo);
	TL_RUN(random_script_undo_redo);
	TL_RUN(ids_are_stable);
	TL_RUN(failed_edits_change_nothing);
	TL_RUN(insert_point_geometry);
	TL_RUN(delete_points_and_loops);
	TL_RUN(nurbs_ends_tied);
	TL_RUN(transform_about_centre);
	TL_RUN(rotate_back_and_forth);
	TL_RUN(drag_is_one_step);
	TL_RUN(drag_transform_from_start);
	TL_RUN(undo_during_drag);
	TL_RUN(modified_through_undo_redo);
	TL_RUN(picking);
	return tl_done();
}
