/* predicates.h - exact geometric predicates for the tessellator (internal).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The triangulation decides every topological question (which side of a
 * trim a grid vertex lies on, which of two directions comes first around
 * a point, whether a point lies inside an ear) with these predicates, so
 * the answers are never wrong and never contradict each other: the sign
 * returned is the sign of the exact determinant of the double inputs.
 */
#ifndef TRIM_CORE_PREDICATES_H
#define TRIM_CORE_PREDICATES_H

#include <trim/trim-types.h>

#include <float.h>

/* The exact sign by floating-point expansions (the slow path). */
int trim_orient2d_exact(REAL ax, REAL ay, REAL bx, REAL by, REAL cx,
                        REAL cy);

/* Sign of the exact determinant
 *     | ax - cx   ay - cy |
 *     | bx - cx   by - cy |
 * +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 collinear.
 * Inputs must be finite and of magnitude below 1e150.  The filter is
 * inline (the triangulation calls it per vertex); only the rare
 * uncertain case pays a call. */
static inline int
trim_orient2d(REAL ax, REAL ay, REAL bx, REAL by, REAL cx, REAL cy)
{
	/* (3 + 16 eps) eps, eps = 2^-53: Shewchuk's bound for this form. */
	const double errbound = (3.0 + 16.0 * (DBL_EPSILON / 2)) *
	                        (DBL_EPSILON / 2);
	double l, r, det, sum;
	/* Points on one grid line (the common degenerate case of cut
	 * cells) are collinear without arithmetic. */
	if ((ax == bx && bx == cx) || (ay == by && by == cy))
		return 0;
	l = (ax - cx) * (by - cy);
	r = (ay - cy) * (bx - cx);
	det = l - r;
	if (l > 0.0) {
		if (r <= 0.0)
			return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
		sum = l + r;
	} else if (l < 0.0) {
		if (r >= 0.0)
			return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
		sum = -l - r;
	} else {
		/* l is exactly zero only if a factor is; then det = -r is
		 * the exact value up to one rounding of r, whose sign is
		 * right (a product of two exact differences can round to
		 * zero only by underflow). */
		if (r == 0.0)
			return trim_orient2d_exact(ax, ay, bx, by, cx, cy);
		return r > 0.0 ? -1 : 1;
	}
	if (det >= errbound * sum || -det >= errbound * sum)
		return det > 0.0 ? 1 : -1;
	return trim_orient2d_exact(ax, ay, bx, by, cx, cy);
}

/* The same for points (inline: the cell clipper calls it per vertex). */
static inline int
trim_orient2d_pt(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	return trim_orient2d(a->x, a->y, b->x, b->y, c->x, c->y);
}

/* How often the exact (slow) path has run in this thread, for tests. */
unsigned long trim_orient2d_exact_count(void);

#endif /* TRIM_CORE_PREDICATES_H */
