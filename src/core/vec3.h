/* vec3.h - the few operations on point_r3 that the evaluator and the
 * mapping share (internal; owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_VEC3_H
#define TRIM_CORE_VEC3_H

#include <math.h>

#include <trim/trim-types.h>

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
