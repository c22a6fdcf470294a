/* dedit-domain-private.h - what the domain view's painter and its editing
 * half (dedit-domain-edit.c) share.  Not for other files.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_DOMAIN_PRIVATE_H
#define DEDIT_DOMAIN_PRIVATE_H

#include "dedit-domain-view.h"
#include "model/dedit-snap.h"

G_BEGIN_DECLS

/* How a painter maps the unit square onto the target. */
typedef struct {
	double ox, oy; /* device position of (0, 0) */
	double s; /* device units per domain unit; v grows upwards */
	double px; /* one device pixel in domain units */
} Xform;

/* The screen's cached layers (dedit-domain-view.c). */
typedef struct _DeditDomainLayers DeditDomainLayers;
void dedit_domain_layers_free(DeditDomainLayers *layers);

/* What a button press started. */
typedef enum {
	DRAG_NONE,
	DRAG_PAN,
	DRAG_POINT, /* a vertex or control point */
	DRAG_MOVE, /* the selected loop, translated */
	DRAG_SCALE, /* ... scaled about its centre (Shift) */
	DRAG_ROTATE /* ... rotated about its centre (Ctrl) */
} DragKind;

struct _DeditDomainView {
	GtkDrawingArea parent_instance;

	DeditDocument *doc;
	gulong changed_id, geometry_id;
	double zoom; /* 1: the square fits the pane */
	double pan_x, pan_y; /* pixels */
	gboolean dragging;
	double drag_x, drag_y;
	gboolean hover;
	double hover_u, hover_v;
	DeditDomainLayers *layers; /* NULL until the first draw */
	double draw_ms; /* the last draw */
	guint paint_id; /* idle that paints a new tessellation at once */

	/* Editing */
	guint sel_loop; /* selected loop id, 0: none */
	int sel_point; /* selected point of it, -1: the loop itself */
	DragKind drag;
	point_r2 drag_from; /* domain point where the button went down */
	point_r2 drag_centre; /* of the loop, for scale and rotate */
	gboolean drawing; /* the "Draw loop" tool */
	GArray *draw_pts; /* point_r2 clicked so far */
	DeditSnapFlags snap;
	GPtrArray *problems; /* DeditProblem, from the last validation */
};

void dedit_domain_to_dev(
    const Xform *x, double u, double v, double *dx, double *dy);
void dedit_domain_view_xform(DeditDomainView *view, Xform *x);

/* The editing half: each returns TRUE when it used the event. */
gboolean dedit_domain_edit_press(DeditDomainView *view, GdkEventButton *ev);
gboolean dedit_domain_edit_release(DeditDomainView *view, GdkEventButton *ev);
gboolean dedit_domain_edit_motion(DeditDomainView *view, GdkEventMotion *ev);
gboolean dedit_domain_edit_key(DeditDomainView *view, GdkEventKey *ev);
/* Selection, control polygons, the loop being drawn, problems. */
void dedit_domain_edit_paint(
    DeditDomainView *view, cairo_t *cr, const Xform *x);
/* The model changed: drop a selection that went away, revalidate. */
void dedit_domain_edit_model_changed(DeditDomainView *view);
void dedit_domain_edit_class_init(GObjectClass *klass);
void dedit_domain_edit_finalize(DeditDomainView *view);

G_END_DECLS

#endif /* DEDIT_DOMAIN_PRIVATE_H */
