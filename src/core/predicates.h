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

/* Sign of the exact determinant
 *     | ax - cx   ay - cy |
 *     | bx - cx   by - cy |
 * +1 when a, b, c turn counter-clockwise, -1 clockwise, 0 collinear.
 * Inputs must be finite and of magnitude below 1e150. */
int trim_orient2d(REAL ax, REAL ay, REAL bx, REAL by, REAL cx, REAL cy);

/* The same for points (inline: the cell clipper calls it per vertex). */
static inline int
trim_orient2d_pt(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	return trim_orient2d(a->x, a->y, b->x, b->y, c->x, c->y);
}

/* How often the exact (slow) path has run in this thread, for tests. */
unsigned long trim_orient2d_exact_count(void);

#endif /* TRIM_CORE_PREDICATES_H */
