/* raster.c - triangles and lines into the pixel buffer.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Triangles: exact integer edge functions on vertices snapped to 1/256
 * pixel, evaluated at pixel centres, with the top-left rule deciding the
 * pixels that fall exactly on an edge.  Each row's span comes from the
 * three edge functions directly (a division per edge, checked exactly in
 * integers), so no pixel inside is missed and none outside is touched.
 * Depth and attributes are planes in screen space, started in double per
 * row and stepped in float along it.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>

#include "render/raster.h"

#define SUB 256 /* sub-pixel steps per pixel */

struct tri {
	int64_t A[3], B[3], C[3]; /* E(Px, Py) = A Px + B Py + C (+ bias) */
	double inv[3];            /* 1 / (SUB A), for the span estimates */
	int ymin, ymax, xmin, xmax;
	double qc, qdx, qdy;      /* q at pixel (px, py) = qc + qdx px + qdy py */
	double ac, adx, ady;      /* one attribute (Gouraud) */
	double nc[3], ndx[3], ndy[3]; /* normal (Phong) */
	int back;
	int persp;
	uint32_t color;
};

/* A plane through three values at the snapped vertices, as its value at
 * the centre of pixel (px, py): c + dx * px + dy * py. */
static inline void
plane(const double x[3], const double y[3], const double v[3], double inv_det,
      double *c, double *dx, double *dy)
{
	double dx1 = x[1] - x[0], dy1 = y[1] - y[0];
	double dx2 = x[2] - x[0], dy2 = y[2] - y[0];
	double dv1 = v[1] - v[0], dv2 = v[2] - v[0];
	*dx = (dv1 * dy2 - dv2 * dy1) * inv_det;
	*dy = (dv2 * dx1 - dv1 * dx2) * inv_det;
	*c = v[0] + *dx * (0.5 - x[0]) + *dy * (0.5 - y[0]);
}

/* Snap, orient and bound the triangle; 0 when it draws nothing here. */
static int
setup_edges(const struct trim_raster *rs, const struct trim_rvert *const v[3],
            struct tri *t, int64_t X[3], int64_t Y[3])
{
	int64_t area, xlo, xhi, ylo, yhi, lo, hi;
	int i;
	/* The guard band holds every vertex the stages above pass on; a
	 * NaN or a far one (a caller's view of 1e300) is no triangle. */
	for (i = 0; i < 3; i++)
		if (!trim_rvert_in_guard(v[i]))
			return 0;
	for (i = 0; i < 3; i++) {
		X[i] = llrintf(v[i]->x * SUB);
		Y[i] = llrintf(v[i]->y * SUB);
	}
	ylo = Y[0] < Y[1] ? (Y[0] < Y[2] ? Y[0] : Y[2]) : (Y[1] < Y[2] ? Y[1] : Y[2]);
	yhi = Y[0] > Y[1] ? (Y[0] > Y[2] ? Y[0] : Y[2]) : (Y[1] > Y[2] ? Y[1] : Y[2]);
	xlo = X[0] < X[1] ? (X[0] < X[2] ? X[0] : X[2]) : (X[1] < X[2] ? X[1] : X[2]);
	xhi = X[0] > X[1] ? (X[0] > X[2] ? X[0] : X[2]) : (X[1] > X[2] ? X[1] : X[2]);
	/* Rows and columns whose pixel centres (256 p + 128) lie within the
	 * bounds; most tiny triangles of a dense mesh stop here. */
	lo = (ylo - SUB / 2 + SUB - 1) >> 8;
	hi = (yhi - SUB / 2) >> 8;
	t->ymin = lo > rs->y0 ? (int)lo : rs->y0;
	t->ymax = hi < rs->y1 - 1 ? (int)hi : rs->y1 - 1;
	lo = (xlo - SUB / 2 + SUB - 1) >> 8;
	hi = (xhi - SUB / 2) >> 8;
	t->xmin = lo > rs->x0 ? (int)lo : rs->x0;
	t->xmax = hi < rs->x1 - 1 ? (int)hi : rs->x1 - 1;
	if (t->ymin > t->ymax || t->xmin > t->xmax)
		return 0;
	area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
	if (area == 0)
		return 0;
	/* Counter-clockwise as the viewer sees it (y down): area < 0. */
	t->back = area > 0;
	return 1;
}

