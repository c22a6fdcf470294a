/* dedit-snap.c - snapping domain points to lines.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>

#include "dedit-snap.h"

double
dedit_snap_to_step(double v, double step, double tol, gboolean *hit)
{
	gboolean ok = FALSE;

	if (step > 0.0 && isfinite(v)) {
		double s = round(v / step) * step;
		if (fabs(s - v) <= tol) {
			v = s;
			ok = TRUE;
		}
	}
	if (hit)
		*hit = ok;
	return v;
}

double
dedit_snap_to_values(
    double v, const double *values, int n, double tol, gboolean *hit)
{
	double best = v, dist = INFINITY;

	for (int i = 0; i < n; i++) {
		double d = fabs(values[i] - v);
		if (d <= tol && d < dist) {
			dist = d;
			best = values[i];
		}
	}
	if (hit)
		*hit = isfinite(dist);
	return best;
}

double
dedit_snap_to_border(double v, double tol, gboolean *hit)
{
	static const double sides[2] = { 0.0, 1.0 };

	return dedit_snap_to_values(v, sides, 2, tol, hit);
}

/* One coordinate: the nearest candidate line among the enabled kinds. */
static double
snap_coord(const DeditSnap *snap, double v, const double *grid_values,
    int ngrid, const double *knots, int nknots, DeditSnapFlags *what)
{
	double best = v, dist = INFINITY, c;
	gboolean hit = FALSE;

	*what = DEDIT_SNAP_NONE;
#define TRY(flag, expr)                                                        \
	do {                                                                   \
		c = (expr);                                                    \
		if (hit && fabs(c - v) < dist) {                               \
			dist = fabs(c - v);                                    \
			best = c;                                              \
			*what = (flag);                                        \
		}                                                              \
	} while (0)
	/* Order matters on ties: the border first, then knots, then grid. */
	if (snap->flags & DEDIT_SNAP_BORDER)
		TRY(DEDIT_SNAP_BORDER,
		    dedit_snap_to_border(v, snap->tol, &hit));
	if (snap->flags & DEDIT_SNAP_KNOTS)
		TRY(DEDIT_SNAP_KNOTS,
		    dedit_snap_to_values(v, knots, nknots, snap->tol, &hit));
	if ((snap->flags & DEDIT_SNAP_GRID) && grid_values)
		TRY(DEDIT_SNAP_GRID,
		    dedit_snap_to_values(
		        v, grid_values, ngrid, snap->tol, &hit));
	else if (snap->flags & DEDIT_SNAP_GRID)
		TRY(DEDIT_SNAP_GRID,
		    dedit_snap_to_step(v, snap->step, snap->tol, &hit));
#undef TRY
	return best;
}

point_r2
dedit_snap_point(const DeditSnap *snap, point_r2 p, DeditSnapResult *result)
{
	const Grid_par_t *g = snap->grid;
	DeditSnapResult r;
	point_r2 q;

	q.x = snap_coord(snap, p.x, g && g->u ? g->u + 1 : NULL, g ? g->nu : 0,
	    snap->knots_u, snap->n_knots_u, &r.x);
	q.y = snap_coord(snap, p.y, g && g->v ? g->v + 1 : NULL, g ? g->nv : 0,
	    snap->knots_v, snap->n_knots_v, &r.y);
	if (result)
		*result = r;
	return q;
}

double *
dedit_snap_knot_lines(const nurbs_surface *surface, int dir, int *n)
{
	int deg = dir ? surface->degv : surface->degu;
	int ncp = dir ? surface->ncpv : surface->ncpu;
	const REAL *k = dir ? surface->kv : surface->ku;
	/* 1-based: the range is [k[deg + 1], k[ncp + 1]]. */
	double lo = k[deg + 1], hi = k[ncp + 1];
	double *out = g_new(double, ncp - deg + 1);
	int count = 0;

	for (int i = deg + 1; i <= ncp + 1 && hi > lo; i++) {
		double t = (k[i] - lo) / (hi - lo);
		if (count == 0 || t > out[count - 1])
			out[count++] = t;
	}
	*n = count;
	return out;
}
