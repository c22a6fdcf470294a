/* scene.c - preparing a visualization: checks, flattening, normals,
 * edges.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Normals: a surface the library made (Trim_new_surface()) carries exact
 * surface normals in its extension, and those are used as they are.  Any
 * other Trimmed_surface_t (the guide's xmview fills only npt, nseg, npol
 * and surface.*) is read from those fields alone, and its vertex normals
 * are the area-weighted average of the normals of the faces around them.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "core/surface.h"
#include "render/scene.h"

/* Most triangles one visualization may hold (keeps indices in 32 bits
 * and every allocation size far from overflow). */
#define SCENE_MAX_ITEMS (1 << 27)

int
trim_scene_check_visual(const Visual_par_t *vis)
{
	if (!vis)
		return trim_error_set(_TRIM_ERR_VIS,
		                      "visualization parameters are NULL");
	if ((int)vis->mode < _TRIM_WIREFRAME || (int)vis->mode > _TRIM_PHONG)
		return trim_error_set(_TRIM_ERR_VIS,
		                      "visualization mode %d is not one of "
		                      "table 2.2 (0..5)",
		                      (int)vis->mode);
	if ((int)vis->sys != _TRIM_OBJSYS && (int)vis->sys != _TRIM_COPSYS)
		return trim_error_set(_TRIM_ERR_VIS,
		                      "light system %d is neither _TRIM_OBJSYS "
		                      "nor _TRIM_COPSYS",
		                      (int)vis->sys);
	if (!(vis->pos.teta >= -360.0 && vis->pos.teta <= 360.0))
		return trim_error_set(_TRIM_ERR_VIS,
		                      "light teta %g is outside [-360, 360]",
		                      vis->pos.teta);
	if (!(vis->pos.fi >= -180.0 && vis->pos.fi <= 180.0))
		return trim_error_set(_TRIM_ERR_VIS,
		                      "light fi %g is outside [-180, 180]",
		                      vis->pos.fi);
	if (!vis->persp_par || !vis->persp_pro)
		return trim_error_set(_TRIM_ERR_VIS,
		                      "projection functions are NULL");
	return 0;
}

static int
check_fraction(const char *what, REAL v)
{
	if (!(v >= 0.0 && v <= 1.0))
		return trim_error_set(_TRIM_ERR_ATTR,
		                      "%s reflection %g is outside [0, 1]", what,
		                      v);
	return 0;
}

int
trim_scene_check_attrib(const Obj_attrib_t *attr)
{
	if (!attr)
		return trim_error_set(_TRIM_ERR_ATTR, "object attributes are NULL");
	if (check_fraction("ambient", attr->Ambient_rfl) ||
	    check_fraction("diffuse", attr->Diffuse_rfl) ||
	    check_fraction("specular", attr->Specular_rfl))
		return _TRIM_ERR_ATTR;
	if (!(attr->Gloss >= 0.0) || !isfinite(attr->Gloss))
		return trim_error_set(_TRIM_ERR_ATTR,
		                      "Phong exponent %g must be a finite "
		                      "number >= 0",
		                      attr->Gloss);
	return 0;
}

/* Count what surface s adds, checking its arrays and indices. */
static int
count_surface(const Trimmed_surface_t *ts, int s, long *npt, long *ntri)
{
	int i, k;
	if (!ts)
		return trim_error_set(_TRIM_ERR_GENERIC, "surface %d is NULL", s);
	if (ts->npt < 0 || ts->npol < 0 || ts->nseg < 0 ||
	    ts->npt > SCENE_MAX_ITEMS || ts->npol > SCENE_MAX_ITEMS ||
	    ts->nseg > SCENE_MAX_ITEMS)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "surface %d: bad counts (npt %d, nseg %d, "
		                      "npol %d)",
		                      s, ts->npt, ts->nseg, ts->npol);
	if ((ts->npt > 0 && !ts->surface.pt) ||
	    (ts->npol > 0 && !ts->surface.pol) ||
	    (ts->nseg > 0 && !ts->surface.seg))
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "surface %d has no surface points or "
		                      "polygons (was Trim_new_surface() called?)",
		                      s);
	for (i = 1; i <= ts->npol; i++) {
		const int *p = ts->surface.pol[i];
		int n = p[3] == 0 ? 3 : 4;
		for (k = 0; k < n; k++)
			if (p[k] < 1 || p[k] > ts->npt)
				return trim_error_set(_TRIM_ERR_GENERIC,
				                      "surface %d, polygon %d: "
				                      "point %d is not in 1..%d",
				                      s, i, p[k], ts->npt);
		*ntri += n - 2;
	}
	for (i = 1; i <= ts->nseg; i++)
		for (k = 0; k < 2; k++)
			if (ts->surface.seg[i][k] < 1 ||
			    ts->surface.seg[i][k] > ts->npt)
				return trim_error_set(_TRIM_ERR_GENERIC,
				                      "surface %d, segment %d: "
				                      "point %d is not in 1..%d",
				                      s, i, ts->surface.seg[i][k],
				                      ts->npt);
	*npt += ts->npt;
	if (*npt > SCENE_MAX_ITEMS || *ntri > SCENE_MAX_ITEMS)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "visualization too large (%ld points, %ld "
		                      "triangles)",
		                      *npt, *ntri);
	return 0;
}

