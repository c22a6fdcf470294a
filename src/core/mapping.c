/* mapping.c - Trim_new_surface: the domain tessellation mapped onto the
 * surface, with exact normals.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Points are evaluated with the prepared evaluator, which contracts the
 * surface along the last row t it saw: the grid points a tessellator
 * emits row by row then cost one curve evaluation each.  Points alone
 * on their row (trim points) are evaluated directly instead.  Normals come
 * from the same derivatives (S_s x S_t, with the limit at poles), so
 * shading is exact rather than averaged from the triangles.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "core/nurbs-eval.h"
#include "core/nurbs-basis.h"
#include "core/surface.h"
#include "core/vec3.h"

/* Free the surface side of tsurf (and the normals), leaving NULLs. */
static void
drop_surface(Trimmed_surface_t *ts, trim_surface_ext *ext)
{
	free(ts->surface.pt);
	free(ts->surface.seg);
	free(ts->surface.pol);
	ts->surface.pt = NULL;
	ts->surface.seg = NULL;
	ts->surface.pol = NULL;
	if (ext) {
		free(ext->normal);
		ext->normal = NULL;
	}
}

/* A copy of n + 1 elements of size sz (element 0 included), or NULL
 * (also for n == 0 with no source). */
static void *
copy_array(const void *src, int n, size_t sz, int *fail)
{
	void *d;
	if (!src || n <= 0)
		return NULL;
	d = malloc(((size_t)n + 1) * sz);
	if (!d)
		*fail = 1;
	else
		memcpy(d, src, ((size_t)n + 1) * sz);
	return d;
}

static int
check_input(const nurbs_surface *nb, const Trimmed_surface_t *ts)
{
	int st;
	if (!ts)
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_new_surface: no tessellation");
	if ((st = trim_nurbs_check(nb)) != 0)
		return st;
	if (ts->npt < 0 || ts->nseg < 0 || ts->npol < 0
	    || (ts->npt > 0 && !ts->domain.pt)
	    || (ts->nseg > 0 && !ts->domain.seg)
	    || (ts->npol > 0 && !ts->domain.pol))
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "Trim_new_surface: inconsistent domain "
		    "tessellation (%d points, %d segments, "
		    "%d polygons)",
		    ts->npt, ts->nseg, ts->npol);
	return 0;
}

/* Bucket 0..n-1 of parameter t (anything outside [0, 1], NaN too,
 * goes to an end). */
static int
row_bucket(REAL t, int n)
{
	if (!(t > 0.0))
		return 0;
	if (t >= 1.0)
		return n - 1;
	return (int)(t * (REAL)(n - 1));
}

/* The points' indices ordered by rows: bucketed on t (one bucket per
 * point), stable, so the points of one iso-line t, which a triangulation
 * numbers column by column, come together and the prepared evaluator's
 * row cache serves them.  The order changes no value, only the speed.
 * NULL when out of memory (then index order it is). */
static int *
row_order(const Trimmed_surface_t *ts)
{
	int n = ts->npt, i;
	int *start = calloc(2 * (size_t)n + 3, sizeof *start);
	int *ord = malloc(((size_t)n + 1) * sizeof *ord);
	int *bucket = start + n + 2; /* [1..n] */
	if (!start || !ord) {
		free(start);
		free(ord);
		return NULL;
	}
	for (i = 1; i <= n; i++) {
		bucket[i] = row_bucket(ts->domain.pt[i].y, n);
		start[bucket[i] + 1]++;
	}
	for (i = 1; i <= n; i++)
		start[i] += start[i - 1];
	for (i = 1; i <= n; i++)
		ord[start[bucket[i]]++] = i;
	free(start);
	return ord;
}

/* ------------------------------------------------------------------
 * Points alone on their row (trim points, mostly: each has a t of its
 * own) gain nothing from the prepared evaluator's row cache, which
 * would contract the row for them alone; they are evaluated directly
 * from the prepared knots and homogeneous points, two coordinates per
 * operation (trim_pair, vec3.h), with knot-span hints (trim points come
 * along their loops).  Rows keep the prepared evaluator.
 * ---------------------------------------------------------------- */

