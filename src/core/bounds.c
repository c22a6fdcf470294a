/* bounds.c - rational Bezier pieces of a NURBS surface and certified
 * bounds of their second derivatives (see bounds.h for the maths).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Bezier control points come from blossoms: the piece of a degree p
 * B-spline over the span [a, b] has control points f(a^(p-m), b^m),
 * m = 0..p, where f is the blossom, evaluated by de Boor's algorithm with
 * one argument per level.  A sub-patch of a Bezier patch is again given
 * by blossoms, with de Casteljau's algorithm.  Both work on homogeneous
 * (weight-premultiplied) points, so rational pieces come out exactly.
 */
#include "config.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>

#include "core/bounds.h"
#include "core/error.h"
#include "core/nurbs-eval.h"
#include "core/trim-sample.h"

#define MAXD TRIM_NURBS_MAX_DEGREE
/* Scratch space for patches (too large for the stack at high degree),
 * sized for one surface's degrees. */
struct work {
	REAL *span; /* the Bezier patch of the current span */
	REAL *tmp; /* half-converted patch */
	REAL *sub; /* a sub-patch */
};

static void
work_free(struct work *w)
{
	if (w)
		free(w->span);
	free(w);
}

static struct work *
work_new(const nurbs_surface *nb)
{
	size_t n = (size_t)(nb->degu + 1) * (size_t)(nb->degv + 1) * 4;
	struct work *w = malloc(sizeof *w);
	if (!w)
		return NULL;
	w->span = malloc(3 * n * sizeof *w->span);
	if (!w->span) {
		free(w);
		return NULL;
	}
	w->tmp = w->span + n;
	w->sub = w->tmp + n;
	return w;
}

/* =====================================================================
 * Blossoms
 * =================================================================== */

/* One level (1 .. p) of the triangle that evaluates a blossom of a
 * degree-p curve at argument x, on control points d[0..p] (4 reals
 * each, overwritten): of the B-spline curve piece on span k (0-based
 * knots U; rows lev..p stay valid), or of a Bezier curve (U NULL; rows
 * 0..p-lev). */
static void
blossom_level(const REAL *U, int p, int k, REAL *d, int lev, REAL x)
{
	int r, c;
	if (U) {
		for (r = p; r >= lev; r--) {
			int i = k - p + r;
			REAL a = (x - U[i]) / (U[i + p + 1 - lev] - U[i]);
			for (c = 0; c < 4; c++)
				d[4 * r + c] = (1.0 - a) * d[4 * (r - 1) + c]
				    + a * d[4 * r + c];
		}
	} else {
		for (r = 0; r <= p - lev; r++)
			for (c = 0; c < 4; c++)
				d[4 * r + c] = (1.0 - x) * d[4 * r + c]
				    + x * d[4 * (r + 1) + c];
	}
}

/* Convert along one direction: `lines` curves of degree p whose control
 * point r of line j is in[(r * rs + j * ls) * 4], written the same way
 * to out.  bspline: knots U and span k, else Bezier sub-range [a, b].
 * Point m is the blossom at a^(p-m) b^m: the levels at a are shared by
 * every m below, so the triangle is run once at a, branching off at
 * each level to finish at b (O(p^3) a line, where a triangle per point
 * took O(p^4); the arithmetic of each point is the same). */
static void
convert(int p, int lines, const REAL *in, REAL *out, int rs, int ls,
    const REAL *U, int k, REAL a, REAL b)
{
	REAL d[(MAXD + 1) * 4], e[(MAXD + 1) * 4];
	size_t row = 4 * sizeof *d;
	int j, r, L, lev;
	for (j = 0; j < lines; j++) {
		for (r = 0; r <= p; r++)
			memcpy(d + 4 * r, in + 4 * (r * rs + j * ls), row);
		for (L = 0; L <= p; L++) { /* d: L levels done at a */
			int m = p - L;
			memcpy(e, d, (size_t)(p + 1) * row);
			for (lev = L + 1; lev <= p; lev++)
				blossom_level(U, p, k, e, lev, b);
			memcpy(out + 4 * (m * rs + j * ls), U ? e + 4 * p : e,
			    row);
			if (L < p)
				blossom_level(U, p, k, d, L + 1, a);
		}
	}
}

/* The rational Bezier patch of span (ku, kv) (0-based span indices),
 * homogeneous, point (i, j) at out[(i * (q + 1) + j) * 4]. */
static void
span_patch(const nurbs_surface *nb, int ku, int kv, REAL *out, REAL *tmp)
{
	const REAL *U = nb->ku + 1, *V = nb->kv + 1;
	int p = nb->degu, q = nb->degv, i, j;
	/* Gather the homogeneous control points of the span into out. */
	for (i = 0; i <= p; i++)
		for (j = 0; j <= q; j++) {
			const point_r4 *c = &nb->cp[(ku - p + i) * nb->ncpv
			    + (kv - q + j) + 1];
			REAL *o = out + 4 * (i * (q + 1) + j);
			o[0] = c->x * c->w;
			o[1] = c->y * c->w;
			o[2] = c->z * c->w;
			o[3] = c->w;
		}
	convert(p, q + 1, out, tmp, q + 1, 1, U, ku, U[ku], U[ku + 1]);
	convert(q, p + 1, tmp, out, 1, q + 1, V, kv, V[kv], V[kv + 1]);
}

/* Sub-patch over local [a0,a1] x [b0,b1] of a Bezier patch. */
static void
sub_patch(int p, int q, const REAL *in, REAL a0, REAL a1, REAL b0, REAL b1,
    REAL *out, REAL *tmp)
{
	convert(p, q + 1, in, tmp, q + 1, 1, NULL, 0, a0, a1);
	convert(q, p + 1, tmp, out, 1, q + 1, NULL, 0, b0, b1);
}

