/* trim-sample.c - CRT sampling of polyline and NURBS trimming loops.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Distances are measured on the surface: consecutive samples p, q must
 * satisfy |S(p) - S(q)| <= CRT.  A segment (or a NURBS trim's knot span)
 * is first cut into pieces of equal surface length, by the chords of a
 * few probes (more on long segments), aimed a little under CRT; then
 * each piece is bisected until its chord fits, so a piece whose ends
 * map to nearby points while its middle wanders off (a loop around a
 * pole, say) is still caught by the length estimate.  A Lipschitz bound
 * of the surface decides some tests without evaluating (never one that
 * would accept a chord the evaluation rejects): samples carry their
 * surface point once evaluated and are evaluated only when a test needs
 * them, so a segment the bound proves short costs no evaluation, and
 * the point where one segment or span ends is evaluated once for both.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/bounds.h"
#include "core/error.h"
#include "core/nurbs-eval.h"
#include "core/search.h"
#include "core/trim-sample.h"

#define LENGTH_PROBES 8   /* chords used to estimate a piece's length */
#define MAX_BISECT 40     /* bisection depth limit */

struct sampler {
	const nurbs_surface *nurbs;
	int span[2]; /* knot spans of the last surface point */
	struct trim_curve_prepared pc; /* the NURBS trim being sampled */
	REAL crt;
	/* bounds of |S_s|, |S_t| and |S_s . S_t| over the square (or inf) */
	REAL lip[3];
	REAL noise; /* bound of the rounding of a computed chord */
	/* The surface's metric when it is exact (exact_metric): the
	 * probes then measure lengths without evaluating. */
	int exact;
	REAL metric[3];
	/* Bounds of |S_ss|, |S_st|, |S_tt| over the square, from the
	 * shared bounds table, taken when a segment first needs them
	 * (curv: 0 not yet, 1 there, -1 none to be had). */
	int curv;
	int c1; /* the surface is C1 across its knot lines */
	struct trim_bounds *bt;
	int own_bt; /* bt taken by the sampler (released at the end) */
	trim_bound2 m2;
	/* One growing block: the loops' records, then the samples (one
	 * allocation a call where there were two; see place_block). */
	struct trim_loop *loop;
	point_r2 *pt;
	int npts, cap;
	int nloops, nrec; /* loops found, records in the block */
	/* The finer length tables of long segments (piece_table), kept
	 * for the whole tree: one allocation, not one a segment. */
	REAL *cl;
	int ncl;
	int failed; /* error code already set */
};

/* ------------------------------------------------------------------
 * A Lipschitz bound of the surface: |S(a) - S(b)| <= lip[0] |a.s - b.s|
 * + lip[1] |a.t - b.t| (the mean value inequality along the segment ab,
 * which stays in the square).  With A = w (S - c) and w the weight
 * B-splines, S_s = (A_s - w_s (S - c)) / w, so |S_s| <= (|A_s| + |w_s|
 * R) / w_min, R = max |P - c| (S lies in the hull of the P); A_s and
 * w_s are B-splines whose control points are the scaled differences of
 * those of A and w, and bound them (convex hull again).
 *
 * Tighter, the metric: along ab, |S_s ds + S_t dt|^2 = |S_s|^2 ds^2 +
 * 2 S_s . S_t ds dt + |S_t|^2 dt^2, so with lip[2] >= |S_s . S_t| the
 * distance is at most sqrt(lip[0]^2 ds^2 + 2 lip[2] |ds dt| + lip[1]^2
 * dt^2).  On a polynomial surface, over a knot span, S_s is a convex
 * combination of its derivative control points and S_t of theirs, so
 * S_s . S_t is at most the largest |q . r| over their pairs: 0 for a
 * plane spanned by two orthogonal directions, however unevenly
 * parametrized along each, and small on most patches; lip[2] is
 * lip[0] lip[1] (the linear bound) when nothing better follows.  Only
 * used to skip evaluations whose test it decides, never to accept a
 * chord.
 * ---------------------------------------------------------------- */

static const point_r4 *
cp_at(const nurbs_surface *nb, int i, int j)
{
	return &nb->cp[i * nb->ncpv + j + 1];
}

/* Hull centre, radius and least weight of the control points. */
static void
hull(const nurbs_surface *nb, point_r3 *c, REAL *R, REAL *wmin)
{
	int i, n = nb->ncpu * nb->ncpv;
	REAL lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, hi[3];
	hi[0] = hi[1] = hi[2] = -HUGE_VAL;
	*wmin = HUGE_VAL;
	for (i = 1; i <= n; i++) {
		const point_r4 *p = &nb->cp[i];
		REAL v[3] = { p->x, p->y, p->z };
		int k;
		for (k = 0; k < 3; k++) {
			lo[k] = v[k] < lo[k] ? v[k] : lo[k];
			hi[k] = v[k] > hi[k] ? v[k] : hi[k];
		}
		*wmin = p->w < *wmin ? p->w : *wmin;
	}
	c->x = 0.5 * (lo[0] + hi[0]);
	c->y = 0.5 * (lo[1] + hi[1]);
	c->z = 0.5 * (lo[2] + hi[2]);
	*R = 0.0;
	for (i = 1; i <= n; i++) {
		const point_r4 *p = &nb->cp[i];
		REAL dx = p->x - c->x, dy = p->y - c->y, dz = p->z - c->z;
		REAL r = sqrt(dx * dx + dy * dy + dz * dz);
		*R = r > *R ? r : *R;
	}
}

