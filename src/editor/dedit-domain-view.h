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
/* Forget zoom and pan. */
void dedit_domain_view_reset_zoom(DeditDomainView *view);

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
