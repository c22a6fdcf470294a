/* nurbs-eval.h - evaluation of NURBS surfaces and trimming curves
 * (internal; owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * All parameters are DOMAIN parameters: (s, t) in the unit square, mapped
 * linearly onto the knot range [ku[degu+1], ku[ncpu+1]] x [...].
 * Derivatives are with respect to s and t (so they include the factor of
 * the knot range), which is what the tessellation bounds need.
 */
#ifndef TRIM_CORE_NURBS_EVAL_H
#define TRIM_CORE_NURBS_EVAL_H

#include <trim/trim-types.h>

/* Surface point at (s, t). */
void trim_nurbs_point(const nurbs_surface *nurbs, REAL s, REAL t,
                      point_r3 *p);

/* Point and first partials S_s, S_t at (s, t); ds or dt may be NULL. */
void trim_nurbs_deriv1(const nurbs_surface *nurbs, REAL s, REAL t,
                       point_r3 *p, point_r3 *ds, point_r3 *dt);

/* Unit normal (S_s x S_t normalised) at (s, t).  At a degenerate point
 * (collapsed edge, pole, S_s parallel to S_t) it falls back to the limit
 * normal from nearby points, and to (0, 0, 1) only for a surface that
 * degenerates everywhere around (s, t). */
void trim_nurbs_normal(const nurbs_surface *nurbs, REAL s, REAL t,
                       point_r3 *n);

/* Point (and derivative, may be NULL) of a NURBS trimming curve at its
 * parameter x in [0, 1] mapped onto [knot[deg+1], knot[ncp+1]]. */
void trim_curve_point(const nurbs_curve *c, REAL x, point_r2 *p,
                      point_r2 *dp);

#endif /* TRIM_CORE_NURBS_EVAL_H */