/* Bound of |S_s| (dir 0) or |S_t| (dir 1) in domain units. */
static REAL
lip_dir(const nurbs_surface *nb, int dir, const point_r3 *c, REAL R,
        REAL wmin)
{
	int p = dir ? nb->degv : nb->degu;
	int n = dir ? nb->ncpv : nb->ncpu, m = dir ? nb->ncpu : nb->ncpv;
	const REAL *U = (dir ? nb->kv : nb->ku) + 1; /* 0-based */
	REAL range = U[n] - U[p], amax = 0.0, wmax = 0.0;
	int i, j;
	for (i = 0; i + 1 < n; i++) {
		REAL d = U[i + p + 1] - U[i + 1];
		if (!(d > 0.0))
			return HUGE_VAL; /* a full-multiplicity knot */
		for (j = 0; j < m; j++) {
			const point_r4 *a = dir ? cp_at(nb, j, i)
			                        : cp_at(nb, i, j);
			const point_r4 *b = dir ? cp_at(nb, j, i + 1)
			                        : cp_at(nb, i + 1, j);
			REAL dx = b->w * (b->x - c->x) - a->w * (a->x - c->x);
			REAL dy = b->w * (b->y - c->y) - a->w * (a->y - c->y);
			REAL dz = b->w * (b->z - c->z) - a->w * (a->z - c->z);
			REAL f = p * range / d;
			REAL da = f * sqrt(dx * dx + dy * dy + dz * dz);
			REAL dw = f * fabs(b->w - a->w);
			amax = da > amax ? da : amax;
			wmax = dw > wmax ? dw : wmax;
		}
	}
	return (amax + wmax * R) / wmin;
}

/* Whether all weights are equal (the surface is polynomial). */
static int
polynomial(const nurbs_surface *nb)
{
	int i, n = nb->ncpu * nb->ncpv;
	for (i = 2; i <= n; i++)
		if (nb->cp[i].w != nb->cp[1].w)
			return 0;
	return 1;
}

/* Work (pairs of control points) beyond which the cross bound is not
 * worked out: a million pairs, a few milliseconds once a surface; and
 * the degree beyond which it is not (its scratch is on the stack). */
#define CROSS_WORK 1e6
#define CROSS_MAXD 7

/* Control point (i, j) of the derivative S_s (dir 0) or S_t (dir 1), in
 * domain units: the difference of two control points scaled by p over
 * the knot interval, times the knot range (the domain is the unit
 * square). */
static point_r3
derivative_cp(const nurbs_surface *nb, int dir, int i, int j)
{
	int p = dir ? nb->degv : nb->degu, n = dir ? nb->ncpv : nb->ncpu;
	const REAL *U = (dir ? nb->kv : nb->ku) + 1; /* 0-based */
	const point_r4 *a = cp_at(nb, i, j);
	const point_r4 *b = dir ? cp_at(nb, i, j + 1) : cp_at(nb, i + 1, j);
	int k = dir ? j : i;
	REAL f = p * (U[n] - U[p]) / (U[k + p + 1] - U[k + 1]);
	point_r3 d = { f * (b->x - a->x), f * (b->y - a->y),
		       f * (b->z - a->z) };
	return d;
}

/* The largest |q . r| over the derivatives' control points of knot span
 * (I, J): there S_s is a convex combination of the q (p x (q + 1) of
 * them) and S_t of the r ((p + 1) x q), so S_s . S_t is one of the
 * products q . r. */
static REAL
span_cross(const nurbs_surface *nb, int I, int J)
{
	point_r3 qs[CROSS_MAXD * (CROSS_MAXD + 1)];
	point_r3 qt[CROSS_MAXD * (CROSS_MAXD + 1)];
	int p = nb->degu, q = nb->degv, i, j, ns = 0, nt = 0;
	REAL x = 0.0;
	for (i = I - p; i <= I; i++)
		for (j = J - q; j <= J; j++) {
			if (i < I)
				qs[ns++] = derivative_cp(nb, 0, i, j);
			if (j < J)
				qt[nt++] = derivative_cp(nb, 1, i, j);
		}
	for (i = 0; i < ns; i++)
		for (j = 0; j < nt; j++)
			x = fmax(x, fabs(qs[i].x * qt[j].x + qs[i].y * qt[j].y +
			                 qs[i].z * qt[j].z));
	return x;
}

/* A bound of |S_s . S_t| over the square: the largest over the knot
 * spans on a polynomial surface (a relative 1e-12 over, for the
 * rounding), else lip[0] lip[1]; never more than that. */
static REAL
cross_bound(const nurbs_surface *nb, const REAL lip[2])
{
	int p = nb->degu, q = nb->degv, I, J;
	const REAL *U = nb->ku + 1, *V = nb->kv + 1;
	REAL lin = lip[0] * lip[1], x = 0.0;
	double work = (double)(nb->ncpu - p) * (nb->ncpv - q) * p * (q + 1) *
	              (p + 1) * q;
	if (p > CROSS_MAXD || q > CROSS_MAXD || !polynomial(nb) ||
	    !(work <= CROSS_WORK))
		return lin;
	for (I = p; I < nb->ncpu && x < lin; I++)
		for (J = q; U[I] < U[I + 1] && J < nb->ncpv && x < lin; J++)
			if (V[J] < V[J + 1])
				x = fmax(x, span_cross(nb, I, J));
	x *= 1.0 + 1e-12;
	return isfinite(x) && x < lin ? x : lin;
}

/* Whether the derivative control points (dir 0: of S_s) of knot span
 * (I, J) are all *d, but for rounding: then the derivative is *d over
 * the span. */
static int
span_constant(const nurbs_surface *nb, int dir, int I, int J, point_r3 *d)
{
	int i, j, p = nb->degu, q = nb->degv;
	REAL tol;
	*d = derivative_cp(nb, dir, I - p, J - q);
	tol = 1e-13 * (fabs(d->x) + fabs(d->y) + fabs(d->z));
	for (i = I - p; i <= I - (dir == 0); i++)
		for (j = J - q; j <= J - (dir == 1); j++) {
			point_r3 e = derivative_cp(nb, dir, i, j);
			if (fabs(e.x - d->x) + fabs(e.y - d->y) +
			        fabs(e.z - d->z) > tol)
				return 0;
		}
	return 1;
}

/* Whether the surface is affine on every knot span, with one metric
 * m = (|S_s|^2, S_s . S_t, |S_t|^2) for all of them (a plane at
 * constant speeds, or planes folded at knot lines as in nurbs-trim):
 * then a straight domain step (ds, dt) has the surface length
 * sqrt(m0 ds^2 + 2 m1 ds dt + m2 dt^2) exactly, and the length probes
 * need no evaluation.  Polynomial surfaces within CROSS_WORK only. */
