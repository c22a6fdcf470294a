/* test-triangulate.c - the cell clipper's polygon triangulation: the fan
 * it picks and the validity of what it emits.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>

#include "core/predicates.h"
#include "core/triangulate-cut.h"
#include "eval/surfaces.h"
#include "testlib.h"

#define MAXN 64

/* The fan choice as first written: every candidate centre in order, each
 * fan evaluated whole, quality = area / sum of squared sides; the fan
 * whose worst triangle is best wins, the first of equals. */
static double
ref_quality(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	double area = (b->x - a->x) * (c->y - a->y) -
	              (c->x - a->x) * (b->y - a->y);
	double l = (b->x - a->x) * (b->x - a->x) +
	           (b->y - a->y) * (b->y - a->y) +
	           (c->x - b->x) * (c->x - b->x) +
	           (c->y - b->y) * (c->y - b->y) +
	           (a->x - c->x) * (a->x - c->x) +
	           (a->y - c->y) * (a->y - c->y);
	return l > 0.0 ? area / l : 0.0;
}

/* No fan whose worst triangle is this flat or flatter (the library's
 * FAN_LEAST_Q). */
#define LEAST_Q 1e-11

/* Polygons up to this size try every vertex (the library's FAN_ALL);
 * bigger ones the vertices extreme in x, y, x + y and x - y, in that
 * order, the first of equals. */
#define ALL_CENTRES 12

static int
ref_centres(const point_r2 *P, int m, int *cand)
{
	int k, j, n = 0;
	if (m <= ALL_CENTRES) {
		for (k = 0; k < m; k++)
			cand[k] = k;
		return m;
	}
	for (j = 0; j < 8; j++) {
		int best = 0;
		for (k = 1; k < m; k++) {
			double a = j < 2 ? P[k].x : j < 4 ? P[k].y :
			           j < 6 ? P[k].x + P[k].y : P[k].x - P[k].y;
			double b = j < 2 ? P[best].x : j < 4 ? P[best].y :
			           j < 6 ? P[best].x + P[best].y :
			                   P[best].x - P[best].y;
			if (j % 2 ? a > b : a < b)
				best = k;
		}
		for (k = 0; k < n && cand[k] != best; k++)
			;
		if (k == n)
			cand[n++] = best;
	}
	return n;
}

/* The best fan from the centres cand[0..ncand-1], or -1. */
static int
best_fan_of(const point_r2 *P, int m, const int *cand, int ncand)
{
	double bq = LEAST_Q;
	int i, k, best = -1;
	for (i = 0; i < ncand; i++) {
		int v = cand[i];
		double worst = 1.0;
		for (k = 1; k + 1 < m; k++) {
			const point_r2 *a = &P[(v + k) % m];
			const point_r2 *b = &P[(v + k + 1) % m];
			double q;
			if (trim_orient2d_pt(&P[v], a, b) <= 0) {
				worst = -1.0;
				break;
			}
			q = ref_quality(&P[v], a, b);
			worst = q < worst ? q : worst;
		}
		if (worst > bq) {
			bq = worst;
			best = v;
		}
	}
	return best;
}

/* The fan the library should pick. */
static int
ref_fan(const point_r2 *P, int m)
{
	int cand[MAXN], n = ref_centres(P, m, cand);
	return best_fan_of(P, m, cand, n);
}

/* Whether P has a fan from any vertex. */
static int
has_fan(const point_r2 *P, int m)
{
	int cand[MAXN], k;
	for (k = 0; k < m; k++)
		cand[k] = k;
	return best_fan_of(P, m, cand, m) >= 0;
}

static double
poly_area(const point_r2 *P, int m)
{
	double a = 0.0;
	int i;
	for (i = 0; i < m; i++) {
		const point_r2 *p = &P[i], *q = &P[(i + 1) % m];
		a += p->x * q->y - q->x * p->y;
	}
	return 0.5 * a;
}

/* Twice the area of a b c over its longest side squared. */
static double
flatness(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	double l = fmax(fmax(hypot(b->x - a->x, b->y - a->y),
	                     hypot(c->x - b->x, c->y - b->y)),
	                hypot(a->x - c->x, a->y - c->y));
	return ((b->x - a->x) * (c->y - a->y) -
	        (c->x - a->x) * (b->y - a->y)) / (l * l);
}

