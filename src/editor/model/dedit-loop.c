/* dedit-loop.c - trimming loops of the editor's model: construction,
 * sampling of NURBS loops, and the in-place edits.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <glib/gi18n-lib.h>

#include "dedit-error.h"
#include "dedit-geom.h"
#include "dedit-loop.h"
#include "dedit-private.h"

/* The quark's name is the macro's first argument, spelled as is. */
/* clang-format off */
G_DEFINE_QUARK(dedit-model-error-quark, dedit_model_error)
/* clang-format on */

/* Samples per knot span of a NURBS loop, and the most samples of one
 * loop: enough for containment and crossings to be right at the scale
 * a person sees, few enough for live validation. */
#define SAMPLES_PER_SPAN 16
#define MAX_SAMPLES 4096

gpointer
dedit_memdup(gconstpointer p, gsize n)
{
	gpointer c = g_malloc(MAX(n, 1));

	if (n > 0)
		memcpy(c, p, n);
	return c;
}

static DeditLoop *
loop_alloc(guint id, DeditLoopKind kind, int n)
{
	DeditLoop *loop = g_new0(DeditLoop, 1);

	loop->id = id;
	loop->kind = kind;
	loop->npts = n;
	loop->pts = g_new0(point_r2, MAX(n, 1));
	loop->ref = 1;
	return loop;
}

DeditLoop *
dedit_loop_new_polyline(guint id, const point_r2 *pts, int n)
{
	DeditLoop *loop = loop_alloc(id, DEDIT_LOOP_POLYLINE, MAX(n, 0));

	if (n > 0)
		memcpy(loop->pts, pts, (size_t)n * sizeof *pts);
	dedit_loop_update(loop);
	return loop;
}

/* Why a NURBS description is not a curve, or NULL when it is one. */
static const char *
nurbs_problem(int deg, int n, const double *w, int nknots, const double *knots)
{
	if (deg < 1)
		return _("the degree must be at least 1");
	if (n <= deg || n > 1000000)
		return _("there must be more control points than the degree");
	if (nknots != n + deg + 1)
		return _(
		    "the number of knots must be control points + degree + 1");
	for (int i = 0; i < n; i++)
		if (!(w[i] > 0.0) || !isfinite(w[i]))
			return _("every weight must be greater than 0");
	for (int i = 0; i + 1 < nknots; i++)
		if (!(knots[i] <= knots[i + 1]))
			return _("the knots must be non-decreasing");
	if (!(knots[deg] < knots[n]))
		return _("the knot vector has an empty parameter range");
	return NULL;
}

DeditLoop *
dedit_loop_new_nurbs(guint id, int deg, int n, const point_r2 *pts,
    const double *w, int nknots, const double *knots, GError **error)
{
	const char *why = nurbs_problem(deg, n, w, nknots, knots);

	if (why) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("Not a valid NURBS trimming curve: %s."), why);
		return NULL;
	}
	DeditLoop *loop = loop_alloc(id, DEDIT_LOOP_NURBS, n);
	memcpy(loop->pts, pts, (size_t)n * sizeof *pts);
	loop->w = dedit_memdup(w, (gsize)n * sizeof *w);
	loop->deg = deg;
	loop->nknots = nknots;
	loop->knots = dedit_memdup(knots, (gsize)nknots * sizeof *knots);
	dedit_loop_update(loop);
	return loop;
}

DeditLoop *
dedit_loop_ref(DeditLoop *loop)
{
	g_atomic_int_inc(&loop->ref);
	return loop;
}

void
dedit_loop_unref(DeditLoop *loop)
{
	if (!loop || !g_atomic_int_dec_and_test(&loop->ref))
		return;
	g_free(loop->pts);
	g_free(loop->w);
	g_free(loop->knots);
	g_free(loop->samp);
	g_free(loop->samp_src);
	g_free(loop);
}