#define MAPD TRIM_NURBS_MAX_DEGREE

/* Homogeneous point and partials at (s, t) for degrees p, q (inlined so
 * that constant degrees unroll): h[0] = (x, y), h[1] = (z, w) of the
 * point, hs and ht of its partials. */
static inline __attribute__((always_inline)) void
direct_sum(const struct trim_nurbs_prepared *pr, int p, int q, REAL s,
           REAL t, int hint[2], trim_pair h[2], trim_pair hs[2],
           trim_pair ht[2])
{
	REAL nu[MAPD + 1], dnu[MAPD + 1], nv[MAPD + 1], dnv[MAPD + 1];
	int ku = trim_nurbs_span_hint(pr->ku, p, pr->ncpu - 1, s, &hint[0]);
	int kv = trim_nurbs_span_hint(pr->kv, q, pr->ncpv - 1, t, &hint[1]);
	const trim_pair zero = { 0.0, 0.0 };
	int i, j;
	if (p == q) { /* both bases at once, in pairs */
		trim_basis_pair B[MAPD + 1], dB[MAPD + 1];
		trim_nurbs_basis2(pr->ku, ku, s, pr->kv, kv, t, p, B, dB);
		for (i = 0; i <= p; i++) {
			nu[i] = B[i][0], nv[i] = B[i][1];
			dnu[i] = dB[i][0], dnv[i] = dB[i][1];
		}
	} else {
		trim_nurbs_basis(pr->ku, p, ku, s, nu, dnu);
		trim_nurbs_basis(pr->kv, q, kv, t, nv, dnv);
	}
	h[0] = h[1] = hs[0] = hs[1] = ht[0] = ht[1] = zero;
#pragma GCC unroll 8
	for (i = 0; i <= p; i++) {
		const REAL *c = pr->hw + 4 * ((size_t)(ku - p + i) *
		                              (size_t)pr->ncpv +
		                              (size_t)(kv - q));
		trim_pair a0 = zero, a1 = zero, d0 = zero, d1 = zero, n, dn;
#pragma GCC unroll 8
		for (j = 0; j <= q; j++, c += 4) {
			trim_pair c0 = *(const trim_pair *)c;
			trim_pair c1 = *(const trim_pair *)(c + 2);
			trim_pair vn = { nv[j], nv[j] };
			trim_pair vd = { dnv[j], dnv[j] };
			a0 += vn * c0, a1 += vn * c1;
			d0 += vd * c0, d1 += vd * c1;
		}
		n = (trim_pair){ nu[i], nu[i] };
		dn = (trim_pair){ dnu[i], dnu[i] };
		h[0] += n * a0, h[1] += n * a1;
		hs[0] += dn * a0, hs[1] += dn * a1;
		ht[0] += n * d0, ht[1] += n * d1;
	}
}

/* The point, and S_s x S_t normalised when n; 0 when the normal is
 * degenerate there (the caller then asks the library's normal, with
 * its fallbacks). */
static int
direct_normal(const trim_pair h[2], const trim_pair hs[2],
              const trim_pair ht[2], point_r3 *p, point_r3 *n)
{
	REAL iw = 1.0 / h[1][1];
	point_r3 ds, dt;
	p->x = h[0][0] * iw, p->y = h[0][1] * iw, p->z = h[1][0] * iw;
	if (!n)
		return 1;
	ds.x = (hs[0][0] - hs[1][1] * p->x) * iw;
	ds.y = (hs[0][1] - hs[1][1] * p->y) * iw;
	ds.z = (hs[1][0] - hs[1][1] * p->z) * iw;
	dt.x = (ht[0][0] - ht[1][1] * p->x) * iw;
	dt.y = (ht[0][1] - ht[1][1] * p->y) * iw;
	dt.z = (ht[1][0] - ht[1][1] * p->z) * iw;
	return trim_nurbs_regular_normal(p, &ds, &dt, n);
}

