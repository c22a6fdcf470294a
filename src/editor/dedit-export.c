/* dedit-export.c - write the mesh, the domain and the 3D view to files.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The domain goes through the same cairo painter as the screen, onto an
 * image, SVG or PDF surface: one drawing code, figures fit for teaching.
 */
#include "config.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <glib/gi18n.h>
#include <glib/gstdio.h>

#include "dedit-export.h"

/* Figure size: points for SVG and PDF, pixels for PNG. */
#define FIGURE_PT 480
#define FIGURE_PX 1200

const char *
dedit_export_suffix(DeditExportKind kind)
{
	switch (kind) {
	case DEDIT_EXPORT_OBJ:
		return ".obj";
	case DEDIT_EXPORT_DOMAIN_SVG:
		return ".svg";
	case DEDIT_EXPORT_DOMAIN_PDF:
		return ".pdf";
	default:
		return ".png";
	}
}

gboolean
dedit_export_obj(DeditDocument *doc, const char *path, GError **error)
{
	const DeditTess *t = dedit_document_get_tess(doc);

	if (!t || !t->tsurf || !t->tsurf->surface.pt) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_GENERIC,
		    _("There is no mesh to export: the tessellation "
		      "failed or has not finished."));
		return FALSE;
	}
	Trim_error_clear();
	Trim_save_mbj(t->tsurf, (char *)path);
	if (Trim_error_number()) {
		g_set_error(error, DEDIT_ERROR, Trim_error_number(), "%s",
		    Trim_error_msg());
		return FALSE;
	}
	return TRUE;
}

static gboolean
cairo_ok(cairo_status_t st, const char *path, GError **error)
{
	if (st == CAIRO_STATUS_SUCCESS)
		return TRUE;
	g_set_error(error, DEDIT_ERROR, _TRIM_ERR_FWRITE,
	    _("Cannot write “%s”: %s"), path, cairo_status_to_string(st));
	return FALSE;
}

/* Write into a temporary name beside path, then rename: a failed export
 * never leaves half a file where a good one was. */
static char *
temp_name(const char *path)
{
	return g_strdup_printf("%s.tmp-%d", path, (int)getpid());
}

static gboolean
finish(const char *tmp, const char *path, gboolean ok, GError **error)
{
	if (ok && g_rename(tmp, path) != 0) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_FWRITE,
		    _("Cannot write “%s”: %s"), path, g_strerror(errno));
		ok = FALSE;
	}
	if (!ok)
		g_unlink(tmp);
	return ok;
}

gboolean
dedit_export_domain(DeditDomainView *view, DeditExportKind kind,
    const char *path, GError **error)
{
	char *tmp = temp_name(path);
	cairo_surface_t *s;
	cairo_t *cr;
	cairo_status_t st;
	int size = kind == DEDIT_EXPORT_DOMAIN_PNG ? FIGURE_PX : FIGURE_PT;
	gboolean ok;

	if (kind == DEDIT_EXPORT_DOMAIN_SVG)
		s = cairo_svg_surface_create(tmp, size, size);
	else if (kind == DEDIT_EXPORT_DOMAIN_PDF)
		s = cairo_pdf_surface_create(tmp, size, size);
	else
		s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, size, size);
	cr = cairo_create(s);
	dedit_domain_view_paint_export(view, cr, size, size);
	cairo_destroy(cr);
	if (kind == DEDIT_EXPORT_DOMAIN_PNG)
		st = cairo_surface_write_to_png(s, tmp);
	else {
		cairo_surface_finish(s);
		st = cairo_surface_status(s);
	}
	cairo_surface_destroy(s);
	ok = finish(tmp, path, cairo_ok(st, path, error), error);
	g_free(tmp);
	return ok;
}

gboolean
dedit_export_view_png(DeditSurfaceView *view, const char *path, GError **error)
{
	cairo_surface_t *s = dedit_surface_view_snapshot(view);
	char *tmp;
	gboolean ok;

	if (!s) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_GENERIC,
		    _("The 3D view has not been drawn yet."));
		return FALSE;
	}
	tmp = temp_name(path);
	ok = cairo_ok(cairo_surface_write_to_png(s, tmp), path, error);
	ok = finish(tmp, path, ok, error);
	cairo_surface_destroy(s);
	g_free(tmp);
	return ok;
}