static int
exact_metric(const nurbs_surface *nb, REAL m[3])
{
	int p = nb->degu, q = nb->degv, I, J, spans = 0;
	const REAL *U = nb->ku + 1, *V = nb->kv + 1;
	double work = (double)(nb->ncpu - p) * (nb->ncpv - q) * (p + 1) *
	              (q + 1);
	if (!polynomial(nb) || !(work <= CROSS_WORK))
		return 0;
	for (I = p; I < nb->ncpu; I++)
		for (J = q; U[I] < U[I + 1] && J < nb->ncpv; J++) {
			point_r3 a, b;
			REAL e[3];
			if (!(V[J] < V[J + 1]))
				continue;
			if (!span_constant(nb, 0, I, J, &a) ||
			    !span_constant(nb, 1, I, J, &b))
				return 0;
			e[0] = a.x * a.x + a.y * a.y + a.z * a.z;
			e[1] = a.x * b.x + a.y * b.y + a.z * b.z;
			e[2] = b.x * b.x + b.y * b.y + b.z * b.z;
			if (spans++ == 0)
				memcpy(m, e, sizeof e);
			else if (fabs(e[0] - m[0]) + fabs(e[1] - m[1]) +
			             fabs(e[2] - m[2]) > 1e-12 * (m[0] + m[2]))
				return 0;
		}
	return spans > 0;
}

int
trim_sample_exact_metric(const nurbs_surface *nb, REAL m[3])
{
	return exact_metric(nb, m);
}

/* The surface length of the domain step a -> b on a surface of exact
 * metric m. */
static REAL
metric_length(const REAL m[3], const point_r2 *a, const point_r2 *b)
{
	REAL dx = b->x - a->x, dy = b->y - a->y;
	REAL l2 = m[0] * dx * dx + 2.0 * m[1] * dx * dy + m[2] * dy * dy;
	return l2 > 0.0 ? sqrt(l2) : 0.0;
}

/* The bound, and *noise: how far the rounding of two evaluated points
 * can move their distance (a generous multiple of the unit roundoff
 * times the size of the control points, which bounds the terms of the
 * sums), so that a test decided by the bound is decided as the
 * evaluation would decide it. */
static void
lipschitz(const nurbs_surface *nb, REAL lip[3], REAL *noise)
{
	point_r3 c;
	REAL R, wmin;
	hull(nb, &c, &R, &wmin);
	lip[0] = lip_dir(nb, 0, &c, R, wmin);
	lip[1] = lip_dir(nb, 1, &c, R, wmin);
	*noise = 1e-12 * (fabs(c.x) + fabs(c.y) + fabs(c.z) + R);
	if (!isfinite(lip[0]) || !isfinite(lip[1]) || !(wmin > 0.0) ||
	    !isfinite(*noise))
		lip[0] = lip[1] = HUGE_VAL;
	lip[2] = isfinite(lip[0]) ? cross_bound(nb, lip) : HUGE_VAL;
}

void
trim_sample_lipschitz(const nurbs_surface *nb, REAL lip[3])
{
	REAL noise;
	lipschitz(nb, lip, &noise);
}

void
trim_sample_lipschitz_noise(const nurbs_surface *nb, REAL lip[3],
                            REAL *noise)
{
	lipschitz(nb, lip, noise);
}

/* Rounding allowance of one computed chord: the noise of its two
 * points, and the bound times a few units of roundoff in the domain
 * (probe positions are lerps, off the segment by an ulp or so). */
static REAL
chord_slack(const struct sampler *s)
{
	return 2.0 * (s->noise + 1e-15 * (s->lip[0] + s->lip[1]));
}

/* The square of the bound of the surface distance over a domain step
 * (dx, dy), both at least 0 (infinite without a bound). */
static REAL
metric2(const struct sampler *s, REAL dx, REAL dy)
{
	const REAL *l = s->lip;
	return l[0] * l[0] * dx * dx + 2.0 * l[2] * dx * dy +
	       l[1] * l[1] * dy * dy;
}

/* Whether the bound proves that chords computed along ab (`chords` of
 * them, summed) stay within limit (margins far above the rounding of
 * the bound). */
static int
bound_within(const struct sampler *s, const point_r2 *a, const point_r2 *b,
             int chords, REAL limit)
{
	REAL r = 0.99 * limit - chords * chord_slack(s);
	return r >= 0.0 && metric2(s, fabs(a->x - b->x), fabs(a->y - b->y)) <=
	                       r * r;
}

/* Whether |S(a) - S(b)| <= crt follows from the bound alone. */
static int
surely_close(const struct sampler *s, const point_r2 *a, const point_r2 *b)
{
	return bound_within(s, a, b, 1, s->crt);
}

static REAL
dist3(const point_r3 *a, const point_r3 *b)
{
	REAL dx = a->x - b->x, dy = a->y - b->y, dz = a->z - b->z;
	return sqrt(dx * dx + dy * dy + dz * dz);
}

/* The surface at (x, y): samples come along a curve, so the spans of
 * the last point are tried first. */
static void
surf(struct sampler *s, REAL x, REAL y, point_r3 *p)
{
	trim_nurbs_point_hint(s->nurbs, x, y, s->span, p);
}

/* A sample: its domain point, and its surface point once a test needed
 * it (have). */
struct sample {
	point_r2 q;
	point_r3 p;
	int have;
};

static void
sample_set(struct sample *x, REAL qx, REAL qy)
{
	x->q.x = qx;
	x->q.y = qy;
	x->have = 0;
}

static const point_r3 *
sample_at(struct sampler *s, struct sample *x)
{
	if (!x->have) {
		surf(s, x->q.x, x->q.y, &x->p);
		x->have = 1;
	}
	return &x->p;
}

/* Whether the surface chord between a and b is within CRT: by the bound
 * when it proves it (which the evaluation would confirm), else by
 * evaluating. */
static int
chord_fits(struct sampler *s, struct sample *a, struct sample *b)
{
	return surely_close(s, &a->q, &b->q) ||
	       dist3(sample_at(s, a), sample_at(s, b)) <= s->crt;
}