/* The edge functions with positive area, biased by the top-left rule:
 * a pixel centre exactly on an edge is inside only for a top edge
 * (horizontal, dx > 0 in this orientation) or a left edge (dy < 0). */
static void
setup_functions(struct tri *t, const int64_t X[3], const int64_t Y[3],
                const int order[3])
{
	int i;
	for (i = 0; i < 3; i++) {
		int a = order[i], b = order[(i + 1) % 3];
		int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
		int include = dy < 0 || (dy == 0 && dx > 0);
		t->A[i] = -dy;
		t->B[i] = dx;
		t->inv[i] = dy ? 1.0 / (double)(-dy * SUB) : 0.0;
		t->C[i] = dy * X[a] - dx * Y[a] - (include ? 0 : 1);
	}
}

/* Columns [*lo, *hi] of row py inside the triangle. */
static inline void
row_span(const struct tri *t, int py, int *lo, int *hi)
{
	int64_t Py = (int64_t)py * SUB + SUB / 2;
	int64_t l = t->xmin, h = t->xmax;
	int i;
	for (i = 0; i < 3; i++) {
		int64_t A8 = t->A[i] * SUB;
		int64_t E = t->B[i] * Py + t->C[i] + t->A[i] * (SUB / 2);
		/* Need A8 * px + E >= 0: estimate the bound in floating
		 * point, then settle it exactly in integers. */
		if (A8 > 0) {
			int64_t p = (int64_t)((double)-E * t->inv[i]);
			while (A8 * p + E < 0)
				p++;
			while (A8 * (p - 1) + E >= 0)
				p--;
			if (p > l)
				l = p;
		} else if (A8 < 0) {
			int64_t p = (int64_t)((double)-E * t->inv[i]);
			while (A8 * p + E < 0)
				p--;
			while (A8 * (p + 1) + E >= 0)
				p++;
			if (p < h)
				h = p;
		} else if (E < 0) {
			h = l - 1;
		}
		if (l > h)
			break;
	}
	*lo = (int)l;
	*hi = (int)h;
}

/* The same span for a narrow triangle, by testing each pixel of the
 * bounding box row: cheaper than the divisions when it is a few pixels
 * wide.  The inside of a row is one run, as the triangle is convex. */
static inline void
row_span_small(const struct tri *t, int py, int *lo, int *hi)
{
	int64_t Py = (int64_t)py * SUB + SUB / 2, E[3], S[3];
	int i, px, l = t->xmax + 1, h = t->xmin - 1;
	for (i = 0; i < 3; i++) {
		S[i] = t->A[i] * SUB;
		E[i] = t->B[i] * Py + t->C[i] + t->A[i] * (SUB / 2) +
		       S[i] * t->xmin;
	}
	for (px = t->xmin; px <= t->xmax; px++) {
		if ((E[0] | E[1] | E[2]) >= 0) {
			l = px < l ? px : l;
			h = px;
		} else if (h >= l) {
			break;
		}
		E[0] += S[0];
		E[1] += S[1];
		E[2] += S[2];
	}
	*lo = l;
	*hi = h;
}

static inline uint32_t
phong_pixel(const struct trim_shade *sh, float nx, float ny, float nz,
            float sign)
{
	float len2 = nx * nx + ny * ny + nz * nz;
	float inv = len2 > 1e-30f ? sign / sqrtf(len2) : 0.0f;
	float nl = (nx * sh->light[0] + ny * sh->light[1] + nz * sh->light[2]) * inv;
	float I = sh->ka, s = 0.0f, r, g, b;
	if (nl > 0.0f) {
		float nv = (nx * sh->view[0] + ny * sh->view[1] +
		            nz * sh->view[2]) * inv;
		float rv = 2.0f * nl * nv - sh->lv;
		I += sh->kd * nl;
		if (rv > 0.0f)
			s = sh->spec[(int)((rv < 1.0f ? rv : 1.0f) *
			                   TRIM_RASTER_LUT)];
	}
	r = sh->color[0] * I + s;
	g = sh->color[1] * I + s;
	b = sh->color[2] * I + s;
	r = r < 255.0f ? r : 255.0f;
	g = g < 255.0f ? g : 255.0f;
	b = b < 255.0f ? b : 255.0f;
	return 0xff000000u | (uint32_t)(int)r << 16 | (uint32_t)(int)g << 8 |
	       (uint32_t)(int)b;
}

