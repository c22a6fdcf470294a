/* stubs-tmp.c - TEMPORARY weak stand-ins for the renderer and the curve
 * evaluator until the render and eval branches are merged.  Delete this
 * file at that merge (a weak stub in a static archive could otherwise
 * shadow the real code).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "core/nurbs-eval.h"
#include "render/render.h"
#include <trim/trim-core.h>

#define WEAK __attribute__((weak))

WEAK trim_pixbuf *
trim_pixbuf_new(int width, int height)
{
	trim_pixbuf *pb = calloc(1, sizeof *pb);

	if (!pb)
		return NULL;
	pb->width = width;
	pb->height = height;
	pb->stride = 4 * width;
	pb->pixels = calloc((size_t)width * (size_t)height, 4);
	pb->depth = calloc((size_t)width * (size_t)height, sizeof(float));
	return pb;
}

WEAK void
trim_pixbuf_free(trim_pixbuf *pb)
{
	if (!pb)
		return;
	free(pb->pixels);
	free(pb->depth);
	free(pb);
}

WEAK void
trim_pixbuf_clear(trim_pixbuf *pb, uint32_t rgb)
{
	int x, y;

	for (y = 0; y < pb->height; y++)
		for (x = 0; x < pb->width; x++)
			pb->pixels[y * (pb->stride / 4) + x] = rgb & 0xffffff;
}

struct trim_scene {
	int dummy;
};

WEAK int
trim_scene_new(const Visual_par_t *vis, const Obj_attrib_t *attr,
               Trimmed_surface_t *const *vtsurf, int nsurf,
               trim_scene **out)
{
	*out = calloc(1, sizeof **out);
	return 0;
}

WEAK void
trim_scene_free(trim_scene *scene)
{
	free(scene);
}

WEAK int
trim_scene_render(trim_scene *scene, View_par_t *view, trim_pixbuf *pb,
                  int vxmin, int vymin, int width, int height)
{
	return 0;
}

WEAK void
Trim_persp3_par(View_par_t *view, int vxmin, int vymin, unsigned int width,
                unsigned int height)
{
}

WEAK void
Trim_persp3(point_r3 *pt, int *vx, int *vy, REAL *pz)
{
	*vx = *vy = 0;
	*pz = 0.0;
}

WEAK void
trim_curve_point(const nurbs_curve *c, REAL x, point_r2 *p, point_r2 *dp)
{
	int i = 1 + (int)(x * (c->ncp - 1));

	p->x = c->cp[i].x;
	p->y = c->cp[i].y;
}

/* Public functions of io, eval and tess, so the examples link. */
#include "core/error.h"

WEAK int
Trim_read_trimmed_nurbs(FILE *f, Trimmed_nurbs_t **tnurbs)
{
	*tnurbs = NULL;
	return trim_error_set(_TRIM_ERR_FREAD, "reader not merged yet");
}

WEAK void
Trim_nurbs_bbox(nurbs_surface *nurbs, Bbox_t *bb)
{
	memset(bb, 0, sizeof *bb);
}

WEAK void
Trim_set_params(Sub_type_t sub, int nu, int nv, REAL srt, REAL crt,
                Trim_par_t *par)
{
	memset(par, 0, sizeof *par);
}

WEAK int
Trim_triangulation(Trimmed_nurbs_t *tnurbs, Trim_par_t *par,
                   Trimmed_surface_t **tsurf)
{
	return trim_error_set(_TRIM_ERR_GENERIC, "tess not merged yet");
}

WEAK void
Trim_new_surface(nurbs_surface *nurbs, Trimmed_surface_t *tsurf)
{
}

WEAK void
Trim_surface_bbox(Trimmed_surface_t *ts, Bbox_t *bb)
{
	int i;

	bb->xmin = bb->ymin = bb->zmin = 1e300;
	bb->xmax = bb->ymax = bb->zmax = -1e300;
	for (i = 1; i <= ts->npt; i++) {
		const point_r3 *p = &ts->surface.pt[i];
		bb->xmin = p->x < bb->xmin ? p->x : bb->xmin;
		bb->ymin = p->y < bb->ymin ? p->y : bb->ymin;
		bb->zmin = p->z < bb->zmin ? p->z : bb->zmin;
		bb->xmax = p->x > bb->xmax ? p->x : bb->xmax;
		bb->ymax = p->y > bb->ymax ? p->y : bb->ymax;
		bb->zmax = p->z > bb->zmax ? p->z : bb->zmax;
	}
}