static void
face_normal(const float *pos, const uint32_t *t, double n[3])
{
	const float *a = pos + 3 * t[0], *b = pos + 3 * t[1], *c = pos + 3 * t[2];
	double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
	double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
	n[0] = u[1] * v[2] - u[2] * v[1];
	n[1] = u[2] * v[0] - u[0] * v[2];
	n[2] = u[0] * v[1] - u[1] * v[0];
}

/* Unit length, or 0 for a null vector. */
static int
unit(float *v)
{
	double x = v[0], y = v[1], z = v[2];
	double l = sqrt(x * x + y * y + z * z);
	if (!(l > 1e-30) || !isfinite(l)) {
		v[0] = v[1] = v[2] = 0.0f; /* unlit rather than NaN */
		return 0;
	}
	v[0] = (float)(x / l);
	v[1] = (float)(y / l);
	v[2] = (float)(z / l);
	return 1;
}

/* The frame of pos: the centre of the box of the finite points that
 * count (trim_surface_used_points), and its largest half side (1 when
 * there is none, or it is 0). */
static void
scene_frame(struct trim_scene *sc, Trimmed_surface_t *const *vt, int nsurf)
{
	double lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3], half = 0.0;
	int s, i, k;
	hi[0] = hi[1] = hi[2] = -INFINITY;
	for (s = 0; s < nsurf; s++) {
		int n;
		unsigned char *used = trim_surface_used_points(vt[s], &n);
		for (i = 1; n > 0 && i <= vt[s]->npt; i++) {
			const point_r3 *p = &vt[s]->surface.pt[i];
			double c[3] = { p->x, p->y, p->z };
			if ((used && !used[i]) || !isfinite(c[0]) ||
			    !isfinite(c[1]) || !isfinite(c[2]))
				continue;
			for (k = 0; k < 3; k++) {
				lo[k] = c[k] < lo[k] ? c[k] : lo[k];
				hi[k] = c[k] > hi[k] ? c[k] : hi[k];
			}
		}
		free(used);
	}
	for (k = 0; k < 3; k++) {
		int any = lo[k] <= hi[k];
		/* Halves first: hi - lo may overflow, hi / 2 - lo / 2 not. */
		sc->origin[k] = any ? hi[k] / 2 + lo[k] / 2 : 0.0;
		if (any && hi[k] / 2 - lo[k] / 2 > half)
			half = hi[k] / 2 - lo[k] / 2;
	}
	sc->unit = half > 0.0 && isfinite(half) ? half : 1.0;
}

/* Copy surface s: points, exact normals where the library has them (the
 * others stay zero), triangles. */
