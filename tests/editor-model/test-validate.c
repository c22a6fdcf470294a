/* test-validate.c - the model's validation finds each kind of problem,
 * where it is, and nothing on valid documents.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include "testlib.h"
#include "fixtures.h"
#include "editor/model/dedit-geom.h"
#include "editor/model/dedit-validate.h"

static int
count_kind(GPtrArray *probs, DeditProblemKind kind)
{
	int n = 0;
	for (guint i = 0; i < probs->len; i++)
		n += ((DeditProblem *)g_ptr_array_index(probs, i))->kind
		    == kind;
	return n;
}

static const DeditProblem *
first_of(GPtrArray *probs, DeditProblemKind kind)
{
	for (guint i = 0; i < probs->len; i++) {
		const DeditProblem *p = g_ptr_array_index(probs, i);
		if (p->kind == kind)
			return p;
	}
	return NULL;
}

/* Nested, sibling, NURBS and many-loop documents: no problems, and the
 * library agrees they are valid. */
static void
valid_documents_have_none(void)
{
	DeditModel *m = fx_model();
	fx_add_square(m, 0.1, 0.1, 0.9, 0.9);
	fx_add_square(m, 0.2, 0.2, 0.8, 0.8);
	fx_add_square(m, 0.3, 0.3, 0.45, 0.45);
	fx_add_circle(m, 0.6, 0.6, 0.1);
	fx_add_square(m, 0.0, 0.0, 0.05, 0.05); /* on the border: allowed */
	GPtrArray *p = dedit_model_validate(m);
	CHECK_INT(p->len, 0);
	g_ptr_array_unref(p);
	CHECK(dedit_model_is_valid(m));
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);

	/* 900 small squares, 3600 segments: none touch. */
	m = fx_model();
	for (int i = 0; i < 30; i++)
		for (int j = 0; j < 30; j++)
			fx_add_square(m, i / 30.0 + 0.005, j / 30.0 + 0.005,
			    (i + 1) / 30.0 - 0.005, (j + 1) / 30.0 - 0.005);
	p = dedit_model_validate(m);
	CHECK_INT(p->len, 0);
	g_ptr_array_unref(p);
	/* Drag one into its neighbour: exactly that pair, twice. */
	guint id = dedit_model_loop_nth(m, 31)->id;
	guint right = dedit_model_loop_nth(m, 61)->id;
	CHECK(dedit_model_transform_loop(m, id, 0.015, 0.003, 1.0, 0.0, NULL));
	p = dedit_model_validate(m);
	CHECK_INT(p->len, 2);
	for (guint i = 0; i < p->len; i++) {
		const DeditProblem *q = g_ptr_array_index(p, i);
		CHECK_INT(q->kind, DEDIT_PROBLEM_LOOPS_CROSS);
		CHECK_INT(q->loop, id);
		CHECK_INT(q->other, right);
		CHECK(q->where.x >= 2 / 30.0 + 0.005 - 1e-12
		    && q->where.x <= 2 / 30.0 + 0.01 + 1e-12);
		CHECK(q->message && strstr(q->message, "cross"));
	}
	g_ptr_array_unref(p);
	dedit_model_free(m);
}

static void
self_intersection(void)
{
	DeditModel *m = fx_model();
	point_r2 bow[4]
	    = { { 0.1, 0.1 }, { 0.3, 0.3 }, { 0.3, 0.1 }, { 0.1, 0.3 } };
	guint id;
	CHECK(dedit_model_add_polyline(m, bow, 4, &id, NULL));
	GPtrArray *p = dedit_model_validate(m);
	CHECK_INT(p->len, 1);
	const DeditProblem *q = first_of(p, DEDIT_PROBLEM_SELF_INTERSECTION);
	CHECK(q != NULL);
	if (q) {
		CHECK_INT(q->loop, id);
		CHECK_INT(q->other, 0);
		CHECK_NEAR(q->where.x, 0.2, 1e-12);
		CHECK_NEAR(q->where.y, 0.2, 1e-12);
		CHECK(q->index == 0 || q->index == 2);
		CHECK_CONTAINS(q->message, "itself");
	}
	g_ptr_array_unref(p);
	/* Untangle it with one move: valid again. */
	CHECK(dedit_model_move_point(m, id, 1, (point_r2) { 0.3, 0.1 }, NULL));
	CHECK(dedit_model_move_point(m, id, 2, (point_r2) { 0.3, 0.3 }, NULL));
	CHECK(dedit_model_is_valid(m));

	/* A polyline folding back over itself. */
	point_r2 fold[4]
	    = { { 0.5, 0.5 }, { 0.9, 0.5 }, { 0.7, 0.5 }, { 0.7, 0.8 } };
	CHECK(dedit_model_add_polyline(m, fold, 4, &id, NULL));
	p = dedit_model_validate(m);
	CHECK(count_kind(p, DEDIT_PROBLEM_SELF_INTERSECTION) >= 1);
	q = first_of(p, DEDIT_PROBLEM_SELF_INTERSECTION);
	CHECK(q && q->loop == id);
	g_ptr_array_unref(p);
	dedit_model_free(m);
}