/* Triangulate P[0..m-1]; check the triangles are counter-clockwise and
 * not flat (height at least 1e-12 of the longest side: stricter than the
 * mesh checker, which needs the trims, and met by these polygons), m - 2
 * of them, covering the polygon's area.  Returns the fan centre when the
 * triangles form a fan in the fan order, else -1. */
static int
clip_and_check(const point_r2 *P, int m, int *ok)
{
	struct trim_tri_out out = { NULL, 0, 0, 0 };
	int poly[MAXN], i, t, centre = -1;
	double area = 0.0;
	for (i = 0; i < m; i++)
		poly[i] = i;
	*ok = trim_ear_clip(P, poly, m, &out) == 0 && !out.failed &&
	      out.ntri == m - 2;
	for (t = 1; *ok && t <= out.ntri; t++) {
		const point_r2 *a = &P[out.tri[t][0]], *b = &P[out.tri[t][1]];
		const point_r2 *c = &P[out.tri[t][2]];
		*ok = trim_orient2d_pt(a, b, c) > 0 &&
		      flatness(a, b, c) >= 1e-12;
		area += 0.5 * ((b->x - a->x) * (c->y - a->y) -
		               (c->x - a->x) * (b->y - a->y));
	}
	if (*ok && fabs(area - poly_area(P, m)) > 1e-12)
		*ok = 0;
	if (*ok && out.ntri > 0) {
		centre = out.tri[1][0];
		for (t = 1; t <= out.ntri; t++)
			if (out.tri[t][0] != centre ||
			    out.tri[t][1] != (centre + t) % m ||
			    out.tri[t][2] != (centre + t + 1) % m)
				centre = -1;
	}
	free(out.tri);
	return centre;
}

/* A random polygon star-shaped from its centre (angles jittered within
 * 0.4 of their sector: every gap below pi), not always from a vertex:
 * some candidate fans are invalid. */
static void
star(point_r2 *P, int m, double rmin)
{
	int i;
	for (i = 0; i < m; i++) {
		double a = 2 * M_PI * (i + 0.4 * ts_rand()) / m;
		double r = rmin + (1 - rmin) * ts_rand();
		P[i].x = 0.5 + 0.4 * r * cos(a);
		P[i].y = 0.5 + 0.4 * r * sin(a);
	}
}

struct fan_tally {
	int invalid; /* triangulations clip_and_check() refused */
	int wrong;   /* fans other than the plain scan's */
	int fans;    /* polygons the plain scan found a fan for */
};

/* Clip P[0..m-1], check it and compare its fan with the plain scan's.
 * Returns whether the scan found a fan: without one the polygon is
 * ear-clipped (the clipper's centre is then -1, or a fan by chance),
 * and only validity counts. */
static int
tally_fan(const point_r2 *P, int m, struct fan_tally *t)
{
	int ok, got = clip_and_check(P, m, &ok), want = ref_fan(P, m);
	t->invalid += !ok;
	if (want < 0)
		return 0;
	t->wrong += got != want;
	t->fans++;
	return 1;
}

static void
fan_is_the_best_one(void)
{
	point_r2 P[MAXN];
	struct fan_tally t = { 0, 0, 0 };
	int k, big = 0;
	for (k = 0; k < 3000; k++) {
		int m = 3 + k % 30;
		star(P, m, k % 2 ? 0.2 : 0.8);
		if (tally_fan(P, m, &t))
			big += m >= 8;
	}
	CHECK_INT(t.invalid, 0);
	CHECK_INT(t.wrong, 0);
	CHECK(t.fans > 1000 && big > 500);
}

/* Exact ties: symmetric dyadic octagons and a square whose fans have
 * equal worst triangles; the first centre wins, as in the reference. */