static void
copy_surface(struct trim_scene *sc, const Trimmed_surface_t *ts, long *pt0,
             long *tri0, unsigned char *have_normal)
{
	const trim_surface_ext *ext = trim_surface_ext_of(ts);
	long base = *pt0, t = *tri0;
	int i, k;
	for (i = 1; i <= ts->npt; i++) {
		float *p = sc->pos + 3 * (base + i - 1);
		float *n = sc->nrm + 3 * (base + i - 1);
		p[0] = (float)((ts->surface.pt[i].x - sc->origin[0]) / sc->unit);
		p[1] = (float)((ts->surface.pt[i].y - sc->origin[1]) / sc->unit);
		p[2] = (float)((ts->surface.pt[i].z - sc->origin[2]) / sc->unit);
		if (ext && ext->normal) {
			n[0] = (float)ext->normal[i].x;
			n[1] = (float)ext->normal[i].y;
			n[2] = (float)ext->normal[i].z;
			have_normal[base + i - 1] = (unsigned char)unit(n);
		}
	}
	for (i = 1; i <= ts->npol; i++) {
		const int *p = ts->surface.pol[i];
		int n = p[3] == 0 ? 3 : 4;
		for (k = 1; k + 1 < n; k++, t++) {
			sc->tri[3 * t] = (uint32_t)(base + p[0] - 1);
			sc->tri[3 * t + 1] = (uint32_t)(base + p[k] - 1);
			sc->tri[3 * t + 2] = (uint32_t)(base + p[k + 1] - 1);
		}
	}
	*pt0 += ts->npt;
	*tri0 = t;
}

/* Average face normals into the vertices that have no exact one, then
 * wind every triangle like its vertex normals and keep its unit face
 * normal. */
static void
finish_normals(struct trim_scene *sc, const unsigned char *have_normal)
{
	long t, i, missing = 0;
	int k;
	for (i = 0; i < sc->npt; i++)
		missing += !have_normal[i];
	/* Library-made surfaces have every normal: skip the averaging. */
	for (t = 0; missing > 0 && t < sc->ntri; t++) {
		double n[3];
		face_normal(sc->pos, sc->tri + 3 * t, n);
		for (k = 0; k < 3; k++) {
			uint32_t v = sc->tri[3 * t + k];
			if (have_normal[v])
				continue;
			sc->nrm[3 * v] += (float)n[0];
			sc->nrm[3 * v + 1] += (float)n[1];
			sc->nrm[3 * v + 2] += (float)n[2];
		}
	}
	for (i = 0; missing > 0 && i < sc->npt; i++)
		if (!have_normal[i])
			unit(sc->nrm + 3 * i);
	for (t = 0; t < sc->ntri; t++) {
		uint32_t *tr = sc->tri + 3 * t;
		float *fn = sc->fnrm + 3 * t;
		double n[3], s = 0.0;
		face_normal(sc->pos, tr, n);
		for (k = 0; k < 3; k++)
			s += n[0] * (double)sc->nrm[3 * tr[k]] +
			     n[1] * (double)sc->nrm[3 * tr[k] + 1] +
			     n[2] * (double)sc->nrm[3 * tr[k] + 2];
		if (s < 0.0) {
			uint32_t x = tr[1];
			tr[1] = tr[2];
			tr[2] = x;
			n[0] = -n[0];
			n[1] = -n[1];
			n[2] = -n[2];
		}
		fn[0] = (float)n[0];
		fn[1] = (float)n[1];
		fn[2] = (float)n[2];
		unit(fn);
	}
}

static int
cmp_u64(const void *a, const void *b)
{
	uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
	return x < y ? -1 : x > y;
}

/* The edges to draw: each surface's segments when it lists them, else
 * the sides of its polygons (each shared side once). */
static int
build_edges(struct trim_scene *sc, Trimmed_surface_t *const *vt, int nsurf)
{
	long cap = 0, n = 0, base = 0, i, w;
	int s, k;
	uint64_t *e;
	for (s = 0; s < nsurf; s++)
		cap += vt[s]->nseg > 0 ? vt[s]->nseg : 4L * vt[s]->npol;
	e = malloc((size_t)(cap > 0 ? cap : 1) * sizeof *e);
	if (!e)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	for (s = 0; s < nsurf; s++) {
		const Trimmed_surface_t *ts = vt[s];
		for (i = 1; i <= ts->nseg; i++) {
			uint64_t a = (uint64_t)(base + ts->surface.seg[i][0] - 1);
			uint64_t b = (uint64_t)(base + ts->surface.seg[i][1] - 1);
			e[n++] = a < b ? a << 32 | b : b << 32 | a;
		}
		for (i = 1; ts->nseg == 0 && i <= ts->npol; i++) {
			const int *p = ts->surface.pol[i];
			int m = p[3] == 0 ? 3 : 4;
			for (k = 0; k < m; k++) {
				uint64_t a = (uint64_t)(base + p[k] - 1);
				uint64_t b = (uint64_t)(base + p[(k + 1) % m] - 1);
				e[n++] = a < b ? a << 32 | b : b << 32 | a;
			}
		}
		base += ts->npt;
	}
	qsort(e, (size_t)n, sizeof *e, cmp_u64);
	sc->edge = malloc((size_t)(n > 0 ? n : 1) * 2 * sizeof *sc->edge);
	if (!sc->edge) {
		free(e);
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	}
	for (i = 0, w = 0; i < n; i++) {
		if ((i > 0 && e[i] == e[i - 1]) || (e[i] >> 32) == (e[i] & 0xffffffffu))
			continue;
		sc->edge[2 * w] = (uint32_t)(e[i] >> 32);
		sc->edge[2 * w + 1] = (uint32_t)(e[i] & 0xffffffffu);
		w++;
	}
	sc->nedge = (int)w;
	free(e);
	return 0;
}

