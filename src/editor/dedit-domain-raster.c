/* dedit-domain-raster.c - mesh edges and grid iso-lines rasterized by
 * hand into A8 masks, for the domain pane and the PNG export.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Pixel (i, j) is the square [i, i + 1) x [j, j + 1) of device space, as
 * in cairo, so a mask lines up with what cairo draws around it.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include <glib.h>

#include "dedit-domain-raster.h"

struct mask {
	guint8 *m;
	int w, h, stride;
};

static gboolean
mask_get(cairo_surface_t *s, struct mask *k)
{
	if (cairo_image_surface_get_format(s) != CAIRO_FORMAT_A8)
		return FALSE;
	cairo_surface_flush(s);
	k->m = cairo_image_surface_get_data(s);
	k->w = cairo_image_surface_get_width(s);
	k->h = cairo_image_surface_get_height(s);
	k->stride = cairo_image_surface_get_stride(s);
	return k->m != NULL;
}

void
dedit_raster_clear(cairo_surface_t *mask)
{
	struct mask k;

	if (!mask_get(mask, &k))
		return;
	memset(k.m, 0, (size_t)k.stride * (size_t)k.h);
	cairo_surface_mark_dirty(mask);
}

void
dedit_raster_merge(cairo_surface_t *dst, cairo_surface_t *src)
{
	struct mask a, b;

	if (!mask_get(dst, &a) || !mask_get(src, &b) || a.w != b.w
	    || a.h != b.h)
		return;
	for (int j = 0; j < a.h; j++) {
		guint8 *p = a.m + (size_t)j * (size_t)a.stride;
		const guint8 *q = b.m + (size_t)j * (size_t)b.stride;
		for (int i = 0; i < a.w; i++)
			p[i] = MAX(p[i], q[i]);
	}
	cairo_surface_mark_dirty(dst);
}

/* ------------------------------------------------------------------
 * One-pixel lines
 * ---------------------------------------------------------------- */

/* Clip (x0, y0)-(x1, y1) to [0, w] x [0, h] (Liang-Barsky); FALSE when
 * nothing is left. */
static gboolean
clip_segment(double w, double h, double *x0, double *y0, double *x1, double *y1)
{
	double dx = *x1 - *x0, dy = *y1 - *y0, t0 = 0, t1 = 1;
	double p[4] = { -dx, dx, -dy, dy };
	double q[4] = { *x0, w - *x0, *y0, h - *y0 };

	for (int i = 0; i < 4; i++) {
		if (p[i] == 0) {
			if (q[i] < 0)
				return FALSE;
			continue;
		}
		double r = q[i] / p[i];
		if (p[i] < 0)
			t0 = MAX(t0, r);
		else
			t1 = MIN(t1, r);
	}
	if (t0 > t1)
		return FALSE;
	*x1 = *x0 + t1 * dx;
	*y1 = *y0 + t1 * dy;
	*x0 += t0 * dx;
	*y0 += t0 * dy;
	return TRUE;
}

#define FIX_ONE 4294967296.0 /* 32.32 fixed point */

/* Samples at most one pixel apart along the segment, each setting the
 * pixel it falls in.  The ends are put in a fixed order first, so a->b
 * and b->a set the same pixels. */
static void
line(const struct mask *k, double x0, double y0, double x1, double y1)
{
	/* Just inside the far border, so the samples stay in the mask. */
	double wl = k->w - 1e-6, hl = k->h - 1e-6;

	if (x1 < x0 || (x1 == x0 && y1 < y0)) {
		double tx = x0, ty = y0;
		x0 = x1, y0 = y1, x1 = tx, y1 = ty;
	}
	/* NaN fails these tests too, and is dropped below. */
	if (!(x0 >= 0 && x1 <= wl && y0 >= 0 && y0 <= hl && y1 >= 0
	        && y1 <= hl)) {
		if (!isfinite(x0 + y0 + x1 + y1)
		    || !clip_segment(wl, hl, &x0, &y0, &x1, &y1))
			return;
	}
	double dx = x1 - x0, dy = y1 - y0;
	double len = MAX(dx, fabs(dy)); /* dx >= 0 */
	int n = (int)len;

	n += n < len;
	if (n == 0) {
		k->m[(int)y0 * k->stride + (int)x0] = 255;
		return;
	}
	double step = FIX_ONE / n;
	int64_t fx = (int64_t)(x0 * FIX_ONE), fy = (int64_t)(y0 * FIX_ONE);
	int64_t sx = (int64_t)(dx * step), sy = (int64_t)(dy * step);
	int64_t maxx = (int64_t)(k->w - 1), maxy = (int64_t)(k->h - 1);

	for (int i = 0; i <= n; i++, fx += sx, fy += sy) {
		/* Rounding of the steps may carry the last sample a hair past
		 * the end. */
		int64_t px = MIN(fx >> 32, maxx), py = MIN(fy >> 32, maxy);
		k->m[MAX(py, 0) * k->stride + MAX(px, 0)] = 255;
	}
}

static void
to_dev(const struct dedit_raster_xform *x, const point_r2 *p, double *dx,
    double *dy)
{
	*dx = x->ox + p->x * x->s;
	*dy = x->oy - p->y * x->s;
}

void
dedit_raster_edges(cairo_surface_t *mask, const struct dedit_raster_xform *x,
    const point_r2 *pt, const int *edges, int nedges)
{
	struct mask k;
	double ox = x->ox, oy = x->oy, s = x->s;

	if (!mask_get(mask, &k))
		return;
	for (int e = 0; e < nedges; e++) {
		const point_r2 *a = &pt[edges[2 * e]],
		               *b = &pt[edges[2 * e + 1]];
		line(&k, ox + a->x * s, oy - a->y * s, ox + b->x * s,
		    oy - b->y * s);
	}
	cairo_surface_mark_dirty(mask);
}

