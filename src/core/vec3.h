/* vec3.h - the few operations on point_r3, and the pair of doubles,
 * that the evaluator and the mapping share (internal; owner: core
 * eval).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_VEC3_H
#define TRIM_CORE_VEC3_H

#include <math.h>

#include <trim/trim-types.h>

/* Two doubles worked on together, for sums done two coordinates at a
 * time (GCC vector extensions: SSE2 on x86-64, plain pairs elsewhere);
 * each lane does the scalar code's operations, so the values are the
 * scalar ones.  may_alias and aligned(8), so that a pair loads two
 * coordinates of a point or a homogeneous control point in place. */
typedef double trim_pair
    __attribute__((vector_size(16), aligned(8), may_alias));

static inline REAL
trim_dot3(const point_r3 *a, const point_r3 *b)
{
	return a->x * b->x + a->y * b->y + a->z * b->z;
}

static inline REAL
trim_norm3(const point_r3 *a)
{
	return sqrt(trim_dot3(a, a));
}

/* o = a x b (o may not be a or b). */
static inline void
trim_cross3(const point_r3 *a, const point_r3 *b, point_r3 *o)
{
	o->x = a->y * b->z - a->z * b->y;
	o->y = a->z * b->x - a->x * b->z;
	o->z = a->x * b->y - a->y * b->x;
}

/* o = a - b. */
static inline void
trim_sub3(const point_r3 *a, const point_r3 *b, point_r3 *o)
{
	o->x = a->x - b->x;
	o->y = a->y - b->y;
	o->z = a->z - b->z;
}

#endif /* TRIM_CORE_VEC3_H */
