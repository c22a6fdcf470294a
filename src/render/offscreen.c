/* offscreen.c - the public headless renderer (trim-render.h).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>

#include <trim/trim-core.h>
#include <trim/trim-render.h>

#include "core/error.h"
#include "render/render.h"

struct Trim_offscreen {
	trim_pixbuf *pb;
};

Trim_offscreen_t *
Trim_offscreen_new(int width, int height)
{
	Trim_offscreen_t *off = calloc(1, sizeof *off);
	if (!off) {
		trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
		return NULL;
	}
	off->pb = trim_pixbuf_new(width, height);
	if (!off->pb) {
		free(off);
		return NULL;
	}
	trim_pixbuf_clear(off->pb, 0);
	return off;
}

void
Trim_offscreen_free(Trim_offscreen_t *off)
{
	if (!off)
		return;
	trim_pixbuf_free(off->pb);
	free(off);
}

void
Trim_offscreen_clear(Trim_offscreen_t *off, BYTE r, BYTE g, BYTE b)
{
	if (off)
		trim_pixbuf_clear(off->pb,
		                  (uint32_t)r << 16 | (uint32_t)g << 8 | b);
}

int
Trim_offscreen_render(Trim_offscreen_t *off, Visual_par_t *vis,
                      Obj_attrib_t *attr, Trimmed_surface_t **vtsurf,
                      int nsurf, View_par_t *view)
{
	Obj_attrib_t def;
	trim_scene *sc;
	int err;
	if (!off)
		return trim_error_set(_TRIM_ERR_GENERIC, "no off-screen image");
	if (!attr) {
		Trim_default_attrib(&def);
		attr = &def;
	}
	err = trim_scene_new(vis, attr, vtsurf, nsurf, &sc);
	if (err)
		return err;
	err = trim_scene_render(sc, view, off->pb, 0, 0, off->pb->width,
	                        off->pb->height);
	trim_scene_free(sc);
	return err;
}

const unsigned int *
Trim_offscreen_pixels(const Trim_offscreen_t *off, int *width, int *height,
                      int *stride)
{
	if (!off)
		return NULL;
	if (width)
		*width = off->pb->width;
	if (height)
		*height = off->pb->height;
	if (stride)
		*stride = off->pb->stride;
	return off->pb->pixels;
}

int
Trim_offscreen_get_rgba(const Trim_offscreen_t *off, unsigned char *rgba)
{
	const trim_pixbuf *pb;
	int x, y;
	if (!off || !rgba)
		return trim_error_set(_TRIM_ERR_GENERIC, "NULL argument");
	pb = off->pb;
	for (y = 0; y < pb->height; y++) {
		const uint32_t *row = pb->pixels + (size_t)y * (pb->stride / 4);
		for (x = 0; x < pb->width; x++, rgba += 4) {
			rgba[0] = (unsigned char)(row[x] >> 16);
			rgba[1] = (unsigned char)(row[x] >> 8);
			rgba[2] = (unsigned char)row[x];
			rgba[3] = 255;
		}
	}
	return 0;
}

int
Trim_render_to_rgba(Visual_par_t *vis, Obj_attrib_t *attr,
                    Trimmed_surface_t **vtsurf, int nsurf, View_par_t *view,
                    int width, int height, const BYTE background[3],
                    unsigned char *rgba)
{
	Trim_offscreen_t *off;
	int err;
	if (!rgba)
		return trim_error_set(_TRIM_ERR_GENERIC, "NULL output buffer");
	off = Trim_offscreen_new(width, height);
	if (!off)
		return _TRIM_ERR_GENERIC;
	if (background)
		Trim_offscreen_clear(off, background[0], background[1],
		                     background[2]);
	err = Trim_offscreen_render(off, vis, attr, vtsurf, nsurf, view);
	if (!err)
		err = Trim_offscreen_get_rgba(off, rgba);
	Trim_offscreen_free(off);
	return err;
}