static void
fan_ties_go_to_the_first(void)
{
	static const point_r2 oct[8] = {
		{ 0.25, 0 }, { 0.75, 0 }, { 1, 0.25 }, { 1, 0.75 },
		{ 0.75, 1 }, { 0.25, 1 }, { 0, 0.75 }, { 0, 0.25 } };
	static const point_r2 mir[8] = {
		{ 0.375, 0 }, { 0.625, 0 }, { 1, 0.25 }, { 0.875, 0.625 },
		{ 0.625, 1 }, { 0.375, 1 }, { 0.125, 0.625 }, { 0, 0.25 } };
	static const point_r2 sq[4] = { { 0, 0 }, { 1, 0 }, { 1, 1 },
		                        { 0, 1 } };
	point_r2 P[8];
	int ok, s, i;
	CHECK_INT(clip_and_check(oct, 8, &ok), ref_fan(oct, 8));
	CHECK(ok);
	CHECK_INT(clip_and_check(sq, 4, &ok), 0);
	CHECK(ok);
	/* The octagons from every starting vertex.  The mirror-symmetric
	 * one has pairs of fans with equal worst triangles but different
	 * first ones, so the bounds visit the later one first. */
	for (s = 0; s < 16; s++) {
		for (i = 0; i < 8; i++)
			P[i] = (s < 8 ? oct : mir)[(i + s) % 8];
		CHECK_INT(clip_and_check(P, 8, &ok), ref_fan(P, 8));
		CHECK(ok);
	}
}

/* A cut cell: the unit square cut by a nearly straight trim arc of n
 * points from its left side to its right one (bulge: its sagitta),
 * keeping the part above (the arc, then the top corners) or below (the
 * bottom corners, then the arc backwards). */
static int
cut_cell(point_r2 *P, int n, double bulge, int above)
{
	double a = 0.2 + 0.6 * ts_rand(), b = 0.2 + 0.6 * ts_rand();
	int i, m = 0;
	if (!above) {
		P[m].x = 0, P[m++].y = 0;
		P[m].x = 1, P[m++].y = 0;
	}
	for (i = 0; i < n; i++) {
		int k = above ? i : n - 1 - i;
		double t = (double)k / (n - 1);
		P[m].x = t;
		P[m++].y = a + (b - a) * t + 4 * bulge * t * (1 - t);
	}
	if (above) {
		P[m].x = 1, P[m++].y = 1;
		P[m].x = 0, P[m++].y = 1;
	}
	return m;
}

/* Cut cells with nearly collinear trim points, where a fan and the fan
 * with the same triangles from other corners differ by rounding alone
 * (the bounds that skip fans work within such margins), and quads that
 * are nearly squares, whose two diagonals are nearly as good. */
