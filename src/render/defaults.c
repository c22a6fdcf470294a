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

void
Trim_default_visual(Visual_par_t *vis)
{
	if (!vis)
		return;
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
	if (!attr)
		return;
	attr->color.c[0] = _TRIM_DEF_COLOR;
	attr->color.c[1] = _TRIM_DEF_COLOR;
	attr->color.c[2] = _TRIM_DEF_COLOR;
	attr->Ambient_rfl = _TRIM_DEF_AMBIENT;
	attr->Diffuse_rfl = _TRIM_DEF_DIFFUSE;
	attr->Specular_rfl = _TRIM_DEF_SPECULAR;
	attr->Gloss = _TRIM_DEF_GLOSS;
}

void
Trim_guide_view(const Bbox_t *bb, View_par_t *view)
{
	double dx, dy, dz, r;
	if (!bb || !view)
		return;
	dx = bb->xmax - bb->xmin;
	dy = bb->ymax - bb->ymin;
	dz = bb->zmax - bb->zmin;
	r = 0.5 * sqrt(dx * dx + dy * dy + dz * dz);
	memset(view, 0, sizeof *view);
	view->cs.x = (bb->xmax + bb->xmin) / 2.0;
	view->cs.y = (bb->ymax + bb->ymin) / 2.0;
	view->cs.z = (bb->zmax + bb->zmin) / 2.0;
	view->cop.x = view->cs.x + 2.0 * r;
	view->cop.y = view->cs.y;
	view->cop.z = view->cs.z + r;
	view->r = r;
	view->da = r / 2.0;
}