/* One span of row py, columns lo..hi, for a compile-time kind. */
static inline __attribute__((always_inline)) void
shade_span(const struct trim_raster *rs, const struct tri *t,
           enum trim_raster_kind kind, int py, int lo, int hi)
{
	const struct trim_shade *sh = rs->sh;
	uint32_t *pix = rs->pix + (size_t)py * rs->pitch;
	float *dep = rs->depth + (size_t)py * rs->pitch;
	double fy = py;
	float q = (float)(t->qc + t->qdx * lo + t->qdy * fy);
	float qdx = (float)t->qdx;
	float a = 0, adx = 0, n[3] = { 0, 0, 0 }, ndx[3] = { 0, 0, 0 };
	float sign = t->back ? -1.0f : 1.0f;
	int px, k;
	if (kind == TRIM_RK_GOURAUD) {
		a = (float)(t->ac + t->adx * lo + t->ady * fy);
		adx = (float)t->adx;
	}
	if (kind == TRIM_RK_PHONG)
		for (k = 0; k < 3; k++) {
			n[k] = (float)(t->nc[k] + t->ndx[k] * lo + t->ndy[k] * fy);
			ndx[k] = (float)t->ndx[k];
		}
	for (px = lo; px <= hi; px++) {
		if (q > dep[px]) {
			dep[px] = q;
			if (kind == TRIM_RK_DEPTH) {
				pix[px] = sh->background;
			} else if (kind == TRIM_RK_FLAT) {
				pix[px] = t->color;
			} else if (kind == TRIM_RK_GOURAUD) {
				float i = t->persp ? a / q : a;
				/* Clamped as a float: a / q may overflow. */
				int ii = !(i > 0.0f) ? 0
				         : i >= (float)(TRIM_RASTER_LUT - 1)
				             ? TRIM_RASTER_LUT - 1
				             : (int)i;
				pix[px] = sh->lut[ii];
			} else {
				pix[px] = phong_pixel(sh, n[0], n[1], n[2], sign);
			}
		}
		q += qdx;
		if (kind == TRIM_RK_GOURAUD)
			a += adx;
		if (kind == TRIM_RK_PHONG) {
			n[0] += ndx[0];
			n[1] += ndx[1];
			n[2] += ndx[2];
		}
	}
}

static inline __attribute__((always_inline)) void
fill(const struct trim_raster *rs, const struct tri *t,
     enum trim_raster_kind kind)
{
	int py, lo, hi;
	for (py = t->ymin; py <= t->ymax; py++) {
		if (!trim_raster_owns(rs, py)) {
			/* Skip to the first row of the next band. */
			py |= (1 << TRIM_RASTER_BAND_SHIFT) - 1;
			continue;
		}
		if (t->xmax - t->xmin < 3)
			row_span_small(t, py, &lo, &hi);
		else
			row_span(t, py, &lo, &hi);
		if (lo <= hi)
			shade_span(rs, t, kind, py, lo, hi);
	}
}

