/* dedit-model.h - the document model of the Trim domain editor: the
 * trimming loops of one trimmed NURBS surface, the edits a person makes
 * to them, and their undo history.  No widgets: the GUI calls these.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * THE DOCUMENT is a surface (constant for the document's life), a flat
 * list of loops (dedit-loop.h; each with a stable id) and one flag,
 * "outside active".  The trimming tree is never edited by hand: it is
 * rebuilt from the geometry.  A loop's parent is the smallest loop that
 * contains it, its depth the number of loops around it.
 *
 * WHICH REGIONS ARE ACTIVE.  "Outside active" tells whether the region
 * outside every loop is part of the surface:
 *   - TRUE (the default, and the state of a new document made from an
 *     untrimmed surface): the whole unit square is active and each loop
 *     a person draws cuts a hole; a loop drawn inside a hole is an
 *     island, and so on.  The tree's root level has holes = 1.
 *   - FALSE: the outermost loops bound the active regions and everything
 *     outside them is removed (root holes = 0), the usual case for CAD
 *     data whose outer trim follows the boundary of a face.
 * A document read from a file keeps the file's root flag; "remove all
 * trims" sets the flag back to TRUE (the whole square active).  The GUI
 * may offer the flag as a toggle (dedit_model_set_outside_active()).
 * So a loop at depth d (0 for the outermost) is a hole when outside is
 * active and d is even, or outside is not active and d is odd.
 *
 * INDICES.  Loops are named by id (guint, never 0).  Point indices and
 * segment indices are 0-based: segment i joins point i to point i + 1
 * (the last joins the last point to the first).  The library's types
 * (Trimmed_nurbs_t) stay 1-based.
 *
 * EDITS.  Every edit is one undoable step.  A drag is framed by
 * dedit_model_begin_drag() / dedit_model_end_drag(): any number of edits
 * in between make one step.  A failed edit (bad id, bad index) sets
 * *error, changes nothing and adds no step.  After every change, the
 * notify callback runs (redraw, retessellate).
 */
#ifndef DEDIT_MODEL_MODEL_H
#define DEDIT_MODEL_MODEL_H

#include <glib.h>

#include <trim/trim-types.h>

#include "dedit-error.h"
#include "dedit-loop.h"

G_BEGIN_DECLS

typedef struct dedit_model DeditModel;

typedef void (*DeditModelNotify)(DeditModel *model, gpointer user_data);

/* ==== Documents ===================================================== */

/* A new document for surface (copied): no loops, the whole square
 * active.  NULL with *error set when the surface is not valid. */
DeditModel *dedit_model_new_from_surface(
    const nurbs_surface *surface, GError **error);

/* A new document holding a copy of tnurbs' surface and every loop of its
 * tree (ids 1, 2, ... in depth-first order), the root flag as "outside
 * active".  A polyline's last point is dropped when it repeats the first.
 * *tree_differs (may be NULL) is set to TRUE when the file's tree does
 * not match the one rebuilt from the geometry (a loop under the wrong
 * parent), which the GUI may want to mention. */
DeditModel *dedit_model_new_from_trimmed_nurbs(
    const Trimmed_nurbs_t *tnurbs, gboolean *tree_differs, GError **error);

void dedit_model_free(DeditModel *model);

/* Called after every change of the document (edits, drag updates, undo,
 * redo).  NULL removes it. */
void dedit_model_set_notify(
    DeditModel *model, DeditModelNotify notify, gpointer user_data);

/* Increases with every change; for caches of the GUI. */
guint64 dedit_model_revision(const DeditModel *model);

/* The surface; borrowed, valid as long as the model. */
const nurbs_surface *dedit_model_get_surface(const DeditModel *model);

/* ==== Reading the loops ============================================= */

int dedit_model_n_loops(const DeditModel *model);
/* Borrowed; valid until the next change of the model. */
const DeditLoop *dedit_model_loop_nth(const DeditModel *model, int i);
const DeditLoop *dedit_model_loop_by_id(const DeditModel *model, guint id);
/* Position of loop id in the list, -1 if none. */
int dedit_model_loop_index(const DeditModel *model, guint id);

gboolean dedit_model_get_outside_active(const DeditModel *model);

/* The rebuilt tree: depth (0 = outermost; -1 for an unknown id), parent
 * id (0 for a root), whether the loop bounds a hole. */
int dedit_model_loop_depth(DeditModel *model, guint id);
guint dedit_model_loop_parent(DeditModel *model, guint id);
gboolean dedit_model_loop_is_hole(DeditModel *model, guint id);

/* Is the domain point p active (part of the trimmed surface)? */
gboolean dedit_model_point_active(DeditModel *model, point_r2 p);

/* ==== Conversion ==================================================== */

/* A new Trimmed_nurbs_t (1-based arrays, as the library's readers make
 * them) with a copy of the surface and the tree rebuilt from the loops:
 * for tessellation and saving.  It shares nothing with the model, so it
 * may be handed to a worker thread.  Free it with
 * dedit_model_free_trimmed_nurbs() (every array is its own malloc()
 * block, so Trim_free_trimmed_nurbs() frees it as well).
 *
 * The model itself is not thread-safe: use it from one thread. */