/* A NURBS figure eight crosses itself. */
static void
nurbs_self_intersection(void)
{
	DeditModel *m = fx_model();
	point_r2 p[5] = { { 0.5, 0.5 }, { 0.9, 0.9 }, { 0.9, 0.1 },
		{ 0.1, 0.9 }, { 0.1, 0.1 } };
	point_r2 cp[6];
	double w[6] = { 1, 1, 1, 1, 1, 1 };
	double kn[9] = { 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1 };
	for (int i = 0; i < 5; i++)
		cp[i] = p[i];
	cp[5] = p[0];
	guint id;
	CHECK(dedit_model_add_nurbs(m, 2, 6, cp, w, 9, kn, &id, NULL));
	GPtrArray *probs = dedit_model_validate(m);
	CHECK(count_kind(probs, DEDIT_PROBLEM_SELF_INTERSECTION) >= 1);
	CHECK_INT(count_kind(probs, DEDIT_PROBLEM_NOT_CLOSED), 0);
	g_ptr_array_unref(probs);
	dedit_model_free(m);
}

static void
loops_cross_and_touch(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, 0.1, 0.1, 0.5, 0.5);
	guint b = fx_add_square(m, 0.3, 0.3, 0.7, 0.7);
	GPtrArray *p = dedit_model_validate(m);
	CHECK_INT(p->len, 2);
	CHECK_INT(count_kind(p, DEDIT_PROBLEM_LOOPS_CROSS), 2);
	const DeditProblem *q = first_of(p, DEDIT_PROBLEM_LOOPS_CROSS);
	CHECK(q && q->loop == a && q->other == b);
	for (guint i = 0; i < p->len; i++) {
		q = g_ptr_array_index(p, i);
		/* The crossings are (0.5, 0.3) and (0.3, 0.5). */
		CHECK_NEAR(q->where.x + q->where.y, 0.8, 1e-12);
		CHECK(q->index >= 0 && q->index < 4);
		CHECK(q->other_index >= 0 && q->other_index < 4);
	}
	g_ptr_array_unref(p);
	CHECK(!dedit_model_is_valid(m));
	dedit_model_free(m);

	/* Touching at one vertex, and along an edge. */
	m = fx_model();
	fx_add_square(m, 0.1, 0.1, 0.3, 0.3);
	point_r2 tri[3] = { { 0.3, 0.3 }, { 0.6, 0.4 }, { 0.4, 0.6 } };
	CHECK(dedit_model_add_polyline(m, tri, 3, NULL, NULL));
	p = dedit_model_validate(m);
	CHECK(count_kind(p, DEDIT_PROBLEM_LOOPS_CROSS) >= 1);
	q = first_of(p, DEDIT_PROBLEM_LOOPS_CROSS);
	CHECK(q && fabs(q->where.x - 0.3) < 1e-12
	    && fabs(q->where.y - 0.3) < 1e-12);
	g_ptr_array_unref(p);
	dedit_model_free(m);

	m = fx_model();
	fx_add_square(m, 0.1, 0.1, 0.3, 0.3);
	fx_add_square(m, 0.3, 0.15, 0.5, 0.25);
	CHECK(!dedit_model_is_valid(m));
	dedit_model_free(m);

	/* A NURBS loop through a polyline. */
	m = fx_model();
	fx_add_square(m, 0.1, 0.1, 0.5, 0.5);
	guint c = fx_add_circle(m, 0.5, 0.5, 0.1);
	p = dedit_model_validate(m);
	CHECK_INT(count_kind(p, DEDIT_PROBLEM_LOOPS_CROSS), 2);
	q = first_of(p, DEDIT_PROBLEM_LOOPS_CROSS);
	CHECK(q && q->other == c);
	g_ptr_array_unref(p);
	dedit_model_free(m);
}

