/* bounds.h - certified bounds of the second derivatives of a NURBS
 * surface, per knot span, from its rational Bezier pieces
 * (internal; owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each knot span of the surface is a rational Bezier patch (knot
 * insertion by blossoming, "The NURBS Book" ch. 5).  Over a Bezier patch
 * with homogeneous control points (w P, w), translated so that P is
 * centred at c with radius R = max |P - c|, and with A = w (S - c):
 *   |A_uu| <= p (p-1) / L_u^2 max |second differences of w (P - c)|,
 * likewise for the first and mixed differences and for the weight w,
 * and w >= w_min (the least weight: w is a convex combination).  The
 * quotient rule S = A / w then gives
 *   |S_u|  <= (|A_u| + |w_u| R) / w_min,
 *   |S_uu| <= (|A_uu| + 2 |w_u| |S_u| + |w_uu| R) / w_min,
 *   |S_uv| <= (|A_uv| + |w_u| |S_v| + |w_v| |S_u| + |w_uv| R) / w_min,
 * a guarantee for rational and polynomial surfaces alike (for equal
 * weights it is the usual second-difference bound).  Bounds get tighter
 * on smaller patches, so a span is split into sub-rectangles and each is
 * bounded on its own sub-patch.  All lengths are domain lengths (the unit
 * square), so the bounds are for S_ss, S_st, S_tt.
 */
#ifndef TRIM_CORE_BOUNDS_H
#define TRIM_CORE_BOUNDS_H

#include <math.h>
#include <pthread.h>

#include <trim/trim-types.h>

#include "core/grid.h"

/* The larger of two bounds, a NaN counting as infinite: a bound that
 * could not be computed bounds nothing, and must not be dropped (as
 * fmax() would) or certify anything. */
static inline REAL
trim_bound_max(REAL a, REAL b)
{
	if (isnan(a) || isnan(b))
		return HUGE_VAL;
	return a > b ? a : b;
}

/* acc = the larger of acc and m, term by term (trim_bound_max). */
static inline void
trim_bound2_max(trim_bound2 *acc, const trim_bound2 *m)
{
	acc->muu = trim_bound_max(acc->muu, m->muu);
	acc->muv = trim_bound_max(acc->muv, m->muv);
	acc->mvv = trim_bound_max(acc->mvv, m->mvv);
}

/* The FMM deviation bound (h^2 Muu + 2 h k Muv + k^2 Mvv) / 8 of an
 * h x k cell with second-derivative bounds m. */
static inline REAL
trim_bound_deviation(const trim_bound2 *m, REAL h, REAL k)
{
	return (h * h * m->muu + 2.0 * h * k * m->muv + k * k * m->mvv) / 8.0;
}

/* Second-derivative bounds over [s0,s1] x [t0,t1], computed on the
 * Bezier sub-patch of that very rectangle (the tightest this module
 * offers).  A rectangle crossing knot lines gets the largest bound of
 * its pieces, which is certified only where the surface is C1 across
 * them (interior multiplicity < degree).  Returns 0, or an error code
 * (error set) for an invalid surface or no memory. */
int trim_bounds_rect_exact(const nurbs_surface *nurbs, REAL s0, REAL s1,
    REAL t0, REAL t1, trim_bound2 *b);

/* A table of bounds: every knot span split into sub x sub rectangles,
 * each bounded on its own sub-patch.  Build it once per surface; lookups
 * are then cheap. */