/* One point alone on its row: the point, and the normal if n. */
static void
map_direct(struct trim_nurbs_prepared *pr, REAL s, REAL t, int hint[2],
           point_r3 *p, point_r3 *n)
{
	trim_pair h[2], hs[2], ht[2];
	s = trim_clamp_unit(s);
	t = trim_clamp_unit(t);
	if (pr->p == 3 && pr->q == 3)
		direct_sum(pr, 3, 3, s, t, hint, h, hs, ht);
	else if (pr->p == 1 && pr->q == 1)
		direct_sum(pr, 1, 1, s, t, hint, h, hs, ht);
	else
		direct_sum(pr, pr->p, pr->q, s, t, hint, h, hs, ht);
	if (!direct_normal(h, hs, ht, p, n))
		trim_nurbs_prepared_normal(pr, s, t, p, n);
}

/* ------------------------------------------------------------------
 * Degree 1 x 1 (planes, folded and ruled faces): each direction's basis
 * is a pair of lerp weights and its derivative the span's 1 / width, so
 * a point is a blend of its patch's four corners and costs less than a
 * row's contraction would save.  Every point goes this way, in index
 * order (no row order needed), and flat patches share one normal.
 * ---------------------------------------------------------------- */

/* The spans of (s, t) in [0, 1]^2 on a degree 1 x 1 surface, and the
 * patch's corner c00 (c01 = c00 + 4, c10 = c00 + 4 ncpv, c11 after it). */
static inline const REAL *
bilinear_span(const struct trim_nurbs_prepared *pr, REAL s, REAL t,
              int hint[2])
{
	int ku = trim_nurbs_span_hint(pr->ku, 1, pr->ncpu - 1, s, &hint[0]);
	int kv = trim_nurbs_span_hint(pr->kv, 1, pr->ncpv - 1, t, &hint[1]);
	return pr->hw + 4 * ((size_t)(ku - 1) * (size_t)pr->ncpv +
	                     (size_t)(kv - 1));
}

/* The homogeneous point and partials at (s, t) of the patch of spans
 * hint[0], hint[1], as direct_sum gives them (pairs (x, y), (z, w)); the
 * partials only when hs. */
static inline void
bilinear_sum(const struct trim_nurbs_prepared *pr, REAL s, REAL t,
             const int hint[2], const REAL *c00, trim_pair h[2],
             trim_pair hs[2], trim_pair ht[2])
{
	int ku = hint[0], kv = hint[1];
	/* inv_fill's one reciprocal a span at degree 1: 1 / (U[k+1] - U[k]) */
	REAL iu = pr->uinv[ku], iv = pr->vinv[kv];
	REAL a1 = (s - pr->ku[ku]) * iu, a0 = (pr->ku[ku + 1] - s) * iu;
	REAL b1 = (t - pr->kv[kv]) * iv, b0 = (pr->kv[kv + 1] - t) * iv;
	const REAL *c10 = c00 + 4 * (size_t)pr->ncpv;
	trim_pair A0 = { a0, a0 }, A1 = { a1, a1 }, B0 = { b0, b0 },
	     B1 = { b1, b1 }, IU = { iu, iu }, IV = { iv, iv };
	int d;
	for (d = 0; d < 2; d++) {
		trim_pair p00 = *(const trim_pair *)(c00 + 2 * d);
		trim_pair p01 = *(const trim_pair *)(c00 + 4 + 2 * d);
		trim_pair p10 = *(const trim_pair *)(c10 + 2 * d);
		trim_pair p11 = *(const trim_pair *)(c10 + 4 + 2 * d);
		trim_pair r0 = B0 * p00 + B1 * p01, r1 = B0 * p10 + B1 * p11;
		h[d] = A0 * r0 + A1 * r1;
		if (hs) {
			hs[d] = (r1 - r0) * IU;
			ht[d] = (A0 * (p01 - p00) + A1 * (p11 - p10)) * IV;
		}
	}
}

