/* obj.c - Wavefront OBJ output of tessellations: Trim_save_mbj() and
 * Trim_save_obj_ex().
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Numbers are printed with %.17g by default, which reads back (strtod)
 * to the very same doubles.  Files are written atomically (save.h): a
 * failed save leaves the old file as it was.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-eval.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/save.h"
#include "core/surface.h"

/* What one save writes. */
struct obj_job {
	const Trimmed_surface_t *ts;
	const point_r3 *normal; /* NULL: no vn */
	unsigned flags;
	int prec;
};

static int
check_polygons(const Trimmed_surface_t *ts, const Polvert_t *pol)
{
	int i, k;
	for (i = 1; i <= ts->npol; i++)
		for (k = 0; k < 4; k++) {
			int v = pol[i][k];
			if ((k == 3 && v == 0))
				continue;
			if (v < 1 || v > ts->npt)
				return trim_error_set(_TRIM_ERR_GENERIC,
				    "polygon %d refers to point %d "
				    "of %d",
				    i, v, ts->npt);
		}
	return 0;
}

static int
check_job(const struct obj_job *j)
{
	const Trimmed_surface_t *ts = j->ts;
	int domain = (j->flags & TRIM_OBJ_DOMAIN) != 0, st;
	if (!ts || ts->npt < 0 || ts->npol < 0)
		return trim_error_set(_TRIM_ERR_GENERIC, "no tessellation");
	if (ts->npt > 0 && !domain && !ts->surface.pt)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "no surface points to save (call Trim_new_surface first)");
	/* A mesh read from a .m file has no domain: fine unless asked. */
	if (ts->npt > 0 && !ts->domain.pt
	    && (domain || (j->flags & TRIM_OBJ_TEXCOORDS)))
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "no domain points to save%s",
		    domain ? "" : " as texture coordinates");
	if (ts->npol > 0 && !(domain ? ts->domain.pol : ts->surface.pol))
		return trim_error_set(_TRIM_ERR_GENERIC, "no polygons to save");
	if ((st = check_polygons(ts, domain ? ts->domain.pol : ts->surface.pol))
	    != 0)
		return st;
	if ((j->flags & TRIM_OBJ_NORMALS) && !domain && ts->npt > 0
	    && !j->normal)
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "out of memory for the normals");
	return 0;
}

/* Area-weighted vertex normals of the surface mesh (each polygon as a
 * fan of triangles): what a tessellation the program made itself gets,
 * since the library keeps exact normals only for its own.  NULL when
 * the mesh is unusable (check_job then says why) or memory runs out. */
static point_r3 *
mesh_normals(const Trimmed_surface_t *ts)
{
	point_r3 *n;
	int i, k;
	if (!ts || ts->npt <= 0 || !ts->surface.pt || ts->npol < 0
	    || (ts->npol > 0 && !ts->surface.pol)
	    || check_polygons(ts, ts->surface.pol) != 0)
		return NULL;
	n = calloc((size_t)ts->npt + 1, sizeof *n);
	for (i = 1; n && i <= ts->npol; i++) {
		const int *v = ts->surface.pol[i];
		const point_r3 *a = &ts->surface.pt[v[0]];
		for (k = 1; k + 1 < (v[3] ? 4 : 3); k++) {
			const point_r3 *b = &ts->surface.pt[v[k]];
			const point_r3 *c = &ts->surface.pt[v[k + 1]];
			REAL ux = b->x - a->x, uy = b->y - a->y,
			     uz = b->z - a->z;
			REAL wx = c->x - a->x, wy = c->y - a->y,
			     wz = c->z - a->z;
			point_r3 f = { uy * wz - uz * wy, uz * wx - ux * wz,
				ux * wy - uy * wx };
			int m;
			for (m = 0; m < (v[3] ? 4 : 3); m++) {
				n[v[m]].x += f.x;
				n[v[m]].y += f.y;
				n[v[m]].z += f.z;
			}
		}
	}
	for (i = 1; n && i <= ts->npt; i++) {
		REAL l
		    = sqrt(n[i].x * n[i].x + n[i].y * n[i].y + n[i].z * n[i].z);
		if (l > 0.0)
			n[i].x /= l, n[i].y /= l, n[i].z /= l;
		else
			n[i].x = 0.0, n[i].y = 0.0, n[i].z = 1.0;
	}
	return n;
}

