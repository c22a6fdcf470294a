/* validate.h - the rules a surface and a trimming tree must obey
 * (internal; owner: core io).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The readers check each value where they read it, so an error can name
 * its line and column; the checks that need a whole block (knot vectors,
 * closed NURBS loops, distinct polyline points) are shared here and also
 * used by the writers, so the library never writes a file it would refuse
 * to read.  The rules:
 *
 * surface  1 <= degree <= TRIM_MAX_DEGREE, ncp > degree, nk = ncp+deg+1,
 *          coordinates finite, weights finite and > 0, knots finite and
 *          non-decreasing, no knot repeated more than deg+1 times, none
 *          repeated deg+1 times inside the parameter range, and a
 *          parameter range [k[deg+1], k[ncp+1]] of positive length.
 * polyline at least 3 pairwise distinct points, all in [0,1] x [0,1].
 * NURBS    the same rules as a surface for its degree, knots and weights,
 *  trim    control points in [0,1] x [0,1] (so, by the convex hull
 *          property, the curve is too), and closed: its points at both
 *          ends of the parameter range agree within TRIM_CLOSED_TOL.
 * tree     flags 0 or 1; every subtree's flag is the negation of its
 *          parent level's; depth at most TRIM_MAX_TREE_DEPTH.  The
 *          geometric nesting of the loops is not verified.
 */
#ifndef TRIM_CORE_VALIDATE_H
#define TRIM_CORE_VALIDATE_H

#include <stddef.h>

#include <trim/trim-types.h>

#define TRIM_CLOSED_TOL 1e-9

/* A knot vector k[1..nk] (nk = ncp + deg + 1) for degree deg: 0 if
 * valid, else the index of the first offending knot, with why filled. */
int trim_knots_check(const REAL *k, int deg, int ncp, char *why, size_t n);

/* Most the weights of one surface or one trimming curve may differ by:
 * where one is 1e16 times another, double precision loses the lighter
 * control points altogether (the curve jumps between the heavy ones),
 * and a trim sampled at any CRT had points off the curve. */
#define TRIM_MAX_WEIGHT_RATIO 1e12

/* Fold weight w into [*lo, *hi], the weights seen so far (start them at
 * HUGE_VAL and 0): whether the range stays within TRIM_MAX_WEIGHT_RATIO. */
int trim_weight_in_range(REAL w, REAL *lo, REAL *hi);

/* Whether (x, y) lies in the closed unit square. */
int trim_in_unit_square(REAL x, REAL y);

/* Whether pts[1..n] holds at least 3 pairwise distinct points. */
int trim_polyline_distinct(const point_r2 *pts, int n);

/* Whether the NURBS trim c is closed (within TRIM_CLOSED_TOL); gap gets
 * the distance between its end points. */
int trim_curve_closed(const nurbs_curve *c, REAL *gap);

/* Point of the NURBS trim at parameter u in its knot range (a plain
 * rational de Boor evaluation; the eval module has the fast one). */
void trim_curve_eval_at(const nurbs_curve *c, REAL u, REAL *x, REAL *y);

/* Whole-object checks: 0, or the code with the error set (code is
 * _TRIM_ERR_GENERIC for a bad argument, as the writers report it). */
int trim_nurbs_validate(const nurbs_surface *s, int code);
int trim_tree_validate(const Trimming_tree_t *tree, int code);

#endif /* TRIM_CORE_VALIDATE_H */
