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
