/* predicates.c - exact orientation test by floating-point expansions.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The fast path evaluates the determinant in doubles and trusts its sign
 * when it exceeds a forward error bound (Shewchuk's ccwerrboundA).  When
 * it does not, the determinant is expanded into its six products, each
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

int
trim_orient2d_exact(REAL ax, REAL ay, REAL bx, REAL by, REAL cx, REAL cy)
{
	return orient_exact(ax, ay, bx, by, cx, cy);
}

unsigned long
trim_orient2d_exact_count(void)
{
	return exact_runs;
}
