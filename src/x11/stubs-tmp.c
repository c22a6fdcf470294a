/* stubs-tmp.c - TEMPORARY weak stand-ins for the public functions of
 * the tess branch (and Trim_surface_bbox) that the guide's examples call,
 * until that branch is merged.  Delete this file at that merge (a weak
 * stub in a static archive could otherwise shadow the real code).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <string.h>

#include <trim/trim-core.h>
#include "core/error.h"

#define WEAK __attribute__((weak))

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