/* b takes a's surface point when they are the same domain point. */
static void
reuse_point(struct sample *b, const struct sample *a)
{
	if (!b->have && a->have && a->q.x == b->q.x && a->q.y == b->q.y) {
		b->p = a->p;
		b->have = 1;
	}
}

static int
over_budget(struct sampler *s, double more)
{
	if ((double)s->npts + more <= (double)TRIM_SAMPLE_MAX_POINTS)
		return 0;
	s->failed = trim_error_set(_TRIM_ERR_CRT,
	                           "CRT %g too small: the trimming curves "
	                           "would need more than %d points",
	                           s->crt, TRIM_SAMPLE_MAX_POINTS);
	return 1;
}

/* Bytes of the block for the loop records and cap points. */
static size_t
block_bytes(const struct sampler *s, int cap)
{
	return (size_t)s->nrec * sizeof *s->loop + (size_t)cap * sizeof *s->pt;
}

/* Resize the block to cap points (records kept); -1 when out of
 * memory (the block unchanged). */
static int
place_block(struct sampler *s, int cap)
{
	char *b = realloc(s->loop, block_bytes(s, cap));
	if (!b)
		return -1;
	s->loop = (struct trim_loop *)(void *)b;
	s->pt = (point_r2 *)(void *)(b + (size_t)s->nrec * sizeof *s->loop);
	s->cap = cap;
	return 0;
}

/* Points of a loop closer than this in both coordinates are one point:
 * the triangulation resolves nothing that small (it snaps to grid lines
 * at 1e-12), and such a pair would make a spike of width zero, which
 * it cannot cut.  A closed NURBS loop's end point comes out a rounding
 * away from its start, and a polyline may repeat a point with other
 * last digits. */
#define SAME_POINT_TOL 1e-12

static int
same_point(const point_r2 *p, REAL x, REAL y)
{
	return fabs(p->x - x) <= SAME_POINT_TOL &&
	       fabs(p->y - y) <= SAME_POINT_TOL;
}

static int
push_point(struct sampler *s, REAL x, REAL y)
{
	if (s->npts == s->cap) {
		int cap = s->cap ? 2 * s->cap : 1024;
		if (over_budget(s, 1.0))
			return -1;
		if (cap > TRIM_SAMPLE_MAX_POINTS + 1)
			cap = TRIM_SAMPLE_MAX_POINTS + 1;
		if (place_block(s, cap)) {
			s->failed = trim_error_set(_TRIM_ERR_GENERIC,
			                           "out of memory sampling "
			                           "trims");
			return -1;
		}
	}
	/* Trims live in the unit square; clamp stray rounding. */
	x = x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
	y = y < 0.0 ? 0.0 : (y > 1.0 ? 1.0 : y);
	if (s->npts > 0 && same_point(&s->pt[s->npts - 1], x, y))
		return 0; /* consecutive duplicates carry nothing */
	s->pt[s->npts].x = x;
	s->pt[s->npts].y = y;
	s->npts++;
	return 0;
}

/* ------------------------------------------------------------------
 * Polylines: straight domain segments.
 * ---------------------------------------------------------------- */

static void
lerp2(const point_r2 *a, const point_r2 *b, REAL t, REAL *x, REAL *y)
{
	*x = a->x + (b->x - a->x) * t;
	*y = a->y + (b->y - a->y) * t;
}

/* Emit the points of (t0, t1] of segment ab, bisecting until the
 * surface chord is within CRT; x1 is the sample at t1 (exactly b at the
 * end, which a lerp to t = 1 need not give).  The point at t0 is out. */
static int
bisect_segment(struct sampler *s, const point_r2 *a, const point_r2 *b,
               REAL t0, struct sample *x0, REAL t1, struct sample *x1,
               int depth)
{
	REAL tm = 0.5 * (t0 + t1);
	struct sample xm;
	if (depth >= MAX_BISECT || chord_fits(s, x0, x1))
		return push_point(s, x1->q.x, x1->q.y);
	lerp2(a, b, tm, &xm.q.x, &xm.q.y);
	xm.have = 0;
	if (bisect_segment(s, a, b, t0, x0, tm, &xm, depth + 1))
		return -1;
	return bisect_segment(s, a, b, tm, &xm, t1, x1, depth + 1);
}

/* Emit segment ab's points after a (b included): pieces of equal
 * surface length (by the probes' chords, one probe per PROBE_PIECES
 * pieces on long segments, so that a surface stretching unevenly along
 * the segment still gets pieces that fit) aimed a little under CRT, so
 * that the bisection, which checks every chord, seldom has to split
 * one (a split piece costs a point and an evaluation more). */
#define PROBE_PIECES 16
#define MAX_PROBES 4096
#define PIECE_AIM 0.97

/* What a path's length probes need: the path (a segment, or a span of a
 * NURBS curve); first is the sample at
 * the path's start (evaluated by the probes unless the metric is exact),
 * last the one at the last probe (the path's end, up to rounding). */
struct length_probe {
	const point_r2 *a, *b;  /* a segment */
	REAL x0, x1;            /* or the span of the curve (s->pc) */
	struct sample *first, last;
};

/* The sample at parameter x of the curve being sampled (s->pc). */
static void
curve_sample(struct sampler *s, REAL x, struct sample *o)
{
	trim_curve_prepared_point(&s->pc, x, &o->q);
	o->have = 0;
}

/* The sample at probe i of np along lp's path. */
static void
probe_at(struct sampler *s, const struct length_probe *lp, int i, int np,
         struct sample *o)
{
	if (lp->a) {
		lerp2(lp->a, lp->b, (REAL)i / np, &o->q.x, &o->q.y);
		o->have = 0;
	} else {
		curve_sample(s, lp->x0 + (lp->x1 - lp->x0) * i / np, o);
	}
}

/* Cumulative surface length cl[0..np] at np + 1 equally spaced
 * parameters of lp's path (cl[0] = 0): in the exact metric when the
 * surface has one, else by surface chords. */
