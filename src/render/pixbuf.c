/* pixbuf.c - the renderer's 32-bit pixel buffer and z-buffer.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>

#include "core/error.h"
#include "render/render.h"

/* Larger buffers than this are surely a bad argument, not a window. */
#define PIXBUF_MAX_SIDE 16384

trim_pixbuf *
trim_pixbuf_new(int width, int height)
{
	trim_pixbuf *pb;
	size_t n;
	if (width <= 0 || height <= 0 || width > PIXBUF_MAX_SIDE ||
	    height > PIXBUF_MAX_SIDE) {
		trim_error_set(_TRIM_ERR_GENERIC,
		               "pixel buffer size %dx%d is not valid "
		               "(1..%d on each side)",
		               width, height, PIXBUF_MAX_SIDE);
		return NULL;
	}
	n = (size_t)width * (size_t)height;
	pb = calloc(1, sizeof *pb);
	if (pb) {
		pb->pixels = calloc(n, sizeof *pb->pixels);
		pb->depth = calloc(n, sizeof *pb->depth);
	}
	if (!pb || !pb->pixels || !pb->depth) {
		trim_pixbuf_free(pb);
		trim_error_set(_TRIM_ERR_GENERIC,
		               "out of memory for a %dx%d pixel buffer", width,
		               height);
		return NULL;
	}
	pb->width = width;
	pb->height = height;
	pb->stride = 4 * width;
	return pb;
}

void
trim_pixbuf_free(trim_pixbuf *pb)
{
	if (!pb)
		return;
	free(pb->pixels);
	free(pb->depth);
	free(pb);
}

void
trim_pixbuf_clear(trim_pixbuf *pb, uint32_t rgb)
{
	size_t i, n;
	if (!pb)
		return;
	rgb &= 0xffffffu;
	n = (size_t)pb->width * (size_t)pb->height;
	for (i = 0; i < n; i++) {
		pb->pixels[i] = rgb;
		pb->depth[i] = 0.0f;
	}
	pb->background = rgb;
}
