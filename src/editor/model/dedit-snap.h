/* dedit-snap.h - snapping a domain point to the grid, to knot lines and
 * to the border of the unit square.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each coordinate snaps on its own: x to the nearest vertical line
 * (grid line, knot line in u, border x = 0 or 1), y to the nearest
 * horizontal one, each only when that line is within the tolerance.  So
 * a point near a grid crossing snaps to the crossing, and a point near
 * one line slides along it.
 */
#ifndef DEDIT_MODEL_SNAP_H
#define DEDIT_MODEL_SNAP_H

#include <glib.h>

#include <trim/trim-types.h>

G_BEGIN_DECLS

typedef enum {
	DEDIT_SNAP_NONE = 0,
	DEDIT_SNAP_GRID = 1 << 0, /* grid lines (a step or a Grid_par_t) */
	DEDIT_SNAP_KNOTS = 1 << 1, /* the surface's knot lines */
	DEDIT_SNAP_BORDER = 1 << 2 /* the sides of the unit square */
} DeditSnapFlags;

/* What to snap to; the arrays are borrowed.  Grid lines come from grid
 * (a tessellation's iso-lines, 1-based u[1..nu], v[1..nv]) when it is
 * not NULL, else every multiple of step (> 0). */
typedef struct {
	DeditSnapFlags flags;
	double tol; /* largest distance a coordinate moves */
	double step; /* regular grid spacing, if grid is NULL */
	const Grid_par_t *grid; /* or NULL */
	const double *knots_u; /* [0..n_knots_u-1], mapped to [0, 1] */
	int n_knots_u;
	const double *knots_v;
	int n_knots_v;
} DeditSnap;

/* What snapped, per coordinate: one of the flags, or NONE. */
typedef struct {
	DeditSnapFlags x, y;
} DeditSnapResult;

/* Snap p by the settings; returns the snapped point, and in *result (may
 * be NULL) which kind of line each coordinate went to. */
point_r2 dedit_snap_point(
    const DeditSnap *snap, point_r2 p, DeditSnapResult *result);

/* The separate helpers: the nearest line within tol, or v itself.
 * *hit (may be NULL) tells whether it snapped. */
double dedit_snap_to_step(double v, double step, double tol, gboolean *hit);
double dedit_snap_to_values(
    double v, const double *values, int n, double tol, gboolean *hit);
double dedit_snap_to_border(double v, double tol, gboolean *hit);

/* The distinct knot values of a surface in direction u (dir 0) or v
 * (dir 1) inside its parameter range, mapped to [0, 1], ascending.  A
 * new array (g_free()); *n receives the count. */
double *dedit_snap_knot_lines(const nurbs_surface *surface, int dir, int *n);

G_END_DECLS

#endif /* DEDIT_MODEL_SNAP_H */
