/* test-random-trims.c - random trimming trees, every mesh checked.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The hand-made stress cases of test-tess.c cover what we thought of;
 * these cover what we did not.  Each case is a tree of star-shaped
 * loops: an outer polyline or NURBS loop, maybe a hole inside it, an
 * island in the hole and a hole in the island, maybe a circle beside
 * it; points snapped, some of the time, to eighths, tenths or thirds,
 * where grid lines and knots lie.  Trees whose loops cross or touch, or
 * do not nest as the tree says, are thrown away (a star with a gap
 * wider than a half turn does not hold its centre), so every tree
 * kept is valid input, and each must tessellate into a mesh that
 * Trim_tess_check finds valid, with a certified bound within SRT.
 *
 * A NURBS loop sampled at a coarse CRT is a polygon up to its chord
 * error away, which may cross a loop that the curve itself misses; the
 * library then samples the trims finer (the count is printed).
 *
 * The cases come from a fixed seed, so a failure names a case that can
 * be run again (TRIM_RANDOM_CASE=k runs case k alone, and
 * TRIM_RANDOM_SAVE=path writes its tree).  Three bugs were found this
 * way: a spike along a slanted line, the refinement's room on a grid of
 * nearly _TRIM_MAXISO lines, and an ear clipped along a diagonal that
 * grazed a vertex.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-eval.h>
#include <trim/trim-io.h>
#include <trim/trim-tess.h>

#include "eval/surfaces.h"
#include "tess/trees.h"
#include "testlib.h"

#define NCASES 1500

/* ------------------------------------------------------------------
 * A random number generator of our own (xorshift64*), so that case k is
 * the same tree with any C library.
 * ---------------------------------------------------------------- */

static uint64_t rng_state;

static void
rng_seed(uint64_t s)
{
	rng_state = s * 0x9E3779B97F4A7C15ull + 1;
}

static double
rng_unit(void) /* [0, 1) */
{
	rng_state ^= rng_state >> 12;
	rng_state ^= rng_state << 25;
	rng_state ^= rng_state >> 27;
	return (double)((rng_state * 0x2545F4914F6CDD1Dull) >> 11) * 0x1p-53;
}

static int
rng_int(int n) /* [0, n) */
{
	return (int)(rng_unit() * n);
}

/* ------------------------------------------------------------------
 * Loops.
 * ---------------------------------------------------------------- */

/* x rounded to the nearest multiple of 1 / q (q 0: unchanged). */
static double
snap_to(double x, int q)
{
	return q ? round(x * q) / q : x;
}

