/* persp.c - the built-in perspective projection (Trim_persp3_par,
 * Trim_persp3) of section 2.4.3.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The guide's interface keeps the projection in hidden state between the
 * two calls.  We keep it per thread, so the editor's worker threads and
 * the renderer's own threads never see each other's view.
 */
#include "config.h"

#include <math.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "render/persp.h"

static _Thread_local struct trim_persp state;

const struct trim_persp *
trim_persp_current(void)
{
	return &state;
}

static int
finite3(const point_r3 *p)
{
	return isfinite(p->x) && isfinite(p->y) && isfinite(p->z);
}

int
trim_persp_check_view(const View_par_t *view)
{
	if (!view)
		return trim_error_set(_TRIM_ERR_VIEW, "view parameters are NULL");
	if (!finite3(&view->cop) || !finite3(&view->cs) ||
	    !isfinite(view->r) || !isfinite(view->di) ||
	    !isfinite(view->da) || !isfinite(view->ox) || !isfinite(view->oy))
		return trim_error_set(_TRIM_ERR_VIEW,
		                      "view parameters: a field is not a "
		                      "finite number");
	if (!(view->r > 0.0))
		return trim_error_set(_TRIM_ERR_VIEW,
		                      "view parameters: r = %g, must be > 0",
		                      view->r);
	if (view->di < 0.0 || view->da < 0.0)
		return trim_error_set(_TRIM_ERR_VIEW,
		                      "view parameters: di = %g, da = %g, "
		                      "must be >= 0 (0 = automatic)",
		                      view->di, view->da);
	if (view->cop.x == view->cs.x && view->cop.y == view->cs.y &&
	    view->cop.z == view->cs.z)
		return trim_error_set(_TRIM_ERR_VIEW,
		                      "view parameters: the centre of "
		                      "projection is the scene centre "
		                      "(%g, %g, %g)",
		                      view->cop.x, view->cop.y, view->cop.z);
	return 0;
}

static void
cross(const double a[3], const double b[3], double out[3])
{
	out[0] = a[1] * b[2] - a[2] * b[1];
	out[1] = a[2] * b[0] - a[0] * b[2];
	out[2] = a[0] * b[1] - a[1] * b[0];
}

double
trim_length3(const double v[3])
{
	double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]), m, s = 0.0;
	int k;
	if (isfinite(n) && n > 1e-150)
		return n;
	m = fmax(fabs(v[0]), fmax(fabs(v[1]), fabs(v[2])));
	if (!(m > 0.0) || !isfinite(m))
		return m;
	for (k = 0; k < 3; k++)
		s += (v[k] / m) * (v[k] / m);
	return m * sqrt(s);
}

static void
normalize(double v[3])
{
	double n = trim_length3(v);
	if (n > 0.0) {
		v[0] /= n;
		v[1] /= n;
		v[2] /= n;
	}
}

void
trim_persp_frame(const View_par_t *view, struct trim_frame *f)
{
	double hint[3] = { 0.0, 0.0, 1.0 };
	f->cop[0] = view->cop.x;
	f->cop[1] = view->cop.y;
	f->cop[2] = view->cop.z;
	f->fwd[0] = view->cs.x - view->cop.x;
	f->fwd[1] = view->cs.y - view->cop.y;
	f->fwd[2] = view->cs.z - view->cop.z;
	f->dist = trim_length3(f->fwd);
	normalize(f->fwd);
	/* Looking straight up or down, world z cannot be "up". */
	if (fabs(f->fwd[2]) > 0.999999) {
		hint[1] = 1.0;
		hint[2] = 0.0;
	}
	cross(f->fwd, hint, f->right);
	normalize(f->right);
	cross(f->right, f->fwd, f->up);
	normalize(f->up);
}

/* The automatic window: the half edge at distance di that just holds the
 * circumscribed sphere (a 90 degree field when the viewer is inside it). */
static double
auto_da(double di, double dist, double r)
{
	double s = r / dist; /* as a ratio: dist^2 may overflow */
	if (dist > r * 1.000001)
		return di * s / sqrt(1.0 - s * s);
	return di;
}

void
Trim_persp3_par(View_par_t *view, int vxmin, int vymin, unsigned int width,
                unsigned int height)
{
	state.valid = 0;
	if (trim_persp_check_view(view) != 0)
		return;
	if (width == 0 || height == 0 || width > 1u << 20 || height > 1u << 20) {
		trim_error_set(_TRIM_ERR_VIEW, "viewport %ux%u is not valid",
		               width, height);
		return;
	}
	trim_persp_frame(view, &state.f);
	/* Automatic di = r: the guide's programs put the viewer at sqrt(5) r
	 * from the centre with da = r / 2, and with di = r that window holds
	 * exactly the circumscribed sphere. */
	if (view->di == 0.0)
		view->di = view->r;
	if (view->da == 0.0)
		view->da = auto_da(view->di, state.f.dist, view->r);
	state.di = view->di;
	state.da = view->da;
	state.ox = view->ox;
	state.oy = view->oy;
	state.r = view->r;
	if (!(state.di > 0.0) || !(state.da > 0.0)) {
		trim_error_set(_TRIM_ERR_VIEW, "view: di = %g, da = %g",
		               state.di, state.da);
		return;
	}
	state.scale = (width < height ? width : height) / (2.0 * state.da);
	state.cx = vxmin + width / 2.0;
	state.cy = vymin + height / 2.0;
	state.znear = 1e-3 * (state.f.dist > view->r ? state.f.dist : view->r);
	state.valid = 1;
}

/* Clamp to a pixel range an int holds with room to spare. */
static int
to_pixel(double v)
{
	if (!(v > -1e9))
		return -1000000000;
	if (v > 1e9)
		return 1000000000;
	return (int)floor(v);
}

void
Trim_persp3(point_r3 *pt, int *vx, int *vy, REAL *pz)
{
	const struct trim_frame *f = &state.f;
	double d[3], xe, ye, ze, zc;
	if (!state.valid || !pt) {
		if (vx)
			*vx = 0;
		if (vy)
			*vy = 0;
		if (pz)
			*pz = -1.0;
		trim_error_set(_TRIM_ERR_VIS, !pt ? "Trim_persp3: pt is NULL"
		               : "Trim_persp3: no view (Trim_persp3_par "
		                 "was not called, or refused its view)");
		return;
	}
	d[0] = pt->x - f->cop[0];
	d[1] = pt->y - f->cop[1];
	d[2] = pt->z - f->cop[2];
	xe = d[0] * f->right[0] + d[1] * f->right[1] + d[2] * f->right[2];
	ye = d[0] * f->up[0] + d[1] * f->up[1] + d[2] * f->up[2];
	ze = d[0] * f->fwd[0] + d[1] * f->fwd[1] + d[2] * f->fwd[2];
	/* Behind the near plane the pixel means nothing; keep it finite.
	 * The depth tells the caller (pz < znear). */
	zc = ze > state.znear ? ze : state.znear;
	if (vx)
		*vx = to_pixel(state.cx +
		               state.scale * (state.di * xe / zc - state.ox));
	if (vy)
		*vy = to_pixel(state.cy -
		               state.scale * (state.di * ye / zc - state.oy));
	if (pz)
		*pz = ze;
}
