/* surface-bbox.c - bounding boxes of tessellated surfaces (section 2.3).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>

#include <trim/trim-core.h>

#include "core/error.h"

static void
box_empty(Bbox_t *bb)
{
	bb->xmin = bb->ymin = bb->zmin = HUGE_VAL;
	bb->xmax = bb->ymax = bb->zmax = -HUGE_VAL;
}

/* Grow bb by the points of tsurf; returns how many it had. */
static int
box_add(Bbox_t *bb, const Trimmed_surface_t *ts)
{
	int i;
	if (!ts || !ts->surface.pt || ts->npt <= 0)
		return 0;
	for (i = 1; i <= ts->npt; i++) {
		const point_r3 *p = &ts->surface.pt[i];
		bb->xmin = fmin(bb->xmin, p->x),
		bb->xmax = fmax(bb->xmax, p->x);
		bb->ymin = fmin(bb->ymin, p->y),
		bb->ymax = fmax(bb->ymax, p->y);
		bb->zmin = fmin(bb->zmin, p->z),
		bb->zmax = fmax(bb->zmax, p->z);
	}
	return ts->npt;
}

static void
box_zero_if_empty(Bbox_t *bb, int n, const char *what)
{
	if (n > 0)
		return;
	bb->xmin = bb->xmax = bb->ymin = bb->ymax = bb->zmin = bb->zmax = 0.0;
	trim_error_set(_TRIM_ERR_GENERIC,
	    "%s: no surface points (call Trim_new_surface first)", what);
}

void
Trim_surface_bbox(Trimmed_surface_t *tsurf, Bbox_t *bb)
{
	if (!bb) {
		trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_surface_bbox: bb is NULL");
		return;
	}
	box_empty(bb);
	box_zero_if_empty(bb, box_add(bb, tsurf), "Trim_surface_bbox");
}

/* NULL entries of vtsurf are skipped; the box is that of all the
 * points of the others. */
void
Trim_surface_list_bbox(Trimmed_surface_t **vtsurf, int nsurf, Bbox_t *bb)
{
	int i, n = 0;
	if (!bb) {
		trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_surface_list_bbox: bb is NULL");
		return;
	}
	box_empty(bb);
	for (i = 0; vtsurf && i < nsurf; i++)
		n += box_add(bb, vtsurf[i]);
	box_zero_if_empty(bb, n, "Trim_surface_list_bbox");
}