static double
clamp01(double x)
{
	return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

/* n angles in [0, 2 pi), increasing. */
static void
sorted_angles(double *a, int n)
{
	int i, j;
	for (i = 0; i < n; i++) {
		double x = rng_unit() * 2.0 * M_PI;
		for (j = i; j > 0 && a[j - 1] > x; j--)
			a[j] = a[j - 1];
		a[j] = x;
	}
}

/* A star polyline around (cx, cy): n points at random angles and radii
 * in [r0, r1], snapped to 1 / q, clockwise if cw; repeated points are
 * dropped (at least three are kept). */
static Trimming_tree_t *
star_polyline(Trimming_tree_t *t, double cx, double cy, double r0, double r1,
              int n, int q, int cw)
{
	double ang[64], xy[2 * 64 + 6];
	int i, m = 0;
	sorted_angles(ang, n);
	for (i = 0; i < n; i++) {
		double a = ang[cw ? n - 1 - i : i];
		double r = r0 + (r1 - r0) * rng_unit();
		double x = clamp01(snap_to(cx + r * cos(a), q));
		double y = clamp01(snap_to(cy + r * sin(a), q));
		if (m > 0 && xy[2 * m - 2] == x && xy[2 * m - 1] == y)
			continue;
		xy[2 * m] = x;
		xy[2 * m + 1] = y;
		m++;
	}
	while (m < 3) { /* snapping merged them: a small triangle */
		xy[2 * m] = cx + 0.01 * (m == 1);
		xy[2 * m + 1] = cy + 0.01 * (m == 2);
		m++;
	}
	return tt_poly(t, xy, m);
}

/* A closed NURBS star of degree deg: n control points around (cx, cy)
 * (weights 1, or random in [0.5, 2] a third of the time), the first
 * repeated at the end, clamped uniform knots. */
static Trimming_tree_t *
star_nurbs(Trimming_tree_t *t, double cx, double cy, double r0, double r1,
           int n, int deg)
{
	double xyw[3 * 17], k[17 + 4];
	int i, ncp = n + 1;
	for (i = 0; i < n; i++) {
		double a = 2.0 * M_PI * (i + 0.8 * rng_unit()) / n;
		double r = r0 + (r1 - r0) * rng_unit();
		xyw[3 * i] = clamp01(cx + r * cos(a));
		xyw[3 * i + 1] = clamp01(cy + r * sin(a));
		xyw[3 * i + 2] = rng_int(3) ? 1.0 : 0.5 + 1.5 * rng_unit();
	}
	memcpy(&xyw[3 * n], &xyw[0], 3 * sizeof xyw[0]);
	for (i = 0; i < ncp + deg + 1; i++)
		k[i] = i <= deg ? 0.0
		                : (i >= ncp ? 1.0
		                            : (double)(i - deg) / (ncp - deg));
	return tt_nurbs(t, deg, xyw, ncp, k);
}

/* ------------------------------------------------------------------
 * Keeping only valid trees: the loops as polygons (NURBS loops by 96
 * points of the curve), each enclosing some area, no two segments
 * meeting but neighbours at their shared point, and every loop inside
 * its parent and outside its siblings.
 * ---------------------------------------------------------------- */

#define CURVE_SAMPLES 96
#define MAX_LOOP_POINTS 128
#define MAX_LOOPS 8

struct polygon {
	point_r2 p[MAX_LOOP_POINTS];
	int n;
};

static void
as_polygon(const Trimming_curve_t *c, struct polygon *g)
{
	int k;
	if (c->nurbs) {
		g->n = CURVE_SAMPLES;
		for (k = 0; k < g->n; k++)
			Trim_curve_eval(c->nurbs, (double)k / g->n, &g->p[k],
			                NULL);
		return;
	}
	g->n = c->num_vertices;
	for (k = 0; k < g->n; k++)
		g->p[k] = c->vertices[k + 1];
}

static double
orient(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	return (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
}

/* Whether p, known to be on the line of a b, lies within its box. */
static int
in_box(const point_r2 *a, const point_r2 *b, const point_r2 *p)
{
	return fmin(a->x, b->x) <= p->x && p->x <= fmax(a->x, b->x) &&
	       fmin(a->y, b->y) <= p->y && p->y <= fmax(a->y, b->y);
}

/* Whether segments a b and c d meet (touching counts). */
static int
segments_meet(const point_r2 *a, const point_r2 *b, const point_r2 *c,
              const point_r2 *d)
{
	double o1 = orient(a, b, c), o2 = orient(a, b, d);
	double o3 = orient(c, d, a), o4 = orient(c, d, b);
	if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) &&
	    ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
		return 1;
	return (o1 == 0 && in_box(a, b, c)) || (o2 == 0 && in_box(a, b, d)) ||
	       (o3 == 0 && in_box(c, d, a)) || (o4 == 0 && in_box(c, d, b));
}

/* Twice the area of g, unsigned. */
static double
area2(const struct polygon *g)
{
	double a = 0.0;
	int i;
	for (i = 0; i < g->n; i++)
		a += orient(&g->p[0], &g->p[i], &g->p[(i + 1) % g->n]);
	return fabs(a);
}

/* Whether the polygon g crosses or touches itself.  Neighbouring
 * segments share a point, and may only fold back along their line
 * (a spike of width zero, which the library drops), not cross. */
static int
self_crossing(const struct polygon *g)
{
	int i, j, n = g->n;
	for (i = 0; i < n; i++)
		for (j = i + 2; j < n; j++) {
			if (i == 0 && j == n - 1)
				continue; /* neighbours across the seam */
			if (segments_meet(&g->p[i], &g->p[(i + 1) % n],
			                  &g->p[j], &g->p[(j + 1) % n]))
				return 1;
		}
	return 0;
}

static int
polygons_meet(const struct polygon *g, const struct polygon *h)
{
	int i, j;
	for (i = 0; i < g->n; i++)
		for (j = 0; j < h->n; j++)
			if (segments_meet(&g->p[i], &g->p[(i + 1) % g->n],
			                  &h->p[j], &h->p[(j + 1) % h->n]))
				return 1;
	return 0;
}

/* Even-odd: whether q lies inside g (q on no edge of g). */
static int
inside(const struct polygon *g, const point_r2 *q)
{
	int i, j, in = 0;
	for (i = 0, j = g->n - 1; i < g->n; j = i++) {
		const point_r2 *a = &g->p[i], *b = &g->p[j];
		if ((a->y > q->y) != (b->y > q->y) &&
		    q->x < (b->x - a->x) * (q->y - a->y) / (b->y - a->y) + a->x)
			in = !in;
	}
	return in;
}

/* The loops of a tree in pre-order, with their parents (-1 at the
 * root). */
struct loops {
	struct polygon g[MAX_LOOPS];
	int parent[MAX_LOOPS];
	int n;
};

static void
gather(const Trimming_tree_t *t, int parent, struct loops *L)
{
	int i;
	for (i = 1; i <= t->ncurves && L->n < MAX_LOOPS; i++) {
		int me = L->n++;
		as_polygon(&t->curves[i], &L->g[me]);
		L->parent[me] = parent;
		gather(&t->curves[i].sub, me, L);
	}
}

/* Whether the tree is valid input: simple loops, none meeting another,
 * each inside its parent and outside the other loops of its level. */
static int
valid_tree(const Trimming_tree_t *t)
{
	static struct loops L;
	int i, j;
	L.n = 0;
	gather(t, -1, &L);
	for (i = 0; i < L.n; i++) {
		if (area2(&L.g[i]) < 1e-9 || self_crossing(&L.g[i]))
			return 0;
		for (j = i + 1; j < L.n; j++)
			if (polygons_meet(&L.g[i], &L.g[j]))
				return 0;
		/* With no crossings, one point of each loop tells: inside
		 * its parent, outside its siblings (the rest follows). */
		for (j = 0; j < L.n; j++) {
			int in = j != i && inside(&L.g[j], &L.g[i].p[0]);
			if (j == L.parent[i] ? !in
			                     : in && L.parent[j] == L.parent[i])
				return 0;
		}
	}
	return 1;
}

/* ------------------------------------------------------------------
 * Cases.
 * ---------------------------------------------------------------- */

/* Tree k: see the head comment. */
static void
random_tree(Trimming_tree_t *t)
{
	int q = (int[]){ 0, 0, 8, 10, 3 }[rng_int(5)];
	double cx = 0.3 + 0.4 * rng_unit(), cy = 0.3 + 0.4 * rng_unit();
	double r1 = 0.15 + 0.4 * rng_unit(), r0 = r1 * (0.3 + 0.6 * rng_unit());
	Trimming_tree_t *sub;
	t->holes = rng_int(2) ? TRUE : FALSE;
	sub = rng_int(3) == 0
	          ? star_nurbs(t, cx, cy, r0, r1, 4 + rng_int(12),
	                       2 + rng_int(2))
	          : star_polyline(t, cx, cy, r0, r1, 3 + rng_int(40), q,
	                          rng_int(2));
	if (rng_int(2)) {
		double h1 = r0 * (0.2 + 0.6 * rng_unit());
		sub = star_polyline(sub, cx, cy, 0.4 * h1, h1, 3 + rng_int(20),
		                    0, rng_int(2));
		if (rng_int(2)) {
			double h2 = h1 * 0.3 * rng_unit() + 1e-3;
			sub = rng_int(2)
			          ? tt_circle(sub, cx, cy, h2)
			          : star_polyline(sub, cx, cy, 0.5 * h2, h2,
			                          3 + rng_int(10), 0,
			                          rng_int(2));
			if (rng_int(2))
				star_polyline(sub, cx, cy, 0.1 * h2, 0.3 * h2,
				              3 + rng_int(6), 0, rng_int(2));
		}
	}
	if (rng_int(3) == 0) { /* a circle beside it */
		double r = 0.01 + 0.05 * rng_unit(), x = rng_unit(),
		       y = rng_unit();
		if (hypot(x - cx, y - cy) > r1 + r + 0.01 && x > r &&
		    x < 1 - r && y > r && y < 1 - r)
			tt_circle(t, x, y, r);
	}
}

/* Parameters of case k on surface s: an adaptive grid most of the time,
 * a uniform one whose lines fall on the snapped points when they were
 * snapped to eighths or tenths (on the bilinear patch: no knots). */
static void
random_params(nurbs_surface **s, nurbs_surface *const *surf, REAL diag,
              Trim_par_t *par, REAL *srt)
{
	REAL crt = pow(10.0, -0.3 - 2.0 * rng_unit()) * diag / 3.5;
	int pick = rng_int(6);
	*srt = pow(10.0, -1.0 - 3.0 * rng_unit()) * diag / 3.5;
	*s = surf[rng_int(3)];
	if (pick == 0) {
		*s = surf[0];
		Trim_set_params(_TRIM_UNIFORM, 9, rng_int(2) ? 9 : 17, 0.0, crt,
		                par);
	} else if (pick == 1) {
		*s = surf[0];
		Trim_set_params(_TRIM_UNIFORM, 11, 6, 0.0, crt, par);
	} else if (pick == 2) {
		Trim_set_params(_TRIM_UNIFORM, 2 + rng_int(30), 2 + rng_int(30),
		                0.0, crt, par);
	} else {
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, *srt, crt, par);
	}
	if (par->sub_type != _TRIM_ADAPTIVE)
		*srt = -1.0;
}