static void
outside_and_too_few(void)
{
	DeditModel *m = fx_model();
	guint a = fx_add_square(m, -0.1, 0.2, 0.3, 0.4);
	point_r2 two[2] = { { 0.5, 0.5 }, { 0.6, 0.6 } };
	point_r2 dup[4]
	    = { { 0.7, 0.7 }, { 0.7, 0.7 }, { 0.8, 0.8 }, { 0.8, 0.8 } };
	guint b, c;
	CHECK(dedit_model_add_polyline(m, two, 2, &b, NULL));
	CHECK(dedit_model_add_polyline(m, dup, 4, &c, NULL));
	GPtrArray *p = dedit_model_validate(m);
	CHECK_INT(p->len, 3);
	const DeditProblem *q = first_of(p, DEDIT_PROBLEM_OUTSIDE_SQUARE);
	CHECK(q && q->loop == a && q->index == 0);
	CHECK(q && q->where.x == -0.1);
	CHECK_CONTAINS(q ? q->message : NULL, "2 points outside");
	CHECK_INT(count_kind(p, DEDIT_PROBLEM_TOO_FEW_POINTS), 2);
	q = first_of(p, DEDIT_PROBLEM_TOO_FEW_POINTS);
	CHECK(q && q->loop == b);
	CHECK_CONTAINS(q ? q->message : NULL, "at least 3");
	g_ptr_array_unref(p);
	/* The library refuses to save it, as the validation predicts. */
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	CHECK(Trim_check_trimmed_nurbs(t) != 0);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);

	/* A NURBS loop with a control point outside, and an open one. */
	m = fx_model();
	fx_add_circle(m, 0.9, 0.5, 0.2);
	point_r2 open[3] = { { 0.2, 0.2 }, { 0.4, 0.2 }, { 0.3, 0.4 } };
	double w[3] = { 1, 1, 1 }, kn[6] = { 0, 0, 0, 1, 1, 1 };
	CHECK(dedit_model_add_nurbs(m, 2, 3, open, w, 6, kn, NULL, NULL));
	p = dedit_model_validate(m);
	CHECK_INT(count_kind(p, DEDIT_PROBLEM_OUTSIDE_SQUARE), 1);
	CHECK_INT(count_kind(p, DEDIT_PROBLEM_NOT_CLOSED), 1);
	g_ptr_array_unref(p);
	dedit_model_free(m);

	/* A control point far outside (with a small weight): reported,
	 * since the library would refuse to save it. */
	m = fx_model();
	point_r2 bulge[4]
	    = { { 0.5, 0.9 }, { 1.2, 0.95 }, { 0.5, 0.5 }, { 0.5, 0.9 } };
	double w4[4] = { 1, 0.01, 1, 1 }, kn4[7] = { 0, 0, 0, 0.5, 1, 1, 1 };
	guint id;
	CHECK(dedit_model_add_nurbs(m, 2, 4, bulge, w4, 7, kn4, &id, NULL));
	p = dedit_model_validate(m);
	const DeditProblem *o = first_of(p, DEDIT_PROBLEM_OUTSIDE_SQUARE);
	CHECK(o && o->loop == id);
	g_ptr_array_unref(p);
	Trimmed_nurbs_t *t2 = dedit_model_to_trimmed_nurbs(m);
	CHECK(Trim_check_trimmed_nurbs(t2) != 0);
	dedit_model_free_trimmed_nurbs(t2);
	dedit_model_free(m);
}

/* Random triangles: the grid finds exactly the meetings that testing
 * all pairs finds. */