/* Planes of depth and of what the kind interpolates. */
static void
setup_planes(const struct trim_raster *rs, struct tri *t,
             enum trim_raster_kind kind, const struct trim_rvert *const v[3],
             const int64_t X[3], const int64_t Y[3])
{
	double x[3], y[3], q[3], val[3], det, qmin, qmax; /* det: 1/det */
	int i, k;
	for (i = 0; i < 3; i++) {
		x[i] = (double)X[i] / SUB;
		y[i] = (double)Y[i] / SUB;
		q[i] = v[i]->q;
	}
	det = 1.0 / ((x[1] - x[0]) * (y[2] - y[0]) -
	             (x[2] - x[0]) * (y[1] - y[0]));
	plane(x, y, q, det, &t->qc, &t->qdx, &t->qdy);
	qmin = q[0] < q[1] ? q[0] : q[1];
	qmin = qmin < q[2] ? qmin : q[2];
	qmax = q[0] > q[1] ? q[0] : q[1];
	qmax = qmax > q[2] ? qmax : q[2];
	/* Affine interpolation is off by at most about a quarter of the
	 * relative depth spread: below 1% that is under a grey level. */
	t->persp = rs->sh->persp_correct && qmax > qmin * 1.01;
	if (kind == TRIM_RK_DEPTH) {
		/* Push the face back by 1.5 pixels of its depth slope plus
		 * a little, so its own edges pass the depth test. */
		{
			double sx = fabs(t->qdx), sy = fabs(t->qdy);
			t->qc -= 1.5 * (sx > sy ? sx : sy) + 1e-5 * qmax;
		}
	} else if (kind == TRIM_RK_GOURAUD) {
		int ai = t->back ? 1 : 0;
		for (i = 0; i < 3; i++)
			val[i] = (double)v[i]->a[ai] * (t->persp ? q[i] : 1.0);
		plane(x, y, val, det, &t->ac, &t->adx, &t->ady);
	} else if (kind == TRIM_RK_PHONG) {
		/* The normal is normalised per pixel, so interpolating n q
		 * is perspective-correct without a division. */
		for (k = 0; k < 3; k++) {
			for (i = 0; i < 3; i++)
				val[i] = (double)v[i]->a[k] * (t->persp ? q[i] : 1.0);
			plane(x, y, val, det, &t->nc[k], &t->ndx[k], &t->ndy[k]);
		}
	}
}

void
trim_raster_triangle(const struct trim_raster *rs, enum trim_raster_kind kind,
                     const struct trim_rvert *v0, const struct trim_rvert *v1,
                     const struct trim_rvert *v2, const uint32_t flat[2])
{
	const struct trim_rvert *v[3] = { v0, v1, v2 };
	/* The vertex order with positive area. */
	static const int as_is[3] = { 0, 1, 2 }, swapped[3] = { 0, 2, 1 };
	int64_t X[3], Y[3];
	struct tri t;
	if (!setup_edges(rs, v, &t, X, Y))
		return;
	setup_functions(&t, X, Y, t.back ? as_is : swapped);
	setup_planes(rs, &t, kind, v, X, Y);
	if (kind == TRIM_RK_FLAT)
		t.color = flat[t.back];
	switch (kind) {
	case TRIM_RK_DEPTH:
		fill(rs, &t, TRIM_RK_DEPTH);
		break;
	case TRIM_RK_FLAT:
		fill(rs, &t, TRIM_RK_FLAT);
		break;
	case TRIM_RK_GOURAUD:
		fill(rs, &t, TRIM_RK_GOURAUD);
		break;
	case TRIM_RK_PHONG:
		fill(rs, &t, TRIM_RK_PHONG);
		break;
	}
}

/* ------------------------------------------------------------------ */
/* Lines */

/* floor and ceil of floats in int range, without a libm call. */
static inline int
ifloor(float v)
{
	int i = (int)v;
	return i - (v < (float)i);
}

static inline int
iceil(float v)
{
	int i = (int)v;
	return i + (v > (float)i);
}

/* Liang-Barsky: clip p + t d, t in [t0, t1], to lo <= p + t d <= hi. */
static int
clip_axis(float p, float d, float lo, float hi, float *t0, float *t1)
{
	float a, b;
	if (d == 0.0f)
		return p >= lo && p <= hi;
	a = (lo - p) / d;
	b = (hi - p) / d;
	if (a > b) {
		float s = a;
		a = b;
		b = s;
	}
	if (a > *t0)
		*t0 = a;
	if (b < *t1)
		*t1 = b;
	return *t0 <= *t1;
}