/* Cases whose trims the library sampled finer than asked (tess.c:
 * NURBS loops closer than their chord error). */
static int finer_crt;

static int
tessellate(Trimmed_nurbs_t *tn, const Trim_par_t *par, Trimmed_surface_t **ts)
{
	Trim_tess_report rep;
	Trim_par_t p = *par;
	int rc;
	*ts = NULL;
	rc = Trim_triangulation_ex(tn, &p, ts, &rep);
	finer_crt += rc == 0 && rep.sample_crt < par->crt;
	Trim_tess_report_free(&rep);
	return rc;
}

static void
save_case(const Trimmed_nurbs_t *tn, int k)
{
	const char *path = getenv("TRIM_RANDOM_SAVE");
	if (path && Trim_save_trimmed_nurbs_file(path, tn) == 0)
		printf("# case %d saved to %s\n", k, path);
}

static void
random_trees_tessellate_into_valid_meshes(void)
{
	nurbs_surface *surf[3] = { ts_bilinear(), ts_wave(6, 0.3),
		                   ts_sphere(1.0, 0, 0, 0) };
	const char *only = getenv("TRIM_RANDOM_CASE");
	int k, kept = 0, first = 0, last = NCASES - 1;
	if (only)
		first = last = atoi(only);
	for (k = first; k <= last; k++) {
		Trimming_tree_t t = { FALSE, 0, NULL };
		Trimmed_nurbs_t tn;
		Trimmed_surface_t *ts = NULL;
		Trim_par_t par;
		REAL srt;
		int rc;
		rng_seed((uint64_t)k + 1);
		random_tree(&t);
		if (!valid_tree(&t)) {
			tt_free_level(&t);
			continue;
		}
		kept++;
		random_params(&tn.nurbs, surf, 3.5, &par, &srt);
		tn.tree = t;
		if (only)
			save_case(&tn, k);
		rc = tessellate(&tn, &par, &ts);
		CHECK_MSG(rc == 0, "case %d: %s", k, Trim_error_msg());
		if (rc == 0) {
			CHECK_MSG(Trim_tess_check(ts, &tn) == 0,
			          "case %d: invalid mesh: %s", k,
			          Trim_error_msg());
			CHECK_MSG(srt < 0 || Trim_surface_bound(ts) <= srt,
			          "case %d: bound %g above SRT %g", k,
			          Trim_surface_bound(ts), srt);
		}
		Trim_delete_surface(ts);
		tt_free_level(&t);
	}
	printf("# %d of %d trees kept, %d sampled at a finer CRT\n", kept,
	       last - first + 1, finer_crt);
	/* The generator must not have drifted into throwing most away. */
	CHECK_MSG(only || kept >= NCASES / 2, "only %d of %d trees kept", kept,
	          NCASES);
	for (k = 0; k < 3; k++)
		ts_free(surf[k]);
}

int
main(void)
{
	TL_RUN(random_trees_tessellate_into_valid_meshes);
	return tl_done();
}
