/* test-predicates.c - the exact orientation test and the tree utilities.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdint.h>

#include "core/predicates.h"
#include "core/tree.h"
#include "eval/surfaces.h"
#include "testlib.h"
#include "tess/trees.h"

/* Exact sign for coordinates k / 2^30 (integers times a power of two):
 * the determinant in 128-bit integers. */
static int
exact_sign(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx,
           int64_t cy)
{
	__int128 d = (__int128)(ax - cx) * (by - cy) -
	             (__int128)(ay - cy) * (bx - cx);
	return d > 0 ? 1 : (d < 0 ? -1 : 0);
}

#define SCALE (1.0 / 1073741824.0)

static int64_t
rnd30(void)
{
	return (int64_t)(ts_rand() * 1073741824.0);
}

static void
orient_random_dyadic(void)
{
	int k, wrong = 0;
	for (k = 0; k < 200000; k++) {
		int64_t p[6];
		int j, s, e;
		for (j = 0; j < 6; j++)
			p[j] = rnd30();
		/* Every fourth triple nearly collinear: c = a + 2 (b - a) + e */
		if (k % 4 == 0) {
			p[4] = 2 * p[2] - p[0] + (k % 3) - 1;
			p[5] = 2 * p[3] - p[1] + (k % 5 == 0);
			if (p[4] < 0 || p[5] < 0 || p[4] >= (1LL << 31) ||
			    p[5] >= (1LL << 31))
				continue;
		}
		s = trim_orient2d(p[0] * SCALE, p[1] * SCALE, p[2] * SCALE,
		                  p[3] * SCALE, p[4] * SCALE, p[5] * SCALE);
		e = exact_sign(p[0], p[1], p[2], p[3], p[4], p[5]);
		wrong += s != e;
	}
	CHECK_INT(wrong, 0);
	CHECK(trim_orient2d_exact_count() > 0);
}

/* Exactly collinear and nearly collinear triples of the uncertain kind,
 * on both sides of the slow path: nearby points (whose differences are
 * exact doubles: the products are split exactly) and points at very
 * different scales (a difference rounds: the full expansion).  The
 * coordinates are integers times 2^-60 (at most 53 significant bits, so
 * exact doubles), checked in 128-bit integers. */
static int
orient_vs_int(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t cx,
              int64_t cy)
{
	const double u = 1.0 / 1152921504606846976.0; /* 2^-60 */
	int s = trim_orient2d((double)ax * u, (double)ay * u, (double)bx * u,
	                      (double)by * u, (double)cx * u, (double)cy * u);
	return s == exact_sign(ax, ay, bx, by, cx, cy);
}

static void
orient_exact_paths(void)
{
	unsigned long before = trim_orient2d_exact_count();
	int k, wrong = 0;
	for (k = 0; k < 50000; k++) {
		/* c, a = c + s d near it and b = c + t d + (e, 0) far away
		 * (up to 2^52 units): the determinant, s dy e, is about
		 * 2^-52 of the products, where the filter gives up. */
		int64_t cx = rnd30(), cy = rnd30();
		int64_t dx = (rnd30() >> 8) + 1, dy = (rnd30() >> 8) + 1;
		int64_t s = k % 8 + 1, t = (1 << 29) + (rnd30() >> 2);
		int64_t e = (k % 3) - 1;
		/* Exact differences (integers below 2^53). */
		wrong += !orient_vs_int(cx + s * dx, cy + s * dy,
		                        cx + t * dx + e, cy + t * dy, cx, cy);
		/* Rounded differences: a = 2 b far from a tiny c, on
		 * the line through b or next to it (a - c needs more than
		 * 53 bits). */
		dx = (rnd30() >> 6) | 1;
		dy = (rnd30() >> 6) | 1;
		wrong += !orient_vs_int(dx << 33, dy << 33, dx << 32, dy << 32,
		                        dx * (k % 3), dy * (k % 3) + e);
	}
	/* Products that round to the same double: (2^27 + 1)^2 against
	 * 2^27 (2^27 + 2), a determinant of 1 below both ulps. */
	wrong += !orient_vs_int((1 << 27) + 1, 1 << 27, (1 << 27) + 2,
	                        (1 << 27) + 1, 0, 0);
	wrong += !orient_vs_int((1 << 27) + 2, (1 << 27) + 1, (1 << 27) + 1,
	                        1 << 27, 0, 0);
	CHECK_INT(wrong, 0);
	/* Both kinds reached the slow path. */
	CHECK(trim_orient2d_exact_count() > before + 1000);
	CHECK_INT(trim_orient2d(0.25, 0.25, 0.5, 0.5, 0.75, 0.75), 0);
	CHECK_INT(trim_orient2d(0.25, 0.25, 0.5, 0.5,
	                        0.75, nextafter(0.75, 1.0)), 1);
	CHECK_INT(trim_orient2d(1e-30, 1e-30, 0.5, 0.5, 0.75, 0.75), 0);
	CHECK_INT(trim_orient2d(1e-30, 3e-30, 0.5, 0.5, 0.75, 0.75), 1);
}

