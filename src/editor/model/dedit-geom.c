/* dedit-geom.c - exact 2D predicates (orientation, segment meeting, point
 * in polygon) for the editor's model.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The orientation sign follows the classic adaptive idea: evaluate the
 * determinant in double precision and trust its sign when it is larger
 * than a bound on the rounding error; otherwise evaluate it exactly as a
 * sum of doubles without rounding (an "expansion") and read the sign of
 * its largest component.  The exact path only runs for nearly collinear
 * points, which is rare, so it favours brevity over speed.
 */
#include "config.h"

#include <float.h>
#include <math.h>

#include "dedit-geom.h"

/* Error bound of the filter: (3 + 16 eps) eps with eps = DBL_EPSILON / 2,
 * the bound for this determinant evaluated as below. */
#define ORIENT_ERRBOUND ((3.0 + 16.0 * (DBL_EPSILON / 2)) * (DBL_EPSILON / 2))

/* a - b = *hi + *lo exactly. */
static void
two_diff(double a, double b, double *hi, double *lo)
{
	double x = a - b;
	double bv = a - x;
	double av = x + bv;
	*hi = x;
	*lo = (a - av) + (bv - b);
}

/* a + b = *hi + *lo exactly. */
static void
two_sum(double a, double b, double *hi, double *lo)
{
	double x = a + b;
	double bv = x - a;
	double av = x - bv;
	*hi = x;
	*lo = (a - av) + (b - bv);
}

/* Add b to the expansion e[0..*n-1] (non-overlapping, increasing
 * magnitude), dropping zero components; e has room for one more. */
static void
grow_expansion(double *e, int *n, double b)
{
	double q = b, h;
	int out = 0;

	for (int i = 0; i < *n; i++) {
		two_sum(q, e[i], &q, &h);
		if (h != 0.0)
			e[out++] = h;
	}
	if (q != 0.0 || out == 0)
		e[out++] = q;
	*n = out;
}

/* The exact sign of (bx-ax)(cy-ay) - (by-ay)(cx-ax). */
static int
orient_exact(point_r2 a, point_r2 b, point_r2 c)
{
	double d[4][2], e[40];
	int n = 0;

	two_diff(b.x, a.x, &d[0][0], &d[0][1]);
	two_diff(c.y, a.y, &d[1][0], &d[1][1]);
	two_diff(b.y, a.y, &d[2][0], &d[2][1]);
	two_diff(c.x, a.x, &d[3][0], &d[3][1]);
	/* Each of the eight partial products is exact as p + err (fma). */
	for (int i = 0; i < 2; i++) {
		for (int j = 0; j < 2; j++) {
			double p = d[0][i] * d[1][j];
			double q = d[2][i] * d[3][j];
			grow_expansion(e, &n, p);
			grow_expansion(e, &n, fma(d[0][i], d[1][j], -p));
			grow_expansion(e, &n, -q);
			grow_expansion(e, &n, -fma(d[2][i], d[3][j], -q));
		}
	}
	for (int i = n - 1; i >= 0; i--) {
		if (e[i] > 0.0)
			return 1;
		if (e[i] < 0.0)
			return -1;
	}
	return 0;
}

int
dedit_geom_orient(point_r2 a, point_r2 b, point_r2 c)
{
	double left = (b.x - a.x) * (c.y - a.y);
	double right = (b.y - a.y) * (c.x - a.x);
	double det = left - right;
	double bound = ORIENT_ERRBOUND * (fabs(left) + fabs(right));

	if (det > bound)
		return 1;
	if (-det > bound)
		return -1;
	if (left == 0.0 && right == 0.0)
		return 0;
	return orient_exact(a, b, c);
}

/* For p collinear with [a, b]: is p within the segment's bounding box? */
static int
within_box(point_r2 p, point_r2 a, point_r2 b)
{
	return fmin(a.x, b.x) <= p.x && p.x <= fmax(a.x, b.x)
	    && fmin(a.y, b.y) <= p.y && p.y <= fmax(a.y, b.y);
}

