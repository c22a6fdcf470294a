/* dedit-domain-view.h - the parametric domain pane of the editor.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_DOMAIN_VIEW_H
#define DEDIT_DOMAIN_VIEW_H

#include <gtk/gtk.h>

#include "dedit-document.h"

G_BEGIN_DECLS

#define DEDIT_TYPE_DOMAIN_VIEW (dedit_domain_view_get_type())
G_DECLARE_FINAL_TYPE(
    DeditDomainView, dedit_domain_view, DEDIT, DOMAIN_VIEW, GtkDrawingArea)

GtkWidget *dedit_domain_view_new(void);
void dedit_domain_view_set_document(DeditDomainView *view, DeditDocument *doc);
/* Paint the whole domain (no zoom) into cr, width x height units: the
 * exports use this with PNG, SVG and PDF surfaces. */
void dedit_domain_view_paint_export(
    DeditDomainView *view, cairo_t *cr, int width, int height);
/* The same for a document, without a widget (headless output). */
void dedit_domain_paint(DeditDocument *doc, cairo_t *cr, int width, int height);
/* How long the last draw of the pane took, in ms. */
double dedit_domain_view_get_draw_ms(DeditDomainView *view);
/* Forget zoom and pan. */
void dedit_domain_view_reset_zoom(DeditDomainView *view);

/* ---- Editing (dedit-domain-edit.c) ----
 * Button 1 selects and drags a point (a polyline vertex or a NURBS
 * control point) or a loop (Shift: scale, Ctrl: rotate about its
 * centre); a double click on a segment inserts a point there; buttons 2
 * and 3 pan.  Every drag is one undo step of the document's model. */

/* What to snap dragged and drawn points to. */
void dedit_domain_view_set_snap(DeditDomainView *view, guint snap_flags);
/* The "Draw loop" tool: clicks add points; Enter or a click on the first
 * point closes the loop, Esc cancels it. */
void dedit_domain_view_set_drawing(DeditDomainView *view, gboolean on);
gboolean dedit_domain_view_get_drawing(DeditDomainView *view);
/* Close the loop being drawn (at least 3 points); FALSE if none. */
gboolean dedit_domain_view_finish_drawing(DeditDomainView *view);
/* The selection: loop id (0: none) and point index (-1: the loop). */
void dedit_domain_view_get_selection(
    DeditDomainView *view, guint *loop, int *point);
void dedit_domain_view_select(DeditDomainView *view, guint loop, int point);
/* Delete the selected point, or the selected loop; FALSE if nothing. */
gboolean dedit_domain_view_delete_selection(DeditDomainView *view);
/* Insert a point after the selected one (middle of its segment). */
gboolean dedit_domain_view_insert_point(DeditDomainView *view);
/* Problems found by the last validation (DeditProblem), borrowed. */
GPtrArray *dedit_domain_view_get_problems(DeditDomainView *view);
/* Widget coordinates of domain point (u, v), for tests. */
void dedit_domain_view_to_widget(
    DeditDomainView *view, double u, double v, double *x, double *y);

/* Where (u, v) lies in tn's trimming tree: TRUE if in the active region;
 * *depth is the number of loops around it (0: outside every loop). */
gboolean dedit_region_classify(
    const Trimmed_nurbs_t *tn, double u, double v, int *depth);
/* The user-visible name of a region (translated). */
const char *dedit_region_name(
    const Trimmed_nurbs_t *tn, gboolean active, int depth);
/* Sample a closed trimming loop into a polyline of *n points (g_free). */
double *dedit_loop_polyline(const Trimming_curve_t *c, int *n);

G_END_DECLS

#endif /* DEDIT_DOMAIN_VIEW_H */