/* One face: "f a b c", "f a/a ...", "f a//a ..." or "f a/a/a ...". */
static void
write_face(FILE *f, const int *v, int n, int vt, int vn)
{
	int k;
	fputc('f', f);
	for (k = 0; k < n; k++) {
		if (vt && vn)
			fprintf(f, " %d/%d/%d", v[k], v[k], v[k]);
		else if (vt)
			fprintf(f, " %d/%d", v[k], v[k]);
		else if (vn)
			fprintf(f, " %d//%d", v[k], v[k]);
		else
			fprintf(f, " %d", v[k]);
	}
	fputc('\n', f);
}

static void
write_obj(FILE *f, const struct obj_job *j)
{
	const Trimmed_surface_t *ts = j->ts;
	int domain = (j->flags & TRIM_OBJ_DOMAIN) != 0, p = j->prec, i;
	int vt = !domain && (j->flags & TRIM_OBJ_TEXCOORDS);
	int vn = !domain && (j->flags & TRIM_OBJ_NORMALS);
	const Polvert_t *pol = domain ? ts->domain.pol : ts->surface.pol;
	locale_t old = trim_c_locale_push(); /* a decimal point, always */
	fprintf(f, "# libtrim %s tessellation: %d points, %d polygons\n",
	    domain ? "domain" : "surface", ts->npt, ts->npol);
	for (i = 1; i <= ts->npt; i++) {
		if (domain)
			fprintf(f, "v %.*g %.*g 0\n", p, ts->domain.pt[i].x, p,
			    ts->domain.pt[i].y);
		else
			fprintf(f, "v %.*g %.*g %.*g\n", p, ts->surface.pt[i].x,
			    p, ts->surface.pt[i].y, p, ts->surface.pt[i].z);
	}
	for (i = 1; vt && i <= ts->npt; i++)
		fprintf(f, "vt %.*g %.*g\n", p, ts->domain.pt[i].x, p,
		    ts->domain.pt[i].y);
	for (i = 1; vn && i <= ts->npt; i++)
		fprintf(f, "vn %.*g %.*g %.*g\n", p, j->normal[i].x, p,
		    j->normal[i].y, p, j->normal[i].z);
	for (i = 1; i <= ts->npol; i++)
		write_face(f, pol[i], pol[i][3] ? 4 : 3, vt, vn);
	trim_c_locale_pop(old);
}

static int
write_job(FILE *f, const void *job)
{
	write_obj(f, job);
	return 0; /* a failed write shows in the stream's error flag */
}

int
Trim_save_obj_ex(const Trimmed_surface_t *tsurf, const char *path,
    unsigned flags, int precision)
{
	struct obj_job j;
	trim_surface_ext *ext = trim_surface_ext_of(tsurf);
	point_r3 *own = NULL;
	int st;
	if (!path || !*path)
		return trim_error_set(
		    _TRIM_ERR_FWRITE, "no file name to save to");
	j.ts = tsurf;
	j.normal = ext ? ext->normal : NULL;
	j.flags = flags;
	j.prec = precision <= 0 || precision > 17 ? 17 : precision;
	if ((flags & TRIM_OBJ_NORMALS) && !(flags & TRIM_OBJ_DOMAIN)
	    && !j.normal)
		j.normal = own = mesh_normals(tsurf);
	if ((st = check_job(&j)) == 0) {
		st = trim_save_atomic(path, write_job, &j);
	}
	free(own);
	return st;
}

void
Trim_save_mbj(Trimmed_surface_t *tsurf, char *fn)
{
	(void)Trim_save_obj_ex(tsurf, fn, 0, 17);
}