int
dedit_geom_segments_meet(point_r2 a, point_r2 b, point_r2 c, point_r2 d)
{
	/* Quick rejection by bounding boxes (exact comparisons). */
	if (fmax(a.x, b.x) < fmin(c.x, d.x) || fmax(c.x, d.x) < fmin(a.x, b.x)
	    || fmax(a.y, b.y) < fmin(c.y, d.y)
	    || fmax(c.y, d.y) < fmin(a.y, b.y))
		return 0;

	int o1 = dedit_geom_orient(a, b, c);
	int o2 = dedit_geom_orient(a, b, d);
	int o3 = dedit_geom_orient(c, d, a);
	int o4 = dedit_geom_orient(c, d, b);

	if (o1 * o2 < 0 && o3 * o4 < 0)
		return 1;
	return (o1 == 0 && within_box(c, a, b))
	    || (o2 == 0 && within_box(d, a, b))
	    || (o3 == 0 && within_box(a, c, d))
	    || (o4 == 0 && within_box(b, c, d));
}

point_r2
dedit_geom_meeting_point(point_r2 a, point_r2 b, point_r2 c, point_r2 d)
{
	double rx = b.x - a.x, ry = b.y - a.y;
	double sx = d.x - c.x, sy = d.y - c.y;
	double den = rx * sy - ry * sx;
	point_r2 p;

	if (den != 0.0) {
		double t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
		t = fmin(1.0, fmax(0.0, t));
		p.x = a.x + t * rx;
		p.y = a.y + t * ry;
		return p;
	}
	/* Parallel (collinear overlap or a touch): the middle of the end
	 * points that lie on the other segment. */
	double sxs = 0.0, sys = 0.0;
	int k = 0;
	const point_r2 cand[4] = { a, b, c, d };
	for (int i = 0; i < 4; i++) {
		point_r2 q = cand[i];
		int on = i < 2
		    ? dedit_geom_orient(c, d, q) == 0 && within_box(q, c, d)
		    : dedit_geom_orient(a, b, q) == 0 && within_box(q, a, b);
		if (on) {
			sxs += q.x;
			sys += q.y;
			k++;
		}
	}
	if (k == 0)
		return a;
	p.x = sxs / k;
	p.y = sys / k;
	return p;
}

int
dedit_geom_point_in_polygon(point_r2 p, const point_r2 *pts, int n)
{
	int inside = 0;

	for (int i = 0; i < n; i++) {
		point_r2 a = pts[i], b = pts[(i + 1) % n];
		int up = a.y <= p.y && p.y < b.y;
		int down = b.y <= p.y && p.y < a.y;

		if (a.x == b.x && a.y == b.y) {
			if (p.x == a.x && p.y == a.y)
				return 0;
			continue;
		}
		int o = (up || down || within_box(p, a, b))
		    ? dedit_geom_orient(a, b, p)
		    : 2;
		if (o == 0 && within_box(p, a, b))
			return 0;
		/* The edge crosses the horizontal line through p; count it
		 * when the crossing lies to the right of p. */
		if ((up && o > 0) || (down && o < 0))
			inside = !inside;
	}
	return inside ? 1 : -1;
}

double
dedit_geom_area2(const point_r2 *pts, int n)
{
	double s = 0.0;

	for (int i = 0; i < n; i++) {
		point_r2 a = pts[i], b = pts[(i + 1) % n];
		s += (a.x - pts[0].x) * (b.y - pts[0].y)
		    - (b.x - pts[0].x) * (a.y - pts[0].y);
	}
	return s;
}

double
dedit_geom_dist2_segment(point_r2 p, point_r2 a, point_r2 b, double *t)
{
	double dx = b.x - a.x, dy = b.y - a.y;
	double len2 = dx * dx + dy * dy;
	double u = 0.0;

	if (len2 > 0.0)
		u = fmin(1.0,
		    fmax(0.0, ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2));
	if (t)
		*t = u;
	double ex = a.x + u * dx - p.x, ey = a.y + u * dy - p.y;
	return ex * ex + ey * ey;
}
