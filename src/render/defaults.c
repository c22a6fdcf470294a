/* defaults.c - the defaults of tables 2.2 and 2.3, and the view of the
 * guide's example programs.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-render.h>

#include "core/error.h"
#include "render/persp.h"

void
Trim_default_visual(Visual_par_t *vis)
{
	if (!vis) {
		trim_error_set(_TRIM_ERR_GENERIC,
		    "Trim_default_visual: vis is NULL");
		return;
	}
	vis->mode = _TRIM_DEF_MODE;
	vis->sys = _TRIM_DEF_SYS;
	vis->pos.teta = _TRIM_DEF_TETA;
	vis->pos.fi = _TRIM_DEF_FI;
	vis->persp_par = Trim_persp3_par;
	vis->persp_pro = Trim_persp3;
}

void
Trim_default_attrib(Obj_attrib_t *attr)
{
	if (!attr) {
		trim_error_set(_TRIM_ERR_GENERIC,
		    "Trim_default_attrib: attr is NULL");
		return;
	}
	attr->color.c[0] = _TRIM_DEF_COLOR;
	attr->color.c[1] = _TRIM_DEF_COLOR;
	attr->color.c[2] = _TRIM_DEF_COLOR;
	attr->Ambient_rfl = _TRIM_DEF_AMBIENT;
	attr->Diffuse_rfl = _TRIM_DEF_DIFFUSE;
	attr->Specular_rfl = _TRIM_DEF_SPECULAR;
	attr->Gloss = _TRIM_DEF_GLOSS;
}

/* Half the box's diagonal: the length of its half sides, each halved
 * before the subtraction (which then cannot overflow) and so exactly
 * the guide's 0.5 sqrt(dx^2 + dy^2 + dz^2) wherever that is finite. */
static double
half_diagonal(const Bbox_t *bb)
{
	double h[3] = { bb->xmax / 2 - bb->xmin / 2,
		        bb->ymax / 2 - bb->ymin / 2,
		        bb->zmax / 2 - bb->zmin / 2 };
	return trim_length3(h);
}

/* The middle of lo and hi, also where lo + hi overflows. */
static double
middle(double lo, double hi)
{
	double c = (hi + lo) / 2.0;
	return isfinite(c) ? c : hi / 2 + lo / 2;
}

void
Trim_guide_view(const Bbox_t *bb, View_par_t *view)
{
	double r;
	if (!bb || !view)
		return;
	r = half_diagonal(bb);
	memset(view, 0, sizeof *view);
	view->cs.x = middle(bb->xmin, bb->xmax);
	view->cs.y = middle(bb->ymin, bb->ymax);
	view->cs.z = middle(bb->zmin, bb->zmax);
	/* A box that is one point (a mesh of coincident vertices) gets a
	 * view around it all the same, of a size it keeps apart from the
	 * centre. */
	if (r == 0.0) {
		r = 1e-6 * fmax(fabs(view->cs.x),
		                fmax(fabs(view->cs.y), fabs(view->cs.z)));
		if (!(r > 1e-300))
			r = 1.0;
	}
	view->cop.x = view->cs.x + 2.0 * r;
	view->cop.y = view->cs.y;
	view->cop.z = view->cs.z + r;
	view->r = r;
	view->da = r / 2.0;
}
