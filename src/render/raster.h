/* raster.h - triangle and line rasterisation into a trim_pixbuf
 * (internal; owner: render).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Screen space: x to the right, y down, in pixels; pixel (i, j) covers
 * [i, i+1) x [j, j+1) and is sampled at its centre.  Vertices are snapped
 * to 1/256 pixel and tested with exact integer edge functions and a
 * top-left rule, so triangles sharing an edge never leave a crack and
 * never draw a pixel twice.  Depth is q = 1/ze (larger is nearer), which is
 * affine in screen space; attributes are interpolated with q when the
 * triangle's depth varies enough for it to matter.
 *
 * Every call draws only the rows its band owns: row y belongs to thread
 * (y >> TRIM_RASTER_BAND_SHIFT) % nthreads.  Threads draw disjoint pixels
 * and each pixel sees the primitives in the same order, so the image does
 * not depend on the number of threads.
 */
#ifndef TRIM_RENDER_RASTER_H
#define TRIM_RENDER_RASTER_H

#include <math.h>
#include <stdint.h>

#include "render/render.h"

#define TRIM_RASTER_BAND_SHIFT 4
/* Vertices must lie within +-TRIM_RASTER_GUARD pixels of the origin;
 * callers clip larger triangles first. */
#define TRIM_RASTER_GUARD 262144.0f
#define TRIM_RASTER_LUT 1024 /* entries of the intensity -> colour table */

/* A vertex ready for the rasteriser. */
struct trim_rvert {
	float x, y; /* pixels */
	float q;    /* 1/depth */
	float a[3]; /* attributes (intensities or a normal) */
};

/* Whether v lies within the guard band (false for a NaN too). */
static inline int
trim_rvert_in_guard(const struct trim_rvert *v)
{
	return fabsf(v->x) < TRIM_RASTER_GUARD &&
	       fabsf(v->y) < TRIM_RASTER_GUARD;
}

enum trim_raster_kind {
	TRIM_RK_DEPTH,   /* hidden-line fill: depth pushed back, background */
	TRIM_RK_FLAT,    /* one colour per face */
	TRIM_RK_GOURAUD, /* a[0] front intensity, a[1] back, in LUT units */
	TRIM_RK_PHONG    /* a[0..2] normal */
};

enum trim_line_kind {
	TRIM_LK_WIRE,      /* constant colour, no depth test */
	TRIM_LK_DEPTHCUE,  /* intensity from depth, nearest wins */
	TRIM_LK_HIDDEN     /* constant colour, depth test */
};

/* Shading constants of one frame. */
struct trim_shade {
	uint32_t lut[TRIM_RASTER_LUT]; /* intensity -> 0xffRRGGBB */
	float lut_scale;               /* LUT index per unit of intensity */
	float color[3];                /* material colour, 0..255 */
	float ka, kd, ks;
	float light[3], view[3];       /* unit, towards light and viewer */
	float lv;                      /* light . view */
	float spec[TRIM_RASTER_LUT + 1]; /* x^gloss on [0, 1] */
	uint32_t line_color;           /* 0xffRRGGBB */
	uint32_t background;           /* 0xffRRGGBB */
	/* Depth cueing: intensity = dc_a - dc_b * depth, clamped to LUT. */
	float dc_a, dc_b;
	int persp_correct;             /* interpolate with 1/q when needed */
};

/* Where and what one thread draws. */
struct trim_raster {
	uint32_t *pix;
	float *depth;
	int pitch;              /* pixels per row */
	int x0, y0, x1, y1;     /* clip rectangle, x1/y1 exclusive */
	int thread, nthreads;
	const struct trim_shade *sh;
};

/* Draw triangle v0 v1 v2 (any winding).  Two-sided: the face is "front"
 * when it winds counter-clockwise on the screen, as seen by the viewer;
 * flat[0]/flat[1] are the colours of its front and back (TRIM_RK_FLAT). */
void trim_raster_triangle(const struct trim_raster *rs,
                          enum trim_raster_kind kind,
                          const struct trim_rvert *v0,
                          const struct trim_rvert *v1,
                          const struct trim_rvert *v2,
                          const uint32_t flat[2]);

/* Draw a line from a to b (a[0] of the vertices is unused). */
void trim_raster_line(const struct trim_raster *rs, enum trim_line_kind kind,
                      const struct trim_rvert *a, const struct trim_rvert *b);

/* True when row y belongs to this thread. */
static inline int
trim_raster_owns(const struct trim_raster *rs, int y)
{
	return ((y >> TRIM_RASTER_BAND_SHIFT) % rs->nthreads) == rs->thread;
}

#endif /* TRIM_RENDER_RASTER_H */
