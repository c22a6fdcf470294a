/* nurbs-eval.c - points, derivatives and normals of NURBS surfaces and
 * trimming curves.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Evaluation works on the homogeneous (weight-premultiplied) control
 * points with the B-spline basis of each direction (the triangular
 * Cox-de Boor scheme, "The NURBS Book" ch. 2), and divides by the weight
 * at the end; derivatives of the quotient follow from the Leibniz rule.
 * Every temporary array is sized by TRIM_NURBS_MAX_DEGREE, and surfaces of
 * higher degree are never evaluated, so nothing can overflow.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-eval.h>

#include "core/error.h"
#include "core/nurbs-eval.h"
#include "core/vec3.h"
#include "core/nurbs-basis.h"
#include "core/search.h"

#define MAXD TRIM_NURBS_MAX_DEGREE

/* Relative size under which a derivative or a cross product counts as
 * rounding noise: a normal is then taken from the limit (see below). */
#define DEGENERATE_TOL 1e-10

/* =====================================================================
 * Checks
 * =================================================================== */

/* The first of the 1-based knots k[1..nk] that is not finite or is less
 * than the one before it; 0 when there is none. */
static int
bad_knot(const REAL *k, int nk)
{
	int i;
	for (i = 1; i <= nk; i++)
		if (!isfinite(k[i]) || (i > 1 && k[i] < k[i - 1]))
			return i;
	return 0;
}

static int
check_knots(const REAL *k, int nk, int deg, int ncp, const char *what)
{
	int i = bad_knot(k, nk);
	if (i && !isfinite(k[i]))
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%s knot %d is not finite", what, i);
	if (i)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%s knot %d (%.17g) is less than "
		    "knot %d (%.17g)",
		    what, i, k[i], i - 1, k[i - 1]);
	if (!(k[deg + 1] < k[ncp + 1]))
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%s parameter range [%.17g, %.17g] is "
		    "empty",
		    what, k[deg + 1], k[ncp + 1]);
	return 0;
}

static int
check_counts(int deg, int ncp, int nk, const char *what)
{
	if (deg < 1 || deg > MAXD)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%s degree %d outside [1, %d]", what, deg, MAXD);
	if (ncp <= deg || ncp > 1000000)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%s has %d control points for degree %d", what, ncp, deg);
	if (nk != ncp + deg + 1)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%s has %d knots, expected %d", what, nk, ncp + deg + 1);
	return 0;
}

int
trim_nurbs_check(const nurbs_surface *nb)
{
	int i, n, st;
	if (!nb || !nb->ku || !nb->kv || !nb->cp)
		return trim_error_set(_TRIM_ERR_GENERIC, "no surface");
	if ((st = check_counts(nb->degu, nb->ncpu, nb->nku, "u"))
	    || (st = check_counts(nb->degv, nb->ncpv, nb->nkv, "v")))
		return st;
	/* The product must fit an int (and a sane allocation). */
	if ((long long)nb->ncpu * nb->ncpv > TRIM_NURBS_MAX_POINTS)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "%d x %d control points: more than %d", nb->ncpu,
		    nb->ncpv, TRIM_NURBS_MAX_POINTS);
	if ((st = check_knots(nb->ku, nb->nku, nb->degu, nb->ncpu, "u"))
	    || (st = check_knots(nb->kv, nb->nkv, nb->degv, nb->ncpv, "v")))
		return st;
	n = nb->ncpu * nb->ncpv;
	for (i = 1; i <= n; i++) {
		const point_r4 *c = &nb->cp[i];
		if (!isfinite(c->x) || !isfinite(c->y) || !isfinite(c->z)
		    || !(c->w > 0.0) || !isfinite(c->w))
			return trim_error_set(_TRIM_ERR_GENERIC,
			    "control point %d (%d, %d) is not "
			    "finite or its weight %.17g is not "
			    "positive",
			    i, (i - 1) / nb->ncpv + 1, (i - 1) % nb->ncpv + 1,
			    c->w);
	}
	return 0;
}

int
trim_curve_check(const nurbs_curve *c)
{
	int i, st;
	if (!c || !c->cp || !c->knot)
		return trim_error_set(_TRIM_ERR_GENERIC, "no trimming curve");
	if ((st = check_counts(c->deg, c->ncp, c->nk, "trimming curve"))
	    || (st = check_knots(
	            c->knot, c->nk, c->deg, c->ncp, "trimming curve")))
		return st;
	for (i = 1; i <= c->ncp; i++)
		if (!isfinite(c->cp[i].x) || !isfinite(c->cp[i].y)
		    || !(c->cp[i].z > 0.0) || !isfinite(c->cp[i].z))
			return trim_error_set(_TRIM_ERR_GENERIC,
			    "trimming curve control point %d "
			    "is not finite or its weight is not "
			    "positive",
			    i);
	return 0;
}

/* =====================================================================
 * Basis functions (0-based knot arrays U[0..n+p+1], n = ncp - 1)
 * =================================================================== */

/* Span k, p <= k <= n, with U[k] <= u < U[k+1]; for u at the end of the
 * range, the last non-empty span. */
int
trim_nurbs_span0(const REAL *U, int p, int n, REAL u)
{
	int lo = p, hi = n + 1;
	if (u >= U[n + 1]) {
		lo = n;
		while (lo > p && !(U[lo] < U[lo + 1]))
			lo--;
		return lo;
	}
	while (hi - lo > 1) { /* invariant: U[lo] <= u < U[hi] */
		int mid = (lo + hi) / 2;
		if (u < U[mid])
			hi = mid;
		else
			lo = mid;
	}
	return lo;
}

int
trim_nurbs_find_span(const REAL *knot, int deg, int ncp, REAL u)
{
	return trim_nurbs_span0(knot + 1, deg, ncp - 1, u) + 1;
}

/* The same with the denominators' reciprocals inv[j(j-1)/2 + r] of
 * span k (see inv_fill), which saves the divisions. */
