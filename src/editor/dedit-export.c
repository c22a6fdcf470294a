/* dedit-export.c - write the mesh, the domain and the 3D view to files.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The domain goes through the same cairo painter as the screen, onto an
 * image, SVG or PDF surface: one drawing code, figures fit for teaching.
 * Every file is saved through the library's atomic save.
 */
#include "config.h"

#include <errno.h>

#include <stdio.h>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <glib/gi18n.h>
#include <trim/trim-io.h>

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

/* Where cairo writes: the save's stream, and the errno of its first
 * failed write (cairo itself only knows "error while writing"). */
struct sink {
	FILE *f;
	int err;
};

static gboolean
cairo_ok(cairo_status_t st, const struct sink *k, const char *path,
    GError **error)
{
	if (st == CAIRO_STATUS_SUCCESS)
		return TRUE;
	g_set_error(error, DEDIT_ERROR, _TRIM_ERR_FWRITE,
	    _("Cannot write “%s”: %s"), path,
	    st == CAIRO_STATUS_WRITE_ERROR && k->err ? g_strerror(k->err)
	                                             : cairo_status_to_string(st));
	return FALSE;
}

/* Figures are saved by the library's rules (Trim_save_open): a failed
 * export never leaves half a file where a good one was, and a symbolic
 * link keeps being one.  A FIFO or a device is written in place, as
 * cairo draws: a failure there leaves what was already sent (a pipe
 * cannot take it back).  cairo writes into the save's stream. */
static cairo_status_t
write_stream(void *closure, const unsigned char *data, unsigned int len)
{
	struct sink *k = closure;

	errno = 0;
	if (fwrite(data, 1, len, k->f) == len)
		return CAIRO_STATUS_SUCCESS;
	if (!k->err)
		k->err = errno ? errno : EIO;
	return CAIRO_STATUS_WRITE_ERROR;
}

/* The library's error (which names the file) as the export's. */
static void
save_failed(GError **error)
{
	g_set_error(error, DEDIT_ERROR, Trim_error_number(),
	    _("Cannot save the figure: %s"), Trim_error_msg());
}

static Trim_save_t *
export_open(const char *path, GError **error)
{
	Trim_save_t *save = Trim_save_open(path, "wb");

	if (!save)
		save_failed(error);
	return save;
}

/* Put the figure in place when ok; the error names what failed, cairo
 * (already in *error) or the save. */
static gboolean
export_close(Trim_save_t *save, gboolean ok, GError **error)
{
	if (Trim_save_close(save, ok) == 0)
		return TRUE;
	if (ok)
		save_failed(error);
	return FALSE;
}

gboolean
dedit_export_domain(DeditDomainView *view, DeditExportKind kind,
    const char *path, GError **error)
{
	Trim_save_t *save = export_open(path, error);
	struct sink k = { Trim_save_stream(save), 0 };
	cairo_surface_t *s;
	cairo_t *cr;
	cairo_status_t st;
	int size = kind == DEDIT_EXPORT_DOMAIN_PNG ? FIGURE_PX : FIGURE_PT;

	if (!save)
		return FALSE;
	if (kind == DEDIT_EXPORT_DOMAIN_SVG)
		s = cairo_svg_surface_create_for_stream(write_stream, &k, size,
		    size);
	else if (kind == DEDIT_EXPORT_DOMAIN_PDF)
		s = cairo_pdf_surface_create_for_stream(write_stream, &k, size,
		    size);
	else
		s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, size, size);
	cr = cairo_create(s);
	dedit_domain_view_paint_export(view, cr, size, size);
	cairo_destroy(cr);
	if (kind == DEDIT_EXPORT_DOMAIN_PNG)
		st = cairo_surface_write_to_png_stream(s, write_stream, &k);
	else {
		cairo_surface_finish(s);
		st = cairo_surface_status(s);
	}
	cairo_surface_destroy(s);
	return export_close(save, cairo_ok(st, &k, path, error), error);
}

gboolean
dedit_export_view_png(DeditSurfaceView *view, const char *path, GError **error)
{
	cairo_surface_t *s = dedit_surface_view_snapshot(view);
	struct sink k = { NULL, 0 };
	Trim_save_t *save;
	gboolean ok;

	if (!s) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_GENERIC,
		    _("The 3D view has not been drawn yet."));
		return FALSE;
	}
	if (!(save = export_open(path, error))) {
		cairo_surface_destroy(s);
		return FALSE;
	}
	k.f = Trim_save_stream(save);
	ok = cairo_ok(cairo_surface_write_to_png_stream(s, write_stream, &k),
	    &k, path, error);
	cairo_surface_destroy(s);
	return export_close(save, ok, error);
}
