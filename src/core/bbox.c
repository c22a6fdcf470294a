/* bbox.c - bounding boxes of NURBS surfaces (section 2.3).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * With positive weights a NURBS surface lies in the convex hull of its
 * (Euclidean) control points, so their bounding box encloses it.  It is
 * not the tightest box, but it is exact to compute and what the guide's
 * programs use to place the view.
 */
#include "config.h"

#include <string.h>

#include <trim/trim-core.h>

#include "core/error.h"

void
Trim_nurbs_bbox(nurbs_surface *nurbs, Bbox_t *bb)
{
	int i, n;
	if (!bb) {
		trim_error_set(_TRIM_ERR_GENERIC,
		               "Trim_nurbs_bbox: bb is NULL");
		return;
	}
	memset(bb, 0, sizeof *bb);
	if (!nurbs || !nurbs->cp || nurbs->ncpu < 1 || nurbs->ncpv < 1) {
		trim_error_set(_TRIM_ERR_GENERIC,
		               "Trim_nurbs_bbox: no surface");
		return;
	}
	n = nurbs->ncpu * nurbs->ncpv;
	bb->xmin = bb->xmax = nurbs->cp[1].x;
	bb->ymin = bb->ymax = nurbs->cp[1].y;
	bb->zmin = bb->zmax = nurbs->cp[1].z;
	for (i = 2; i <= n; i++) {
		const point_r4 *p = &nurbs->cp[i];
		if (p->x < bb->xmin)
			bb->xmin = p->x;
		if (p->x > bb->xmax)
			bb->xmax = p->x;
		if (p->y < bb->ymin)
			bb->ymin = p->y;
		if (p->y > bb->ymax)
			bb->ymax = p->y;
		if (p->z < bb->zmin)
			bb->zmin = p->z;
		if (p->z > bb->zmax)
			bb->zmax = p->z;
	}
}
