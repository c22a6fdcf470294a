/* nurbs-eval.h - evaluation of NURBS surfaces and trimming curves
 * (internal; owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * All parameters are DOMAIN parameters: (s, t) in the unit square, mapped
 * linearly onto the knot range [ku[degu+1], ku[ncpu+1]] x [...].
 * Derivatives are with respect to s and t (so they include the factor of
 * the knot range), which is what the tessellation bounds need.
 *
 * Parameters outside [0, 1] (and NaN) are clamped to the square.  Degrees
 * above TRIM_NURBS_MAX_DEGREE are refused by trim_nurbs_check(); the
 * evaluators return NaN for such a surface instead of overflowing.
 */
#ifndef TRIM_CORE_NURBS_EVAL_H
#define TRIM_CORE_NURBS_EVAL_H

#include <trim/trim-types.h>

/* Highest degree in each direction the evaluators accept. */
#define TRIM_NURBS_MAX_DEGREE 64

/* Most control points (ncpu x ncpv) of a surface the evaluators take. */
#define TRIM_NURBS_MAX_POINTS (1 << 26)

/* 0 when nurbs can be evaluated (degrees in [1, TRIM_NURBS_MAX_DEGREE],
 * counts consistent, a non-empty parameter range in both directions,
 * knots non-decreasing, weights > 0, finite numbers); otherwise
 * _TRIM_ERR_GENERIC with the offending value in the message. */
int trim_nurbs_check(const nurbs_surface *nurbs);

/* The same for a NURBS trimming curve. */
int trim_curve_check(const nurbs_curve *c);

/* Surface point at (s, t). */
void trim_nurbs_point(const nurbs_surface *nurbs, REAL s, REAL t, point_r3 *p);

/* trim_nurbs_point for a sequence of nearby points: hint[0], hint[1]
 * (start them at 0) keep the knot spans of the last point, tried first.
 * The same values as trim_nurbs_point. */
void trim_nurbs_point_hint(
    const nurbs_surface *nurbs, REAL s, REAL t, int hint[2], point_r3 *p);

/* Point and first partials S_s, S_t at (s, t); ds or dt may be NULL. */
void trim_nurbs_deriv1(const nurbs_surface *nurbs, REAL s, REAL t, point_r3 *p,
    point_r3 *ds, point_r3 *dt);

/* Partial derivatives up to order 2: d[k][l] = d^(k+l) S / ds^k dt^l
 * for k + l <= 2 (d[0][0] is the point; d[1][2], d[2][1], d[2][2] are
 * left untouched). */
void trim_nurbs_deriv2(
    const nurbs_surface *nurbs, REAL s, REAL t, point_r3 d[3][3]);

/* Unit normal (S_s x S_t normalised) at (s, t).  At a degenerate point
 * (collapsed edge, pole, S_s parallel to S_t) it falls back to the limit
 * normal from nearby points, and to (0, 0, 1) only for a surface that
 * degenerates everywhere around (s, t). */
void trim_nurbs_normal(const nurbs_surface *nurbs, REAL s, REAL t, point_r3 *n);

/* Point (and derivative, may be NULL) of a NURBS trimming curve at its
 * parameter x in [0, 1] mapped onto [knot[deg+1], knot[ncp+1]]. */
void trim_curve_point(const nurbs_curve *c, REAL x, point_r2 *p, point_r2 *dp);

/* trim_curve_point for a sequence of nearby parameters: *hint (start it
 * at -1) keeps the knot span of the last one, tried first.  The same
 * values. */
void trim_curve_point_hint(const nurbs_curve *c, REAL x, int *hint,
    point_r2 *p, point_r2 *dp);

/* ---------------------------------------------------------------------
 * Prepared trimming curve, for many points of one NURBS trim.
 *
 * Each non-empty knot span of a curve of degree 1 to
 * TRIM_CURVE_PREP_DEGREE is kept as three polynomials (x w, y w and w in
 * the power basis of the span's local parameter), so a point costs a
 * few multiply-adds and one division where the Cox-de Boor triangle
 * takes deg (deg + 1) / 2 more.  The values agree with
 * trim_curve_point() to rounding.  Other degrees, bad knots and a
 * failed allocation leave it unprepared: it then calls
 * trim_curve_point_hint() itself.  The curve must stay unchanged while
 * it is in use.
 * ------------------------------------------------------------------- */
#define TRIM_CURVE_PREP_DEGREE 3

struct trim_curve_prepared {
	const nurbs_curve *c;
	int deg; /* 0: unprepared */
	int nspan, cap; /* spans, and the room of the block */
	int last; /* span of the last point, tried first */
	REAL *xs; /* [nspan + 1]: span ends in the curve's [0, 1] */
	REAL *ih; /* [nspan]: 1 / span widths there */
	REAL *coef; /* [nspan][3][deg + 1]: x w, y w, w, lowest power first */
	REAL *block; /* small, or one allocation kept across curves */
	/* Room for 8 cubic spans in place: a trim's usual size, without
	 * an allocation. */
	REAL small[8 * (2 + 3 * (TRIM_CURVE_PREP_DEGREE + 1)) + 1];
};

/* Prepare pc for c (pc zeroed before its first use; it may then be
 * prepared again for other curves, reusing its memory). */
void trim_curve_prepare(struct trim_curve_prepared *pc, const nurbs_curve *c);
/* The point of the curve at its parameter x in [0, 1]. */
void trim_curve_prepared_point(
    struct trim_curve_prepared *pc, REAL x, point_r2 *p);
void trim_curve_prepared_free(struct trim_curve_prepared *pc);