static int
alloc_arrays(struct trim_scene *sc, long npt, long ntri)
{
	size_t p = (size_t)(npt > 0 ? npt : 1), t = (size_t)(ntri > 0 ? ntri : 1);
	sc->pos = malloc(p * 3 * sizeof *sc->pos);
	sc->nrm = calloc(p * 3, sizeof *sc->nrm);
	sc->verts = malloc(p * sizeof *sc->verts);
	sc->hot = malloc(p * sizeof *sc->hot);
	sc->tri = malloc(t * 3 * sizeof *sc->tri);
	sc->fnrm = malloc(t * 3 * sizeof *sc->fnrm);
	if (!sc->pos || !sc->nrm || !sc->verts || !sc->hot || !sc->tri || !sc->fnrm)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "out of memory for %ld points, %ld "
		                      "triangles",
		                      npt, ntri);
	return 0;
}

static int
build(struct trim_scene *sc, Trimmed_surface_t *const *vt, int nsurf)
{
	long npt = 0, ntri = 0, p0 = 0, t0 = 0;
	unsigned char *have;
	int s, err;
	for (s = 0; s < nsurf; s++)
		if ((err = count_surface(vt[s], s, &npt, &ntri)) != 0)
			return err;
	if ((err = alloc_arrays(sc, npt, ntri)) != 0)
		return err;
	sc->npt = (int)npt;
	sc->ntri = (int)ntri;
	have = calloc((size_t)(npt > 0 ? npt : 1), 1);
	if (!have)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	scene_frame(sc, vt, nsurf);
	for (s = 0; s < nsurf; s++)
		copy_surface(sc, vt[s], &p0, &t0, have);
	finish_normals(sc, have);
	free(have);
	if (sc->vis.mode == _TRIM_WIREFRAME || sc->vis.mode == _TRIM_DEPTHCUEING ||
	    sc->vis.mode == _TRIM_HIDDENLINE)
		return build_edges(sc, vt, nsurf);
	return 0;
}

int
trim_scene_new(const Visual_par_t *vis, const Obj_attrib_t *attr,
               Trimmed_surface_t *const *vtsurf, int nsurf, trim_scene **out)
{
	struct trim_scene *sc;
	int err;
	if (out)
		*out = NULL;
	if ((err = trim_scene_check_visual(vis)) != 0 ||
	    (err = trim_scene_check_attrib(attr)) != 0)
		return err;
	if (!out || nsurf < 0 || (nsurf > 0 && !vtsurf))
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "bad surface list (%d surfaces)", nsurf);
	sc = calloc(1, sizeof *sc);
	if (!sc)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	sc->vis = *vis;
	sc->attr = *attr;
	pthread_mutex_init(&sc->lock, NULL);
	if ((err = build(sc, vtsurf, nsurf)) != 0) {
		trim_scene_free(sc);
		return err;
	}
	*out = sc;
	return 0;
}

void
trim_scene_free(trim_scene *sc)
{
	int i, j;
	if (!sc)
		return;
	pthread_mutex_destroy(&sc->lock);
	free(sc->pos);
	free(sc->nrm);
	free(sc->tri);
	free(sc->fnrm);
	free(sc->edge);
	free(sc->verts);
	free(sc->hot);
	for (i = 0; i < TRIM_RENDER_MAX_THREADS; i++)
		for (j = 0; j < TRIM_RENDER_MAX_THREADS; j++) {
			free(sc->tbin[i][j].id);
			free(sc->ebin[i][j].id);
		}
	free(sc);
}