static inline __attribute__((always_inline)) void
basis_inv(
    const REAL *U, int p, int k, REAL u, const REAL *inv, REAL *N, REAL *dN)
{
	REAL left[MAXD + 1], right[MAXD + 1];
	int j, r;
	N[0] = 1.0;
#pragma GCC unroll 8
	for (j = 1; j < p; j++) {
		const REAL *iv = inv + j * (j - 1) / 2;
		REAL saved = 0.0;
		left[j] = u - U[k + 1 - j];
		right[j] = U[k + j] - u;
#pragma GCC unroll 8
		for (r = 0; r < j; r++) {
			REAL temp = N[r] * iv[r];
			N[r] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		N[j] = saved;
	}
	{ /* the last step, with the derivatives */
		const REAL *iv = inv + p * (p - 1) / 2;
		REAL saved = 0.0, prev = 0.0;
		left[p] = u - U[k + 1 - p];
		right[p] = U[k + p] - u;
#pragma GCC unroll 8
		for (r = 0; r < p; r++) {
			REAL temp = N[r] * iv[r];
			dN[r] = p * (prev - temp);
			prev = temp;
			N[r] = saved + right[r + 1] * temp;
			saved = left[p - r] * temp;
		}
		N[p] = saved;
		dN[p] = p * prev;
	}
}

/* REALs of the reciprocal denominators' table of a direction of degree
 * p and n + 1 control points. */
static size_t
inv_size(int p, int n)
{
	return (size_t)(n + 1) * ((size_t)p * (size_t)(p + 1) / 2);
}

/* Reciprocal denominators of every non-empty span k of U (n = ncp - 1):
 * 1 / (U[k+r+1] - U[k+1-j+r]), j = 1..p, r < j, at
 * [k * p(p+1)/2 + j(j-1)/2 + r], into t (inv_size(p, n) REALs; empty
 * spans get zeros). */
static void
inv_fill(const REAL *U, int p, int n, REAL *t)
{
	size_t tri = (size_t)p * (size_t)(p + 1) / 2;
	int k, j, r;
	memset(t, 0, inv_size(p, n) * sizeof *t);
	for (k = p; k <= n; k++) {
		if (!(U[k] < U[k + 1]))
			continue;
		for (j = 1; j <= p; j++)
			for (r = 0; r < j; r++)
				t[(size_t)k * tri
				    + (size_t)(j * (j - 1) / 2 + r)]
				    = 1.0 / (U[k + r + 1] - U[k + 1 - j + r]);
	}
}

/* Basis functions and derivatives up to order 2, ders[d][r] ("The NURBS
 * Book", algorithm A2.3, with n = 2). */
static void
basis_ders2(const REAL *U, int p, int k, REAL u, REAL ders[3][MAXD + 1])
{
	REAL ndu[MAXD + 1][MAXD + 1], left[MAXD + 1], right[MAXD + 1];
	REAL a[2][MAXD + 1];
	int j, r, d, n = p < 2 ? p : 2;
	ndu[0][0] = 1.0;
	for (j = 1; j <= p; j++) {
		REAL saved = 0.0;
		left[j] = u - U[k + 1 - j];
		right[j] = U[k + j] - u;
		for (r = 0; r < j; r++) {
			REAL temp;
			ndu[j][r] = right[r + 1] + left[j - r];
			temp = ndu[r][j - 1] / ndu[j][r];
			ndu[r][j] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		ndu[j][j] = saved;
	}
	for (j = 0; j <= p; j++) {
		ders[0][j] = ndu[j][p];
		ders[1][j] = ders[2][j] = 0.0;
	}
	for (r = 0; r <= p; r++) {
		int s1 = 0, s2 = 1;
		a[0][0] = 1.0;
		for (d = 1; d <= n; d++) {
			REAL dd = 0.0;
			int rk = r - d, pk = p - d, j1, j2, tmp;
			if (r >= d) {
				a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
				dd = a[s2][0] * ndu[rk][pk];
			}
			j1 = rk >= -1 ? 1 : -rk;
			j2 = (r - 1 <= pk) ? d - 1 : p - r;
			for (j = j1; j <= j2; j++) {
				a[s2][j] = (a[s1][j] - a[s1][j - 1])
				    / ndu[pk + 1][rk + j];
				dd += a[s2][j] * ndu[rk + j][pk];
			}
			if (r <= pk) {
				a[s2][d] = -a[s1][d - 1] / ndu[pk + 1][r];
				dd += a[s2][d] * ndu[r][pk];
			}
			ders[d][r] = dd;
			tmp = s1;
			s1 = s2;
			s2 = tmp;
		}
	}
	for (d = 1, r = p; d <= n; d++) {
		for (j = 0; j <= p; j++)
			ders[d][j] *= r;
		r *= p - d;
	}
}

/* =====================================================================
 * Surfaces
 * =================================================================== */

static void
set_nan(point_r3 *p)
{
	if (p)
		p->x = p->y = p->z = NAN;
}

static int
degrees_ok(const nurbs_surface *nb)
{
	return nb && nb->degu >= 1 && nb->degu <= MAXD && nb->degv >= 1
	    && nb->degv <= MAXD;
}

/* Where (s, t) falls: knot-range parameters, spans and range lengths. */
struct locus {
	REAL u, v, lu, lv;
	int ku, kv;
};

static void
locate(const nurbs_surface *nb, REAL s, REAL t, struct locus *l)
{
	const REAL *U = nb->ku + 1, *V = nb->kv + 1;
	REAL u0 = U[nb->degu], u1 = U[nb->ncpu];
	REAL v0 = V[nb->degv], v1 = V[nb->ncpv];
	l->lu = u1 - u0;
	l->lv = v1 - v0;
	l->u = u0 + trim_clamp_unit(s) * l->lu;
	l->v = v0 + trim_clamp_unit(t) * l->lv;
	if (l->u > u1)
		l->u = u1;
	if (l->v > v1)
		l->v = v1;
	l->ku = trim_nurbs_span0(U, nb->degu, nb->ncpu - 1, l->u);
	l->kv = trim_nurbs_span0(V, nb->degv, nb->ncpv - 1, l->v);
}

static void
scale3(point_r3 *o, const REAL *h, const REAL *hd, const point_r3 *pt, REAL f)
{
	o->x = (hd[0] - hd[3] * pt->x) / h[3] * f;
	o->y = (hd[1] - hd[3] * pt->y) / h[3] * f;
	o->z = (hd[2] - hd[3] * pt->z) / h[3] * f;
}

void
trim_nurbs_deriv1(const nurbs_surface *nb, REAL s, REAL t, point_r3 *p,
    point_r3 *ds, point_r3 *dt)
{
	REAL nu[MAXD + 1], dnu[MAXD + 1], nv[MAXD + 1], dnv[MAXD + 1];
	REAL a[4] = { 0 }, as[4] = { 0 }, at[4] = { 0 };
	struct locus l;
	point_r3 pt;
	int i, j, c;
	if (!degrees_ok(nb)) {
		set_nan(p), set_nan(ds), set_nan(dt);
		return;
	}
	locate(nb, s, t, &l);
	trim_nurbs_basis(nb->ku + 1, nb->degu, l.ku, l.u, nu, dnu);
	trim_nurbs_basis(nb->kv + 1, nb->degv, l.kv, l.v, nv, dnv);
	for (i = 0; i <= nb->degu; i++) {
		const point_r4 *row = nb->cp + (l.ku - nb->degu + i) * nb->ncpv
		    + (l.kv - nb->degv) + 1;
		REAL r[4] = { 0 }, rt[4] = { 0 };
		for (j = 0; j <= nb->degv; j++) {
			REAL b = nv[j] * row[j].w, db = dnv[j] * row[j].w;
			r[0] += b * row[j].x, rt[0] += db * row[j].x;
			r[1] += b * row[j].y, rt[1] += db * row[j].y;
			r[2] += b * row[j].z, rt[2] += db * row[j].z;
			r[3] += b, rt[3] += db;
		}
		for (c = 0; c < 4; c++) {
			a[c] += nu[i] * r[c];
			as[c] += dnu[i] * r[c];
			at[c] += nu[i] * rt[c];
		}
	}
	pt.x = a[0] / a[3];
	pt.y = a[1] / a[3];
	pt.z = a[2] / a[3];
	if (ds)
		scale3(ds, a, as, &pt, l.lu);
	if (dt)
		scale3(dt, a, at, &pt, l.lv);
	if (p)
		*p = pt;
}

/* The point at the located l, for degrees p, q: always inlined, so the
 * common degrees get loops the compiler unrolls (the same operations in
 * the same order as for any degree).  Sums in pairs (trim_pair of
 * vec3.h) (x, y) and (z, w): w's term is b times 1, which is b. */
static inline __attribute__((always_inline)) void
point_at(const nurbs_surface *nb, int p, int q, const struct locus *l,
    point_r3 *o)
{
	REAL nu[MAXD + 1], nv[MAXD + 1];
	trim_pair a01 = { 0.0, 0.0 }, a23 = { 0.0, 0.0 };
	int i, j;
	if (p == q) { /* both bases at once, in pairs */
		trim_basis_pair B[MAXD + 1];
		trim_nurbs_basis2(nb->ku + 1, l->ku, l->u, nb->kv + 1, l->kv,
		    l->v, p, B, NULL);
		for (i = 0; i <= p; i++)
			nu[i] = B[i][0], nv[i] = B[i][1];
	} else {
		trim_nurbs_basis(nb->ku + 1, p, l->ku, l->u, nu, NULL);
		trim_nurbs_basis(nb->kv + 1, q, l->kv, l->v, nv, NULL);
	}
#pragma GCC unroll 8
	for (i = 0; i <= p; i++) {
		const point_r4 *row
		    = nb->cp + (l->ku - p + i) * nb->ncpv + (l->kv - q) + 1;
		trim_pair r01 = { 0.0, 0.0 }, r23 = { 0.0, 0.0 }, n;
#pragma GCC unroll 8
		for (j = 0; j <= q; j++) {
			REAL b = nv[j] * row[j].w;
			trim_pair bb = { b, b }, z1 = { row[j].z, 1.0 };
			r01 += bb * *(const trim_pair *)&row[j].x;
			r23 += bb * z1;
		}
		n = (trim_pair){ nu[i], nu[i] };
		a01 += n * r01;
		a23 += n * r23;
	}
	o->x = a01[0] / a23[1];
	o->y = a01[1] / a23[1];
	o->z = a23[0] / a23[1];
}

/* point_at for the degrees at hand, the common ones unrolled (inlined
 * into its two callers: the locus stays in registers). */
static inline __attribute__((always_inline)) void
point_at_any(const nurbs_surface *nb, const struct locus *l, point_r3 *p)
{
	if (nb->degu == 3 && nb->degv == 3)
		point_at(nb, 3, 3, l, p);
	else if (nb->degu == 2 && nb->degv == 2)
		point_at(nb, 2, 2, l, p);
	else if (nb->degu == 1 && nb->degv == 1)
		point_at(nb, 1, 1, l, p);
	else
		point_at(nb, nb->degu, nb->degv, l, p);
}

void
trim_nurbs_point_hint(
    const nurbs_surface *nb, REAL s, REAL t, int hint[2], point_r3 *p)
{
	struct locus l;
	const REAL *U = nb->ku + 1, *V = nb->kv + 1;
	REAL u0, u1, v0, v1;
	if (!degrees_ok(nb)) {
		set_nan(p);
		return;
	}
	/* locate(), with the hints */
	u0 = U[nb->degu], u1 = U[nb->ncpu];
	v0 = V[nb->degv], v1 = V[nb->ncpv];
	l.lu = u1 - u0;
	l.lv = v1 - v0;
	l.u = u0 + trim_clamp_unit(s) * l.lu;
	l.v = v0 + trim_clamp_unit(t) * l.lv;
	if (l.u > u1)
		l.u = u1;
	if (l.v > v1)
		l.v = v1;
	l.ku = trim_nurbs_span_hint(U, nb->degu, nb->ncpu - 1, l.u, &hint[0]);
	l.kv = trim_nurbs_span_hint(V, nb->degv, nb->ncpv - 1, l.v, &hint[1]);
	point_at_any(nb, &l, p);
}

void
trim_nurbs_point(const nurbs_surface *nb, REAL s, REAL t, point_r3 *p)
{
	struct locus l;
	if (!degrees_ok(nb)) {
		set_nan(p);
		return;
	}
	locate(nb, s, t, &l);
	point_at_any(nb, &l, p);
}

static void
p3_comb(point_r3 *o, const REAL *h, const point_r3 *a, REAL fa,
    const point_r3 *b, REAL fb, const point_r3 *c, REAL fc, const point_r3 *d,
    REAL fd, REAL w)
{
	o->x = (h[0] - fa * a->x - fb * b->x - fc * c->x - fd * d->x) / w;
	o->y = (h[1] - fa * a->y - fb * b->y - fc * c->y - fd * d->y) / w;
	o->z = (h[2] - fa * a->z - fb * b->z - fc * c->z - fd * d->z) / w;
}

/* Derivatives of S = A / w from those of the homogeneous A (h[k][l],
 * xyz and w): A^(k,l) = sum of binomial products of w and S terms. */
static void
quotient2(REAL h[3][3][4], point_r3 d[3][3])
{
	static const point_r3 zero = { 0, 0, 0 };
	REAL w = h[0][0][3];
	point_r3 *S = &d[0][0];
	p3_comb(S, h[0][0], &zero, 0, &zero, 0, &zero, 0, &zero, 0, w);
	p3_comb(&d[1][0], h[1][0], S, h[1][0][3], &zero, 0, &zero, 0, &zero,
	    0, w);
	p3_comb(&d[0][1], h[0][1], S, h[0][1][3], &zero, 0, &zero, 0, &zero,
	    0, w);
	p3_comb(&d[2][0], h[2][0], &d[1][0], 2 * h[1][0][3], S, h[2][0][3],
	    &zero, 0, &zero, 0, w);
	p3_comb(&d[0][2], h[0][2], &d[0][1], 2 * h[0][1][3], S, h[0][2][3],
	    &zero, 0, &zero, 0, w);
	p3_comb(&d[1][1], h[1][1], &d[0][1], h[1][0][3], &d[1][0],
	    h[0][1][3], S, h[1][1][3], &zero, 0, w);
}

void
trim_nurbs_deriv2(const nurbs_surface *nb, REAL s, REAL t, point_r3 d[3][3])
{
	REAL du[3][MAXD + 1], dv[3][MAXD + 1], h[3][3][4];
	struct locus l;
	int i, j, k, m, c;
	if (!degrees_ok(nb)) {
		for (k = 0; k < 3; k++)
			for (m = 0; k + m < 3; m++)
				set_nan(&d[k][m]);
		return;
	}
	locate(nb, s, t, &l);
	basis_ders2(nb->ku + 1, nb->degu, l.ku, l.u, du);
	basis_ders2(nb->kv + 1, nb->degv, l.kv, l.v, dv);
	memset(h, 0, sizeof h);
	for (i = 0; i <= nb->degu; i++)
		for (j = 0; j <= nb->degv; j++) {
			const point_r4 *q = nb->cp
			    + (l.ku - nb->degu + i) * nb->ncpv
			    + (l.kv - nb->degv + j) + 1;
			REAL hw[4]
			    = { q->x * q->w, q->y * q->w, q->z * q->w, q->w };
			for (k = 0; k < 3; k++)
				for (m = 0; k + m < 3; m++)
					for (c = 0; c < 4; c++)
						h[k][m][c] += du[k][i]
						    * dv[m][j] * hw[c];
		}
	quotient2(h, d);
	/* From knot-range parameters to domain parameters. */
	for (k = 0; k < 3; k++)
		for (m = 0; k + m < 3; m++) {
			REAL f = pow(l.lu, k) * pow(l.lv, m);
			d[k][m].x *= f;
			d[k][m].y *= f;
			d[k][m].z *= f;
		}
}

/* =====================================================================
 * Normals
 * =================================================================== */

static void
axpy3(point_r3 *o, REAL a, const point_r3 *x, REAL b, const point_r3 *y)
{
	o->x = a * x->x + b * y->x;
	o->y = a * x->y + b * y->y;
	o->z = a * x->z + b * y->z;
}

static inline __attribute__((always_inline)) int
regular_normal(
    const point_r3 *p, const point_r3 *ds, const point_r3 *dt, point_r3 *n)
{
	const REAL tol2 = DEGENERATE_TOL * DEGENERATE_TOL;
	REAL ls = trim_dot3(ds, ds), lt = trim_dot3(dt, dt), mag, ln, f;
	point_r3 c;
	/* Squared lengths: one square root for the whole test. */
	mag = trim_dot3(p, p) + ls + lt;
	if (!(ls > tol2 * mag) || !(lt > tol2 * mag))
		return 0;
	trim_cross3(ds, dt, &c);
	ln = trim_dot3(&c, &c);
	if (!(ln > tol2 * ls * lt) || !isfinite(ln))
		return 0;
	f = 1.0 / sqrt(ln);
	n->x = c.x * f;
	n->y = c.y * f;
	n->z = c.z * f;
	return 1;
}

int
trim_nurbs_regular_normal(
    const point_r3 *p, const point_r3 *ds, const point_r3 *dt, point_r3 *n)
{
	return regular_normal(p, ds, dt, n);
}

static int
unit_if_large(const point_r3 *c, REAL scale, point_r3 *n)
{
	REAL ln = trim_norm3(c);
	if (!(ln > DEGENERATE_TOL * scale) || !isfinite(ln))
		return 0;
	n->x = c->x / ln;
	n->y = c->y / ln;
	n->z = c->z / ln;
	return 1;
}

/* The limit of the normal approaching (s, t) along the direction (a, b)
 * into the domain: with S_s(h) = S_s + h (a S_ss + b S_st) and likewise
 * S_t, the cross product is S_s x S_t + h T1 + h^2 T2 + ..., so when the
 * first term vanishes (a pole, a collapsed edge) the normal is T1, and
 * T2 when both partials vanish. */
static int
limit_normal(const nurbs_surface *nb, REAL s, REAL t, point_r3 *n)
{
	point_r3 d[3][3], es, et, c1, c2;
	REAL a = 0.5 - s, b = 0.5 - t, len = hypot(a, b), mag;
	if (len == 0.0)
		a = b = 1.0;
	trim_nurbs_deriv2(nb, s, t, d);
	axpy3(&es, a, &d[2][0], b, &d[1][1]);
	axpy3(&et, a, &d[1][1], b, &d[0][2]);
	mag = trim_norm3(&d[1][0]) + trim_norm3(&d[0][1]) + trim_norm3(&es) +
	      trim_norm3(&et);
	mag *= mag;
	trim_cross3(&d[1][0], &et, &c1);
	trim_cross3(&es, &d[0][1], &c2);
	c1.x += c2.x, c1.y += c2.y, c1.z += c2.z;
	if (unit_if_large(&c1, mag, n))
		return 1;
	trim_cross3(&es, &et, &c2);
	return unit_if_large(&c2, mag, n);
}

/* Last resort: the normal of a point a little way towards the centre. */
static int
nearby_normal(const nurbs_surface *nb, REAL s, REAL t, point_r3 *n)
{
	static const REAL step[] = { 1e-7, 1e-5, 1e-3, 1e-2, 1e-1 };
	size_t i;
	s = trim_clamp_unit(s);
	t = trim_clamp_unit(t);
	for (i = 0; i < sizeof step / sizeof step[0]; i++) {
		REAL s1 = s + step[i] * (0.5 - s), t1 = t + step[i] * (0.5 - t);
		point_r3 p, ds, dt;
		trim_nurbs_deriv1(nb, s1, t1, &p, &ds, &dt);
		if (trim_nurbs_regular_normal(&p, &ds, &dt, n))
			return 1;
	}
	return 0;
}

static void
fallback_normal(const nurbs_surface *nb, REAL s, REAL t, point_r3 *n)
{
	if (limit_normal(nb, s, t, n) || nearby_normal(nb, s, t, n))
		return;
	n->x = 0.0;
	n->y = 0.0;
	n->z = 1.0;
}

void
trim_nurbs_normal(const nurbs_surface *nb, REAL s, REAL t, point_r3 *n)
{
	point_r3 p, ds, dt;
	if (!degrees_ok(nb)) {
		set_nan(n);
		return;
	}
	trim_nurbs_deriv1(nb, s, t, &p, &ds, &dt);
	if (!trim_nurbs_regular_normal(&p, &ds, &dt, n))
		fallback_normal(nb, s, t, n);
}

/* =====================================================================
 * Trimming curves
 * =================================================================== */

/* The homogeneous point a (x w, y w, w) of curve c at knot-range u in
 * span k for degree p, and its derivative ad when ad != NULL (inlined:
 * constant degrees unroll, and a point alone skips the derivative's
 * sums). */
static inline __attribute__((always_inline)) void
curve_sum(const nurbs_curve *c, int p, int k, REAL u, REAL a[3], REAL *ad)
{
	REAL n[MAXD + 1], dn[MAXD + 1];
	const point_r3 *q = &c->cp[k - p + 1];
	int i;
	trim_nurbs_basis(c->knot + 1, p, k, u, n, ad ? dn : NULL);
	a[0] = a[1] = a[2] = 0.0;
	if (ad)
		ad[0] = ad[1] = ad[2] = 0.0;
#pragma GCC unroll 8
	for (i = 0; i <= p; i++) {
		REAL h0 = q[i].x * q[i].z, h1 = q[i].y * q[i].z, h2 = q[i].z;
		a[0] += n[i] * h0, a[1] += n[i] * h1, a[2] += n[i] * h2;
		if (ad) {
			ad[0] += dn[i] * h0, ad[1] += dn[i] * h1;
			ad[2] += dn[i] * h2;
		}
	}
}

void
trim_curve_point(const nurbs_curve *c, REAL x, point_r2 *p, point_r2 *dp)
{
	int hint = -1;
	trim_curve_point_hint(c, x, &hint, p, dp);
}

void
trim_curve_point_hint(const nurbs_curve *c, REAL x, int *hint, point_r2 *p,
    point_r2 *dp)
{
	REAL a[3], ad[3], *pd = dp ? ad : NULL;
	const REAL *U;
	REAL u0, u1, u, px, py;
	int k;
	if (!c || c->deg < 1 || c->deg > MAXD) {
		if (p)
			p->x = p->y = NAN;
		if (dp)
			dp->x = dp->y = NAN;
		return;
	}
	U = c->knot + 1;
	u0 = U[c->deg];
	u1 = U[c->ncp];
	u = u0 + trim_clamp_unit(x) * (u1 - u0);
	if (u > u1)
		u = u1;
	k = trim_nurbs_span_hint(U, c->deg, c->ncp - 1, u, hint);
	if (c->deg == 2 && !dp)
		curve_sum(c, 2, k, u, a, NULL);
	else if (c->deg == 3 && !dp)
		curve_sum(c, 3, k, u, a, NULL);
	else
		curve_sum(c, c->deg, k, u, a, pd);
	px = a[0] / a[2];
	py = a[1] / a[2];
	if (p) {
		p->x = px;
		p->y = py;
	}
	if (dp) {
		dp->x = (ad[0] - ad[2] * px) / a[2] * (u1 - u0);
		dp->y = (ad[1] - ad[2] * py) / a[2] * (u1 - u0);
	}
}

/* ---------------------------------------------------------------------
 * Prepared trimming curves
 * ------------------------------------------------------------------- */

#define CPD TRIM_CURVE_PREP_DEGREE

/* The basis functions of span k of U (degree p) as polynomials N[r] in
 * t, u = U[k] + (U[k+1] - U[k]) t: the Cox-de Boor triangle of
 * trim_nurbs_basis() run on polynomials, left[j] = u - U[k+1-j] and
 * right[j] = U[k+j] - u being linear in t (B + h t and A - h t below).
 * At step j the N[r] have degree j - 1. */
static void
span_basis_poly(const REAL *U, int p, int k, REAL N[CPD + 1][CPD + 1])
{
	REAL h = U[k + 1] - U[k];
	int j, r, i;
	memset(N, 0, sizeof(REAL) * (CPD + 1) * (CPD + 1));
	N[0][0] = 1.0;
	for (j = 1; j <= p; j++) {
		REAL saved[CPD + 1] = { 0.0 };
		for (r = 0; r < j; r++) {
			REAL id = 1.0 / (U[k + r + 1] - U[k + 1 - j + r]);
			REAL A = U[k + r + 1] - U[k], B = U[k] - U[k + 1 - j + r];
			REAL prev = 0.0; /* temp's coefficient i - 1 */
			for (i = 0; i <= j; i++) {
				REAL t = N[r][i] * id; /* N[r][j] is 0 */
				/* N[r] = saved + right temp, saved = left temp */
				N[r][i] = saved[i] + A * t - h * prev;
				saved[i] = B * t + h * prev;
				prev = t;
			}
		}
		memcpy(N[j], saved, sizeof saved);
	}
}

/* Whether c can be prepared: degree 1 to CPD, consistent counts, and
 * knots as check_knots wants them (finite, non-decreasing, a range that
 * is not empty), tested without setting an error. */
static int
preparable(const nurbs_curve *c)
{
	if (c->deg < 1 || c->deg > CPD || c->ncp <= c->deg ||
	    c->nk != c->ncp + c->deg + 1 || !c->cp || !c->knot)
		return 0;
	return !bad_knot(c->knot, c->nk) &&
	       c->knot[c->deg + 1] < c->knot[c->ncp + 1];
}

/* Room for n spans of degree p in pc's block; -1 when out of memory. */
static int
curve_room(struct trim_curve_prepared *pc, int n, int p)
{
	size_t per = 2 + 3 * (size_t)(p + 1), need = (size_t)n * per + 1;
	REAL *b;
	if (!pc->block) {
		pc->block = pc->small;
		pc->cap = (int)(sizeof pc->small / sizeof *pc->small);
	}
	if (need <= (size_t)pc->cap)
		return 0;
	b = realloc(pc->block == pc->small ? NULL : pc->block,
	            need * sizeof *b);
	if (!b)
		return -1;
	pc->block = b;
	pc->cap = (int)need;
	return 0;
}

/* Span k's polynomials into co[3][p + 1]. */
static void
span_coefficients(const nurbs_curve *c, int k, REAL *co)
{
	REAL N[CPD + 1][CPD + 1];
	const point_r3 *q = &c->cp[k - c->deg + 1];
	int p = c->deg, r, i;
	span_basis_poly(c->knot + 1, p, k, N);
	memset(co, 0, 3 * (size_t)(p + 1) * sizeof *co);
	for (r = 0; r <= p; r++) {
		REAL h[3] = { q[r].x * q[r].z, q[r].y * q[r].z, q[r].z };
		int d;
		for (d = 0; d < 3; d++)
			for (i = 0; i <= p; i++)
				co[d * (p + 1) + i] += N[r][i] * h[d];
	}
}

void
trim_curve_prepare(struct trim_curve_prepared *pc, const nurbs_curve *c)
{
	const REAL *U;
	REAL u0, w;
	int k, n = 0, p;
	pc->c = c;
	pc->deg = 0;
	pc->last = -1;
	if (!c || !preparable(c))
		return;
	U = c->knot + 1;
	p = c->deg;
	for (k = p; k < c->ncp; k++)
		n += U[k] < U[k + 1];
	if (curve_room(pc, n, p))
		return;
	pc->xs = pc->block;
	pc->ih = pc->xs + n + 1;
	pc->coef = pc->ih + n;
	u0 = U[p];
	w = U[c->ncp] - u0;
	for (k = p, n = 0; k < c->ncp; k++) {
		if (!(U[k] < U[k + 1]))
			continue;
		/* the same mapping as trim_curve_point's, inverted */
		pc->xs[n] = (U[k] - u0) / w;
		pc->ih[n] = w / (U[k + 1] - U[k]);
		span_coefficients(c, k, pc->coef + 3 * (size_t)(p + 1) * n);
		n++;
	}
	pc->xs[0] = 0.0;
	pc->xs[n] = 1.0;
	pc->nspan = n;
	pc->deg = p;
	pc->last = 0;
}

/* The span of x (in [0, 1]): the last one first, else the last span
 * starting at or below x. */
static int
prepared_curve_span(struct trim_curve_prepared *pc, REAL x)
{
	int lo = pc->last;
	const REAL *xs = pc->xs;
	if (xs[lo] <= x && (x < xs[lo + 1] || lo == pc->nspan - 1))
		return lo;
	return pc->last = trim_index_below(xs, pc->nspan, x);
}

/* Horner on co[0..p] at t (inlined so that constant degrees unroll). */
static inline __attribute__((always_inline)) REAL
horner(const REAL *co, int p, REAL t)
{
	REAL v = co[p];
	int i;
#pragma GCC unroll 4
	for (i = p - 1; i >= 0; i--)
		v = v * t + co[i];
	return v;
}

static inline __attribute__((always_inline)) void
prepared_curve_sum(const REAL *co, int p, REAL t, point_r2 *o)
{
	REAL X = horner(co, p, t), Y = horner(co + p + 1, p, t);
	REAL W = horner(co + 2 * (p + 1), p, t);
	o->x = X / W;
	o->y = Y / W;
}

void
trim_curve_prepared_point(struct trim_curve_prepared *pc, REAL x,
                          point_r2 *p)
{
	const REAL *co;
	REAL t;
	int k;
	if (!pc->deg) {
		trim_curve_point_hint(pc->c, x, &pc->last, p, NULL);
		return;
	}
	x = trim_clamp_unit(x);
	k = prepared_curve_span(pc, x);
	t = (x - pc->xs[k]) * pc->ih[k];
	co = pc->coef + 3 * (size_t)(pc->deg + 1) * k;
	if (pc->deg == 2)
		prepared_curve_sum(co, 2, t, p);
	else if (pc->deg == 3)
		prepared_curve_sum(co, 3, t, p);
	else
		prepared_curve_sum(co, 1, t, p);
}

void
trim_curve_prepared_free(struct trim_curve_prepared *pc)
{
	if (pc->block != pc->small)
		free(pc->block);
	pc->block = NULL;
	pc->cap = 0;
	pc->deg = 0;
}

/* =====================================================================
 * Prepared evaluator
 * =================================================================== */

/* REALs per column cache entry for degree p: s, span, N, dN. */
static int
col_stride(int p)
{
	return 2 * (p + 1) + 2;
}

static int
col_served(int p)
{
	return p >= TRIM_NURBS_COL_MIN_DEGREE && p <= TRIM_NURBS_COL_DEGREE;
}

/* The column cache for degree p in u (none unless col_served(p))
 * in place at col, every slot empty.  Returns the REALs it took. */
static size_t
col_place(struct trim_nurbs_prepared *pr, int p, REAL *col)
{
	size_t e = (size_t)col_stride(p);
	int i;
	if (!col_served(p))
		return 0;
	pr->col = col;
	for (i = 0; i < TRIM_NURBS_COL_ENTRIES; i++)
		pr->col[(size_t)i * e] = NAN; /* the bits of no s */
	return TRIM_NURBS_COL_ENTRIES * e;
}

static int
prepare_oom(struct trim_nurbs_prepared *pr, const nurbs_surface *nb)
{
	trim_nurbs_prepared_free(pr);
	return trim_error_set(_TRIM_ERR_GENERIC,
	    "out of memory preparing a %dx%d surface", nb->ncpu, nb->ncpv);
}

/* REALs of the prepared evaluator's block for nb: knots, homogeneous
 * points, row cache, column cache, reciprocal tables, and the row
 * generations (unsigned, rounded up to REALs) last. */
static size_t
prepare_size(const nurbs_surface *nb)
{
	size_t ncp = (size_t)nb->ncpu * (size_t)nb->ncpv;
	size_t gen = ((size_t)nb->ncpu * sizeof(unsigned) + sizeof(REAL) - 1) /
	             sizeof(REAL);
	size_t col = col_served(nb->degu)
	                 ? TRIM_NURBS_COL_ENTRIES * (size_t)col_stride(nb->degu)
	                 : 0;
	return (size_t)nb->nku + (size_t)nb->nkv + 4 * ncp +
	       8 * (size_t)nb->ncpu + col + inv_size(nb->degu, nb->ncpu - 1) +
	       inv_size(nb->degv, nb->ncpv - 1) + gen;
}

/* One allocation for all of it: a prepared evaluator serves one mesh,
 * often a small one, where a few allocations cost as much as mapping
 * it. */
int
trim_nurbs_prepare(struct trim_nurbs_prepared *pr, const nurbs_surface *nb)
{
	size_t ncp;
	REAL *b;
	int i, st;
	memset(pr, 0, sizeof *pr);
	pr->row_span = -1;
	pr->cols_span = -1;
	if ((st = trim_nurbs_check(nb)) != 0)
		return st;
	ncp = (size_t)nb->ncpu * (size_t)nb->ncpv;
	if (!(b = pr->block = malloc(prepare_size(nb) * sizeof *b)))
		return prepare_oom(pr, nb);
	pr->nurbs = nb;
	pr->p = nb->degu;
	pr->q = nb->degv;
	pr->ncpu = nb->ncpu;
	pr->ncpv = nb->ncpv;
	pr->ku = b, b += nb->nku;
	pr->kv = b, b += nb->nkv;
	pr->hw = b, b += 4 * ncp;
	pr->rowq = b, b += 8 * (size_t)nb->ncpu;
	b += col_place(pr, pr->p, b);
	/* Knots in domain units, so derivatives come out per unit of s. */
	for (i = 0; i < nb->nku; i++)
		pr->ku[i] = (nb->ku[i + 1] - nb->ku[pr->p + 1])
		    / (nb->ku[nb->ncpu + 1] - nb->ku[pr->p + 1]);
	for (i = 0; i < nb->nkv; i++)
		pr->kv[i] = (nb->kv[i + 1] - nb->kv[pr->q + 1])
		    / (nb->kv[nb->ncpv + 1] - nb->kv[pr->q + 1]);
	pr->uinv = b, b += inv_size(pr->p, pr->ncpu - 1);
	pr->vinv = b, b += inv_size(pr->q, pr->ncpv - 1);
	inv_fill(pr->ku, pr->p, pr->ncpu - 1, pr->uinv);
	inv_fill(pr->kv, pr->q, pr->ncpv - 1, pr->vinv);
	pr->rowgen = (unsigned *)(void *)b;
	memset(pr->rowgen, 0, (size_t)nb->ncpu * sizeof *pr->rowgen);
	pr->last_span = pr->p;
	for (i = 0; i < (int)ncp; i++) {
		const point_r4 *c = &nb->cp[i + 1];
		pr->hw[4 * i + 0] = c->x * c->w;
		pr->hw[4 * i + 1] = c->y * c->w;
		pr->hw[4 * i + 2] = c->z * c->w;
		pr->hw[4 * i + 3] = c->w;
	}
	return 0;
}

void
trim_nurbs_prepared_free(struct trim_nurbs_prepared *pr)
{
	if (!pr)
		return;
	free(pr->block);
	memset(pr, 0, sizeof *pr);
	pr->row_span = -1;
}

static void
set_row(struct trim_nurbs_prepared *pr, REAL t)
{
	int k = pr->row_span;
	pr->row_t = t;
	/* Rows come in order: the last span usually holds t. */
	if (!(k >= 0 && t < pr->kv[pr->ncpv] && pr->kv[k] <= t
	        && t < pr->kv[k + 1]))
		k = trim_nurbs_span0(pr->kv, pr->q, pr->ncpv - 1, t);
	pr->row_span = k;
	if (pr->q == 3)
		basis_inv(pr->kv, 3, k, t, pr->vinv + (size_t)k * 6, pr->nv,
		    pr->dnv);
	else
		basis_inv(pr->kv, pr->q, k, t,
		    pr->vinv + (size_t)k * (size_t)(pr->q * (pr->q + 1) / 2),
		    pr->nv, pr->dnv);
	if (++pr->gen == 0) { /* wrapped: forget every column */
		memset(pr->rowgen, 0, (size_t)pr->ncpu * sizeof *pr->rowgen);
		pr->gen = 1;
		pr->cols_span = -1;
	}
}

/* Contract column i of the control net along v at the row.  The sums
 * live in locals: stores through o could alias pr->nv, which would keep
 * the compiler reloading it. */
static inline __attribute__((always_inline)) const REAL *
row_column(struct trim_nurbs_prepared *pr, int q, int i)
{
	REAL *o = pr->rowq + 8 * i;
	REAL x = 0.0, y = 0.0, z = 0.0, w = 0.0;
	REAL dx = 0.0, dy = 0.0, dz = 0.0, dw = 0.0;
	const REAL *h, *nv = pr->nv, *dnv = pr->dnv;
	int j;
	if (pr->rowgen[i] == pr->gen)
		return o;
	h = pr->hw
	    + 4
	        * ((size_t)i * (size_t)pr->ncpv
	            + (size_t)(pr->row_span - q));
#pragma GCC unroll 8
	for (j = 0; j <= q; j++, h += 4) {
		REAL n = nv[j], d = dnv[j];
		x += n * h[0], y += n * h[1], z += n * h[2], w += n * h[3];
		dx += d * h[0], dy += d * h[1], dz += d * h[2], dw += d * h[3];
	}
	o[0] = x, o[1] = y, o[2] = z, o[3] = w;
	o[4] = dx, o[5] = dy, o[6] = dz, o[7] = dw;
	pr->rowgen[i] = pr->gen;
	return o;
}

/* The column cache entry of s: its slot's, which holds s or is to be
 * filled for it. */
static inline REAL *
col_entry(const struct trim_nurbs_prepared *pr, REAL s)
{
	unsigned long long bits;
	unsigned slot;
	memcpy(&bits, &s, sizeof bits);
	slot = (unsigned)((bits * 0x9E3779B97F4A7C15ull) >> 56);
	return pr->col + (size_t)slot * (size_t)col_stride(pr->p);
}

/* The span of s (in [0, 1]), from the last one when it holds s. */
static inline int
prepared_span(struct trim_nurbs_prepared *pr, REAL s)
{
	const REAL *U = pr->ku;
	int k = pr->last_span;
	/* Points come in rows: the span of the last s usually holds s. */
	if (!(U[k] <= s && s < U[k + 1]))
		pr->last_span = k = trim_nurbs_span0(U, pr->p, pr->ncpu - 1, s);
	return k;
}

/* The u basis nu, dnu at s and its span *k: from the column cache when
 * it has s (the same values: they were computed the same way), else
 * computed, and cached.  Returns where N and dN are. */
static inline __attribute__((always_inline)) const REAL *
prepared_ubasis(struct trim_nurbs_prepared *pr, int p, REAL s, int *k,
    REAL *buf)
{
	REAL *e = pr->col ? col_entry(pr, s) : NULL, *o = buf;
	/* bits, not values: 0 and -0 may give bases that differ in the
	 * signs of zeros */
	if (e && memcmp(e, &s, sizeof s) == 0) {
		*k = (int)e[1];
		return e + 2;
	}
	*k = prepared_span(pr, s);
	if (e) {
		e[0] = s;
		e[1] = (REAL)*k;
		o = e + 2;
	}
	basis_inv(pr->ku, p, *k, s,
	    pr->uinv + (size_t)*k * (size_t)(p * (p + 1) / 2), o, o + p + 1);
	return o;
}

/* The homogeneous point and its partials at s, for degrees p, q
 * (inlined, so that constant degrees unroll), in pairs: a[0] = (x, y),
 * a[1] = (z, w) of the point, as and at of its partials (each lane the
 * operations of a scalar sum, in the same order). */
static inline __attribute__((always_inline)) void
prepared_sum(struct trim_nurbs_prepared *pr, int p, int q, REAL s,
    trim_pair a[2], trim_pair as[2], trim_pair at[2])
{
	REAL buf[2 * (MAXD + 1)];
	const trim_pair zero = { 0.0, 0.0 };
	int i, k;
	const REAL *nu = prepared_ubasis(pr, p, s, &k, buf), *dnu = nu + p + 1;
	a[0] = a[1] = as[0] = as[1] = at[0] = at[1] = zero;
	if (k != pr->cols_span || pr->cols_gen != pr->gen) {
		for (i = 0; i <= p; i++)
			row_column(pr, q, k - p + i);
		pr->cols_span = k;
		pr->cols_gen = pr->gen;
	}
#pragma GCC unroll 8
	for (i = 0; i <= p; i++) {
		const REAL *o = pr->rowq + 8 * (k - p + i);
		trim_pair n = { nu[i], nu[i] }, d = { dnu[i], dnu[i] };
		trim_pair o0 = *(const trim_pair *)o;
		trim_pair o1 = *(const trim_pair *)(o + 2);
		a[0] += n * o0, a[1] += n * o1;
		as[0] += d * o0, as[1] += d * o1;
		at[0] += n * *(const trim_pair *)(o + 4);
		at[1] += n * *(const trim_pair *)(o + 6);
	}
}

/* Point and partials at (s, t) (inlined into the two entry points). */
static inline __attribute__((always_inline)) void
prepared_eval(struct trim_nurbs_prepared *pr, REAL s, REAL t, point_r3 *p,
    point_r3 *ds, point_r3 *dt)
{
	trim_pair a[2], as[2], at[2];
	REAL iw;
	point_r3 pt;
	s = trim_clamp_unit(s);
	t = trim_clamp_unit(t);
	if (pr->row_span < 0 || t != pr->row_t)
		set_row(pr, t);
	if (pr->p == 3 && pr->q == 3)
		prepared_sum(pr, 3, 3, s, a, as, at);
	else if (pr->p == 1 && pr->q == 1)
		prepared_sum(pr, 1, 1, s, a, as, at);
	else
		prepared_sum(pr, pr->p, pr->q, s, a, as, at);
	iw = 1.0 / a[1][1];
	{ /* (x, y) in pairs, z alone: the same operations */
		trim_pair iw2 = { iw, iw }, xy = a[0] * iw2;
		pt.x = xy[0];
		pt.y = xy[1];
		pt.z = a[1][0] * iw;
		if (ds) {
			trim_pair w = { as[1][1], as[1][1] };
			trim_pair d = (as[0] - w * xy) * iw2;
			ds->x = d[0];
			ds->y = d[1];
			ds->z = (as[1][0] - as[1][1] * pt.z) * iw;
		}
		if (dt) {
			trim_pair w = { at[1][1], at[1][1] };
			trim_pair d = (at[0] - w * xy) * iw2;
			dt->x = d[0];
			dt->y = d[1];
			dt->z = (at[1][0] - at[1][1] * pt.z) * iw;
		}
	}
	if (p)
		*p = pt;
}

void
trim_nurbs_prepared_eval(struct trim_nurbs_prepared *pr, REAL s, REAL t,
    point_r3 *p, point_r3 *ds, point_r3 *dt)
{
	prepared_eval(pr, s, t, p, ds, dt);
}

void
trim_nurbs_prepared_normal(
    struct trim_nurbs_prepared *pr, REAL s, REAL t, point_r3 *p, point_r3 *n)
{
	point_r3 pt, ds, dt;
	prepared_eval(pr, s, t, &pt, &ds, &dt);
	if (!regular_normal(&pt, &ds, &dt, n))
		fallback_normal(pr->nurbs, s, t, n);
	if (p)
		*p = pt;
}

void
trim_nurbs_prepared_row(struct trim_nurbs_prepared *pr, const point_r2 *dom,
    const int *idx, int m, point_r3 *p, point_r3 *n)
{
	int k;
	/* prepared_eval inlined, one call a row: the row is set by the
	 * first point (the others have the same t) */
	for (k = 0; k < m; k++) {
		const point_r2 *d = &dom[idx[k]];
		point_r3 ds, dt;
		if (!n) {
			prepared_eval(pr, d->x, d->y, &p[idx[k]], NULL, NULL);
			continue;
		}
		prepared_eval(pr, d->x, d->y, &p[idx[k]], &ds, &dt);
		if (!regular_normal(&p[idx[k]], &ds, &dt, &n[idx[k]]))
			fallback_normal(pr->nurbs, d->x, d->y, &n[idx[k]]);
	}
}

/* =====================================================================
 * Public extensions (trim-eval.h)
 * =================================================================== */

void
Trim_nurbs_eval(const nurbs_surface *nurbs, REAL s, REAL t, point_r3 *p,
    point_r3 *ds, point_r3 *dt)
{
	trim_nurbs_deriv1(nurbs, s, t, p, ds, dt);
}

void
Trim_nurbs_normal(const nurbs_surface *nurbs, REAL s, REAL t, point_r3 *n)
{
	trim_nurbs_normal(nurbs, s, t, n);
}

void
Trim_curve_eval(const nurbs_curve *c, REAL x, point_r2 *p, point_r2 *dp)
{
	trim_curve_point(c, x, p, dp);
}
