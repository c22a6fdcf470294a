/* test-snap.c - snapping domain points to grid, knot lines and border.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include "testlib.h"
#include "fixtures.h"
#include "editor/model/dedit-snap.h"

static void
single_helpers(void)
{
	gboolean hit = FALSE;
	CHECK_NEAR(dedit_snap_to_step(0.48, 0.25, 0.03, &hit), 0.5, 0.0);
	CHECK(hit);
	CHECK_NEAR(dedit_snap_to_step(0.4, 0.25, 0.03, &hit), 0.4, 0.0);
	CHECK(!hit);
	CHECK_NEAR(dedit_snap_to_step(0.4, 0.0, 1.0, &hit), 0.4, 0.0);
	CHECK(!hit);
	double v[3] = { 0.1, 0.35, 0.37 };
	CHECK_NEAR(dedit_snap_to_values(0.362, v, 3, 0.05, &hit), 0.37, 0.0);
	CHECK(hit);
	CHECK_NEAR(dedit_snap_to_values(0.2, v, 3, 0.05, &hit), 0.2, 0.0);
	CHECK(!hit);
	CHECK_NEAR(dedit_snap_to_border(0.995, 0.01, &hit), 1.0, 0.0);
	CHECK(hit);
	CHECK_NEAR(dedit_snap_to_border(-0.004, 0.01, &hit), 0.0, 0.0);
	CHECK(hit);
	CHECK_NEAR(dedit_snap_to_border(0.5, 0.01, &hit), 0.5, 0.0);
	CHECK(!hit);
}

static void
combined(void)
{
	double ku[3] = { 0.0, 0.3, 1.0 }, kv[2] = { 0.0, 1.0 };
	DeditSnap s = { DEDIT_SNAP_GRID | DEDIT_SNAP_KNOTS | DEDIT_SNAP_BORDER,
		0.02, 0.125, NULL, ku, 3, kv, 2 };
	DeditSnapResult r;

	/* x near the knot 0.3 (and not a grid line), y near grid 0.625. */
	point_r2 q = dedit_snap_point(&s, (point_r2) { 0.31, 0.63 }, &r);
	CHECK_NEAR(q.x, 0.3, 0.0);
	CHECK_NEAR(q.y, 0.625, 0.0);
	CHECK_INT(r.x, DEDIT_SNAP_KNOTS);
	CHECK_INT(r.y, DEDIT_SNAP_GRID);
	/* Nearer line wins: 0.24 is 0.01 from grid 0.25, 0.06 from 0.3. */
	q = dedit_snap_point(&s, (point_r2) { 0.24, 0.99 }, &r);
	CHECK_NEAR(q.x, 0.25, 0.0);
	CHECK_NEAR(q.y, 1.0, 0.0);
	CHECK_INT(r.y, DEDIT_SNAP_BORDER);
	/* Nothing near: unchanged. */
	q = dedit_snap_point(&s, (point_r2) { 0.2, 0.56 }, &r);
	CHECK_NEAR(q.x, 0.2, 0.0);
	CHECK_NEAR(q.y, 0.56, 0.0);
	CHECK_INT(r.x, DEDIT_SNAP_NONE);
	CHECK_INT(r.y, DEDIT_SNAP_NONE);
	/* Only the border enabled: grid lines are ignored. */
	s.flags = DEDIT_SNAP_BORDER;
	q = dedit_snap_point(&s, (point_r2) { 0.251, 0.015 }, &r);
	CHECK_NEAR(q.x, 0.251, 0.0);
	CHECK_NEAR(q.y, 0.0, 0.0);
	/* Nothing enabled. */
	s.flags = DEDIT_SNAP_NONE;
	q = dedit_snap_point(&s, (point_r2) { 0.999, 0.001 }, NULL);
	CHECK_NEAR(q.x, 0.999, 0.0);
}

/* A tessellation's grid (1-based iso-lines). */
static void
grid_par(void)
{
	REAL u[4] = { 0, 0.0, 0.4, 1.0 }, v[3] = { 0, 0.0, 1.0 };
	Grid_par_t g = { u, v, 3, 2 };
	DeditSnap s = { DEDIT_SNAP_GRID, 0.05, 0.0, &g, NULL, 0, NULL, 0 };
	DeditSnapResult r;
	point_r2 q = dedit_snap_point(&s, (point_r2) { 0.43, 0.5 }, &r);
	CHECK_NEAR(q.x, 0.4, 0.0);
	CHECK_NEAR(q.y, 0.5, 0.0);
	CHECK_INT(r.x, DEDIT_SNAP_GRID);
	q = dedit_snap_point(&s, (point_r2) { 0.5, 0.97 }, &r);
	CHECK_NEAR(q.x, 0.5, 0.0);
	CHECK_NEAR(q.y, 1.0, 0.0);
}

static void
knot_lines_of_surface(void)
{
	nurbs_surface *s = fx_plane();
	/* u: degree 2, 4 control points, knots 2 2 2 3 6 6 6 -> range [2, 6],
	 * lines at 0, 0.25, 1. */
	s->degu = 2;
	s->ncpu = 4;
	s->nku = 7;
	g_free(s->ku);
	s->ku = g_new0(REAL, 8);
	REAL k[7] = { 2, 2, 2, 3, 6, 6, 6 };
	memcpy(s->ku + 1, k, sizeof k);
	int n = 0;
	double *lines = dedit_snap_knot_lines(s, 0, &n);
	CHECK_INT(n, 3);
	if (n == 3) {
		CHECK_NEAR(lines[0], 0.0, 0.0);
		CHECK_NEAR(lines[1], 0.25, 0.0);
		CHECK_NEAR(lines[2], 1.0, 0.0);
	}
	g_free(lines);
	lines = dedit_snap_knot_lines(s, 1, &n);
	CHECK_INT(n, 2);
	g_free(lines);
	fx_free_surface(s);
}

int
main(void)
{
	TL_RUN(single_helpers);
	TL_RUN(combined);
	TL_RUN(grid_par);
	TL_RUN(knot_lines_of_surface);
	return tl_done();
}