/* =====================================================================
 * The bound of one patch
 * =================================================================== */

struct diffs {
	REAL a1, a2, w1, w2; /* max first/second differences, A and w */
};

static REAL
len3(REAL x, REAL y, REAL z)
{
	return sqrt(x * x + y * y + z * z);
}

/* Differences along a direction with point stride st, over n steps. */
static void
diffs_along(const REAL *A, int p, int q, int dir, struct diffs *d)
{
	int n = dir ? q : p, lines = dir ? p + 1 : q + 1;
	int st = dir ? 1 : q + 1, ls = dir ? q + 1 : 1, j, r;
	memset(d, 0, sizeof *d);
	for (j = 0; j < lines; j++)
		for (r = 0; r < n; r++) {
			const REAL *x0 = A + 4 * (j * ls + r * st);
			const REAL *x1 = x0 + 4 * st, *x2 = x1 + 4 * st;
			d->a1 = fmax(d->a1,
			    len3(x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]));
			d->w1 = fmax(d->w1, fabs(x1[3] - x0[3]));
			if (r + 1 >= n)
				continue;
			d->a2 = fmax(d->a2,
			    len3(x2[0] - 2 * x1[0] + x0[0],
			        x2[1] - 2 * x1[1] + x0[1],
			        x2[2] - 2 * x1[2] + x0[2]));
			d->w2 = fmax(d->w2, fabs(x2[3] - 2 * x1[3] + x0[3]));
		}
}

/* Max mixed differences of A (xyz) and w. */
static void
diffs_mixed(const REAL *A, int p, int q, REAL *a, REAL *w)
{
	int i, j, c;
	*a = *w = 0.0;
	for (i = 0; i < p; i++)
		for (j = 0; j < q; j++) {
			const REAL *x00 = A + 4 * (i * (q + 1) + j);
			const REAL *x01 = x00 + 4, *x10 = x00 + 4 * (q + 1);
			const REAL *x11 = x10 + 4;
			REAL m[4];
			for (c = 0; c < 4; c++)
				m[c] = x11[c] - x10[c] - x01[c] + x00[c];
			*a = fmax(*a, len3(m[0], m[1], m[2]));
			*w = fmax(*w, fabs(m[3]));
		}
}

/* Translate the homogeneous patch h to A = w (P - c) in place, c the
 * centre of the box of the Euclidean points; returns R and the least
 * weight. */
static void
centre_patch(REAL *h, int n, REAL *radius, REAL *wmin)
{
	REAL lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL };
	REAL hi[3] = { -HUGE_VAL, -HUGE_VAL, -HUGE_VAL }, c[3], r = 0.0;
	int i, k;
	*wmin = HUGE_VAL;
	for (i = 0; i < n; i++)
		for (k = 0; k < 3; k++) {
			REAL x = h[4 * i + k] / h[4 * i + 3];
			lo[k] = fmin(lo[k], x);
			hi[k] = fmax(hi[k], x);
		}
	for (k = 0; k < 3; k++)
		c[k] = 0.5 * (lo[k] + hi[k]);
	for (i = 0; i < n; i++) {
		REAL *x = h + 4 * i;
		r = fmax(r,
		    len3(x[0] / x[3] - c[0], x[1] / x[3] - c[1],
		        x[2] / x[3] - c[2]));
		*wmin = fmin(*wmin, x[3]);
		for (k = 0; k < 3; k++)
			x[k] -= c[k] * x[3];
	}
	*radius = r;
}

/* Bounds of S_ss, S_st, S_tt over a Bezier patch (h, destroyed) that
 * covers lu x lv of the domain, by the quotient-rule inequalities. */
static void
simple_bound(int p, int q, REAL *h, REAL lu, REAL lv, trim_bound2 *b)
{
	struct diffs du, dv;
	REAL R, wmin, am, wm, au, wu, auu, wuu, av, wv, avv, wvv, su, sv;
	/* Rounding in the extraction is far below any useful SRT; this
	 * margin only keeps the bound from being undercut by it. */
	const REAL safety = 1.0 + 1e-9;
	centre_patch(h, (p + 1) * (q + 1), &R, &wmin);
	diffs_along(h, p, q, 0, &du);
	diffs_along(h, p, q, 1, &dv);
	diffs_mixed(h, p, q, &am, &wm);
	au = p / lu * du.a1, wu = p / lu * du.w1;
	av = q / lv * dv.a1, wv = q / lv * dv.w1;
	auu = p * (p - 1) / (lu * lu) * du.a2;
	wuu = p * (p - 1) / (lu * lu) * du.w2;
	avv = q * (q - 1) / (lv * lv) * dv.a2;
	wvv = q * (q - 1) / (lv * lv) * dv.w2;
	su = (au + wu * R) / wmin;
	sv = (av + wv * R) / wmin;
	b->muu = safety * (auu + 2.0 * wu * su + wuu * R) / wmin;
	b->mvv = safety * (avv + 2.0 * wv * sv + wvv * R) / wmin;
	b->muv = safety
	    * (p * q / (lu * lv) * am + wu * sv + wv * su
	        + p * q / (lu * lv) * wm * R)
	    / wmin;
}