static void
probe_lengths(struct sampler *s, struct length_probe *lp, int np, REAL *cl)
{
	struct sample prev, cur;
	int i;
	cl[0] = 0.0;
	if (!s->exact)
		sample_at(s, lp->first);
	prev = *lp->first;
	for (i = 1; i <= np; i++) {
		probe_at(s, lp, i, np, &cur);
		cl[i] = cl[i - 1] +
		        (s->exact ? metric_length(s->metric, &prev.q, &cur.q)
		                  : dist3(sample_at(s, &prev), sample_at(s, &cur)));
		prev = cur;
	}
	lp->last = prev;
}

/* Parameter where the probes' length reaches target (*k: the probe
 * interval to start from, advanced), linear within an interval. */
static REAL
param_at(const REAL *cl, int np, REAL target, int *k)
{
	REAL d;
	while (*k < np - 1 && cl[*k + 1] < target)
		(*k)++;
	d = cl[*k + 1] - cl[*k];
	if (!(d > 0.0))
		return (REAL)*k / np;
	d = (target - cl[*k]) / d;
	d = d < 0.0 ? 0.0 : (d > 1.0 ? 1.0 : d);
	return (*k + d) / np;
}

/* Room for n entries in the sampler's length table (grown by doubling,
 * at most MAX_PROBES + 1); -1 with the error set when out of memory. */
static int
length_room(struct sampler *s, int n)
{
	REAL *p;
	int cap = s->ncl;
	if (n <= cap)
		return 0;
	cap = 2 * cap > n ? 2 * cap : n;
	cap = cap > MAX_PROBES + 1 ? MAX_PROBES + 1 : cap;
	if (!(p = realloc(s->cl, (size_t)cap * sizeof *p))) {
		s->failed = trim_error_set(_TRIM_ERR_GENERIC,
		                           "out of memory sampling trims");
		return -1;
	}
	s->cl = p;
	s->ncl = cap;
	return 0;
}

/* The pieces of about CRT along the path, with the table of cumulative
 * lengths they are placed by: *cl starts as the caller's table of *np + 1
 * entries; a path longer than PROBE_PIECES pieces a probe gets a finer
 * table (the sampler's, s->cl).  -1 with the error set when over budget
 * or out of memory. */
static double
piece_table(struct sampler *s, struct length_probe *lp, int *np, REAL **cl)
{
	double pieces;
	probe_lengths(s, lp, *np, *cl);
	pieces = ceil((*cl)[*np] / (PIECE_AIM * s->crt));
	if (over_budget(s, pieces))
		return -1.0;
	if (pieces > PROBE_PIECES * *np) {
		double want = ceil(pieces / PROBE_PIECES);
		*np = want > MAX_PROBES ? MAX_PROBES : (int)want;
		if (length_room(s, *np + 1))
			return -1.0;
		*cl = s->cl;
		probe_lengths(s, lp, *np, *cl);
		pieces = ceil((*cl)[*np] / (PIECE_AIM * s->crt));
	}
	return pieces;
}

/* The n pieces of segment ab after its first sample *x, up to the
 * sample *xb at b (left in *x). */
static int
sample_pieces(struct sampler *s, const struct length_probe *lp,
              const REAL *cl, int np, int n, struct sample *x,
              const struct sample *xb)
{
	struct sample prev = *x, cur;
	REAL t0 = 0.0;
	int i, k = 0;
	for (i = 1; i <= n; i++) {
		REAL t1 = 1.0;
		if (i == n)
			cur = *xb;
		else {
			t1 = param_at(cl, np, cl[np] * i / n, &k);
			t1 = t1 < t0 ? t0 : t1;
			lerp2(lp->a, lp->b, t1, &cur.q.x, &cur.q.y);
			cur.have = 0;
		}
		if (bisect_segment(s, lp->a, lp->b, t0, &prev, t1, &cur, 0))
			return -1;
		prev = cur;
		t0 = t1;
	}
	*x = prev;
	return 0;
}

/* Whether the interior knots of a direction leave the surface C1
 * (multiplicity below the degree). */
static int
knots_c1(const REAL *k, int deg, int ncp)
{
	int i = deg + 2, m;
	while (i <= ncp) {
		for (m = 1; i + m <= ncp && k[i + m] == k[i]; m++)
			;
		if (k[i] > k[deg + 1] && k[i] < k[ncp + 1] && m >= deg)
			return 0;
		i += m;
	}
	return 1;
}

/* The second-derivative bounds over the square (the largest of the
 * shared table's spans), or NULL when there is no table (no memory,
 * too many knots: then the probes measure every segment). */
static const trim_bound2 *
curvature(struct sampler *s)
{
	const nurbs_surface *nb = s->nurbs;
	Trim_error_t saved;
	int i, n;
	if (s->curv)
		return s->curv > 0 ? &s->m2 : NULL;
	s->curv = -1;
	if (!isfinite(s->lip[0]) || !isfinite(s->lip[1]))
		return NULL;
	/* Without a table the probes do the work and sampling succeeds:
	 * the table's error must not outlive it. */
	saved = *Trim_error_state();
	if (!s->bt) {
		if (!(s->bt = trim_bounds_shared(nb))) {
			*Trim_error_state() = saved;
			return NULL;
		}
		s->own_bt = 1;
	}
	n = s->bt->nsu * s->bt->nsv;
	memset(&s->m2, 0, sizeof s->m2);
	for (i = 0; i < n; i++)
		trim_bound2_max(&s->m2, &s->bt->span[i]);
	if (!isfinite(s->m2.muu + s->m2.muv + s->m2.mvv))
		return NULL;
	s->c1 = knots_c1(nb->ku, nb->degu, nb->ncpu) &&
	        knots_c1(nb->kv, nb->degv, nb->ncpv);
	s->curv = 1;
	return &s->m2;
}

/* Whether a break of b[1..n-1] lies strictly between lo and hi. */
static int
break_between(const REAL *b, int n, REAL lo, REAL hi)
{
	int c; /* the first break above lo */
	if (!(lo < hi))
		return 0;
	c = trim_index_below(b, n, lo) + 1;
	return c < n && b[c] < hi;
}