static inline void
line_pixel(const struct trim_raster *rs, enum trim_line_kind kind, int px,
           int py, float q)
{
	const struct trim_shade *sh = rs->sh;
	size_t i = (size_t)py * rs->pitch + px;
	if (kind == TRIM_LK_WIRE) {
		rs->pix[i] = sh->line_color;
	} else if (kind == TRIM_LK_HIDDEN) {
		if (q >= rs->depth[i]) {
			rs->depth[i] = q;
			rs->pix[i] = sh->line_color;
		}
	} else if (q > rs->depth[i]) {
		float f = sh->dc_a - sh->dc_b / q;
		int ii = !(f > 0.0f) ? 0
		         : f >= (float)(TRIM_RASTER_LUT - 1) ? TRIM_RASTER_LUT - 1
		                                             : (int)f;
		rs->depth[i] = q;
		rs->pix[i] = sh->lut[ii];
	}
}

void
trim_raster_line(const struct trim_raster *rs, enum trim_line_kind kind,
                 const struct trim_rvert *a, const struct trim_rvert *b)
{
	float dx = b->x - a->x, dy = b->y - a->y, dq = b->q - a->q;
	float t0 = 0.0f, t1 = 1.0f, ax, ay, aq, len, inv;
	int i, lo, hi;
	if (!trim_rvert_in_guard(a) || !trim_rvert_in_guard(b))
		return; /* NaN or far: see setup_edges() */
	/* Most lines lie inside: clip only those that do not. */
	if (!(a->x >= rs->x0 && a->x <= rs->x1 && b->x >= rs->x0 &&
	      b->x <= rs->x1 && a->y >= rs->y0 && a->y <= rs->y1 &&
	      b->y >= rs->y0 && b->y <= rs->y1) &&
	    (!clip_axis(a->x, dx, (float)rs->x0, (float)rs->x1, &t0, &t1) ||
	     !clip_axis(a->y, dy, (float)rs->y0, (float)rs->y1, &t0, &t1)))
		return;
	ax = a->x + t0 * dx;
	ay = a->y + t0 * dy;
	aq = a->q + t0 * dq;
	dx *= t1 - t0;
	dy *= t1 - t0;
	dq *= t1 - t0;
	if (fabsf(dx) >= fabsf(dy)) {
		/* x-major: one pixel per column whose centre it crosses. */
		float x0 = dx >= 0 ? ax : ax + dx, x1 = dx >= 0 ? ax + dx : ax;
		len = dx;
		if (len == 0.0f)
			return;
		lo = iceil(x0 - 0.5f);
		hi = ifloor(x1 - 0.5f);
		lo = lo < rs->x0 ? rs->x0 : lo;
		hi = hi >= rs->x1 ? rs->x1 - 1 : hi;
		inv = 1.0f / len;
		for (i = lo; i <= hi; i++) {
			float t = ((float)i + 0.5f - ax) * inv;
			int py = ifloor(ay + t * dy);
			if (py < rs->y0 || py >= rs->y1 || !trim_raster_owns(rs, py))
				continue;
			line_pixel(rs, kind, i, py, aq + t * dq);
		}
	} else {
		float y0 = dy >= 0 ? ay : ay + dy, y1 = dy >= 0 ? ay + dy : ay;
		len = dy;
		lo = iceil(y0 - 0.5f);
		hi = ifloor(y1 - 0.5f);
		lo = lo < rs->y0 ? rs->y0 : lo;
		hi = hi >= rs->y1 ? rs->y1 - 1 : hi;
		inv = 1.0f / len;
		for (i = lo; i <= hi; i++) {
			float t;
			int px;
			if (!trim_raster_owns(rs, i))
				continue;
			t = ((float)i + 0.5f - ay) * inv;
			px = ifloor(ax + t * dx);
			if (px < rs->x0 || px >= rs->x1)
				continue;
			line_pixel(rs, kind, px, i, aq + t * dq);
		}
	}
}
