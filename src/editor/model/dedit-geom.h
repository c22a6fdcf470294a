/* dedit-geom.h - exact 2D predicates of the editor's model: orientation,
 * segment intersection, point in polygon.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The validation and the containment that rebuilds the trimming tree both
 * ask yes/no questions about floating-point coordinates ("do these two
 * segments touch?", "is this point inside that loop?").  Answered with
 * plain double arithmetic, nearly degenerate cases come out differently
 * from one call to the next and a tree can flicker while a point is
 * dragged, so the sign of the orientation determinant is computed exactly
 * (a floating-point filter first, exact expansions when it cannot decide).
 */
#ifndef DEDIT_MODEL_GEOM_H
#define DEDIT_MODEL_GEOM_H

#include <trim/trim-types.h>

/* The exact sign of the orientation of the triangle (a, b, c): +1 when c
 * lies to the left of the directed line a->b (counter-clockwise), -1 to
 * the right, 0 when the three points are collinear. */
int dedit_geom_orient(point_r2 a, point_r2 b, point_r2 c);

/* TRUE when the closed segments [a, b] and [c, d] share at least one
 * point (a proper crossing, a touch at an end point, or a collinear
 * overlap).  Exact. */
int dedit_geom_segments_meet(point_r2 a, point_r2 b, point_r2 c, point_r2 d);

/* An approximate common point of two segments that meet (for showing
 * where): the crossing point, or for collinear overlaps the middle of the
 * overlap. */
point_r2 dedit_geom_meeting_point(
    point_r2 a, point_r2 b, point_r2 c, point_r2 d);

/* Where p is with respect to the closed polygon pts[0..n-1] (the last
 * point joins the first): +1 inside, -1 outside, 0 on its boundary.
 * Even-odd rule, exact. */
int dedit_geom_point_in_polygon(point_r2 p, const point_r2 *pts, int n);

/* Twice the signed area of the polygon pts[0..n-1] (positive when
 * counter-clockwise).  Plain floating point. */
double dedit_geom_area2(const point_r2 *pts, int n);

/* Squared distance from p to the segment [a, b]; *t receives the
 * parameter of the nearest point (0 at a, 1 at b). */
double dedit_geom_dist2_segment(point_r2 p, point_r2 a, point_r2 b, double *t);

#endif /* DEDIT_MODEL_GEOM_H */
