/* render.h - the software renderer's interface to the layers above it
 * (internal; owner: render).  No X11 here.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The renderer draws a list of tessellated surfaces into a pixel buffer
 * that it owns; x11/ and the editor only borrow the pixels to show them.
 */
#ifndef TRIM_RENDER_RENDER_H
#define TRIM_RENDER_RENDER_H

#include <stdint.h>

#include <trim/trim-types.h>

/* A 32-bit pixel buffer.  Pixel (x, y), 0-based from the top left, is
 * pixels[y * stride / 4 + x] = 0xAARRGGBB: the layout of cairo's
 * CAIRO_FORMAT_ARGB32/RGB24 and of 24/32-bit TrueColor X visuals with
 * masks ff0000/ff00/ff, so both can wrap it without a copy.  A = 0xff on
 * pixels the last render drew, 0 on pixels it left as background. */
typedef struct trim_pixbuf {
	int width, height;
	int stride;       /* bytes per row, a multiple of 4 */
	uint32_t *pixels; /* owned */
	float *depth;     /* z-buffer, width * height, owned: 1/depth of
	                     the nearest surface drawn, 0 = nothing */
	uint32_t background; /* rgb of the last trim_pixbuf_clear() */
} trim_pixbuf;

/* New buffer (stride as cairo_format_stride_for_width would choose: 4 *
 * width).  NULL with _TRIM_ERR_GENERIC set on a bad size or no memory. */
trim_pixbuf *trim_pixbuf_new(int width, int height);
void trim_pixbuf_free(trim_pixbuf *pb);

/* Fill every pixel with background rgb (alpha 0) and reset the depths. */
void trim_pixbuf_clear(trim_pixbuf *pb, uint32_t rgb);

/* A prepared visualization: the mode, light and attributes of
 * Trim_visual_create(), with per-surface data it precomputes (normals,
 * edge lists).  The surfaces are borrowed and must outlive the scene. */
typedef struct trim_scene trim_scene;

/* Returns 0 or _TRIM_ERR_VIS / _TRIM_ERR_ATTR / _TRIM_ERR_GENERIC with
 * the error set; *out is NULL on failure. */
int trim_scene_new(const Visual_par_t *vis, const Obj_attrib_t *attr,
                   Trimmed_surface_t *const *vtsurf, int nsurf,
                   trim_scene **out);
void trim_scene_free(trim_scene *scene);

/* Render with view into the viewport (vxmin, vymin, width, height) of pb,
 * through the scene's projection functions: vis->persp_par is always
 * called (Trim_persp3_par fills view->di and view->da when they are 0.0);
 * with the built-in pair the renderer projects internally in floating
 * point and clips against the near plane, with any other persp_pro it
 * calls it once per point from this thread.  Draws over what pb holds,
 * depth-tested against pb->depth (clear it first for a new picture); only
 * pixels inside both the viewport and pb are touched.  Uses up to
 * TRIM_RENDER_THREADS (default: the online cores) threads; the picture is
 * the same for any number.  Concurrent renders of one scene serialise.
 * Returns 0 or _TRIM_ERR_VIEW (degenerate view: NaN, r <= 0, cop == cs,
 * di or da < 0, empty viewport) with the error set. */
int trim_scene_render(trim_scene *scene, View_par_t *view, trim_pixbuf *pb,
                      int vxmin, int vymin, int width, int height);

/* The number of threads a frame may use (1..16); 0 restores the default
 * (TRIM_RENDER_THREADS, else the online cores).  For tests and
 * benchmarks: the image is the same for any number. */
void trim_render_set_threads(int n);

#endif /* TRIM_RENDER_RENDER_H */