void
dedit_raster_polygons(cairo_surface_t *mask, const struct dedit_raster_xform *x,
    const point_r2 *pt, const Polvert_t *pol, int npol)
{
	struct mask k;

	if (!mask_get(mask, &k))
		return;
	for (int i = 1; i <= npol; i++) {
		const int *p = pol[i];
		int n = p[3] ? 4 : 3;
		for (int j = 0; j < n; j++) {
			double ax, ay, bx, by;
			to_dev(x, &pt[p[j]], &ax, &ay);
			to_dev(x, &pt[p[(j + 1) % n]], &bx, &by);
			line(&k, ax, ay, bx, by);
		}
	}
	cairo_surface_mark_dirty(mask);
}

/* ------------------------------------------------------------------
 * Grid iso-lines: axis-aligned rectangles, so the coverage of a pixel
 * is the part of its width under vertical lines and the part of its
 * height under horizontal ones.
 * ---------------------------------------------------------------- */

/* Add the length of [a, b] inside each cell [i, i + 1) to cov[0..n-1]. */
static void
add_interval(float *cov, int n, double a, double b)
{
	if (!(b > 0) || !(a < n))
		return;
	a = MAX(a, 0.0);
	b = MIN(b, (double)n);
	for (int i = (int)floor(a); i < n && i < b; i++)
		cov[i] += (float)(MIN(b, i + 1.0) - MAX(a, (double)i));
}

/* Cover of the strips [c_k - half, c_k + half], c_k = o + sign s t[k],
 * k = 1..nt, as the union: t is sorted, so overlapping neighbours merge
 * before they are added (dense lines never count twice). */
static void
strips(
    float *cov, int n, const REAL *t, int nt, double o, double s, double half)
{
	double a = 0, b = 0;
	gboolean open = FALSE;

	for (int k = 1; k <= nt; k++) {
		double c = o + s * t[k], lo = MIN(c - half, c + half);
		double hi = MAX(c - half, c + half);
		if (open && lo <= b && hi >= a) {
			a = MIN(a, lo);
			b = MAX(b, hi);
			continue;
		}
		if (open)
			add_interval(cov, n, a, b);
		a = lo, b = hi, open = TRUE;
	}
	if (open)
		add_interval(cov, n, a, b);
	for (int i = 0; i < n; i++)
		cov[i] = MIN(cov[i], 1.0f);
}

void
dedit_raster_grid(cairo_surface_t *mask, const struct dedit_raster_xform *x,
    const REAL *u, int nu, const REAL *v, int nv, double width)
{
	struct mask k;
	float *col, *row, *colext, *rowext;

	if (!mask_get(mask, &k) || (nu <= 0 && nv <= 0))
		return;
	col = g_new0(float, 2 * ((size_t)k.w + (size_t)k.h));
	colext = col + k.w;
	row = colext + k.w;
	rowext = row + k.h;
	/* vertical lines: columns they cover, rows the square spans */
	strips(col, k.w, u, nu, x->ox, x->s, 0.5 * width);
	add_interval(rowext, k.h, x->oy - x->s, x->oy);
	/* horizontal lines: v grows upwards */
	strips(row, k.h, v, nv, x->oy, -x->s, 0.5 * width);
	add_interval(colext, k.w, x->ox, x->ox + x->s);
	/* Most rows cross only the vertical lines, fully: one pattern. */
	guint8 *plain = g_malloc((size_t)k.w);
	for (int i = 0; i < k.w; i++)
		plain[i] = (guint8)(col[i] * 255.0f + 0.5f);
	for (int j = 0; j < k.h; j++) {
		guint8 *m = k.m + (size_t)j * (size_t)k.stride;
		float rv = rowext[j], rh = row[j];
		if (rv == 0 && rh == 0)
			continue;
		if (rv == 1 && rh == 0) {
			memcpy(m, plain, (size_t)k.w);
			continue;
		}
		for (int i = 0; i < k.w; i++) {
			float a = col[i] * rv, b = rh * colext[i];
			float c = a + b - a * b;
			m[i] = (guint8)(MIN(c, 1.0f) * 255.0f + 0.5f);
		}
	}
	g_free(plain);
	g_free(col);
	cairo_surface_mark_dirty(mask);
}

/* ------------------------------------------------------------------
 * Trim points: small squares, filled by cairo (which is safe on an
 * image of one thread's own): the union of many overlapping squares
 * is what its rasterizer does exactly.
 * ---------------------------------------------------------------- */

void
dedit_raster_boxes(cairo_surface_t *mask, const struct dedit_raster_xform *x,
    const double *uv, int n, double r)
{
	double w = cairo_image_surface_get_width(mask);
	double h = cairo_image_surface_get_height(mask);
	cairo_t *cr;

	if (cairo_image_surface_get_format(mask) != CAIRO_FORMAT_A8 || !(r > 0)
	    || r > 64)
		return;
	cr = cairo_create(mask);
	for (int p = 0; p < n; p++) {
		double cx = x->ox + uv[2 * p] * x->s;
		double cy = x->oy - uv[2 * p + 1] * x->s;
		if (cx + r > 0 && cx - r < w && cy + r > 0 && cy - r < h)
			cairo_rectangle(cr, cx - r, cy - r, 2 * r, 2 * r);
	}
	cairo_fill(cr);
	cairo_destroy(cr);
}
