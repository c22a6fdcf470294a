/* dedit-loop.h - one trimming loop of the editor's model: a closed
 * polyline or a closed NURBS curve, with a stable id.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Loops are shared between the document and its undo history, so a loop
 * that is in the history is never changed: the model copies a loop before
 * it edits it unless it holds the only reference (copy on write).  The
 * fields are public for reading (drawing, hit tests); only the model
 * writes them.
 *
 * Unlike the library's types, the arrays here are 0-BASED: pts[0..npts-1].
 */
#ifndef DEDIT_MODEL_LOOP_H
#define DEDIT_MODEL_LOOP_H

#include <glib.h>

#include <trim/trim-types.h>

G_BEGIN_DECLS

typedef enum {
	DEDIT_LOOP_POLYLINE = 0, /* pts are the vertices */
	DEDIT_LOOP_NURBS = 1 /* pts are the control points */
} DeditLoopKind;

typedef struct dedit_loop {
	guint id; /* stable: kept through edits, undo and redo */
	DeditLoopKind kind;
	int npts; /* vertices or control points */
	point_r2 *pts; /* [0..npts-1] */
	double *w; /* NURBS weights [0..npts-1]; NULL for a polyline */
	int deg; /* NURBS degree; 0 for a polyline */
	int nknots; /* NURBS knots, npts + deg + 1; 0 for a polyline */
	double *knots; /* [0..nknots-1], non-decreasing; NULL: polyline */

	/* Derived from the above by dedit_loop_update(): the closed polygon
	 * that stands for the loop in containment and validation (a polyline:
	 * its vertices without a repeated closing point; a NURBS curve: points
	 * of the curve), its bounding box and its area. */
	int nsamp;
	point_r2 *samp; /* [0..nsamp-1]; for a polyline, an own copy */
	int *samp_src; /* polyline: index in pts of each sample; NURBS:
	                  the control point with the most influence */
	point_r2 bmin, bmax;
	double area; /* absolute area of samp */

	gint ref; /* private: reference count */
} DeditLoop;

/* A new polyline loop with a copy of pts[0..n-1] (n >= 0). */
DeditLoop *dedit_loop_new_polyline(guint id, const point_r2 *pts, int n);

/* A new NURBS loop; FALSE-like NULL with *error set when the counts or
 * values are not a valid curve (deg >= 1, n > deg, nknots == n + deg + 1,
 * knots non-decreasing with a non-empty range, weights > 0). */
DeditLoop *dedit_loop_new_nurbs(guint id, int deg, int n, const point_r2 *pts,
    const double *w, int nknots, const double *knots, GError **error);

DeditLoop *dedit_loop_ref(DeditLoop *loop);
void dedit_loop_unref(DeditLoop *loop);

/* A deep copy with reference count 1 and the same id. */
DeditLoop *dedit_loop_copy(const DeditLoop *loop);

/* Recompute the derived fields after pts, w or knots changed. */
void dedit_loop_update(DeditLoop *loop);

/* TRUE when a and b hold the same id, kind and numbers (derived fields
 * are not compared: they follow from the others). */
gboolean dedit_loop_equal(const DeditLoop *a, const DeditLoop *b);

/* Point of a NURBS loop at parameter t (clamped to its range). */
point_r2 dedit_loop_nurbs_point(const DeditLoop *loop, double t);

/* The centre that scales and rotates are about: the mean of pts.  A
 * rotation or a scale about it leaves it where it is (the box's middle
 * would move), so that [ then ] gives the loop back but for rounding. */
point_r2 dedit_loop_centre(const DeditLoop *loop);

/* TRUE when the first and last control points (and weights) of a NURBS
 * loop coincide, so editing one end must move the other. */
gboolean dedit_loop_ends_tied(const DeditLoop *loop);

/* Edits in place (the caller owns the only reference); each calls
 * dedit_loop_update(). */
void dedit_loop_set_point(DeditLoop *loop, int index, point_r2 p);
/* Insert a point on segment seg (pts[seg] -> pts[seg + 1]) at fraction f:
 * a polyline gets the point itself; a NURBS loop gets a knot (Boehm's
 * insertion, which keeps the curve's shape).  Returns the new point's
 * index. */
int dedit_loop_insert(DeditLoop *loop, int seg, double f);
/* Remove the point at index (a NURBS loop also loses one knot). */
void dedit_loop_remove(DeditLoop *loop, int index);
/* p -> c + s R(angle) (p - c) + (dx, dy) for every point. */
void dedit_loop_transform(DeditLoop *loop, point_r2 c, double dx, double dy,
    double scale, double angle);

G_END_DECLS

#endif /* DEDIT_MODEL_LOOP_H */