/* Knot span of parameter u for 1-based knots knot[1..ncp+deg+1]: the
 * 1-based index k, deg+1 <= k <= ncp, with knot[k] <= u < knot[k+1]
 * (the last non-empty span for u at or past the end). */
int trim_nurbs_find_span(const REAL *knot, int deg, int ncp, REAL u);
/* The same for 0-based knots U[0..n+p+1]: span k, p <= k <= n. */
int trim_nurbs_span0(const REAL *U, int p, int n, REAL u);

/* A domain coordinate clamped to the unit square's [0, 1] (a NaN to 0),
 * as every evaluator takes its (s, t). */
static inline REAL
trim_clamp_unit(REAL x)
{
	if (!(x >= 0.0)) /* also NaN */
		return 0.0;
	return x > 1.0 ? 1.0 : x;
}

/* trim_nurbs_span0 that tries span *hint first (the span of a nearby
 * point) and leaves the answer there: the span is unique, so the answer
 * is trim_nurbs_span0's. */
static inline int
trim_nurbs_span_hint(const REAL *U, int p, int n, REAL u, int *hint)
{
	int k = *hint;
	if (k >= p && k <= n && u < U[n + 1] && U[k] <= u && u < U[k + 1])
		return k;
	return *hint = trim_nurbs_span0(U, p, n, u);
}

/* n = ds x dt normalised, from a point p and its partials ds, dt, when
 * neither derivative is rounding noise (compared with the size of the
 * point) and they are not parallel.  Returns whether it could (else the
 * evaluators' normal functions have the fallbacks). */
int trim_nurbs_regular_normal(const point_r3 *p, const point_r3 *ds,
                              const point_r3 *dt, point_r3 *n);

/* ---------------------------------------------------------------------
 * Prepared evaluator, for many points of one surface.
 *
 * It keeps the control points premultiplied by their weights, the knots
 * mapped to the unit square, and the surface contracted to a curve along
 * the last row t evaluated, so points on one iso-line t (a grid row) cost
 * one curve evaluation each.  Any (s, t) order works; rows are fastest.
 * One prepared evaluator per thread (it caches).  The surface must stay
 * unchanged while it is in use.
 * ------------------------------------------------------------------- */
struct trim_nurbs_prepared {
	const nurbs_surface *nurbs;
	REAL *block; /* the one allocation the arrays below live in */
	int p, q; /* degrees in u and v */
	int ncpu, ncpv; /* control points */
	REAL *ku, *kv; /* 0-based knots in domain units */
	REAL *hw; /* 0-based homogeneous control points, 4 each */
	/* 1 / (knot differences) of the basis recursion, per span: the
	 * denominators do not depend on the parameter. */
	REAL *uinv, *vinv;
	int last_span; /* span of the last s, tried first */
	/* Row cache: the surface contracted along v at t = row_t. */
	REAL row_t;
	int row_span; /* 0-based span index in v, or -1 */
	REAL *rowq; /* ncpu x 8: Q_i(t) and dQ_i/dt */
	unsigned *rowgen; /* rowq[i] valid when rowgen[i] == gen */
	unsigned gen;
	/* The columns of span cols_span are all valid when cols_gen ==
	 * gen (points of a row mostly share a span). */
	int cols_span;
	unsigned cols_gen;
	REAL nv[TRIM_NURBS_MAX_DEGREE + 1]; /* v basis at row_t */
	REAL dnv[TRIM_NURBS_MAX_DEGREE + 1]; /* and its derivative */
	/* Column cache: the u basis (and its derivative) of the last s
	 * values seen, direct-mapped by the bits of s, for degrees from
	 * TRIM_NURBS_COL_MIN_DEGREE to TRIM_NURBS_COL_DEGREE (else NULL):
	 * the points of a grid share their s with the points of the other
	 * rows.  Entry e holds s, then the span as a REAL, then p + 1
	 * values N and p + 1 dN. */
	REAL *col;
};

/* Entries of the column cache, and the degrees it serves: not 1, whose
 * basis (two weights) costs less than a look-up, and whose surfaces are
 * mostly mapped without the prepared evaluator's rows (mapping.c's
 * bilinear path), so that a cache of 12 kB would be set up for nothing
 * on every call. */
#define TRIM_NURBS_COL_ENTRIES 256
#define TRIM_NURBS_COL_MIN_DEGREE 2
#define TRIM_NURBS_COL_DEGREE 8

/* Prepare pr for nurbs.  Returns 0, or an error code (error set) when the
 * surface is invalid (trim_nurbs_check) or memory runs out; pr is then
 * safe to pass to trim_nurbs_prepared_free(). */
int trim_nurbs_prepare(
    struct trim_nurbs_prepared *pr, const nurbs_surface *nurbs);
void trim_nurbs_prepared_free(struct trim_nurbs_prepared *pr);

/* Point and first partials at (s, t); ds and dt may be NULL. */
void trim_nurbs_prepared_eval(struct trim_nurbs_prepared *pr, REAL s, REAL t,
    point_r3 *p, point_r3 *ds, point_r3 *dt);

/* Point and unit normal (with the fallback of trim_nurbs_normal). */
void trim_nurbs_prepared_normal(
    struct trim_nurbs_prepared *pr, REAL s, REAL t, point_r3 *p, point_r3 *n);

/* trim_nurbs_prepared_normal (trim_nurbs_prepared_eval when n is NULL)
 * at the m domain points dom[idx[0..m-1]], into p[idx[k]] and
 * n[idx[k]]: the same values, in one call, for the points of a row
 * (the same t), which is fastest. */
void trim_nurbs_prepared_row(struct trim_nurbs_prepared *pr,
    const point_r2 *dom, const int *idx, int m, point_r3 *p, point_r3 *n);

#endif /* TRIM_CORE_NURBS_EVAL_H */