/* =====================================================================
 * Rational patches: exact numerators in Bernstein form
 *
 * The quotient-rule inequalities lose the cancellation between the
 * terms of S_uu = (A_uu - 2 w_u S_u - w_uu S) / w.  Written over the
 * common denominator, S_uu = N_uu / w^3 with the polynomial
 *   N_uu = w^2 A_uu - w w_uu A - 2 w w_u A_u + 2 w_u^2 A,
 *   N_uv = w^2 A_uv - w w_v A_u - w w_u A_v - w w_uv A + 2 w_u w_v A,
 * whose Bernstein coefficients bound it (convex hull), while the
 * coefficients of w^3 bound the denominator from below.  Under
 * subdivision both converge to the true values, so the bound converges
 * to max |S_uu| itself.
 * =================================================================== */

/* A scalar tensor Bernstein polynomial of degree (m, n); m < 0 is the
 * zero polynomial. */
struct bpoly {
	int m, n;
	REAL *c; /* [(i * (n + 1) + j)], NULL for zero */
};

/* Rational patches up to this degree get the exact-numerator bound; the
 * products reach degree 3 RATIONAL_MAXD, and their cost grows like the
 * fourth power of the degree. */
#define RATIONAL_MAXD 4
#define BINOM_N (3 * RATIONAL_MAXD + 1)

/* Binomial coefficients C(n, k), n < BINOM_N, exact in doubles. */
static const REAL *
binom_row(int n)
{
	static const REAL rows[BINOM_N][BINOM_N] = {
		{ 1 },
		{ 1, 1 },
		{ 1, 2, 1 },
		{ 1, 3, 3, 1 },
		{ 1, 4, 6, 4, 1 },
		{ 1, 5, 10, 10, 5, 1 },
		{ 1, 6, 15, 20, 15, 6, 1 },
		{ 1, 7, 21, 35, 35, 21, 7, 1 },
		{ 1, 8, 28, 56, 70, 56, 28, 8, 1 },
		{ 1, 9, 36, 84, 126, 126, 84, 36, 9, 1 },
		{ 1, 10, 45, 120, 210, 252, 210, 120, 45, 10, 1 },
		{ 1, 11, 55, 165, 330, 462, 462, 330, 165, 55, 11, 1 },
		{ 1, 12, 66, 220, 495, 792, 924, 792, 495, 220, 66, 12, 1 },
	};
	return rows[n];
}

static void
bp_free(struct bpoly *f)
{
	free(f->c);
	f->c = NULL;
	f->m = -1;
}

static int
bp_alloc(struct bpoly *f, int m, int n)
{
	f->m = m;
	f->n = n;
	f->c = calloc((size_t)(m + 1) * (size_t)(n + 1), sizeof *f->c);
	return f->c ? 0 : -1;
}

/* Component k of the homogeneous patch h. */
static int
bp_component(struct bpoly *f, const REAL *h, int p, int q, int k)
{
	int i;
	if (bp_alloc(f, p, q))
		return -1;
	for (i = 0; i < (p + 1) * (q + 1); i++)
		f->c[i] = h[4 * i + k];
	return 0;
}

/* Derivative along u (dir 0) or v (dir 1). */
static int
bp_deriv(struct bpoly *o, const struct bpoly *f, int dir)
{
	int i, j, m = f->m - !dir, n = f->n - dir;
	o->m = -1;
	o->c = NULL;
	if (f->m < 0 || m < 0 || n < 0)
		return 0; /* zero */
	if (bp_alloc(o, m, n))
		return -1;
	for (i = 0; i <= m; i++)
		for (j = 0; j <= n; j++) {
			const REAL *a = f->c + i * (f->n + 1) + j;
			const REAL *b = dir ? a + 1 : a + (f->n + 1);
			o->c[i * (n + 1) + j] = (dir ? f->n : f->m) * (*b - *a);
		}
	return 0;
}

/* o = f g: in the scaled basis C(m,i) C(n,j) u^i (1-u)^(m-i) ... the
 * product is a plain convolution. */
static int
bp_mul(struct bpoly *o, const struct bpoly *f, const struct bpoly *g)
{
	REAL gs[BINOM_N * BINOM_N];
	const REAL *fm, *fn, *gm, *gn, *om, *on;
	int i, j, a, b, m, n;
	o->m = -1;
	o->c = NULL;
	if (f->m < 0 || g->m < 0)
		return 0;
	m = f->m + g->m;
	n = f->n + g->n;
	if (bp_alloc(o, m, n))
		return -1;
	fm = binom_row(f->m), fn = binom_row(f->n);
	gm = binom_row(g->m), gn = binom_row(g->n);
	om = binom_row(m), on = binom_row(n);
	for (i = 0; i <= g->m; i++)
		for (j = 0; j <= g->n; j++)
			gs[i * (g->n + 1) + j]
			    = g->c[i * (g->n + 1) + j] * gm[i] * gn[j];
	for (a = 0; a <= f->m; a++)
		for (b = 0; b <= f->n; b++) {
			REAL fa = f->c[a * (f->n + 1) + b] * fm[a] * fn[b];
			REAL *oc = o->c + a * (n + 1) + b;
			for (i = 0; i <= g->m; i++)
				for (j = 0; j <= g->n; j++)
					oc[i * (n + 1) + j]
					    += fa * gs[i * (g->n + 1) + j];
		}
	for (i = 0; i <= m; i++)
		for (j = 0; j <= n; j++)
			o->c[i * (n + 1) + j] /= om[i] * on[j];
	return 0;
}

/* acc += s f g (acc zero or of the same degree as the product). */
static int
bp_acc(struct bpoly *acc, REAL s, const struct bpoly *f, const struct bpoly *g)
{
	struct bpoly u;
	int i, st = bp_mul(&u, f, g);
	if (st != 0 || u.m < 0)
		return st;
	if (acc->m < 0) {
		*acc = u;
		for (i = 0; i < (u.m + 1) * (u.n + 1); i++)
			acc->c[i] *= s;
		return 0;
	}
	for (i = 0; i < (u.m + 1) * (u.n + 1); i++)
		acc->c[i] += s * u.c[i];
	bp_free(&u);
	return 0;
}

