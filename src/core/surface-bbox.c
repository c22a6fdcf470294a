/* surface-bbox.c - bounding boxes of tessellated surfaces (section 2.3).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "core/surface.h"

static void
box_empty(Bbox_t *bb)
{
	bb->xmin = bb->ymin = bb->zmin = HUGE_VAL;
	bb->xmax = bb->ymax = bb->zmax = -HUGE_VAL;
}

static void
box_grow(Bbox_t *bb, const point_r3 *p)
{
	bb->xmin = fmin(bb->xmin, p->x), bb->xmax = fmax(bb->xmax, p->x);
	bb->ymin = fmin(bb->ymin, p->y), bb->ymax = fmax(bb->ymax, p->y);
	bb->zmin = fmin(bb->zmin, p->z), bb->zmax = fmax(bb->zmax, p->z);
}

/* Mark in used[1..npt] the points that polygons or segments of ts name
 * (indices out of range are no point); returns how many it marked. */
static int
mark_used(const Trimmed_surface_t *ts, unsigned char *used)
{
	int i, k, n = 0;
	for (i = 1; ts->surface.pol && i <= ts->npol; i++)
		for (k = 0; k < 4; k++) {
			int v = ts->surface.pol[i][k];
			if (v >= 1 && v <= ts->npt && !used[v])
				used[v] = 1, n++;
		}
	for (i = 1; ts->surface.seg && i <= ts->nseg; i++)
		for (k = 0; k < 2; k++) {
			int v = ts->surface.seg[i][k];
			if (v >= 1 && v <= ts->npt && !used[v])
				used[v] = 1, n++;
		}
	return n;
}

unsigned char *
trim_surface_used_points(const Trimmed_surface_t *ts, int *n)
{
	unsigned char *used = NULL;
	*n = ts && ts->surface.pt && ts->npt > 0 ? ts->npt : 0;
	if (*n > 0 && (ts->npol > 0 || ts->nseg > 0))
		used = calloc((size_t)ts->npt + 1, 1);
	if (used) {
		int m = mark_used(ts, used);
		if (m > 0)
			*n = m;
		else {
			free(used);
			used = NULL;
		}
	}
	return used;
}

/* Grow bb by the points of tsurf that count (see
 * trim_surface_used_points); returns how many they were. */
static int
box_add(Bbox_t *bb, const Trimmed_surface_t *ts)
{
	int i, n;
	unsigned char *used = trim_surface_used_points(ts, &n);
	for (i = 1; n > 0 && i <= ts->npt; i++)
		if (!used || used[i])
			box_grow(bb, &ts->surface.pt[i]);
	free(used);
	return n;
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
