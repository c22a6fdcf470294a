/* dedit-domain-raster.h - the domain pane's dense layers (mesh edges,
 * grid iso-lines) rasterized by hand into A8 coverage masks.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * cairo's stroker needs tens of milliseconds for the 75k edges of a
 * 50k-triangle mesh or the few hundred iso-lines of an adaptive grid;
 * these take one or two.  They serve raster targets only (the screen and
 * the PNG export): SVG and PDF keep cairo's vector strokes.  Masks are
 * in device pixels; the caller paints them with cairo_mask_surface() and
 * the layer's colour, so the look is the same as a cairo stroke.
 */
#ifndef DEDIT_DOMAIN_RASTER_H
#define DEDIT_DOMAIN_RASTER_H

#include <cairo.h>
#include <trim/trim-core.h>

/* Where the unit square lies in the mask, in device pixels: (u, v) is at
 * (ox + u s, oy - v s). */
struct dedit_raster_xform {
	double ox, oy, s;
};

/* Clear an A8 image surface (flushes it first). */
void dedit_raster_clear(cairo_surface_t *mask);

/* One-pixel lines between pt[edges[2k]] and pt[edges[2k + 1]], k <
 * nedges, set to full coverage (overlaps stay full, as one cairo stroke
 * of the whole path would be).  A line is the same whichever way round
 * its ends are given, so each edge needs drawing only once. */
void dedit_raster_edges(cairo_surface_t *mask,
    const struct dedit_raster_xform *x, const point_r2 *pt, const int *edges,
    int nedges);

/* The same for the outlines of polygons pol[1..npol] (quads when
 * pol[i][3] != 0): every inner edge is drawn twice. */
void dedit_raster_polygons(cairo_surface_t *mask,
    const struct dedit_raster_xform *x, const point_r2 *pt,
    const Polvert_t *pol, int npol);

/* Antialiased iso-lines u = u[1..nu] and v = v[1..nv] across the unit
 * square, width device pixels wide with butt ends: the coverage of the
 * union of their rectangles, as cairo strokes them. */
void dedit_raster_grid(cairo_surface_t *mask,
    const struct dedit_raster_xform *x, const REAL *u, int nu, const REAL *v,
    int nv, double width);

/* dst = max(dst, src), two masks of one size. */
void dedit_raster_merge(cairo_surface_t *dst, cairo_surface_t *src);

/* Antialiased squares of half side r centred on (uv[2k], uv[2k + 1]),
 * k < n (the trim points), added to the mask: cairo's fill of them. */
void dedit_raster_boxes(cairo_surface_t *mask,
    const struct dedit_raster_xform *x, const double *uv, int n, double r);

#endif /* DEDIT_DOMAIN_RASTER_H */
