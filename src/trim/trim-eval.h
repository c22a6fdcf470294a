/* trim-eval.h - libtrim extensions beyond the 2.0 guide: surface
 * evaluation (owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 */
#ifndef TRIM_TRIM_EVAL_H
#define TRIM_TRIM_EVAL_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Point p and first partial derivatives ds = dS/ds, dt = dS/dt of the
 * surface at the DOMAIN point (s, t) of the unit square (mapped linearly
 * onto the knot range [ku[degu+1], ku[ncpu+1]] x [kv[degv+1],
 * kv[ncpv+1]]; values outside [0, 1] are clamped).  Any of p, ds, dt may
 * be NULL.  Rational surfaces of degree 1 to 32 in each direction,
 * clamped or unclamped knots.  The surface is assumed valid (as the
 * readers return it); a degree outside [1, 32] gives NaN. */
TRIM_API void Trim_nurbs_eval(const nurbs_surface *nurbs, REAL s, REAL t,
                              point_r3 *p, point_r3 *ds, point_r3 *dt);

/* Unit normal dS/ds x dS/dt at the domain point (s, t).  At a degenerate
 * point (a pole, a collapsed edge) it is the limit of the normal
 * approaching (s, t) from inside the domain; (0, 0, 1) only where the
 * surface degenerates all around. */
TRIM_API void Trim_nurbs_normal(const nurbs_surface *nurbs, REAL s, REAL t,
                                point_r3 *n);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_EVAL_H */