/* ------------------------------------------------------------------
 * Flat patches.  On a patch of equal weights, S_s x S_t is linear in
 * (s, t) (the s t term is d x d = 0 for d = P11 - P10 - P01 + P00), so
 * when it points one way at the four corners it points that way all
 * over: the normal of a planar patch (a plane, a folded plane's faces)
 * is one vector, and its points cost no square root and no division
 * for it.  Corners whose directions differ by more than FLAT_SINE (a
 * sine), or a collapsed corner, leave the patch to the point-wise
 * normal.
 * ---------------------------------------------------------------- */

#define FLAT_SINE 1e-14
#define FLAT_SLOTS 8

struct flat_patch {
	const REAL *c00; /* the patch's corner, NULL: slot empty */
	int flat;
	point_r3 n;      /* the unit normal, when flat */
};

static void
corner(const REAL *c, REAL w, point_r3 *p)
{
	p->x = c[0] / w, p->y = c[1] / w, p->z = c[2] / w;
}

/* Whether m points the way of n (|m x n| <= FLAT_SINE |m| |n|, m . n >
 * 0), n not tiny. */
static int
same_way(const point_r3 *m, const point_r3 *n)
{
	point_r3 c;
	REAL mm = trim_dot3(m, m), nn = trim_dot3(n, n);
	trim_cross3(m, n, &c);
	return trim_dot3(m, n) > 0.0 && nn > 1e-280 &&
	       trim_dot3(&c, &c) <= FLAT_SINE * FLAT_SINE * mm * nn;
}

static void
classify_patch(const struct trim_nurbs_prepared *pr, struct flat_patch *f)
{
	const REAL *c00 = f->c00, *c01 = c00 + 4;
	const REAL *c10 = c00 + 4 * (size_t)pr->ncpv, *c11 = c10 + 4;
	point_r3 p00, p01, p10, p11, b, c, b1, c1, n[4];
	REAL f0;
	int k;
	f->flat = 0;
	if (!(c00[3] == c01[3] && c00[3] == c10[3] && c00[3] == c11[3]))
		return; /* rational: the normal turns */
	corner(c00, c00[3], &p00), corner(c01, c01[3], &p01);
	corner(c10, c10[3], &p10), corner(c11, c11[3], &p11);
	/* S_s along t = 0 and t = 1, S_t along s = 0 and s = 1, each up
	 * to the span's (positive) scale; n[k]: corners (0,0), (1,0),
	 * (0,1), (1,1) */
	trim_sub3(&p10, &p00, &b);
	trim_sub3(&p11, &p01, &b1);
	trim_sub3(&p01, &p00, &c);
	trim_sub3(&p11, &p10, &c1);
	trim_cross3(&b, &c, &n[0]), trim_cross3(&b, &c1, &n[1]);
	trim_cross3(&b1, &c, &n[2]), trim_cross3(&b1, &c1, &n[3]);
	for (k = 1; k < 4; k++)
		if (!same_way(&n[k], &n[0]))
			return;
	f0 = 1.0 / trim_norm3(&n[0]);
	f->n.x = n[0].x * f0, f->n.y = n[0].y * f0, f->n.z = n[0].z * f0;
	f->flat = 1;
}

/* The patch record of c00 from the slots (classified when new). */
static const struct flat_patch *
patch_of(const struct trim_nurbs_prepared *pr, struct flat_patch *slot,
         const REAL *c00)
{
	size_t i = (size_t)(c00 - pr->hw) / 4;
	struct flat_patch *f = &slot[(i ^ (i >> 3)) % FLAT_SLOTS];
	if (f->c00 != c00) {
		f->c00 = c00;
		classify_patch(pr, f);
	}
	return f;
}

