/* mapping.c - Trim_new_surface: the domain tessellation mapped onto the
 * surface, with exact normals.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Points are evaluated with the prepared evaluator, which contracts the
 * surface along the last row t it saw: the grid points a tessellator
 * emits row by row then cost one curve evaluation each.  Normals come
 * from the same derivatives (S_s x S_t, with the limit at poles), so
 * shading is exact rather than averaged from the triangles.
 */
#include "config.h"

#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "core/nurbs-eval.h"
#include "core/surface.h"

/* Free the surface side of tsurf (and the normals), leaving NULLs. */
static void
drop_surface(Trimmed_surface_t *ts, trim_surface_ext *ext)
{
	free(ts->surface.pt);
	free(ts->surface.seg);
	free(ts->surface.pol);
	ts->surface.pt = NULL;
	ts->surface.seg = NULL;
	ts->surface.pol = NULL;
	if (ext) {
		free(ext->normal);
		ext->normal = NULL;
	}
}

/* A copy of n + 1 elements of size sz (element 0 included), or NULL
 * (also for n == 0 with no source). */
static void *
copy_array(const void *src, int n, size_t sz, int *fail)
{
	void *d;
	if (!src || n <= 0)
		return NULL;
	d = malloc(((size_t)n + 1) * sz);
	if (!d)
		*fail = 1;
	else
		memcpy(d, src, ((size_t)n + 1) * sz);
	return d;
}

static int
check_input(const nurbs_surface *nb, const Trimmed_surface_t *ts)
{
	int st;
	if (!ts)
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_new_surface: no tessellation");
	if ((st = trim_nurbs_check(nb)) != 0)
		return st;
	if (ts->npt < 0 || ts->nseg < 0 || ts->npol < 0
	    || (ts->npt > 0 && !ts->domain.pt)
	    || (ts->nseg > 0 && !ts->domain.seg)
	    || (ts->npol > 0 && !ts->domain.pol))
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "Trim_new_surface: inconsistent domain "
		    "tessellation (%d points, %d segments, "
		    "%d polygons)",
		    ts->npt, ts->nseg, ts->npol);
	return 0;
}

/* Bucket 0..n-1 of parameter t (anything outside [0, 1], NaN too,
 * goes to an end). */
static int
row_bucket(REAL t, int n)
{
	if (!(t > 0.0))
		return 0;
	if (t >= 1.0)
		return n - 1;
	return (int)(t * (REAL)(n - 1));
}

/* The points' indices ordered by rows: bucketed on t (one bucket per
 * point), stable, so the points of one iso-line t, which a triangulation
 * numbers column by column, come together and the prepared evaluator's
 * row cache serves them.  The order changes no value, only the speed.
 * NULL when out of memory (then index order it is). */
static int *
row_order(const Trimmed_surface_t *ts)
{
	int n = ts->npt, i;
	int *start = calloc((size_t)n + 2, sizeof *start);
	int *ord = malloc(((size_t)n + 1) * sizeof *ord);
	if (!start || !ord) {
		free(start);
		free(ord);
		return NULL;
	}
	for (i = 1; i <= n; i++)
		start[row_bucket(ts->domain.pt[i].y, n) + 1]++;
	for (i = 1; i <= n; i++)
		start[i] += start[i - 1];
	for (i = 1; i <= n; i++)
		ord[start[row_bucket(ts->domain.pt[i].y, n)]++] = i;
	free(start);
	return ord;
}

static void
map_points(
    struct trim_nurbs_prepared *pr, Trimmed_surface_t *ts, point_r3 *normal)
{
	int *ord = ts->npt > 1 ? row_order(ts) : NULL, k;
	for (k = 0; k < ts->npt; k++) {
		int i = ord ? ord[k] : k + 1;
		const point_r2 *d = &ts->domain.pt[i];
		if (normal)
			trim_nurbs_prepared_normal(
			    pr, d->x, d->y, &ts->surface.pt[i], &normal[i]);
		else
			trim_nurbs_prepared_eval(
			    pr, d->x, d->y, &ts->surface.pt[i], NULL, NULL);
	}
	free(ord);
}

void
Trim_new_surface(nurbs_surface *nurbs, Trimmed_surface_t *tsurf)
{
	struct trim_nurbs_prepared pr;
	trim_surface_ext *ext;
	int fail = 0;
	if (check_input(nurbs, tsurf) != 0)
		return;
	ext = trim_surface_ext_of(tsurf);
	drop_surface(tsurf, ext);
	if (trim_nurbs_prepare(&pr, nurbs) != 0)
		return;
	tsurf->surface.pt
	    = malloc(((size_t)tsurf->npt + 1) * sizeof *tsurf->surface.pt);
	if (ext && tsurf->npt > 0)
		ext->normal
		    = malloc(((size_t)tsurf->npt + 1) * sizeof *ext->normal);
	tsurf->surface.seg = copy_array(
	    tsurf->domain.seg, tsurf->nseg, sizeof *tsurf->surface.seg, &fail);
	tsurf->surface.pol = copy_array(
	    tsurf->domain.pol, tsurf->npol, sizeof *tsurf->surface.pol, &fail);
	if (fail || !tsurf->surface.pt
	    || (ext && tsurf->npt > 0 && !ext->normal)) {
		drop_surface(tsurf, ext);
		trim_nurbs_prepared_free(&pr);
		trim_error_set(_TRIM_ERR_GENERIC,
		    "out of memory mapping %d points", tsurf->npt);
		return;
	}
	map_points(&pr, tsurf, ext ? ext->normal : NULL);
	trim_nurbs_prepared_free(&pr);
}