Trimmed_nurbs_t *dedit_model_to_trimmed_nurbs(DeditModel *model);
void dedit_model_free_trimmed_nurbs(Trimmed_nurbs_t *tnurbs);

/* TRUE when the two documents hold equal surfaces, flags and loops (ids,
 * order and every number); the history is not compared. */
gboolean dedit_model_equal(const DeditModel *a, const DeditModel *b);

/* ==== Edits ========================================================= */

/* Move point index of loop id to p (polyline vertex or NURBS control
 * point; the two tied ends of a closed NURBS curve move together). */
gboolean dedit_model_move_point(
    DeditModel *model, guint id, int index, point_r2 p, GError **error);

/* Insert a point on segment seg of loop id at fraction f (0..1) of the
 * segment.  A polyline gets that point; a NURBS loop a knot, placed from
 * seg and f, which keeps the curve's shape.  *new_index (may be NULL)
 * receives the new point's index. */
gboolean dedit_model_insert_point(DeditModel *model, guint id, int seg,
    double f, int *new_index, GError **error);

/* Delete the points indices[0..n-1] (any order, repeats allowed) of loop
 * id.  A polyline that would be left with no point is deleted as a whole
 * (fewer than 3 are allowed, and reported by the validation).  A NURBS
 * loop must keep more control points than its degree, and the tied ends
 * of a closed curve cannot be deleted. */
gboolean dedit_model_delete_points(
    DeditModel *model, guint id, const int *indices, int n, GError **error);

gboolean dedit_model_delete_loop(DeditModel *model, guint id, GError **error);

/* Add a closed polyline through pts[0..n-1] (n >= 1, e.g. clicked
 * points; a last point equal to the first is dropped).  *id (may be
 * NULL) receives the new loop's id. */
gboolean dedit_model_add_polyline(
    DeditModel *model, const point_r2 *pts, int n, guint *id, GError **error);

/* Add a closed NURBS loop: control points pts[0..n-1] with weights
 * w[0..n-1], knots[0..nknots-1] (nknots = n + deg + 1). */
gboolean dedit_model_add_nurbs(DeditModel *model, int deg, int n,
    const point_r2 *pts, const double *w, int nknots, const double *knots,
    guint *id, GError **error);

/* Move by (dx, dy), scale by scale (> 0) and rotate by angle (radians,
 * counter-clockwise) loop id about its centre (dedit_loop_centre()).
 * Inside a drag the transform applies to the loop as it was when the
 * drag began, so the GUI passes the total motion since the button went
 * down, not increments. */
gboolean dedit_model_transform_loop(DeditModel *model, guint id, double dx,
    double dy, double scale, double angle, GError **error);

/* Set the weight (> 0) of control point index of NURBS loop id. */
gboolean dedit_model_set_weight(
    DeditModel *model, guint id, int index, double weight, GError **error);

/* Remove every loop; the whole square becomes active.  One step (none if
 * the document already had no loops and outside active). */
void dedit_model_clear_trims(DeditModel *model);

void dedit_model_set_outside_active(DeditModel *model, gboolean active);

/* ==== Drags ========================================================= */

/* Open a drag: edits until dedit_model_end_drag() make one undo step
 * named label (e.g. "Move point").  Drags do not nest: a begin while a
 * drag is open is ignored. */
void dedit_model_begin_drag(DeditModel *model, const char *label);
/* Close the drag; adds the step if anything changed. */
void dedit_model_end_drag(DeditModel *model);
/* Close the drag and put the document back as it was at its begin. */
void dedit_model_cancel_drag(DeditModel *model);
gboolean dedit_model_in_drag(const DeditModel *model);

/* ==== Undo and redo ================================================= */

gboolean dedit_model_can_undo(const DeditModel *model);
gboolean dedit_model_can_redo(const DeditModel *model);
/* Name of the step undo/redo would take back or repeat, or NULL. */
const char *dedit_model_undo_label(const DeditModel *model);
const char *dedit_model_redo_label(const DeditModel *model);
/* FALSE when there was nothing to undo/redo.  An open drag is ended
 * first. */
gboolean dedit_model_undo(DeditModel *model);
gboolean dedit_model_redo(DeditModel *model);

/* Unsaved changes?  Right through undo and redo: undoing back to the
 * saved state clears it, redoing past it sets it again. */
gboolean dedit_model_is_modified(const DeditModel *model);
/* Record the current state as the saved one (after a successful save). */
void dedit_model_mark_saved(DeditModel *model);
/* Mark the document as differing from every file (a recovered one). */
void dedit_model_mark_modified(DeditModel *model);

/* ==== Picking ======================================================= */

/* The point (of any loop) nearest p within tol; FALSE if none. */
gboolean dedit_model_pick_point(
    const DeditModel *model, point_r2 p, double tol, guint *id, int *index);
/* The segment of the control polygon / polyline nearest p within tol,
 * with the fraction *f of the nearest point along it. */
gboolean dedit_model_pick_segment(const DeditModel *model, point_r2 p,
    double tol, guint *id, int *seg, double *f);
/* The innermost loop whose curve passes within tol of p or that contains
 * p; 0 if none. */
guint dedit_model_pick_loop(DeditModel *model, point_r2 p, double tol);

G_END_DECLS

#endif /* DEDIT_MODEL_MODEL_H */