static void
orient_classic_degenerate(void)
{
	/* Points on y = x near 0.5, one ulp apart: the naive formula gets
	 * many of these wrong. */
	REAL x0 = 0.5, ulp = 0x1p-53;
	int i, j, wrong = 0;
	for (i = 0; i < 64; i++)
		for (j = 0; j < 64; j++) {
			REAL px = x0 + i * ulp, py = x0 + j * ulp;
			int s = trim_orient2d(px, py, 12.0, 12.0, 24.0, 24.0);
			int e = (py > px) - (py < px); /* left of y = x */
			wrong += s != e;
		}
	CHECK_INT(wrong, 0);
	CHECK_INT(trim_orient2d(0, 0, 1, 1, 2, 2), 0);
	CHECK_INT(trim_orient2d(0, 0, 1, 0, 0, 1), 1);
	CHECK_INT(trim_orient2d(0, 0, 0, 1, 1, 0), -1);
	/* 0.1, 0.3, 0.7 are not exactly collinear as doubles: the sign
	 * must match exact rational arithmetic on the stored values. */
	CHECK_INT(trim_orient2d(0.1, 0.1, 0.3, 0.3, 0.7, 0.7), 0);
}

static void
tree_levels_and_activity(void)
{
	Trimming_tree_t t = { FALSE, 0, NULL }, *l1, *l2, *l3;
	struct trim_loops L;
	point_r2 p;
	int idx[4], k;
	l1 = tt_rect(&t, 0.1, 0.1, 0.9, 0.9);
	l2 = tt_rect(l1, 0.2, 0.2, 0.8, 0.8);
	l3 = tt_rect(l2, 0.3, 0.3, 0.7, 0.7);
	tt_rect(l3, 0.4, 0.4, 0.6, 0.6);
	CHECK_INT(trim_tree_count(&t), 4);
	CHECK_INT(trim_tree_depth(&t), 4);
	/* Flatten by hand (unit square points, no sampling). */
	memset(&L, 0, sizeof L);
	L.nloops = 4;
	L.loop = calloc(4, sizeof *L.loop);
	L.pt = calloc(16, sizeof *L.pt);
	L.npts = 16;
	for (k = 0; k < 4; k++) {
		REAL a = 0.1 * (k + 1), b = 1.0 - a;
		int ccw = k % 2 == 0;
		L.loop[k].first = 4 * k;
		L.loop[k].n = 4;
		L.loop[k].depth = k;
		L.loop[k].parent = k - 1;
		L.loop[k].active_inside = ccw;
		L.pt[4 * k].x = a, L.pt[4 * k].y = a;
		L.pt[4 * k + 1].x = ccw ? b : a, L.pt[4 * k + 1].y = ccw ? a : b;
		L.pt[4 * k + 2].x = b, L.pt[4 * k + 2].y = b;
		L.pt[4 * k + 3].x = ccw ? a : b, L.pt[4 * k + 3].y = ccw ? b : a;
		idx[k] = k;
	}
	(void)idx;
	p.y = 0.5;
	p.x = 0.05; CHECK_INT(trim_tree_point_active(&L, &p), 0);
	p.x = 0.15; CHECK_INT(trim_tree_point_active(&L, &p), 1);
	p.x = 0.25; CHECK_INT(trim_tree_point_active(&L, &p), 0);
	p.x = 0.35; CHECK_INT(trim_tree_point_active(&L, &p), 1);
	p.x = 0.45; CHECK_INT(trim_tree_point_active(&L, &p), 0);
	p.x = L.pt[8].x; /* on loop 2 */
	CHECK_INT(trim_tree_point_active(&L, &p), -1);
	/* 0.64 - 0.36 + 0.16 - 0.04 */
	CHECK_NEAR(trim_tree_active_area(&L), 0.40, 1e-12);
	free(L.loop);
	free(L.pt);
	tt_free_level(&t);
}

int
main(void)
{
	TL_RUN(orient_random_dyadic);
	TL_RUN(orient_classic_degenerate);
	TL_RUN(orient_exact_paths);
	TL_RUN(tree_levels_and_activity);
	return tl_done();
}