/* A bound of the surface length of segment ab whose computed chord is
 * c: along the segment g(t) = S(a + t (b - a)) has |g''| <= K (the
 * second-derivative bounds), so |g' - (g(1) - g(0))| <= K (t^2 + (1 -
 * t)^2) / 2 and, the mean of g' being the chord, the length is at most
 * sqrt(c^2 + 7 K^2 / 60) (Cauchy-Schwarz).  Only where g' is
 * Lipschitz: a C1 surface, or a segment within one knot span; HUGE_VAL
 * elsewhere and without bounds. */
static REAL
arc_bound(struct sampler *s, const point_r2 *a, const point_r2 *b, REAL c)
{
	const trim_bound2 *m = curvature(s);
	REAL dx = fabs(a->x - b->x), dy = fabs(a->y - b->y), k;
	if (!m)
		return HUGE_VAL;
	if (!s->c1 &&
	    (break_between(s->bt->bu, s->bt->nsu, fmin(a->x, b->x),
	                   fmax(a->x, b->x)) ||
	     break_between(s->bt->bv, s->bt->nsv, fmin(a->y, b->y),
	                   fmax(a->y, b->y))))
		return HUGE_VAL;
	k = m->muu * dx * dx + 2.0 * m->muv * dx * dy + m->mvv * dy * dy;
	c += s->noise;
	return sqrt(c * c + 7.0 / 60.0 * k * k);
}

/* Whether segment ab is one piece for the probes (their chords sum to
 * at most PIECE_AIM CRT), proved from its chord alone: the probes'
 * polyline is never longer than the arc.  Margins for the rounding of
 * the probes' chords and positions (a few units of roundoff in the
 * domain). */
static int
one_piece(struct sampler *s, struct sample *a, struct sample *b)
{
	REAL c = dist3(sample_at(s, a), sample_at(s, b));
	return arc_bound(s, &a->q, &b->q, c) + LENGTH_PROBES * chord_slack(s) <=
	       0.99 * PIECE_AIM * s->crt;
}

REAL
trim_sample_arc_bound(const nurbs_surface *nurbs, const point_r2 *a,
                      const point_r2 *b)
{
	struct sampler s;
	point_r3 pa, pb;
	REAL r;
	memset(&s, 0, sizeof s);
	s.nurbs = nurbs;
	lipschitz(nurbs, s.lip, &s.noise);
	trim_nurbs_point(nurbs, a->x, a->y, &pa);
	trim_nurbs_point(nurbs, b->x, b->y, &pb);
	r = arc_bound(&s, a, b, dist3(&pa, &pb));
	if (s.own_bt)
		trim_bounds_release(s.bt);
	return r;
}

/* Segment from the sample *x (its start, a) to b; *x becomes the sample
 * at b.  A segment the bound proves shorter than a piece is one piece
 * whose chord fits: its end is all it emits, and nothing is evaluated
 * (as the probes and the bisection would find). */