/* Largest norm of the vector coefficients of (x, y, z). */
static REAL
bp_max_norm(const struct bpoly *x)
{
	REAL r = 0.0;
	int i, n;
	if (x[0].m < 0)
		return 0.0;
	n = (x[0].m + 1) * (x[0].n + 1);
	for (i = 0; i < n; i++)
		r = fmax(r, len3(x[0].c[i], x[1].c[i], x[2].c[i]));
	return r;
}

/* The factors of one patch: A (3), w and their first and second
 * derivatives, indexed [d][k]: d = 0 f, 1 f_u, 2 f_v, 3 f_uu, 4 f_uv,
 * 5 f_vv; k = 0..2 A, 3 w. */
struct factors {
	struct bpoly f[6][4];
	struct bpoly w2; /* w^2 */
};

static void
factors_free(struct factors *F)
{
	int d, k;
	for (d = 0; d < 6; d++)
		for (k = 0; k < 4; k++)
			bp_free(&F->f[d][k]);
	bp_free(&F->w2);
}

static int
factors_make(struct factors *F, const REAL *h, int p, int q)
{
	int k, st = 0;
	for (k = 0; k < 4 && !st; k++) {
		st = bp_component(&F->f[0][k], h, p, q, k);
		st = st ? st : bp_deriv(&F->f[1][k], &F->f[0][k], 0);
		st = st ? st : bp_deriv(&F->f[2][k], &F->f[0][k], 1);
		st = st ? st : bp_deriv(&F->f[3][k], &F->f[1][k], 0);
		st = st ? st : bp_deriv(&F->f[4][k], &F->f[1][k], 1);
		st = st ? st : bp_deriv(&F->f[5][k], &F->f[2][k], 1);
	}
	return st ? st : bp_mul(&F->w2, &F->f[0][3], &F->f[0][3]);
}

/* n[k] += s (f g) h[k] for the three components, f g formed once. */
static int
add_term(struct bpoly *n, REAL s, const struct bpoly *f, const struct bpoly *g,
    const struct bpoly *h)
{
	struct bpoly fg;
	int k, st = bp_mul(&fg, f, g);
	for (k = 0; k < 3 && !st; k++)
		st = bp_acc(&n[k], s, &fg, &h[k]);
	bp_free(&fg);
	return st;
}

/* |N| for one second derivative: e = 3 (uu), 5 (vv) with first
 * derivative index a = b = 1 or 2; or e = 4 (uv) with a = 1, b = 2.
 * The components A of F->f[d][0..2] are contiguous, so &F->f[d][0] is
 * the vector (x, y, z). */
static int
numerator_bound(const struct factors *F, int e, int a, int b, REAL *out)
{
	const struct bpoly *w = &F->f[0][3];
	struct bpoly n[3];
	int k, st;
	for (k = 0; k < 3; k++)
		n[k].m = -1, n[k].c = NULL;
	st = 0;
	for (k = 0; k < 3 && !st; k++)
		st = bp_acc(&n[k], 1.0, &F->w2, &F->f[e][k]);
	st = st ? st : add_term(n, -1.0, w, &F->f[e][3], F->f[0]);
	if (a == b) {
		st = st ? st : add_term(n, -2.0, w, &F->f[a][3], F->f[a]);
	} else {
		st = st ? st : add_term(n, -1.0, w, &F->f[a][3], F->f[b]);
		st = st ? st : add_term(n, -1.0, w, &F->f[b][3], F->f[a]);
	}
	st = st ? st : add_term(n, 2.0, &F->f[a][3], &F->f[b][3], F->f[0]);
	/* The terms may vanish in different ways (degree 1): all three
	 * components share their degree unless one is identically zero. */
	for (k = 0; k < 3 && !st; k++)
		if (n[k].m < 0 && (n[0].m >= 0 || n[1].m >= 0 || n[2].m >= 0)) {
			int r = n[0].m >= 0 ? 0 : (n[1].m >= 0 ? 1 : 2);
			st = bp_alloc(&n[k], n[r].m, n[r].n);
		}
	*out = st ? HUGE_VAL : bp_max_norm(n);
	for (k = 0; k < 3; k++)
		bp_free(&n[k]);
	return st;
}

/* Bounds of S_uu, S_uv, S_vv (per unit of local parameter) of the
 * rational patch h; returns -1 when out of memory. */
static int
rational_bound(int p, int q, const REAL *h, trim_bound2 *b)
{
	struct factors F;
	struct bpoly w3;
	REAL dmin = HUGE_VAL, nuu, nuv, nvv;
	int d, k, i, st;
	for (d = 0; d < 6; d++)
		for (k = 0; k < 4; k++)
			F.f[d][k].m = -1, F.f[d][k].c = NULL;
	F.w2.m = -1, F.w2.c = NULL;
	w3.m = -1, w3.c = NULL;
	st = factors_make(&F, h, p, q);
	st = st ? st : bp_mul(&w3, &F.w2, &F.f[0][3]);
	st = st ? st : numerator_bound(&F, 3, 1, 1, &nuu);
	st = st ? st : numerator_bound(&F, 4, 1, 2, &nuv);
	st = st ? st : numerator_bound(&F, 5, 2, 2, &nvv);
	if (!st) {
		for (i = 0; i < (w3.m + 1) * (w3.n + 1); i++)
			dmin = fmin(dmin, w3.c[i]);
		b->muu = nuu / dmin;
		b->muv = nuv / dmin;
		b->mvv = nvv / dmin;
	}
	bp_free(&w3);
	factors_free(&F);
	return st;
}

