/* trim-render.h - libtrim extensions beyond the 2.0 guide: headless
 * rendering into a pixel buffer (owner: render).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 *
 * The same renderer as Trim_visual_do(), without a display: a program or
 * a test draws tessellated surfaces into an off-screen image and reads
 * its pixels back.
 *
 *     Trim_offscreen_t *off = Trim_offscreen_new(800, 600);
 *     Trim_offscreen_clear(off, 0, 0, 0);
 *     Trim_offscreen_render(off, &vis, &attr, vtsurf, nsurf, &view);
 *     const unsigned int *px = Trim_offscreen_pixels(off, &w, &h, &stride);
 *     Trim_offscreen_free(off);
 */
#ifndef TRIM_TRIM_RENDER_H
#define TRIM_TRIM_RENDER_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* An off-screen image with its z-buffer. */
typedef struct Trim_offscreen Trim_offscreen_t;

/* A new width x height image (1..16384 on each side), cleared to black.
 * NULL with _TRIM_ERR_GENERIC set on a bad size or no memory. */
TRIM_API Trim_offscreen_t *Trim_offscreen_new(int width, int height);

/* Free it.  NULL is allowed. */
TRIM_API void Trim_offscreen_free(Trim_offscreen_t *off);

/* Fill the whole image with the background (r, g, b) and reset depths. */
TRIM_API void Trim_offscreen_clear(Trim_offscreen_t *off, BYTE r, BYTE g,
                                   BYTE b);

/* Draw the nsurf surfaces vtsurf[0..nsurf-1] (surface.* filled, e.g. by
 * Trim_new_surface()) over the image with the method, light and
 * projection of vis, the attributes attr (NULL: the defaults) and the
 * view (table 2.4; di and da of 0.0 are filled in as Trim_persp3_par()
 * does).  What is drawn covers the background; call
 * Trim_offscreen_clear() first for a fresh picture.  Each call prepares
 * the surfaces anew (normals, edges: linear in their size), so a program
 * drawing many frames of one scene should prefer Trim_visual_create() /
 * Trim_visual_do().  Uses every core; returns 0, or
 * _TRIM_ERR_VIS, _TRIM_ERR_ATTR, _TRIM_ERR_VIEW or _TRIM_ERR_GENERIC
 * with the error set. */
TRIM_API int Trim_offscreen_render(Trim_offscreen_t *off, Visual_par_t *vis,
                                   Obj_attrib_t *attr,
                                   Trimmed_surface_t **vtsurf, int nsurf,
                                   View_par_t *view);

/* The pixels, borrowed until the next call on off: pixel (x, y) from the
 * top left is px[y * (*stride / 4) + x] = 0xAARRGGBB, with A = 0xff where
 * something was drawn since the last clear and 0 on background.  Any of
 * width, height, stride may be NULL. */
TRIM_API const unsigned int *Trim_offscreen_pixels(const Trim_offscreen_t *off,
                                                   int *width, int *height,
                                                   int *stride);

/* Copy the image out as width * height * 4 bytes R, G, B, A (A = 255
 * everywhere: an opaque picture).  Returns 0 or _TRIM_ERR_GENERIC. */
TRIM_API int Trim_offscreen_get_rgba(const Trim_offscreen_t *off,
                                     unsigned char *rgba);

/* One call: render into a width x height picture on a (r, g, b)
 * background and copy it to rgba as Trim_offscreen_get_rgba() does. */
TRIM_API int Trim_render_to_rgba(Visual_par_t *vis, Obj_attrib_t *attr,
                                 Trimmed_surface_t **vtsurf, int nsurf,
                                 View_par_t *view, int width, int height,
                                 const BYTE background[3],
                                 unsigned char *rgba);

/* The view the guide's example programs (xtreeview, xmview: visual_do)
 * set up for a scene whose bounding box is bb: the scene centre at the
 * box centre, the centre of projection 2 r along x and r along z from it
 * (r: half the box diagonal, the radius of the scene), the automatic
 * distance (di = 0) and da = r / 2, no offset.  bb as
 * Trim_surface_list_bbox() gives it. */
TRIM_API void Trim_guide_view(const Bbox_t *bb, View_par_t *view);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_RENDER_H */
