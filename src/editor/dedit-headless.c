/* dedit-headless.c - the editor's two panes rendered into one PNG, for a
 * machine without a display (`make demo` there, and the benchmark).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <string.h>

#include <cairo.h>
#include <glib/gi18n.h>
#include <trim/trim-ext.h>

#include "dedit-domain-view.h"
#include "dedit-headless.h"
#include "dedit-surface-view.h"

/* The shaded surface as a cairo image of w x h, or NULL. */
static cairo_surface_t *
render_surface(DeditDocument *doc, int mode, int w, int h)
{
	const DeditTess *t = dedit_document_get_tess(doc);
	Trimmed_surface_t *vt[1];
	Trim_offscreen_t *off;
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	const unsigned int *px;
	cairo_surface_t *s;
	int stride;

	if (!t || !t->tsurf || !(off = Trim_offscreen_new(w, h)))
		return NULL;
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	vis.mode = (Drawing_mode_t)mode;
	attr.color.c[0] = 240, attr.color.c[1] = 217, attr.color.c[2] = 168;
	memset(&view, 0, sizeof(view));
	dedit_view_frame_bbox(&view, &t->geom->bbox);
	vt[0] = t->tsurf;
	Trim_offscreen_clear(off, 0, 0, 0);
	Trim_offscreen_render(off, &vis, &attr, vt, 1, &view);
	px = Trim_offscreen_pixels(off, NULL, NULL, &stride);
	s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
	for (int y = 0; y < h; y++)
		memcpy(cairo_image_surface_get_data(s)
		        + (size_t)y * (size_t)cairo_image_surface_get_stride(s),
		    (const unsigned char *)px + (size_t)y * (size_t)stride,
		    (size_t)w * 4);
	cairo_surface_mark_dirty(s);
	Trim_offscreen_free(off);
	return s;
}

gboolean
dedit_headless_render(DeditDocument *doc, int mode, int width, int height,
    const char *out, GError **error)
{
	cairo_surface_t *img
	    = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
	cairo_surface_t *surf;
	cairo_t *cr = cairo_create(img);
	cairo_status_t st;
	int half = width / 2;

	dedit_document_wait(doc);
	dedit_domain_paint(doc, cr, half, height);
	surf = render_surface(doc, mode, width - half, height);
	if (surf) {
		cairo_set_source_surface(cr, surf, half, 0);
		cairo_paint(cr);
		cairo_surface_destroy(surf);
	}
	cairo_destroy(cr);
	st = cairo_surface_write_to_png(img, out);
	cairo_surface_destroy(img);
	if (st != CAIRO_STATUS_SUCCESS) {
		g_set_error(error, DEDIT_ERROR, _TRIM_ERR_FWRITE,
		    _("Cannot write “%s”: %s"), out,
		    cairo_status_to_string(st));
		return FALSE;
	}
	return TRUE;
}