/* The tighter of the two bounds for a rational patch; the quotient-rule
 * bound alone for equal weights (where both agree). */
static void
patch_bound(int p, int q, REAL *h, REAL lu, REAL lv, trim_bound2 *b)
{
	const REAL safety = 1.0 + 1e-9;
	trim_bound2 r;
	int i, rational = 0;
	for (i = 1; i < (p + 1) * (q + 1); i++)
		rational |= h[4 * i + 3] != h[3];
	if (rational && p <= RATIONAL_MAXD && q <= RATIONAL_MAXD
	    && rational_bound(p, q, h, &r) == 0) {
		simple_bound(p, q, h, lu, lv, b);
		b->muu = fmin(b->muu, safety * r.muu / (lu * lu));
		b->muv = fmin(b->muv, safety * r.muv / (lu * lv));
		b->mvv = fmin(b->mvv, safety * r.mvv / (lv * lv));
		return;
	}
	simple_bound(p, q, h, lu, lv, b);
}

/* =====================================================================
 * Spans
 * =================================================================== */

REAL *
trim_bounds_breaks(const nurbs_surface *nb, int dir, int *n)
{
	const REAL *k = dir ? nb->kv : nb->ku;
	int deg = dir ? nb->degv : nb->degu, ncp = dir ? nb->ncpv : nb->ncpu;
	REAL k0 = k[deg + 1], k1 = k[ncp + 1];
	REAL *b = malloc((size_t)(ncp - deg + 1) * sizeof *b);
	int i, m = 0;
	if (!b) {
		trim_error_set(_TRIM_ERR_GENERIC, "out of memory for knots");
		return NULL;
	}
	b[0] = 0.0;
	for (i = deg + 2; i <= ncp + 1; i++)
		if (k[i] > k[i - 1])
			b[++m] = (k[i] - k0) / (k1 - k0);
	b[m] = 1.0;
	*n = m;
	return b;
}

/* Index I of the span [b[I], b[I+1]) holding x (the last for x >= 1). */
static int
break_index(const REAL *b, int n, REAL x)
{
	int lo = 0, hi = n;
	if (x >= b[n])
		return n - 1;
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (x < b[mid])
			hi = mid;
		else
			lo = mid;
	}
	return lo;
}

/* 0-based knot span of the surface whose range is break interval I. */
static int
knot_span(const nurbs_surface *nb, int dir, const REAL *b, int I)
{
	const REAL *k = dir ? nb->kv : nb->ku;
	int deg = dir ? nb->degv : nb->degu, ncp = dir ? nb->ncpv : nb->ncpu;
	REAL x
	    = k[deg + 1] + 0.5 * (b[I] + b[I + 1]) * (k[ncp + 1] - k[deg + 1]);
	return trim_nurbs_find_span(k, deg, ncp, x) - 1;
}

/* Bound of the sub-patch over local [a0,a1] x [b0,b1] of the span patch
 * in w->span, the span measuring lu x lv of the domain. */
static void
local_bound(const nurbs_surface *nb, struct work *w, REAL a0, REAL a1, REAL b0,
    REAL b1, REAL lu, REAL lv, trim_bound2 *m)
{
	/* A zero-width piece is bounded as a sliver around it. */
	const REAL eps = 1e-9;
	if (a1 - a0 < eps)
		a0 = fmax(0.0, a0 - eps), a1 = fmin(1.0, a0 + 2 * eps);
	if (b1 - b0 < eps)
		b0 = fmax(0.0, b0 - eps), b1 = fmin(1.0, b0 + 2 * eps);
	sub_patch(nb->degu, nb->degv, w->span, a0, a1, b0, b1, w->sub, w->tmp);
	patch_bound(
	    nb->degu, nb->degv, w->sub, (a1 - a0) * lu, (b1 - b0) * lv, m);
}

