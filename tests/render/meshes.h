/* meshes.h - small meshes built in memory for the renderer's tests and
 * benchmark (header only).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * They are made as the guide's xmview makes its surfaces: a malloc'ed
 * Trimmed_surface_t with only npt, nseg, npol and surface.* filled, so
 * the renderer must average its normals from the faces.
 */
#ifndef TRIM_TESTS_RENDER_MESHES_H
#define TRIM_TESTS_RENDER_MESHES_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-render.h>

__attribute__((unused)) static void
mesh_free(Trimmed_surface_t *ts)
{
	if (!ts)
		return;
	free(ts->surface.pt);
	free(ts->surface.seg);
	free(ts->surface.pol);
	free(ts);
}

/* Allocate a surface for npt points and npol polygons, 1-based. */
static Trimmed_surface_t *
mesh_alloc(int npt, int npol)
{
	Trimmed_surface_t *ts = calloc(1, sizeof *ts);
	if (!ts)
		return NULL;
	ts->surface.pt = calloc((size_t)npt + 1, sizeof *ts->surface.pt);
	ts->surface.pol = calloc((size_t)npol + 1, sizeof *ts->surface.pol);
	if (!ts->surface.pt || !ts->surface.pol) {
		mesh_free(ts);
		return NULL;
	}
	ts->npt = npt;
	ts->npol = npol;
	return ts;
}

/* The segments of the wave grid, as xmview lists them: every side of
 * every cell once, and the diagonals of split cells. */
static void
mesh_wave_segments(Trimmed_surface_t *ts, int n, int quads)
{
	int i, j, m = 0, max = 2 * n * (n + 1) + (quads ? 0 : n * n);
	ts->surface.seg = calloc((size_t)max + 1, sizeof *ts->surface.seg);
	if (!ts->surface.seg)
		return;
	for (j = 0; j <= n; j++)
		for (i = 0; i <= n; i++) {
			int a = j * (n + 1) + i + 1;
			if (i < n)
				ts->surface.seg[++m][0] = a, ts->surface.seg[m][1] = a + 1;
			if (j < n)
				ts->surface.seg[++m][0] = a,
				ts->surface.seg[m][1] = a + n + 1;
			if (i < n && j < n && !quads)
				ts->surface.seg[++m][0] = a,
				ts->surface.seg[m][1] = a + n + 2;
		}
	ts->nseg = m;
}

/* A wave z = amp sin(2 pi f x) cos(2 pi f y) over [-1, 1]^2 sampled on
 * n x n cells, each split into two triangles (quads when quads != 0). */
__attribute__((unused)) static Trimmed_surface_t *
mesh_wave(int n, double amp, double f, int quads)
{
	int i, j, p = 0;
	Trimmed_surface_t *ts =
		mesh_alloc((n + 1) * (n + 1), quads ? n * n : 2 * n * n);
	if (!ts)
		return NULL;
	for (j = 0; j <= n; j++)
		for (i = 0; i <= n; i++) {
			point_r3 *pt = &ts->surface.pt[j * (n + 1) + i + 1];
			pt->x = -1.0 + 2.0 * i / n;
			pt->y = -1.0 + 2.0 * j / n;
			pt->z = amp * sin(2 * M_PI * f * pt->x) *
			        cos(2 * M_PI * f * pt->y);
		}
	mesh_wave_segments(ts, n, quads);
	for (j = 0; j < n; j++)
		for (i = 0; i < n; i++) {
			int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2,
			    d = a + n + 1;
			if (quads) {
				int *q = ts->surface.pol[++p];
				q[0] = a, q[1] = b, q[2] = c, q[3] = d;
			} else {
				int *t = ts->surface.pol[++p];
				t[0] = a, t[1] = b, t[2] = c, t[3] = 0;
				t = ts->surface.pol[++p];
				t[0] = a, t[1] = c, t[2] = d, t[3] = 0;
			}
		}
	return ts;
}

/* Vertex (j, i) of a UV sphere with nlat x nlon cells: one vertex per
 * pole, the seam shared, so averaged normals are smooth everywhere. */
static int
sphere_index(int j, int i, int nlat, int nlon)
{
	if (j == 0)
		return 1;
	if (j == nlat)
		return 2 + (nlat - 1) * nlon;
	return 2 + (j - 1) * nlon + i % nlon;
}

/* A UV sphere of radius r with nlat x nlon cells, triangles wound
 * counter-clockwise seen from outside. */
__attribute__((unused)) static Trimmed_surface_t *
mesh_sphere(int nlat, int nlon, double r)
{
	int i, j, p = 0, npt = 2 + (nlat - 1) * nlon;
	Trimmed_surface_t *ts = mesh_alloc(npt, 2 * nlat * nlon);
	if (!ts)
		return NULL;
	for (j = 0; j <= nlat; j++)
		for (i = 0; i < nlon; i++) {
			double th = M_PI * j / nlat, ph = 2 * M_PI * i / nlon;
			point_r3 *pt = &ts->surface.pt[sphere_index(j, i, nlat, nlon)];
			pt->x = r * sin(th) * cos(ph);
			pt->y = r * sin(th) * sin(ph);
			pt->z = r * cos(th);
		}
	for (j = 0; j < nlat; j++)
		for (i = 0; i < nlon; i++) {
			int a = sphere_index(j, i, nlat, nlon);
			int b = sphere_index(j, i + 1, nlat, nlon);
			int c = sphere_index(j + 1, i + 1, nlat, nlon);
			int d = sphere_index(j + 1, i, nlat, nlon);
			int *t = ts->surface.pol[++p];
			t[0] = a, t[1] = d, t[2] = c, t[3] = 0;
			t = ts->surface.pol[++p];
			t[0] = a, t[1] = c, t[2] = b, t[3] = 0;
		}
	return ts;
}

/* The guide's view of a surface list (xtreeview's visual_do). */
__attribute__((unused)) static void
mesh_guide_view(Trimmed_surface_t **vt, int n, View_par_t *view)
{
	Bbox_t bb;
	Trim_surface_list_bbox(vt, n, &bb);
	Trim_guide_view(&bb, view);
}

#endif /* TRIM_TESTS_RENDER_MESHES_H */