DeditLoop *
dedit_loop_copy(const DeditLoop *loop)
{
	DeditLoop *c = g_new0(DeditLoop, 1);

	*c = *loop;
	c->ref = 1;
	c->pts = dedit_memdup(
	    loop->pts, (gsize)MAX(loop->npts, 1) * sizeof *c->pts);
	if (loop->w)
		c->w = dedit_memdup(loop->w, (gsize)loop->npts * sizeof *c->w);
	if (loop->knots)
		c->knots = dedit_memdup(
		    loop->knots, (gsize)loop->nknots * sizeof *c->knots);
	c->samp = dedit_memdup(
	    loop->samp, (gsize)MAX(loop->nsamp, 1) * sizeof *c->samp);
	c->samp_src = dedit_memdup(
	    loop->samp_src, (gsize)MAX(loop->nsamp, 1) * sizeof *c->samp_src);
	return c;
}

gboolean
dedit_loop_equal(const DeditLoop *a, const DeditLoop *b)
{
	if (a->id != b->id || a->kind != b->kind || a->npts != b->npts
	    || a->deg != b->deg || a->nknots != b->nknots)
		return FALSE;
	if (a->npts > 0
	    && memcmp(a->pts, b->pts, (size_t)a->npts * sizeof *a->pts) != 0)
		return FALSE;
	if (a->kind == DEDIT_LOOP_POLYLINE)
		return TRUE;
	return memcmp(a->w, b->w, (size_t)a->npts * sizeof *a->w) == 0
	    && memcmp(a->knots, b->knots, (size_t)a->nknots * sizeof *a->knots)
	    == 0;
}

/* ==== NURBS evaluation ============================================== */

/* The span k (deg <= k < npts) with knots[k] <= t < knots[k + 1], the
 * last non-empty one for t at the end of the range. */
static int
find_span(const DeditLoop *loop, double t)
{
	int lo = loop->deg, hi = loop->npts - 1;

	if (t >= loop->knots[hi + 1]) {
		while (hi > lo && loop->knots[hi] >= loop->knots[hi + 1])
			hi--;
		return hi;
	}
	while (lo < hi) {
		int mid = (lo + hi + 1) / 2;
		if (loop->knots[mid] <= t)
			lo = mid;
		else
			hi = mid - 1;
	}
	return lo;
}

point_r2
dedit_loop_nurbs_point(const DeditLoop *loop, double t)
{
	int p = loop->deg;
	double t0 = loop->knots[p], t1 = loop->knots[loop->npts];
	double d[3 * 64];
	point_r2 r = { 0.0, 0.0 };

	if (p >= 64)
		return loop->pts[0];
	t = fmin(t1, fmax(t0, t));
	int k = find_span(loop, t);
	/* de Boor's algorithm on homogeneous points (w x, w y, w). */
	for (int j = 0; j <= p; j++) {
		int i = j + k - p;
		d[3 * j] = loop->pts[i].x * loop->w[i];
		d[3 * j + 1] = loop->pts[i].y * loop->w[i];
		d[3 * j + 2] = loop->w[i];
	}
	for (int s = 1; s <= p; s++) {
		for (int j = p; j >= s; j--) {
			double lo = loop->knots[j + k - p];
			double den = loop->knots[j + 1 + k - s] - lo;
			double a = den > 0.0 ? (t - lo) / den : 0.0;
			for (int c = 0; c < 3; c++)
				d[3 * j + c] = (1.0 - a) * d[3 * (j - 1) + c]
				    + a * d[3 * j + c];
		}
	}
	if (d[3 * p + 2] != 0.0) {
		r.x = d[3 * p] / d[3 * p + 2];
		r.y = d[3 * p + 1] / d[3 * p + 2];
	}
	return r;
}

/* Greville abscissa of control point i: where on the curve it pulls most. */
static double
greville(const DeditLoop *loop, int i)
{
	double s = 0.0;

	for (int j = 1; j <= loop->deg; j++)
		s += loop->knots[i + j];
	return s / loop->deg;
}

/* Sample a NURBS loop: SAMPLES_PER_SPAN points in each non-empty span,
 * the end of the range left out (it closes onto the start). */