static int
sample_segment(struct sampler *s, struct sample *x, const point_r2 *b)
{
	REAL cl8[LENGTH_PROBES + 1], *cl = cl8;
	point_r2 a = x->q;
	struct length_probe lp = { &a, b, 0.0, 0.0,
	                           x, { { 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, 0 } };
	struct sample xb;
	int np = LENGTH_PROBES, rc;
	double pieces;
	sample_set(&xb, b->x, b->y);
	if (bound_within(s, &a, b, LENGTH_PROBES, PIECE_AIM * s->crt) ||
	    one_piece(s, x, &xb)) {
		/* the chord fits: one_piece's is shorter than a piece */
		if (over_budget(s, 1.0))
			return -1;
		*x = xb;
		return push_point(s, b->x, b->y);
	}
	pieces = piece_table(s, &lp, &np, &cl);
	if (pieces < 0.0)
		rc = -1;
	else {
		if (!(pieces >= 1.0))
			pieces = 1.0;
		reuse_point(&xb, &lp.last);
		rc = over_budget(s, pieces) ? -1
		                            : sample_pieces(s, &lp, cl, np,
		                                            (int)pieces, x,
		                                            &xb);
	}
	return rc;
}

static int
sample_polyline(struct sampler *s, const Trimming_curve_t *c)
{
	int n = c->num_vertices, i;
	const point_r2 *v = c->vertices;
	struct sample x;
	if (n < 1 || !v)
		return 0;
	/* A loop is closed whether or not it repeats its first point. */
	while (n > 1 && v[n].x == v[1].x && v[n].y == v[1].y)
		n--;
	if (push_point(s, v[1].x, v[1].y))
		return -1;
	sample_set(&x, v[1].x, v[1].y);
	for (i = 1; i <= n; i++) {
		const point_r2 *b = &v[i < n ? i + 1 : 1];
		if (v[i].x == b->x && v[i].y == b->y)
			continue;
		/* x is at v[i]: where the last segment ended */
		if (sample_segment(s, &x, b))
			return -1;
	}
	return 0;
}

/* ------------------------------------------------------------------
 * NURBS trims: curves in the domain.
 * ---------------------------------------------------------------- */

static int
bisect_curve(struct sampler *s, REAL x0, struct sample *a, REAL x1,
             struct sample *b, int depth)
{
	REAL xm = 0.5 * (x0 + x1);
	struct sample m;
	point_r2 qc;
	point_r3 pchord;
	int split;
	curve_sample(s, xm, &m);
	/* Chord length, and how far the polyline's midpoint maps from
	 * the curve's on the surface: the Lipschitz bound settles the
	 * tests without evaluating when the points are near in the
	 * domain, which is the rule once the pieces are short; the
	 * curve's midpoint on the surface is then only needed to split. */
	qc.x = 0.5 * (a->q.x + b->q.x);
	qc.y = 0.5 * (a->q.y + b->q.y);
	split = !chord_fits(s, a, b);
	if (!split && !surely_close(s, &m.q, &qc)) {
		surf(s, qc.x, qc.y, &pchord);
		split = dist3(sample_at(s, &m), &pchord) > s->crt;
	}
	if (depth >= MAX_BISECT || !split)
		return push_point(s, b->q.x, b->q.y);
	if (bisect_curve(s, x0, a, xm, &m, depth + 1))
		return -1;
	return bisect_curve(s, xm, &m, x1, b, depth + 1);
}

/* The n pieces of the span after its first sample *x (left at the
 * span's end). */
static int
curve_pieces(struct sampler *s, const struct length_probe *lp,
             const REAL *cl, int np, int n, struct sample *x)
{
	struct sample prev = *x, cur;
	REAL x0 = lp->x0, x1 = lp->x1, xa = x0;
	int i, k = 0;
	for (i = 1; i <= n; i++) {
		REAL xb = x1;
		if (i < n) {
			xb = x0 + (x1 - x0) * param_at(cl, np, cl[np] * i / n,
			                               &k);
			xb = xb < xa ? xa : xb;
		}
		/* The span's end is the last probe's point when the
		 * probes' parameter there is x1 itself. */
		if (i == n && x0 + (x1 - x0) * np / np == x1)
			cur = lp->last;
		else {
			curve_sample(s, xb, &cur);
			if (i == n)
				reuse_point(&cur, &lp->last);
		}
		if (bisect_curve(s, xa, &prev, xb, &cur, 0))
			return -1;
		prev = cur;
		xa = xb;
	}
	*x = prev;
	return 0;
}

/* A bound of the surface length of the span whose control points are
 * q[0..deg] (HUGE_VAL when a weight is not positive or there is no
 * bound): with positive weights, knot insertion and the rational de
 * Casteljau steps cut corners of the projected control polygon, which
 * shortens it in any norm, the metric's too (the larger of two norms,
 * one for each sign of ds dt), and the curve's surface length is at
 * most its length in the metric. */
static REAL
span_bound(const struct sampler *s, const point_r3 *q, int deg)
{
	REAL b = 0.0;
	int i;
	if (!isfinite(s->lip[0]) || !isfinite(s->lip[1]))
		return HUGE_VAL;
	for (i = 0; i <= deg; i++)
		if (!(q[i].z > 0.0) || !isfinite(q[i].x + q[i].y + q[i].z))
			return HUGE_VAL;
	for (i = 1; i <= deg; i++)
		b += sqrt(metric2(s, fabs(q[i].x - q[i - 1].x),
		                  fabs(q[i].y - q[i - 1].y)));
	return b;
}

/* The span's pieces when the bound proves the probes would ask for
 * no more than the least number: placed at equal parameter steps (the
 * probes, which would only place them by length, are skipped; the
 * bisection still checks every chord and midpoint). */
static int
even_pieces(struct sampler *s, REAL x0, REAL x1, int n, struct sample *x)
{
	struct sample prev = *x, cur;
	REAL xa = x0;
	int i;
	if (over_budget(s, n))
		return -1;
	for (i = 1; i <= n; i++) {
		REAL xb = i == n ? x1 : x0 + (x1 - x0) * i / n;
		curve_sample(s, xb, &cur);
		if (bisect_curve(s, xa, &prev, xb, &cur, 0))
			return -1;
		prev = cur;
		xa = xb;
	}
	*x = prev;
	return 0;
}

/* Sample [x0, x1] of curve c, one knot span whose control points are
 * q[0..deg], from its first sample *x (left at the span's end): pieces
 * of equal surface length as for polyline segments (at least 4 when
 * curved), then bisection where a chord or the curve's midpoint is off
 * by more than CRT.  A span the bound proves short enough for the
 * least number of pieces skips the probes. */
static int
sample_span(struct sampler *s, const nurbs_curve *c, const point_r3 *q,
            REAL x0, REAL x1, struct sample *x)
{
	REAL cl8[LENGTH_PROBES + 1], *cl = cl8;
	REAL least = c->deg > 1 ? 4.0 : 1.0;
	struct length_probe lp = { NULL, NULL, x0, x1,
	                           x, { { 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, 0 } };
	int np = LENGTH_PROBES, rc;
	double pieces;
	if (span_bound(s, q, c->deg) + np * chord_slack(s) <=
	    0.99 * least * PIECE_AIM * s->crt)
		return even_pieces(s, x0, x1, (int)least, x);
	pieces = piece_table(s, &lp, &np, &cl);
	if (pieces < 0.0)
		rc = -1;
	else {
		if (!(pieces >= least))
			pieces = least;
		rc = over_budget(s, pieces) ? -1
		                            : curve_pieces(s, &lp, cl, np,
		                                           (int)pieces, x);
	}
	return rc;
}

static int
sample_nurbs(struct sampler *s, const nurbs_curve *c)
{
	/* c is valid (trim-sample.h): counts, knots and range checked */
	REAL k0 = c->knot[c->deg + 1], k1 = c->knot[c->ncp + 1], prev;
	int i;
	struct sample x;
	trim_curve_prepare(&s->pc, c);
	curve_sample(s, 0.0, &x);
	if (push_point(s, x.q.x, x.q.y))
		return -1;
	prev = 0.0;
	for (i = c->deg + 2; i <= c->ncp + 1; i++) {
		REAL xk = (c->knot[i] - k0) / (k1 - k0);
		if (i == c->ncp + 1)
			xk = 1.0;
		if (!(xk > prev))
			continue;
		/* x is the sample at prev: where the last span ended */
		/* the span [knot[i - 1], knot[i]]: points i - 1 - deg on */
		if (sample_span(s, c, &c->cp[i - 1 - c->deg], prev, xk, &x))
			return -1;
		prev = xk;
	}
	return 0;
}

/* ------------------------------------------------------------------
 * The tree.
 * ---------------------------------------------------------------- */

static void
reverse_points(point_r2 *p, int n)
{
	int i;
	for (i = 0; i < n / 2; i++) {
		point_r2 t = p[i];
		p[i] = p[n - 1 - i];
		p[n - 1 - i] = t;
	}
}

/* Whether the loop turns back at b along the line it came on: a b and
 * b c point apart, and the end of the shorter lies within
 * SAME_POINT_TOL of the longer one's line.  Such a spike (a polyline
 * running on past a point and back, or out and back to one point) has
 * width zero, so it encloses nothing, and the cell cut cannot trace
 * it.  The test is on a distance, not an angle: the legs' directions
 * carry the rounding of their ends, which for legs 1e-5 long is more
 * than 1e-12 of a radian. */
static inline int
is_spike(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	REAL ux = b->x - a->x, uy = b->y - a->y;
	REAL vx = c->x - b->x, vy = c->y - b->y;
	REAL cross = ux * vy - uy * vx, dot = ux * vx + uy * vy;
	REAL lu = ux * ux + uy * uy, lv = vx * vx + vy * vy;
	return dot < 0.0 && cross * cross <= SAME_POINT_TOL * SAME_POINT_TOL *
	                                         (lu > lv ? lu : lv);
}

/* Drop the spikes of the loop pt[0..*n-1]: each tip, then again where
 * the point before it turns back in its turn; a spike out and back to
 * one point leaves that point once.  The seam (the last points and the
 * first) comes last, the start moving on as its points go, so that the
 * pass stays linear; there the last points that are the first one go
 * too (a loop is closed whether or not it repeats its start). */
static void
drop_spikes(point_r2 *pt, int *n)
{
	int m, b = 0, i, changed = 1;
	if (*n < 3)
		return;
	/* Most loops have none: the points before the first tip stay. */
	for (m = 2; m < *n && !is_spike(&pt[m - 2], &pt[m - 1], &pt[m]); m++)
		;
	for (i = m; i < *n; i++) {
		pt[m++] = pt[i];
		while (m >= 3 && is_spike(&pt[m - 3], &pt[m - 2], &pt[m - 1])) {
			pt[m - 2] = pt[m - 1];
			m--;
			if (same_point(&pt[m - 2], pt[m - 1].x, pt[m - 1].y))
				m--;
		}
	}
	while (changed && m - b >= 3) {
		if (is_spike(&pt[m - 2], &pt[m - 1], &pt[b]) ||
		    same_point(&pt[b], pt[m - 1].x, pt[m - 1].y))
			m--;
		else if (is_spike(&pt[m - 1], &pt[b], &pt[b + 1]))
			b++;
		else
			changed = 0;
	}
	if (b > 0)
		memmove(pt, pt + b, (size_t)(m - b) * sizeof *pt);
	*n = m - b;
}

static int
visit_curve(const Trimming_curve_t *c, int index, int depth, int parent,
            int active_inside, void *data)
{
	struct sampler *s = data;
	struct trim_loop *l = &s->loop[index];
	REAL area;
	l->curve = c;
	l->depth = depth;
	l->parent = parent;
	l->active_inside = active_inside;
	l->first = s->npts;
	if ((c->nurbs ? sample_nurbs(s, c->nurbs) : sample_polyline(s, c)))
		return s->failed ? s->failed : _TRIM_ERR_GENERIC;
	l = &s->loop[index]; /* the block may have moved */
	l->n = s->npts - l->first;
	drop_spikes(s->pt + l->first, &l->n);
	s->npts = l->first + l->n;
	area = l->n >= 3 ? trim_polygon_area(s->pt + l->first, l->n) : 0.0;
	if (area == 0.0) {
		/* Encloses nothing: drop its points. */
		s->npts = l->first;
		l->n = 0;
		return 0;
	}
	/* Active region on the left: active loops CCW, holes CW. */
	if ((area > 0.0) != (active_inside != 0))
		reverse_points(s->pt + l->first, l->n);
	s->nloops = index + 1;
	return 0;
}

/* The points grew by doubling, and they live through the whole
 * triangulation: give back the unused room (a shrinking realloc stays
 * in place) when it is worth a call, as it was up to half the buffer
 * and, at the first call on a small mesh, the largest slack in the
 * heap. */
static void
shrink_points(struct sampler *s)
{
	if (s->cap - s->npts >= 64)
		place_block(s, s->npts); /* failing only keeps the room */
}

int
trim_sample_tree(const nurbs_surface *nurbs, const Trimming_tree_t *tree,
                 REAL crt, struct trim_loops *out)
{
	return trim_sample_tree_table(nurbs, NULL, tree, crt, out);
}

int
trim_sample_tree_table(const nurbs_surface *nurbs, struct trim_bounds *bt,
                       const Trimming_tree_t *tree, REAL crt,
                       struct trim_loops *out)
{
	struct sampler s;
	int n, rc;
	memset(out, 0, sizeof *out);
	if (!(crt > 0.0) || !isfinite(crt))
		return trim_error_set(_TRIM_ERR_CRT,
		                      "CRT must be a positive number, not %g",
		                      crt);
	n = trim_tree_count(tree);
	if (n < 0)
		return _TRIM_ERR_GENERIC;
	memset(&s, 0, sizeof s);
	s.nurbs = nurbs;
	s.crt = crt;
	if ((s.bt = bt)) {
		s.lip[0] = bt->lip[0];
		s.lip[1] = bt->lip[1];
		s.lip[2] = bt->lip[2];
		s.noise = bt->lip_noise;
		s.exact = bt->exact;
		memcpy(s.metric, bt->metric, sizeof s.metric);
	} else {
		lipschitz(nurbs, s.lip, &s.noise);
		s.exact = exact_metric(nurbs, s.metric);
	}
	s.nrec = n > 0 ? n : 1;
	if (place_block(&s, 1024))
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "out of memory for %d trims", n);
	memset(s.loop, 0, (size_t)s.nrec * sizeof *s.loop);
	rc = trim_tree_walk(tree, visit_curve, &s);
	trim_curve_prepared_free(&s.pc);
	if (s.own_bt)
		trim_bounds_release(s.bt);
	free(s.cl);
	if (rc) {
		free(s.loop);
		return rc;
	}
	shrink_points(&s);
	out->nloops = n;
	out->loop = s.loop;
	out->npts = s.npts;
	out->pt = s.pt;
	out->root_holes = tree->holes ? TRUE : FALSE;
	return 0;
}

void
trim_loops_clear(struct trim_loops *loops)
{
	/* One block when trim_sample_tree made them (loop first). */
	free(loops->loop ? (void *)loops->loop : (void *)loops->pt);
	memset(loops, 0, sizeof *loops);
}
