/* test-geom.c - the exact predicates of the editor's model.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Exactness is checked against integer arithmetic: coordinates are
 * multiples of 2^-40 below 1 (exact doubles), so the determinant times
 * 2^80 is an integer that __int128 holds exactly.
 */
#include "config.h"

#include <glib.h>

#include "testlib.h"
#include "editor/model/dedit-geom.h"

#define SCALE 1099511627776.0 /* 2^40 */

typedef struct {
	long long x, y;
} ipt;

static point_r2
to_real(ipt p)
{
	return (point_r2) { p.x / SCALE, p.y / SCALE };
}

static int
orient_int(ipt a, ipt b, ipt c)
{
	__int128 l = (__int128)(b.x - a.x) * (c.y - a.y);
	__int128 r = (__int128)(b.y - a.y) * (c.x - a.x);
	return (l > r) - (l < r);
}

static void
orient_simple(void)
{
	point_r2 a = { 0, 0 }, b = { 1, 0 }, c = { 0.5, 0.5 }, d = { 0.5, -1 };
	CHECK_INT(dedit_geom_orient(a, b, c), 1);
	CHECK_INT(dedit_geom_orient(a, b, d), -1);
	CHECK_INT(dedit_geom_orient(a, b, (point_r2) { 3, 0 }), 0);
	CHECK_INT(dedit_geom_orient(a, a, c), 0);
}

/* Nearly collinear triples: the exact sign every time. */
static void
orient_exact_near_collinear(void)
{
	GRand *r = g_rand_new_with_seed(42);
	int wrong = 0, zero = 0, naive_wrong = 0;
	long long lim = 1LL << 40;

	for (int i = 0; i < 20000; i++) {
		/* a, b and c on one line through a with direction d, then c
		 * nudged by at most one unit. */
		ipt d = { g_rand_int_range(r, -(1 << 18), 1 << 18),
			g_rand_int_range(r, -(1 << 18), 1 << 18) };
		long long m = g_rand_int_range(r, -(1 << 18), 1 << 18);
		long long n = g_rand_int_range(r, -(1 << 18), 1 << 18);
		ipt a = { (1LL << 39) + g_rand_int_range(r, 0, 1 << 30),
			(1LL << 39) + g_rand_int_range(r, 0, 1 << 30) };
		ipt b = { a.x + n * d.x, a.y + n * d.y };
		ipt c = { a.x + m * d.x + g_rand_int_range(r, -1, 2),
			a.y + m * d.y + g_rand_int_range(r, -1, 2) };
		c.x = CLAMP(c.x, 0, lim - 1);
		c.y = CLAMP(c.y, 0, lim - 1);
		point_r2 pa = to_real(a), pb = to_real(b), pc = to_real(c);
		int want = orient_int(a, b, c);
		int got = dedit_geom_orient(pa, pb, pc);
		double naive = (pb.x - pa.x) * (pc.y - pa.y)
		    - (pb.y - pa.y) * (pc.x - pa.x);
		wrong += got != want;
		zero += want == 0;
		naive_wrong += ((naive > 0) - (naive < 0)) != want;
	}
	CHECK_INT(wrong, 0);
	/* Some of the cases were exactly collinear. */
	CHECK(zero > 0);
	printf("# %d collinear, naive wrong %d times\n", zero, naive_wrong);
	g_rand_free(r);
}

static void
segments(void)
{
	point_r2 a = { 0.125, 0.125 }, b = { 0.875, 0.625 };
	point_r2 on = { 0.5, 0.375 }; /* exactly on [a, b] */
	point_r2 off = { 0.5, nextafter(0.375, 1.0) };
	point_r2 far = { 0.5, 0.9 };

	CHECK_INT(dedit_geom_orient(a, b, on), 0);
	CHECK(dedit_geom_segments_meet(a, b, on, far)); /* a touch */
	CHECK(!dedit_geom_segments_meet(a, b, off, far)); /* one ulp off */
	CHECK(dedit_geom_segments_meet(a, b, (point_r2) { 0.5, 0.0 }, far));
	/* Collinear: overlapping and disjoint. */
	point_r2 m1 = { 0.5, 0.375 }, m2 = { 1.25, 0.875 };
	CHECK(dedit_geom_segments_meet(a, b, m1, m2));
	point_r2 p = dedit_geom_meeting_point(a, b, m1, m2);
	CHECK_NEAR(p.x, (0.5 + 0.875) / 2, 1e-15);
	point_r2 q1 = { 1.0, 0.70833333333333337 }, q2 = { 1.25, 0.875 };
	CHECK(!dedit_geom_segments_meet(a, b, q1, q2));
	/* Crossing point. */
	p = dedit_geom_meeting_point((point_r2) { 0, 0 }, (point_r2) { 1, 1 },
	    (point_r2) { 0, 1 }, (point_r2) { 1, 0 });
	CHECK_NEAR(p.x, 0.5, 1e-15);
	CHECK_NEAR(p.y, 0.5, 1e-15);
}

static void
point_in_polygon(void)
{
	point_r2 sq[4] = { { 0.25, 0.25 }, { 0.75, 0.25 }, { 0.75, 0.75 },
		{ 0.25, 0.75 } };
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.5, 0.5 }, sq, 4), 1);
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.1, 0.5 }, sq, 4), -1);
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.25, 0.5 }, sq, 4), 0);
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.75, 0.75 }, sq, 4), 0);
	/* On the horizontal through a vertex, outside and inside. */
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.1, 0.25 }, sq, 4), -1);
	point_r2 diamond[4]
	    = { { 0.5, 0.1 }, { 0.9, 0.5 }, { 0.5, 0.9 }, { 0.1, 0.5 } };
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.5, 0.5 }, diamond, 4),
	    1);
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.05, 0.5 }, diamond, 4),
	    -1);
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.95, 0.5 }, diamond, 4),
	    -1);
	CHECK_INT(
	    dedit_geom_point_in_polygon((point_r2) { 0.5, 0.05 }, diamond, 4),
	    -1);
	CHECK_NEAR(dedit_geom_area2(sq, 4), 0.5, 1e-15);
	CHECK_NEAR(dedit_geom_area2(diamond, 4), 0.64, 1e-15);
	double t;
	CHECK_NEAR(
	    dedit_geom_dist2_segment((point_r2) { 0.5, 0.0 }, sq[0], sq[1], &t),
	    0.0625, 1e-15);
	CHECK_NEAR(t, 0.5, 1e-15);
}

int
main(void)
{
	TL_RUN(orient_simple);
	TL_RUN(orient_exact_near_collinear);
	TL_RUN(segments);
	TL_RUN(point_in_polygon);
	return tl_done();
}