static void
fan_near_ties(void)
{
	point_r2 P[MAXN];
	struct fan_tally t = { 0, 0, 0 };
	int k;
	for (k = 0; k < 4000; k++) {
		int m, i;
		if (k % 4 == 3) {
			static const point_r2 sq[4] = {
				{ 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
			for (i = 0, m = 4; i < 4; i++) {
				P[i].x = sq[(i + k) % 4].x + 1e-9 * ts_rand();
				P[i].y = sq[(i + k) % 4].y + 1e-9 * ts_rand();
			}
		} else {
			double bulge = (k % 3 ? 1e-3 : 1e-9) *
			               (ts_rand() - 0.5);
			m = cut_cell(P, 2 + k % 11, bulge, k % 2);
		}
		tally_fan(P, m, &t);
	}
	CHECK_INT(t.invalid, 0);
	CHECK_INT(t.wrong, 0);
	CHECK(t.fans > 2000);
}

/* Polygons too big for every candidate (fans from extreme vertices) or
 * without any fan (ear clipping): still valid. */
static void
big_and_fanless_polygons_valid(void)
{
	point_r2 P[MAXN];
	int k, invalid = 0, i, n;
	for (k = 0; k < 300; k++) {
		int m = 33 + k % 31, ok;
		star(P, m, 0.3);
		clip_and_check(P, m, &ok);
		invalid += !ok;
	}
	/* A comb, counter-clockwise: the bottom, the right side, then
	 * teeth of width 1/8 down to y = 1/4 leftwards; no vertex sees
	 * every edge. */
	n = 0;
	P[n].x = 0, P[n++].y = 0;
	P[n].x = 1, P[n++].y = 0;
	P[n].x = 1, P[n++].y = 1;
	for (i = 0; i < 4; i++) {
		double x0 = 1 - 0.25 * i;
		P[n].x = x0 - 0.125, P[n++].y = 1;
		P[n].x = x0 - 0.125, P[n++].y = 0.25;
		P[n].x = x0 - 0.25, P[n++].y = 0.25;
		if (i < 3)
			P[n].x = x0 - 0.25, P[n++].y = 1;
	}
	CHECK_INT(n, 18);
	CHECK(!has_fan(P, n));
	clip_and_check(P, n, &i);
	invalid += !i;
	CHECK_INT(invalid, 0);
}

/* Point t of the way from a to b, rounded as the trim sampler's are:
 * on the segment but for the rounding of the coordinates. */
static point_r2
lerp(const point_r2 *a, const point_r2 *b, double t)
{
	point_r2 p = { a->x + t * (b->x - a->x), a->y + t * (b->y - a->y) };
	return p;
}

/* Append the points of segment a b, from a, split into k pieces (b is
 * left to the next side). */
static int
put_side(point_r2 *P, int n, const point_r2 *a, const point_r2 *b, int k)
{
	int i;
	for (i = 0; i < k; i++)
		P[n++] = lerp(a, b, (double)i / k);
	return n;
}

/* Straight trim segments split into collinear points (but for
 * rounding) make no triangle of three of them.  Cases: the cut cell of
 * baseline.tree (SRT 0.1, CRT 0.01) that used to give eight such
 * triangles (it has no fan); triangles with points on all three sides
 * (no fan either); cells cut by a straight trim that dips to the bottom
 * side at its end, as in that cell. */
static void
flat_runs_make_no_flat_triangles(void)
{
	static const point_r2 cell[16] = {
		{ 0.80000000000000004, 0.35541038372308831 },
		{ 0.80234914723274253, 0.35525828359880879 },
		{ 0.81267085722167476, 0.35458998433249972 },
		{ 0.8227963135777191, 0.35393439189083603 },
		{ 0.83253221750796669, 0.35330402178157927 },
		{ 0.84200438843967773, 0.35269072758024983 },
		{ 0.85124162771800005, 0.35209264448752164 },
		{ 0.86001040220331149, 0.35152489306249157 },
		{ 0.86850839880226494, 0.35097467368040597 },
		{ 0.87673335580797551, 0.350442132779893 },
		{ 0.88450424157063501, 0.34993899160858266 },
		{ 0.89216904260722463, 0.34944271909999153 },
		{ 0.8865589646744092, 0.34478438901012637 },
		{ 0.90000000000000002, 0.34478438901012637 },
		{ 0.90000000000000002, 0.40000000000000002 },
		{ 0.80000000000000004, 0.40000000000000002 } };
	point_r2 P[MAXN], c[3];
	int ok, k, n, i, invalid = 0, cases = 0;
	CHECK(!has_fan(cell, 16));
	clip_and_check(cell, 16, &ok);
	CHECK(ok);
	for (k = 0; k < 400; k++) {
		int ks = 2 + k % 17;
		for (i = 0; i < 3; i++) {
			double a = 2 * M_PI * (i + 0.3 * ts_rand()) / 3;
			c[i].x = 0.5 + 0.4 * cos(a);
			c[i].y = 0.5 + 0.4 * sin(a);
		}
		for (n = 0, i = 0; i < 3; i++)
			n = put_side(P, n, &c[i], &c[(i + 1) % 3], ks);
		clip_and_check(P, n, &ok);
		invalid += !ok;
		cases++;
	}
	for (k = 0; k < 400; k++) {
		/* Cell [x0, x0 + h]^2; the trim from the left side to near
		 * the right one, then down to the bottom side. */
		double h = 0.01 + 0.2 * ts_rand(), x0 = 0.7 * ts_rand();
		double y0 = 0.7 * ts_rand();
		point_r2 L = { x0, y0 + h * (0.3 + 0.6 * ts_rand()) };
		point_r2 R = { x0 + h * (0.8 + 0.15 * ts_rand()),
			       y0 + h * (0.2 + 0.6 * ts_rand()) };
		n = put_side(P, 0, &L, &R, 2 + k % 40);
		P[n++] = R;
		P[n].x = R.x - 0.05 * h, P[n++].y = y0;
		P[n].x = x0 + h, P[n++].y = y0;
		P[n].x = x0 + h, P[n++].y = y0 + h;
		P[n].x = x0, P[n++].y = y0 + h;
		clip_and_check(P, n, &ok);
		invalid += !ok;
		cases++;
	}
	CHECK_INT(invalid, 0);
	CHECK_INT(cases, 800);
}

int
main(void)
{
	TL_RUN(fan_is_the_best_one);
	TL_RUN(fan_ties_go_to_the_first);
	TL_RUN(fan_near_ties);
	TL_RUN(big_and_fanless_polygons_valid);
	TL_RUN(flat_runs_make_no_flat_triangles);
	return tl_done();
}