static void
map_bilinear(struct trim_nurbs_prepared *pr, Trimmed_surface_t *ts,
             point_r3 *normal)
{
	struct flat_patch slot[FLAT_SLOTS];
	const point_r2 *d = ts->domain.pt;
	int k, hint[2] = { 1, 1 };
	memset(slot, 0, sizeof slot);
	for (k = 1; k <= ts->npt; k++) {
		REAL s = trim_clamp_unit(d[k].x), t = trim_clamp_unit(d[k].y);
		const REAL *c00 = bilinear_span(pr, s, t, hint);
		const struct flat_patch *f =
		        normal ? patch_of(pr, slot, c00) : NULL;
		point_r3 *p = &ts->surface.pt[k];
		trim_pair h[2], hs[2], ht[2];
		if (!normal || f->flat) {
			bilinear_sum(pr, s, t, hint, c00, h, NULL, NULL);
			direct_normal(h, NULL, NULL, p, NULL);
			if (normal)
				normal[k] = f->n;
			continue;
		}
		bilinear_sum(pr, s, t, hint, c00, h, hs, ht);
		if (!direct_normal(h, hs, ht, p, &normal[k]))
			trim_nurbs_prepared_normal(pr, s, t, p, &normal[k]);
	}
}

/* Points in row order: a run of points with the same t (a row of the
 * grid, with the trim points on it) goes to the prepared evaluator in
 * one call, a point alone on its row to the direct path.  Without the
 * order (out of memory), all go to the prepared evaluator. */
static void
map_points(
    struct trim_nurbs_prepared *pr, Trimmed_surface_t *ts, point_r3 *normal)
{
	const point_r2 *d = ts->domain.pt;
	int *ord = ts->npt > 1 ? row_order(ts) : NULL, k, m, hint[2];
	hint[0] = pr->p;
	hint[1] = pr->q;
	if (!ord) {
		for (k = 1; k <= ts->npt; k++)
			trim_nurbs_prepared_row(pr, d, &k, 1, ts->surface.pt,
			                        normal);
		return;
	}
	for (k = 0; k < ts->npt; k += m) {
		REAL t = d[ord[k]].y;
		for (m = 1; k + m < ts->npt && d[ord[k + m]].y == t; m++)
			;
		if (m > 1)
			trim_nurbs_prepared_row(pr, d, ord + k, m,
			                        ts->surface.pt, normal);
		else
			map_direct(pr, d[ord[k]].x, t, hint,
			           &ts->surface.pt[ord[k]],
			           normal ? &normal[ord[k]] : NULL);
	}
	free(ord);
}

void
Trim_new_surface(nurbs_surface *nurbs, Trimmed_surface_t *tsurf)
{
	struct trim_nurbs_prepared pr;
	trim_surface_ext *ext;
	int fail = 0;
	if (check_input(nurbs, tsurf) != 0)
		return;
	ext = trim_surface_ext_of(tsurf);
	drop_surface(tsurf, ext);
	if (trim_nurbs_prepare(&pr, nurbs) != 0)
		return;
	tsurf->surface.pt
	    = malloc(((size_t)tsurf->npt + 1) * sizeof *tsurf->surface.pt);
	if (ext && tsurf->npt > 0)
		ext->normal
		    = malloc(((size_t)tsurf->npt + 1) * sizeof *ext->normal);
	tsurf->surface.seg = copy_array(
	    tsurf->domain.seg, tsurf->nseg, sizeof *tsurf->surface.seg, &fail);
	tsurf->surface.pol = copy_array(
	    tsurf->domain.pol, tsurf->npol, sizeof *tsurf->surface.pol, &fail);
	if (fail || !tsurf->surface.pt
	    || (ext && tsurf->npt > 0 && !ext->normal)) {
		drop_surface(tsurf, ext);
		trim_nurbs_prepared_free(&pr);
		trim_error_set(_TRIM_ERR_GENERIC,
		    "out of memory mapping %d points", tsurf->npt);
		return;
	}
	if (pr.p == 1 && pr.q == 1)
		map_bilinear(&pr, tsurf, ext ? ext->normal : NULL);
	else
		map_points(&pr, tsurf, ext ? ext->normal : NULL);
	trim_nurbs_prepared_free(&pr);
}
