/* defaults.c - the defaults of tables 2.2 and 2.3.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <trim/trim-core.h>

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