static void
sample_nurbs(DeditLoop *loop)
{
	int p = loop->deg, spans = 0;

	for (int k = p; k < loop->npts; k++)
		spans += loop->knots[k] < loop->knots[k + 1];
	int per = CLAMP(MAX_SAMPLES / MAX(spans, 1), 1, SAMPLES_PER_SPAN);
	loop->samp = g_new(point_r2, MAX(spans * per, 1));
	loop->samp_src = g_new(int, MAX(spans * per, 1));
	loop->nsamp = 0;
	for (int k = p; k < loop->npts; k++) {
		double a = loop->knots[k], b = loop->knots[k + 1];
		if (!(a < b))
			continue;
		for (int s = 0; s < per; s++) {
			double t = a + (b - a) * s / per;
			int src = k - p;
			/* The control point whose Greville abscissa is nearest.
			 */
			for (int i = k - p; i <= k; i++)
				if (fabs(greville(loop, i) - t)
				    < fabs(greville(loop, src) - t))
					src = i;
			loop->samp[loop->nsamp]
			    = dedit_loop_nurbs_point(loop, t);
			loop->samp_src[loop->nsamp++] = src;
		}
	}
}

/* A polyline's polygon: its vertices, without a last one that repeats
 * the first (the loop is closed either way). */
static void
sample_polyline(DeditLoop *loop)
{
	int n = loop->npts;

	if (n > 1 && loop->pts[0].x == loop->pts[n - 1].x
	    && loop->pts[0].y == loop->pts[n - 1].y)
		n--;
	loop->samp = g_new(point_r2, MAX(n, 1));
	loop->samp_src = g_new(int, MAX(n, 1));
	loop->nsamp = n;
	for (int i = 0; i < n; i++) {
		loop->samp[i] = loop->pts[i];
		loop->samp_src[i] = i;
	}
}

void
dedit_loop_update(DeditLoop *loop)
{
	g_clear_pointer(&loop->samp, g_free);
	g_clear_pointer(&loop->samp_src, g_free);
	if (loop->kind == DEDIT_LOOP_NURBS)
		sample_nurbs(loop);
	else
		sample_polyline(loop);
	loop->bmin.x = loop->bmin.y = INFINITY;
	loop->bmax.x = loop->bmax.y = -INFINITY;
	for (int i = 0; i < loop->nsamp; i++) {
		loop->bmin.x = fmin(loop->bmin.x, loop->samp[i].x);
		loop->bmin.y = fmin(loop->bmin.y, loop->samp[i].y);
		loop->bmax.x = fmax(loop->bmax.x, loop->samp[i].x);
		loop->bmax.y = fmax(loop->bmax.y, loop->samp[i].y);
	}
	loop->area = fabs(dedit_geom_area2(loop->samp, loop->nsamp)) / 2.0;
}

/* ==== Edits ========================================================= */

point_r2
dedit_loop_centre(const DeditLoop *loop)
{
	point_r2 c = { 0.0, 0.0 };

	for (int i = 0; i < loop->npts; i++) {
		c.x += loop->pts[i].x;
		c.y += loop->pts[i].y;
	}
	if (loop->npts > 0) {
		c.x /= loop->npts;
		c.y /= loop->npts;
	}
	return c;
}

gboolean
dedit_loop_ends_tied(const DeditLoop *loop)
{
	int n = loop->npts;

	return loop->kind == DEDIT_LOOP_NURBS && n > 1
	    && loop->pts[0].x == loop->pts[n - 1].x
	    && loop->pts[0].y == loop->pts[n - 1].y
	    && loop->w[0] == loop->w[n - 1];
}

void
dedit_loop_set_point(DeditLoop *loop, int index, point_r2 p)
{
	int last = loop->npts - 1;

	if (dedit_loop_ends_tied(loop) && (index == 0 || index == last)) {
		loop->pts[0] = p;
		loop->pts[last] = p;
	} else
		loop->pts[index] = p;
	dedit_loop_update(loop);
}

