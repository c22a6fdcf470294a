/* predicates.c - exact orientation test by floating-point expansions.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The fast path evaluates the determinant in doubles and trusts its sign
 * when it exceeds a forward error bound (Shewchuk's ccwerrboundA).  When
 * it does not and the coordinate differences are exact (the common case:
 * nearby points), the two products of differences are split exactly
 * (Dekker) and subtracted into a four-component expansion.  Otherwise
 * the determinant is expanded into its six products, each
 * product is split exactly into two doubles with fma(), and the twelve
 * terms are summed into a non-overlapping expansion (Knuth's TwoSum, the
 * "grow expansion" of Shewchuk 1997), whose most significant non-zero
 * component carries the exact sign.  No step rounds, so the sign is exact
 * as long as no product underflows, which coordinates of the unit square
 * (or anything above 1e-140) guarantee.
 */
#include "config.h"

#include <float.h>
#include <math.h>

#include "core/predicates.h"

static _Thread_local unsigned long exact_runs;

/* a + b = x + y exactly, with x = fl(a + b). */
static inline void
two_sum(double a, double b, double *x, double *y)
{
	double s = a + b;
	double bv = s - a;
	double av = s - bv;
	*x = s;
	*y = (a - av) + (b - bv);
}

/* Add b to the expansion e[0..n-1] (increasing magnitude); the result
 * has n + 1 components, written back to e.  Returns the new length. */
static int
grow_expansion(double *e, int n, double b)
{
	double q = b, hi, lo;
	int i;
	for (i = 0; i < n; i++) {
		two_sum(q, e[i], &hi, &lo);
		e[i] = lo;
		q = hi;
	}
	e[n] = q;
	return n + 1;
}

/* Add the exact product x*y (two components) to the expansion. */
static int
add_product(double *e, int n, double x, double y)
{
	double p = x * y;
	double err = fma(x, y, -p);
	n = grow_expansion(e, n, err);
	return grow_expansion(e, n, p);
}

static int
orient_exact(double ax, double ay, double bx, double by, double cx,
             double cy)
{
	/* det = ax by - ax cy - cx by - ay bx + ay cx + cy bx; the cx cy
	 * terms of the expanded form cancel. */
	double e[12];
	int n = 0, i;
	exact_runs++;
	n = add_product(e, n, ax, by);
	n = add_product(e, n, -ax, cy);
	n = add_product(e, n, -cx, by);
	n = add_product(e, n, -ay, bx);
	n = add_product(e, n, ay, cx);
	n = add_product(e, n, cy, bx);
	for (i = n - 1; i >= 0; i--)
		if (e[i] != 0.0)
			return e[i] > 0.0 ? 1 : -1;
	return 0;
}

/* a - b = x + y exactly, with x = fl(a - b). */
static inline void
two_diff(double a, double b, double *x, double *y)
{
	double s = a - b;
	double bv = a - s;
	double av = s + bv;
	*x = s;
	*y = (a - av) + (bv - b);
}

/* a * b = x + y exactly, with x = fl(a * b): Dekker's product of the
 * 26-bit halves, each partial product exact (so a contracted fma
 * changes nothing).  Needs |a|, |b| below 2^996. */
static inline void
two_product(double a, double b, double *x, double *y)
{
	const double splitter = 134217729.0; /* 2^27 + 1 */
	double p = a * b, c, ah, al, bh, bl;
	c = splitter * a;
	ah = c - (c - a);
	al = a - ah;
	c = splitter * b;
	bh = c - (c - b);
	bl = b - bh;
	*x = p;
	*y = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
}

/* The sign of the determinant when the four differences are exact
 * doubles (nearby points, the usual uncertain case): then it is
 * l - r with l, r exact products, a four-component expansion.  Returns
 * 2 when a difference rounded, for the full expansion. */
static int
orient_exact_diffs(double ax, double ay, double bx, double by, double cx,
                   double cy)
{
	double acx, acy, bcx, bcy, t0, t1, t2, t3, l1, l0, r1, r0;
	double i, j, x0, x1, x2, x3, z;
	two_diff(ax, cx, &acx, &t0);
	two_diff(ay, cy, &acy, &t1);
	two_diff(bx, cx, &bcx, &t2);
	two_diff(by, cy, &bcy, &t3);
	if (t0 != 0.0 || t1 != 0.0 || t2 != 0.0 || t3 != 0.0)
		return 2;
	two_product(acx, bcy, &l1, &l0);
	two_product(acy, bcx, &r1, &r0);
	/* (l1 + l0) - (r1 + r0) as x3 + x2 + x1 + x0, non-overlapping,
	 * by Shewchuk's Two_Two_Diff; the largest non-zero component
	 * carries the sign. */
	two_diff(l0, r0, &i, &x0);
	two_sum(l1, i, &j, &z);
	two_diff(z, r1, &i, &x1);
	two_sum(j, i, &x3, &x2);
	if (x3 != 0.0)
		return x3 > 0.0 ? 1 : -1;
	if (x2 != 0.0)
		return x2 > 0.0 ? 1 : -1;
	if (x1 != 0.0)
		return x1 > 0.0 ? 1 : -1;
	return x0 > 0.0 ? 1 : (x0 < 0.0 ? -1 : 0);
}

int
trim_orient2d_exact(REAL ax, REAL ay, REAL bx, REAL by, REAL cx, REAL cy)
{
	int s = orient_exact_diffs(ax, ay, bx, by, cx, cy);
	if (s != 2) {
		exact_runs++;
		return s;
	}
	return orient_exact(ax, ay, bx, by, cx, cy);
}

unsigned long
trim_orient2d_exact_count(void)
{
	return exact_runs;
}