static REAL
clamp01(REAL x)
{
	return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

/* The pieces of [s0,s1] x [t0,t1] in each span, bounded exactly. */
static void
rect_exact(const nurbs_surface *nb, struct work *w, const REAL *bu, int nsu,
    const REAL *bv, int nsv, const REAL *r, trim_bound2 *b)
{
	int I0 = break_index(bu, nsu, r[0]), I1 = break_index(bu, nsu, r[1]);
	int J0 = break_index(bv, nsv, r[2]), J1 = break_index(bv, nsv, r[3]);
	int I, J;
	/* A rectangle ending on a break does not enter the next span. */
	if (I1 > I0 && r[1] <= bu[I1])
		I1--;
	if (J1 > J0 && r[3] <= bv[J1])
		J1--;
	memset(b, 0, sizeof *b);
	for (I = I0; I <= I1; I++)
		for (J = J0; J <= J1; J++) {
			REAL lu = bu[I + 1] - bu[I], lv = bv[J + 1] - bv[J];
			trim_bound2 m;
			span_patch(nb, knot_span(nb, 0, bu, I),
			    knot_span(nb, 1, bv, J), w->span, w->tmp);
			local_bound(nb, w, clamp01((r[0] - bu[I]) / lu),
			    clamp01((r[1] - bu[I]) / lu),
			    clamp01((r[2] - bv[J]) / lv),
			    clamp01((r[3] - bv[J]) / lv), lu, lv, &m);
			trim_bound2_max(b, &m);
		}
}

int
trim_bounds_rect_exact(
    const nurbs_surface *nb, REAL s0, REAL s1, REAL t0, REAL t1, trim_bound2 *b)
{
	REAL *bu = NULL, *bv = NULL, r[4];
	struct work *w = NULL;
	int nsu, nsv, st;
	memset(b, 0, sizeof *b);
	if ((st = trim_nurbs_check(nb)) != 0)
		return st;
	bu = trim_bounds_breaks(nb, 0, &nsu);
	bv = trim_bounds_breaks(nb, 1, &nsv);
	w = work_new(nb);
	if (!bu || !bv || !w) {
		st = trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
		goto done;
	}
	r[0] = clamp01(fmin(s0, s1)), r[1] = clamp01(fmax(s0, s1));
	r[2] = clamp01(fmin(t0, t1)), r[3] = clamp01(fmax(t0, t1));
	rect_exact(nb, w, bu, nsu, bv, nsv, r, b);
done:
	free(bu);
	free(bv);
	work_free(w);
	return st;
}

/* =====================================================================
 * The table
 * =================================================================== */

void
trim_bounds_free(struct trim_bounds *b)
{
	if (!b)
		return;
	free(b->bu);
	free(b->bv);
	free(b->rect);
	free(b->span);
	free(b->sbu);
	free(b->sbv);
	trim_grid_aid_free(b->aid);
	trim_grid_clear(&b->memo_grid);
	pthread_mutex_destroy(&b->memo_lock);
	free(b);
}

int
trim_bounds_grid_get(
    struct trim_bounds *t, REAL srt, Grid_par_t *g, int *fu, int *fv)
{
	int hit = 0;
	pthread_mutex_lock(&t->memo_lock);
	if (t->memo_grid.nu > 0 && t->memo_srt == srt) {
		hit = trim_grid_copy(g, &t->memo_grid) == 0 ? 1 : -1;
		*fu = t->memo_fu;
		*fv = t->memo_fv;
	}
	pthread_mutex_unlock(&t->memo_lock);
	return hit;
}

void
trim_bounds_grid_put(
    struct trim_bounds *t, REAL srt, const Grid_par_t *g, int fu, int fv)
{
	Grid_par_t copy, old;
	if (trim_grid_copy(&copy, g) != 0) { /* no memo then: only slower */
		Trim_error_clear();
		return;
	}
	pthread_mutex_lock(&t->memo_lock);
	old = t->memo_grid;
	t->memo_grid = copy;
	t->memo_fu = fu;
	t->memo_fv = fv;
	t->memo_srt = srt;
	pthread_mutex_unlock(&t->memo_lock);
	trim_grid_clear(&old);
}

/* Fill the sub x sub rectangles of span (I, J) and the span's max. */
static void
fill_span(const nurbs_surface *nb, struct trim_bounds *t, struct work *w, int I,
    int J)
{
	REAL lu = t->bu[I + 1] - t->bu[I], lv = t->bv[J + 1] - t->bv[J];
	trim_bound2 *sp = &t->span[I * t->nsv + J];
	int a, c, S = t->sub, p = nb->degu, q = nb->degv;
	memset(sp, 0, sizeof *sp);
	span_patch(nb, knot_span(nb, 0, t->bu, I), knot_span(nb, 1, t->bv, J),
	    w->span, w->tmp);
	/* The strip [a/S, (a+1)/S] in u is converted once for all its
	 * rectangles. */
	for (a = 0; a < S; a++) {
		convert(p, q + 1, w->span, w->tmp, q + 1, 1, NULL, 0,
		    (REAL)a / S, (REAL)(a + 1) / S);
		for (c = 0; c < S; c++) {
			trim_bound2 *m = &t->rect[(size_t)(I * S + a)
			        * (size_t)(t->nsv * S)
			    + (size_t)(J * S + c)];
			convert(q, p + 1, w->tmp, w->sub, 1, q + 1, NULL, 0,
			    (REAL)c / S, (REAL)(c + 1) / S);
			patch_bound(p, q, w->sub, lu / S, lv / S, m);
			trim_bound2_max(sp, m);
		}
	}
}

/* Breaks of the sub-rectangles: span I's [b[I], b[I+1]] cut in S. */
static REAL *
sub_breaks(const REAL *b, int n, int S)
{
	REAL *o = malloc(((size_t)n * (size_t)S + 1) * sizeof *o);
	int I, a;
	if (!o)
		return NULL;
	for (I = 0; I < n; I++)
		for (a = 0; a < S; a++)
			o[I * S + a]
			    = a == 0 ? b[I] : b[I] + (b[I + 1] - b[I]) * a / S;
	o[n * S] = 1.0;
	return o;
}

/* Rectangles per span and direction: up to 8, fewer when there are many
 * spans (at most about 48 intervals a direction: small spans gain little
 * from splitting), and a budget of rectangles that is smaller for
 * rational surfaces of low degree, whose exact-numerator bound costs
 * more. */
static int
default_sub(const nurbs_surface *nb, int nsu, int nsv)
{
	int i, n = nb->ncpu * nb->ncpv, rational = 0, sub = 8;
	long budget;
	for (i = 2; i <= n && !rational; i++)
		rational = nb->cp[i].w != nb->cp[1].w;
	budget
	    = rational && nb->degu <= RATIONAL_MAXD && nb->degv <= RATIONAL_MAXD
	    ? 256
	    : 2304;
	while (sub > 1
	    && ((nsu > nsv ? nsu : nsv) * sub > 48
	        || (long)nsu * nsv * sub * sub > budget))
		sub--;
	return sub;
}

static int
any_nan(const trim_bound2 *m, size_t n)
{
	size_t i;
	for (i = 0; i < n; i++)
		if (isnan(m[i].muu) || isnan(m[i].muv) || isnan(m[i].mvv))
			return 1;
	return 0;
}

/* Only grids use the table, and no grid holds more knots than
 * _TRIM_MAXISO: refuse (error set) before allocating for more. */
static int
too_many_knots(const struct trim_bounds *t)
{
	if (t->nsu + 1 <= _TRIM_MAXISO && t->nsv + 1 <= _TRIM_MAXISO)
		return 0;
	return trim_error_set(_TRIM_ERR_GRID,
	    "the surface has %d x %d distinct knot values: a grid "
	    "through all of them needs more than %d iso-lines",
	    t->nsu + 1, t->nsv + 1, _TRIM_MAXISO);
}

struct trim_bounds *
trim_bounds_new(const nurbs_surface *nb, int sub)
{
	struct trim_bounds *t;
	struct work *w;
	size_t nspan;
	int I, J;
	if (trim_nurbs_check(nb) != 0)
		return NULL;
	t = calloc(1, sizeof *t);
	if (t)
		pthread_mutex_init(&t->memo_lock, NULL);
	w = work_new(nb);
	if (!t || !w)
		goto oom;
	t->bu = trim_bounds_breaks(nb, 0, &t->nsu);
	t->bv = trim_bounds_breaks(nb, 1, &t->nsv);
	if (!t->bu || !t->bv)
		goto oom;
	if (too_many_knots(t))
		goto fail;
	nspan = (size_t)t->nsu * (size_t)t->nsv;
	t->sub = sub > 0 ? sub : default_sub(nb, t->nsu, t->nsv);
	while (t->sub > 1 && nspan * (size_t)(t->sub * t->sub) > (1u << 20))
		t->sub /= 2;
	t->span = malloc(nspan * sizeof *t->span);
	t->rect = malloc(nspan * (size_t)(t->sub * t->sub) * sizeof *t->rect);
	t->sbu = sub_breaks(t->bu, t->nsu, t->sub);
	t->sbv = sub_breaks(t->bv, t->nsv, t->sub);
	if (!t->span || !t->rect || !t->sbu || !t->sbv)
		goto oom;
	for (I = 0; I < t->nsu; I++)
		for (J = 0; J < t->nsv; J++)
			fill_span(nb, t, w, I, J);
	t->rect_nan = any_nan(t->rect, nspan * (size_t)(t->sub * t->sub));
	work_free(w);
	w = NULL;
	if (!(t->aid = trim_grid_aid_new(t)))
		goto fail;
	trim_sample_lipschitz_noise(nb, t->lip, &t->lip_noise);
	t->exact = trim_sample_exact_metric(nb, t->metric);
	return t;
oom:
	trim_error_set(_TRIM_ERR_GENERIC,
	    "out of memory for the bounds of a %dx%d surface", nb->ncpu,
	    nb->ncpv);
fail:
	work_free(w);
	trim_bounds_free(t);
	return NULL;
}

/* Index range [*lo, *hi] of the intervals of breaks b[0..n] that
 * [x0, x1] overlaps; an interval ending on a break does not enter the
 * next one (exact comparisons: grid lines are the same doubles). */
static void
interval_range(const REAL *b, int n, REAL x0, REAL x1, int *lo, int *hi)
{
	*lo = break_index(b, n, x0);
	*hi = break_index(b, n, x1);
	if (*hi > *lo && x1 <= b[*hi])
		(*hi)--;
}

void
trim_bounds_range(const struct trim_bounds *t, int dir, REAL x0, REAL x1,
    int *lo, int *hi)
{
	if (dir == 0)
		interval_range(t->sbu, t->nsu * t->sub, x0, x1, lo, hi);
	else
		interval_range(t->sbv, t->nsv * t->sub, x0, x1, lo, hi);
}

/* The walk of trim_bounds_ranges: break_index() for increasing x from
 * *i on (the same index: the one with b[i] <= x < b[i + 1], or n - 1). */
static int
walk_index(const REAL *b, int n, REAL x, int *i)
{
	while (*i < n - 1 && x >= b[*i + 1])
		(*i)++;
	return *i;
}

void
trim_bounds_ranges(const struct trim_bounds *t, int dir, const REAL *x,
    int nx, int *r)
{
	const REAL *b = dir ? t->sbv : t->sbu;
	int n = (dir ? t->nsv : t->nsu) * t->sub, k, ilo = 0, ihi = 0;
	for (k = 0; k < nx; k++) {
		int lo = walk_index(b, n, x[k], &ilo);
		int hi = walk_index(b, n, x[k + 1], &ihi);
		if (hi > lo && x[k + 1] <= b[hi])
			hi--;
		r[2 * k] = lo;
		r[2 * k + 1] = hi;
	}
}

void
trim_bounds_lookup_range(const struct trim_bounds *t, int a0, int a1, int c0,
    int c1, trim_bound2 *m)
{
	int nv = t->nsv * t->sub, a, c;
	memset(m, 0, sizeof *m);
	for (a = a0; a <= a1; a++)
		for (c = c0; c <= c1; c++)
			trim_bound2_max(
			    m, &t->rect[(size_t)a * (size_t)nv + (size_t)c]);
}

void
trim_bounds_lookup(const struct trim_bounds *t, REAL s0, REAL s1, REAL t0,
    REAL t1, trim_bound2 *m)
{
	int a0, a1, c0, c1;
	trim_bounds_range(t, 0, s0, s1, &a0, &a1);
	trim_bounds_range(t, 1, t0, t1, &c0, &c1);
	trim_bounds_lookup_range(t, a0, a1, c0, c1, m);
}

/* =====================================================================
 * Shared tables: a small cache by surface contents
 * =================================================================== */

/* An editor retessellates one surface while a slider moves; its table
 * is the same every time.  The cache keeps the last few tables with a
 * copy of their surface (compared byte for byte: a changed surface is
 * a different key, whatever its address), under a mutex.  Tables are
 * read-only once built and counted by references, so threads share
 * them; a table evicted while in use is freed by its last user. */
#define CACHE_SLOTS 4
#define CACHE_MAX_BYTES (4u << 20) /* bigger tables are not kept */

struct cache_slot {
	struct trim_bounds *t; /* holds one reference, or NULL */
	nurbs_surface key;     /* a copy: ku, kv, cp in block */
	void *block;
	unsigned long used;    /* last use, for eviction */
};

static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;
static struct cache_slot cache[CACHE_SLOTS];
static unsigned long cache_clock;

static size_t
key_bytes(const nurbs_surface *nb)
{
	return ((size_t)nb->nku + (size_t)nb->nkv) * sizeof(REAL)
	    + (size_t)nb->ncpu * (size_t)nb->ncpv * sizeof(point_r4);
}

static int
key_equal(const nurbs_surface *k, const nurbs_surface *nb)
{
	size_t ncp = (size_t)nb->ncpu * (size_t)nb->ncpv;
	return k->degu == nb->degu && k->degv == nb->degv
	    && k->ncpu == nb->ncpu && k->ncpv == nb->ncpv
	    && k->nku == nb->nku && k->nkv == nb->nkv
	    && memcmp(k->ku + 1, nb->ku + 1, (size_t)nb->nku * sizeof(REAL))
	    == 0
	    && memcmp(k->kv + 1, nb->kv + 1, (size_t)nb->nkv * sizeof(REAL))
	    == 0
	    && memcmp(k->cp + 1, nb->cp + 1, ncp * sizeof(point_r4)) == 0;
}

/* A copy of nb's numbers in one block (1-based views), or 0. */
static int
key_copy(struct cache_slot *c, const nurbs_surface *nb)
{
	size_t ncp = (size_t)nb->ncpu * (size_t)nb->ncpv;
	nurbs_surface *k = &c->key;
	char *blk = malloc(key_bytes(nb));
	if (!blk)
		return 0;
	c->block = blk;
	*k = *nb;
	k->name = NULL;
	k->cp = (point_r4 *)(void *)blk - 1;
	k->ku = (REAL *)(void *)(blk + ncp * sizeof(point_r4)) - 1;
	k->kv = k->ku + nb->nku;
	memcpy(k->cp + 1, nb->cp + 1, ncp * sizeof(point_r4));
	memcpy(k->ku + 1, nb->ku + 1, (size_t)nb->nku * sizeof(REAL));
	memcpy(k->kv + 1, nb->kv + 1, (size_t)nb->nkv * sizeof(REAL));
	return 1;
}

static void
slot_clear(struct cache_slot *c)
{
	if (c->t && --c->t->refs == 0)
		trim_bounds_free(c->t);
	free(c->block);
	memset(c, 0, sizeof *c);
}

/* What a table holds (for the cache's limit): its bounds and what
 * planning keeps with them. */
static size_t
table_bytes(const struct trim_bounds *t)
{
	size_t nspan = (size_t)t->nsu * (size_t)t->nsv;
	return nspan * (size_t)(t->sub * t->sub + 1) * sizeof(trim_bound2)
	    + trim_grid_aid_bytes(t);
}

/* Keep t (one more reference) in the least recently used slot. */
static void
cache_put(const nurbs_surface *nb, struct trim_bounds *t)
{
	struct cache_slot *c = &cache[0];
	int i;
	for (i = 1; i < CACHE_SLOTS; i++)
		if (cache[i].used < c->used)
			c = &cache[i];
	slot_clear(c);
	if (!key_copy(c, nb))
		return;
	c->t = t;
	t->refs++;
	c->used = ++cache_clock;
}

struct trim_bounds *
trim_bounds_shared(const nurbs_surface *nb)
{
	struct trim_bounds *t = NULL;
	int i;
	/* A surface equal byte for byte to a key is as valid as the
	 * surface the key was made from: only a miss needs the full check
	 * (one pass over the control points less a call). */
	if (!nb || !nb->ku || !nb->kv || !nb->cp) {
		trim_nurbs_check(nb); /* sets the error */
		return NULL;
	}
	pthread_mutex_lock(&cache_lock);
	for (i = 0; i < CACHE_SLOTS && !t; i++)
		if (cache[i].t && key_equal(&cache[i].key, nb)) {
			t = cache[i].t;
			t->refs++;
			cache[i].used = ++cache_clock;
		}
	pthread_mutex_unlock(&cache_lock);
	if (t)
		return t;
	if (trim_nurbs_check(nb) != 0)
		return NULL;
	/* Built outside the lock: two threads may both build it. */
	if (!(t = trim_bounds_new(nb, 0)))
		return NULL;
	t->refs = 1;
	if (table_bytes(t) + key_bytes(nb) <= CACHE_MAX_BYTES) {
		pthread_mutex_lock(&cache_lock);
		cache_put(nb, t);
		pthread_mutex_unlock(&cache_lock);
	}
	return t;
}

void
trim_bounds_release(struct trim_bounds *t)
{
	int last;
	if (!t)
		return;
	pthread_mutex_lock(&cache_lock);
	last = --t->refs == 0;
	pthread_mutex_unlock(&cache_lock);
	if (last)
		trim_bounds_free(t);
}

/* At exit, so that leak checkers see every block freed. */
static void __attribute__((destructor))
cache_clear(void)
{
	int i;
	pthread_mutex_lock(&cache_lock);
	for (i = 0; i < CACHE_SLOTS; i++)
		slot_clear(&cache[i]);
	pthread_mutex_unlock(&cache_lock);
}