/* Boehm's knot insertion of t into a NURBS loop. */
static int
insert_knot(DeditLoop *loop, double t, int seg)
{
	int p = loop->deg, n = loop->npts;
	int k = find_span(loop, t);
	point_r2 *q = g_new(point_r2, n + 1);
	double *qw = g_new(double, n + 1);
	double *kn = g_new(double, loop->nknots + 1);

	for (int i = 0; i <= n; i++) {
		if (i <= k - p || i >= k + 1) {
			int src = i <= k - p ? i : i - 1;
			q[i] = loop->pts[src];
			qw[i] = loop->w[src];
			continue;
		}
		double den = loop->knots[i + p] - loop->knots[i];
		double a = den > 0.0 ? (t - loop->knots[i]) / den : 0.0;
		double w0 = loop->w[i - 1], w1 = loop->w[i];
		qw[i] = a * w1 + (1.0 - a) * w0;
		q[i].x = (a * w1 * loop->pts[i].x
		             + (1.0 - a) * w0 * loop->pts[i - 1].x)
		    / qw[i];
		q[i].y = (a * w1 * loop->pts[i].y
		             + (1.0 - a) * w0 * loop->pts[i - 1].y)
		    / qw[i];
	}
	memcpy(kn, loop->knots, (size_t)(k + 1) * sizeof *kn);
	kn[k + 1] = t;
	memcpy(kn + k + 2, loop->knots + k + 1,
	    (size_t)(loop->nknots - k - 1) * sizeof *kn);
	g_free(loop->pts);
	g_free(loop->w);
	g_free(loop->knots);
	loop->pts = q;
	loop->w = qw;
	loop->knots = kn;
	loop->npts++;
	loop->nknots++;
	/* The new control points are k-p+1..k; report the one on seg. */
	return CLAMP(seg + 1, k - p + 1, k);
}

int
dedit_loop_insert(DeditLoop *loop, int seg, double f)
{
	int n = loop->npts, idx;

	f = CLAMP(f, 0.0, 1.0);
	if (loop->kind == DEDIT_LOOP_NURBS) {
		int s1 = MIN(seg + 1, n - 1);
		double t
		    = (1.0 - f) * greville(loop, seg) + f * greville(loop, s1);
		double t0 = loop->knots[loop->deg], t1 = loop->knots[n];
		double eps = 1e-9 * (t1 - t0);
		/* Never at an end of the range: a knot there would only
		 * repeat a clamped end. */
		t = CLAMP(t, t0 + eps, t1 - eps);
		idx = insert_knot(loop, t, seg);
	} else {
		point_r2 a = loop->pts[seg], b = loop->pts[(seg + 1) % n];
		point_r2 m = { a.x + f * (b.x - a.x), a.y + f * (b.y - a.y) };
		loop->pts = g_renew(point_r2, loop->pts, n + 1);
		memmove(loop->pts + seg + 2, loop->pts + seg + 1,
		    (size_t)(n - seg - 1) * sizeof *loop->pts);
		loop->pts[seg + 1] = m;
		loop->npts++;
		idx = seg + 1;
	}
	dedit_loop_update(loop);
	return idx;
}

void
dedit_loop_remove(DeditLoop *loop, int index)
{
	int n = loop->npts;

	memmove(loop->pts + index, loop->pts + index + 1,
	    (size_t)(n - index - 1) * sizeof *loop->pts);
	if (loop->kind == DEDIT_LOOP_NURBS) {
		/* Drop the interior knot nearest the point's Greville
		 * abscissa, so the knot count stays npts + deg + 1. */
		double g = greville(loop, index);
		int p = loop->deg, best = p + 1;
		for (int j = p + 1; j <= n - 1; j++)
			if (fabs(loop->knots[j] - g)
			    < fabs(loop->knots[best] - g))
				best = j;
		memmove(loop->w + index, loop->w + index + 1,
		    (size_t)(n - index - 1) * sizeof *loop->w);
		memmove(loop->knots + best, loop->knots + best + 1,
		    (size_t)(loop->nknots - best - 1) * sizeof *loop->knots);
		loop->nknots--;
	}
	loop->npts--;
	dedit_loop_update(loop);
}

void
dedit_loop_transform(DeditLoop *loop, point_r2 c, double dx, double dy,
    double scale, double angle)
{
	double cs = cos(angle) * scale, sn = sin(angle) * scale;

	for (int i = 0; i < loop->npts; i++) {
		double x = loop->pts[i].x - c.x, y = loop->pts[i].y - c.y;
		loop->pts[i].x = c.x + cs * x - sn * y + dx;
		loop->pts[i].y = c.y + sn * x + cs * y + dy;
	}
	dedit_loop_update(loop);
}
