/* dedit-export.c - write the mesh, the domain and the 3D view to files.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The domain goes through the same cairo painter as the screen, onto an
 * image, SVG or PDF surface: one drawing code, figures fit for teaching.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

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

/* Figures are written into a temporary name beside their file, then
 * renamed over it: a failed export never leaves half a file where a
 * good one was.  As the library's saves do (core/save.c), a symbolic
 * link keeps being one (its target is replaced), and what is neither a
 * regular file nor a directory (a FIFO, a device) is written in place,
 * never replaced by a file. */
struct export_file {
	char *target; /* path, or the file its links lead to */
	char *tmp;
	gboolean in_place;
};

static void
export_begin(struct export_file *f, const char *path)
{
	GStatBuf st;
	char *real = realpath(path, NULL);
	f->target = real ? g_strdup(real) : g_strdup(path);
	free(real);
	f->in_place = g_stat(f->target, &st) == 0 && !S_ISREG(st.st_mode) &&
	              !S_ISDIR(st.st_mode);
	if (f->in_place) {
		/* beside a device there may be no right to write */
		int fd;
		f->tmp = g_build_filename(g_get_tmp_dir(), "trim-export-XXXXXX",
		    NULL);
		if ((fd = g_mkstemp(f->tmp)) >= 0)
			close(fd);
	} else {
		f->tmp = g_strdup_printf("%s.tmp-%d", f->target, (int)getpid());
	}
}

/* Copy the file at from into the open descriptor fd. */
static gboolean
copy_into(const char *from, int fd)
{
	char *data = NULL;
	gsize len = 0, done = 0;
	gboolean ok = g_file_get_contents(from, &data, &len, NULL);
	while (ok && done < len) {
		ssize_t n = write(fd, data + done, len - done);
		if (n < 0 && errno == EINTR)
			continue;
		ok = n > 0;
		done += ok ? (gsize)n : 0;
	}
	g_free(data);
	return ok;
}

static gboolean
export_end(struct export_file *f, const char *path, gboolean ok,
    GError **error)
{
	if (ok && f->in_place) {
		int fd = g_open(f->target, O_WRONLY | O_APPEND, 0);
		ok = fd >= 0 && copy_into(f->tmp, fd);
		if (fd >= 0 && close(fd) != 0)
			ok = FALSE;
	} else if (ok) {
		ok = g_rename(f->tmp, f->target) == 0;
	}
	if (!ok && error && !*error)
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_FWRITE,
		    _("Cannot write “%s”: %s"), path, g_strerror(errno));
	g_unlink(f->tmp);
	g_free(f->tmp);
	g_free(f->target);
	return ok;
}

gboolean
dedit_export_domain(DeditDomainView *view, DeditExportKind kind,
    const char *path, GError **error)
{
	struct export_file f;
	cairo_surface_t *s;
	cairo_t *cr;
	cairo_status_t st;
	int size = kind == DEDIT_EXPORT_DOMAIN_PNG ? FIGURE_PX : FIGURE_PT;

	export_begin(&f, path);
	if (kind == DEDIT_EXPORT_DOMAIN_SVG)
		s = cairo_svg_surface_create(f.tmp, size, size);
	else if (kind == DEDIT_EXPORT_DOMAIN_PDF)
		s = cairo_pdf_surface_create(f.tmp, size, size);
	else
		s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, size, size);
	cr = cairo_create(s);
	dedit_domain_view_paint_export(view, cr, size, size);
	cairo_destroy(cr);
	if (kind == DEDIT_EXPORT_DOMAIN_PNG)
		st = cairo_surface_write_to_png(s, f.tmp);
	else {
		cairo_surface_finish(s);
		st = cairo_surface_status(s);
	}
	cairo_surface_destroy(s);
	return export_end(&f, path, cairo_ok(st, path, error), error);
}

gboolean
dedit_export_view_png(DeditSurfaceView *view, const char *path, GError **error)
{
	cairo_surface_t *s = dedit_surface_view_snapshot(view);
	struct export_file f;
	gboolean ok;

	if (!s) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_GENERIC,
		    _("The 3D view has not been drawn yet."));
		return FALSE;
	}
	export_begin(&f, path);
	ok = cairo_ok(cairo_surface_write_to_png(s, f.tmp), path, error);
	cairo_surface_destroy(s);
	return export_end(&f, path, ok, error);
}