static void
matches_all_pairs(void)
{
	GRand *r = g_rand_new_with_seed(7);
	for (int round = 0; round < 5; round++) {
		DeditModel *m = fx_model();
		point_r2 tri[60][3];
		int n = 20 + round * 10;
		for (int i = 0; i < n; i++) {
			double cx = g_rand_double_range(r, 0.1, 0.9);
			double cy = g_rand_double_range(r, 0.1, 0.9);
			for (int k = 0; k < 3; k++) {
				double ang = k * 2.1 + g_rand_double(r);
				tri[i][k] = (point_r2) { cx + 0.08 * cos(ang),
					cy + 0.08 * sin(ang) };
			}
			dedit_model_add_polyline(m, tri[i], 3, NULL, NULL);
		}
		int want = 0;
		for (int i = 0; i < n; i++)
			for (int j = i + 1; j < n; j++)
				for (int a = 0; a < 3; a++)
					for (int b = 0; b < 3; b++)
						want
						    += dedit_geom_segments_meet(
						        tri[i][a],
						        tri[i][(a + 1) % 3],
						        tri[j][b],
						        tri[j][(b + 1) % 3]);
		GPtrArray *p = dedit_model_validate(m);
		CHECK_INT(count_kind(p, DEDIT_PROBLEM_LOOPS_CROSS), want);
		CHECK_INT(count_kind(p, DEDIT_PROBLEM_SELF_INTERSECTION), 0);
		CHECK(want > 0);
		g_ptr_array_unref(p);
		dedit_model_free(m);
	}
	g_rand_free(r);
}

/* Many crossings are capped, not all listed. */
static void
crossings_capped(void)
{
	DeditModel *m = fx_model();
	point_r2 comb[200];
	/* A zig-zag between y = 0.2 and 0.8 and a horizontal strip through
	 * it: every tooth crosses twice. */
	for (int i = 0; i < 100; i++) {
		comb[2 * i] = (point_r2) { 0.1 + 0.008 * i, 0.2 };
		comb[2 * i + 1] = (point_r2) { 0.104 + 0.008 * i, 0.8 };
	}
	CHECK(dedit_model_add_polyline(m, comb, 200, NULL, NULL));
	fx_add_square(m, 0.05, 0.45, 0.95, 0.55);
	GPtrArray *p = dedit_model_validate(m);
	CHECK_INT(count_kind(p, DEDIT_PROBLEM_LOOPS_CROSS),
	    DEDIT_VALIDATE_MAX_PER_PAIR);
	g_ptr_array_unref(p);
	dedit_model_free(m);
}

/* Save verdicts: no problem saves; crossing loops (the format holds
 * them) warn; each problem the format cannot hold refuses, with its
 * message, and the library's check agrees it would not write them. */
static void
save_verdicts(void)
{
	static const point_r2 two[2] = { { 0.5, 0.5 }, { 0.6, 0.6 } };
	static const point_r2 open[3]
	    = { { 0.2, 0.2 }, { 0.4, 0.2 }, { 0.3, 0.4 } };
	static const double w[3] = { 1, 1, 1 }, kn[6] = { 0, 0, 0, 1, 1, 1 };
	DeditModel *m = fx_model();
	char *why = (char *)1;
	fx_add_square(m, 0.1, 0.1, 0.5, 0.5);
	CHECK_INT(dedit_model_save_verdict(m, &why), DEDIT_SAVE_OK);
	CHECK(why == NULL);
	fx_add_square(m, 0.3, 0.3, 0.7, 0.7); /* crosses the first */
	CHECK_INT(dedit_model_save_verdict(m, &why), DEDIT_SAVE_WARN);
	CHECK(why == NULL);
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	dedit_model_free_trimmed_nurbs(t);
	dedit_model_free(m);
	for (int k = 0; k < 3; k++) {
		m = fx_model();
		fx_add_square(m, 0.3, 0.3, 0.7, 0.7);
		if (k == 0)
			fx_add_square(m, -0.1, 0.2, 0.2, 0.4);
		else if (k == 1)
			CHECK(dedit_model_add_polyline(m, two, 2, NULL, NULL));
		else
			CHECK(dedit_model_add_nurbs(m, 2, 3, open, w, 6, kn,
			    NULL, NULL));
		CHECK_INT(dedit_model_save_verdict(m, &why),
		    DEDIT_SAVE_REFUSED);
		CHECK(why != NULL && *why);
		g_free(why);
		t = dedit_model_to_trimmed_nurbs(m);
		CHECK(Trim_check_trimmed_nurbs(t) != 0);
		dedit_model_free_trimmed_nurbs(t);
		dedit_model_free(m);
	}
}

int
main(void)
{
	TL_RUN(valid_documents_have_none);
	TL_RUN(self_intersection);
	TL_RUN(nurbs_self_intersection);
	TL_RUN(loops_cross_and_touch);
	TL_RUN(outside_and_too_few);
	TL_RUN(matches_all_pairs);
	TL_RUN(crossings_capped);
	TL_RUN(save_verdicts);
	return tl_done();
}
