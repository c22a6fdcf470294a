/* dedit-surface-view.h - the shaded 3D surface pane of the editor.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_SURFACE_VIEW_H
#define DEDIT_SURFACE_VIEW_H

#include <gtk/gtk.h>

#include "dedit-document.h"

G_BEGIN_DECLS

#define DEDIT_TYPE_SURFACE_VIEW (dedit_surface_view_get_type())
G_DECLARE_FINAL_TYPE(
    DeditSurfaceView, dedit_surface_view, DEDIT, SURFACE_VIEW, GtkDrawingArea)

GtkWidget *dedit_surface_view_new(void);
void dedit_surface_view_set_document(
    DeditSurfaceView *view, DeditDocument *doc);
/* Drawing mode (Drawing_mode_t), light position in degrees, colour. */
void dedit_surface_view_set_mode(DeditSurfaceView *view, int mode);
int dedit_surface_view_get_mode(DeditSurfaceView *view);
void dedit_surface_view_set_light(
    DeditSurfaceView *view, double teta, double fi);
/* Light fixed to the viewer (_TRIM_COPSYS) or to the object. */
void dedit_surface_view_set_light_viewer(
    DeditSurfaceView *view, gboolean viewer);
void dedit_surface_view_set_colour(
    DeditSurfaceView *view, double r, double g, double b);
/* Mark the surface point over domain point (u, v), or none. */
void dedit_surface_view_set_mark(
    DeditSurfaceView *view, gboolean on, double u, double v);
/* Back to the guide's view of the whole surface. */
void dedit_surface_view_reset_view(DeditSurfaceView *view);
/* The guide's view of box bb (scene centre at its centre, centre of
 * projection at +2r in x and +r in z), framing its bounding sphere: the
 * pane's start view, and the headless render's. */
void dedit_view_frame_bbox(View_par_t *v, const Bbox_t *bb);
/* Why the X path is not used, or NULL when it is. */
const char *dedit_surface_view_get_fallback_reason(DeditSurfaceView *view);
/* The last frame as an image (a new reference), or NULL. */
cairo_surface_t *dedit_surface_view_snapshot(DeditSurfaceView *view);
/* TRUE once a frame of the current tessellation has been drawn. */
gboolean dedit_surface_view_snapshot_ready(DeditSurfaceView *view);
/* Time of the last frame, in milliseconds. */
double dedit_surface_view_get_render_ms(DeditSurfaceView *view);
/* The X window drawn into (0 in the fallback). */
unsigned long dedit_surface_view_get_xid(DeditSurfaceView *view);

G_END_DECLS

#endif /* DEDIT_SURFACE_VIEW_H */
