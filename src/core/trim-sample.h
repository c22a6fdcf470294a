/* trim-sample.h - sampling the trimming curves against CRT (internal;
 * owner: tessellation).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every loop of the tree becomes a closed polygon whose consecutive
 * points, mapped onto the surface, are at most CRT apart.  Polylines keep
 * their points and get extra points on each segment; NURBS trims are
 * sampled adaptively so that both the chord between consecutive samples
 * and the deviation of the polyline from the curve at each piece's
 * midpoint (both measured on the surface) stay within CRT.
 */
#ifndef TRIM_CORE_TRIM_SAMPLE_H
#define TRIM_CORE_TRIM_SAMPLE_H

#include <trim/trim-types.h>

#include "core/tree.h"

/* The point budget: sampling that would need more points than this over
 * all loops fails with _TRIM_ERR_CRT instead of exhausting memory.  Two
 * million points (32 MB of domain points) is far beyond what an
 * interactive editor or any example needs. */
#define TRIM_SAMPLE_MAX_POINTS 2000000

/* Sample every loop of tree on surface nurbs with tolerance crt > 0 and
 * orient the loops (active region on the left).  The surface and the
 * tree must have passed validate.h's checks (trim_nurbs_validate,
 * trim_tree_validate), as the tessellation and Trim_tess_check make
 * sure: the sampler reads a curve's knots and points without checking
 * their counts again.  Loops with fewer than three distinct points or
 * zero area are kept with n = 0.  Returns 0, or _TRIM_ERR_CRT (crt <= 0
 * or over the budget), _TRIM_ERR_GENERIC (out of memory), error set; out
 * is then empty. */
int trim_sample_tree(const nurbs_surface *nurbs, const Trimming_tree_t *tree,
                     REAL crt, struct trim_loops *out);

/* The same with the surface's shared bounds table bt (bounds.h), which
 * the tessellator holds anyway: its Lipschitz bound and its bounds are
 * taken from there instead of worked out or looked up again.  bt NULL:
 * as trim_sample_tree. */
struct trim_bounds;
int trim_sample_tree_table(const nurbs_surface *nurbs,
                           struct trim_bounds *bt,
                           const Trimming_tree_t *tree, REAL crt,
                           struct trim_loops *out);

/* Bounds lip[0] >= |S_s|, lip[1] >= |S_t| and lip[2] >= |S_s . S_t|
 * over the unit square, from the control net, so that with dx = |a.x -
 * b.x|, dy = |a.y - b.y|, |S(a) - S(b)| <= lip[0] dx + lip[1] dy and
 * |S(a) - S(b)|^2 <= lip[0]^2 dx^2 + 2 lip[2] dx dy + lip[1]^2 dy^2;
 * HUGE_VAL for surfaces where no such bound follows (a knot of full
 * multiplicity inside).  The sampler uses them to skip surface
 * evaluations whose test it already decides. */
void trim_sample_lipschitz(const nurbs_surface *nurbs, REAL lip[3]);

/* The same and *noise, the rounding allowance of an evaluated chord that
 * goes with it (what the sampler and the bounds table keep). */
void trim_sample_lipschitz_noise(const nurbs_surface *nurbs, REAL lip[3],
                                 REAL *noise);

/* Whether the surface is affine on every knot span with one metric for
 * all, m = (|S_s|^2, S_s . S_t, |S_t|^2) in domain units (a plane at
 * constant speeds, or planes folded at knot lines): then the surface
 * length of a domain segment is sqrt(m0 ds^2 + 2 m1 ds dt + m2 dt^2),
 * which the sampler's length probes use instead of evaluating. */
int trim_sample_exact_metric(const nurbs_surface *nurbs, REAL m[3]);

/* A bound of the length of the surface curve S(a + t (b - a)), t in
 * [0, 1], from its chord and the second-derivative bounds of bounds.h:
 * what lets the sampler skip the length probes of a segment shorter
 * than a piece.  HUGE_VAL where it has none (a segment across a knot
 * line where the surface is not C1, no bounds table). */
REAL trim_sample_arc_bound(const nurbs_surface *nurbs, const point_r2 *a,
                           const point_r2 *b);

/* Free the arrays of loops (as trim_sample_tree made them: one block,
 * loop first and pt inside it) and zero it. */
void trim_loops_clear(struct trim_loops *loops);

#endif /* TRIM_CORE_TRIM_SAMPLE_H */