struct trim_bounds {
	int nsu, nsv; /* knot spans (distinct knot intervals) */
	REAL *bu, *bv; /* span breaks in domain units, [0..nsu], [0..nsv] */
	int sub; /* sub-rectangles per span and direction */
	REAL *sbu, *sbv; /* their breaks, [0..nsu*sub], [0..nsv*sub] */
	trim_bound2 *rect; /* [(I * sub + a) * (nsv * sub) + J * sub + b] */
	int rect_nan; /* some bound of rect is NaN (else plain maxima do) */
	trim_bound2 *span; /* [I * nsv + J], the max over its rectangles */
	struct trim_grid_aid *aid; /* for grid planning (grid.h) */
	/* The sampler's Lipschitz bound of the surface and its rounding
	 * allowance (trim_sample_lipschitz_noise), made once with the
	 * table instead of once a tessellation. */
	REAL lip[3], lip_noise;
	/* trim_sample_exact_metric()'s answer, made with the table too */
	int exact;
	REAL metric[3];
	int refs; /* references, for trim_bounds_shared() tables */
	/* The last adaptive grid planned on this table, for the next
	 * tessellation at the same SRT (planning costs as much as a small
	 * mesh, and an editor retessellates with new trims and the same
	 * surface and SRT).  Guarded by memo_lock; see
	 * trim_bounds_grid_get(). */
	pthread_mutex_t memo_lock;
	Grid_par_t memo_grid; /* nu == 0: none yet */
	REAL memo_srt;
	int memo_fu, memo_fv;
};

/* The distinct knot values of a direction (0: u, 1: v) mapped to the
 * unit square, increasing, first 0 and last 1, into a new array (caller
 * frees) of *n + 1 values (*n spans).  NULL (error set) on no memory. */
REAL *trim_bounds_breaks(const nurbs_surface *nurbs, int dir, int *n);

/* New table, or NULL (error set: _TRIM_ERR_GRID when a direction has
 * more than _TRIM_MAXISO distinct knots, as no grid could hold them).
 * sub <= 0 picks a default (8, less for surfaces with many spans: about
 * 48 rectangles a direction at most). */
struct trim_bounds *trim_bounds_new(const nurbs_surface *nurbs, int sub);
void trim_bounds_free(struct trim_bounds *b);

/* The default table of nurbs (as trim_bounds_new(nurbs, 0)), shared:
 * taken from a small thread-safe cache keyed by the surface's contents
 * (degrees, knots, control points; not its address), or built and kept
 * there.  Read-only; give it back with trim_bounds_release(), never
 * trim_bounds_free().  NULL (error set) as trim_bounds_new. */
struct trim_bounds *trim_bounds_shared(const nurbs_surface *nurbs);
void trim_bounds_release(struct trim_bounds *b);

/* The grid trim_grid_adaptive_refined(t, srt, ...) gave last time, if
 * srt is the same: 1 and g allocated (trim_grid_alloc) and filled, *fu,
 * *fv set; 0 when there is none; -1 out of memory (error set).  Put a
 * successful plan there with trim_bounds_grid_put().  Both are safe on
 * a table shared between threads (the memo is the one part of a shared
 * table that changes, under its lock). */
int trim_bounds_grid_get(struct trim_bounds *t, REAL srt, Grid_par_t *g,
    int *fu, int *fv);
void trim_bounds_grid_put(struct trim_bounds *t, REAL srt,
    const Grid_par_t *g, int fu, int fv);

/* Bounds over [s0,s1] x [t0,t1] from the table: the largest over the
 * sub-rectangles it overlaps, by exact comparison with their breaks (so
 * a cell between grid lines that are breaks stays in its rectangle; see
 * trim_bounds_rect_exact for cells crossing knots). */
void trim_bounds_lookup(const struct trim_bounds *b, REAL s0, REAL s1, REAL t0,
    REAL t1, trim_bound2 *m);

/* trim_bounds_lookup in two steps, for many cells of one grid: the
 * sub-rectangles [lo, hi] that [x0, x1] overlaps in direction dir (0 u,
 * 1 v), found once per grid column and row, then the bound over the
 * sub-rectangles [a0, a1] x [c0, c1]. */
void trim_bounds_range(const struct trim_bounds *b, int dir, REAL x0, REAL x1,
    int *lo, int *hi);
void trim_bounds_lookup_range(const struct trim_bounds *b, int a0, int a1,
    int c0, int c1, trim_bound2 *m);

/* trim_bounds_range for the nx intervals [x[k], x[k+1]] of increasing
 * values x[0..nx] (the lines of a grid), into r[2k] (lo), r[2k+1] (hi):
 * the same ranges, found by one walk along the breaks instead of a
 * search per interval. */
void trim_bounds_ranges(const struct trim_bounds *b, int dir, const REAL *x,
    int nx, int *r);

#endif /* TRIM_CORE_BOUNDS_H */
