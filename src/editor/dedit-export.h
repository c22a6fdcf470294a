/* dedit-export.h - exports of the editor: OBJ mesh, domain figures
 * (PNG, SVG, PDF) and the 3D view (PNG).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_EXPORT_H
#define DEDIT_EXPORT_H

#include "dedit-document.h"
#include "dedit-domain-view.h"
#include "dedit-surface-view.h"

G_BEGIN_DECLS

typedef enum {
	DEDIT_EXPORT_OBJ,
	DEDIT_EXPORT_DOMAIN_PNG,
	DEDIT_EXPORT_DOMAIN_SVG,
	DEDIT_EXPORT_DOMAIN_PDF,
	DEDIT_EXPORT_VIEW_PNG
} DeditExportKind;

/* The usual file name suffix of an export, e.g. ".svg". */
const char *dedit_export_suffix(DeditExportKind kind);

gboolean dedit_export_obj(DeditDocument *doc, const char *path, GError **error);
gboolean dedit_export_domain(DeditDomainView *view, DeditExportKind kind,
    const char *path, GError **error);
gboolean dedit_export_view_png(
    DeditSurfaceView *view, const char *path, GError **error);

G_END_DECLS

#endif /* DEDIT_EXPORT_H */
