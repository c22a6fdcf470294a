/* test-mapping.c - tessellation parameters, Trim_new_surface, OBJ output
 * and bounding boxes of tessellated surfaces.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <dirent.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <trim/trim-core.h>
#include <trim/trim-eval.h>
#include <trim/trim-io.h>

#include "core/nurbs-eval.h"
#include "core/surface.h"
#include "eval/surfaces.h"
#include "testlib.h"

static char tmpdir[256];

static const char *
tmp_path(const char *name)
{
	static char buf[4][512];
	static int k;
	char *o = buf[k++ % 4];
	snprintf(o, sizeof buf[0], "%s/%s", tmpdir, name);
	return o;
}

static void
params_round_trip_and_clamp(void)
{
	Trim_par_t par;
	Sub_type_t sub;
	int nu, nv;
	REAL srt, crt;
	Trim_error_clear();
	Trim_set_params(_TRIM_UNIFORM, 0, 1000, 0.0, 0.25, &par);
	CHECK_INT(Trim_error_number(), 0);
	Trim_get_params(&par, &sub, &nu, &nv, &srt, &crt);
	CHECK_INT(sub, _TRIM_UNIFORM);
	CHECK_INT(nu, _TRIM_MINISO);
	CHECK_INT(nv, _TRIM_MAXISO);
	CHECK(srt == 0.0 && crt == 0.25);
	Trim_set_params(_TRIM_ADAPTIVE, 5, 5, 1e-3, 0.5, &par);
	Trim_get_params(&par, &sub, &nu, &nv, &srt, &crt);
	CHECK_INT(sub, _TRIM_ADAPTIVE);
	CHECK(srt == 1e-3 && crt == 0.5 && nu == 0 && nv == 0);
	Trim_get_params(&par, NULL, NULL, NULL, NULL, &crt); /* NULLs ok */
	CHECK(crt == 0.5);
	Trim_set_params(_TRIM_ADAPTIVE, 5, 5, -1.0, 0.5, &par);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_SRT);
	Trim_set_params(_TRIM_UNIFORM, 5, 5, 0.0, 0.0, &par);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_CRT);
	CHECK_INT(par.sub_par.niso.nu, 5); /* still filled */
	Trim_error_clear();
	Trim_set_params(_TRIM_UNIFORM, 5, 5, 0.0, 1.0, NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	/* An unknown grid type is an error now and in the tessellation
	 * that is given it: no grid the caller never asked for. */
	Trim_error_clear();
	Trim_set_params((Sub_type_t)7, 5, 5, 0.01, 0.05, &par);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "grid type 7");
	{
		nurbs_surface *nb = NULL;
		Trimmed_surface_t *ts = NULL;
		CHECK_INT(Trim_read_nurbs_file(TRIM_SRCDIR "/data/wave.db", &nb),
		          0);
		Trim_error_clear();
		CHECK_INT(Trim_nurbs_triangulation(nb, &par, &ts),
		          _TRIM_ERR_GENERIC);
		CHECK(ts == NULL);
		CHECK_CONTAINS(Trim_error_msg(), "grid type 7");
		Trim_free_nurbs(nb);
	}
}

/* A library-made tessellation of the whole square: an n x n grid of
 * points split into triangles (and a quad in the corner), with the
 * boundary as segments. */
static Trimmed_surface_t *
grid_tessellation(int n, int library)
{
	Trimmed_surface_t *ts
	    = library ? trim_surface_new() : calloc(1, sizeof *ts);
	int i, j, k = 0;
	ts->npt = n * n;
	ts->domain.pt = calloc((size_t)ts->npt + 1, sizeof *ts->domain.pt);
	for (i = 0; i < n; i++)
		for (j = 0; j < n; j++) {
			ts->domain.pt[i * n + j + 1].x = (double)i / (n - 1);
			ts->domain.pt[i * n + j + 1].y = (double)j / (n - 1);
		}
	ts->npol = 2 * (n - 1) * (n - 1) - 1;
	ts->domain.pol = calloc((size_t)ts->npol + 1, sizeof *ts->domain.pol);
	for (i = 0; i < n - 1; i++)
		for (j = 0; j < n - 1; j++) {
			int a = i * n + j + 1, b = a + n, c = b + 1, d = a + 1;
			if (i == 0 && j == 0) {
				Polvert_t q = { a, b, c, d };
				memcpy(ts->domain.pol[++k], q, sizeof q);
				continue;
			}
			Polvert_t t1 = { a, b, c, 0 }, t2 = { a, c, d, 0 };
			memcpy(ts->domain.pol[++k], t1, sizeof t1);
			memcpy(ts->domain.pol[++k], t2, sizeof t2);
		}
	ts->nseg = n - 1;
	ts->domain.seg = calloc((size_t)ts->nseg + 1, sizeof *ts->domain.seg);
	for (i = 1; i <= ts->nseg; i++)
		ts->domain.seg[i][0] = i, ts->domain.seg[i][1] = i + 1;
	return ts;
}

static void
mapping_evaluates_points_and_normals(void)
{
	nurbs_surface *ns = ts_sphere(1.5, 0, 0, 0);
	Trimmed_surface_t *ts = grid_tessellation(17, 1);
	trim_surface_ext *ext = trim_surface_ext_of(ts);
	int i, round;
	CHECK(ext != NULL);
	Trim_error_clear();
	for (round = 0; round < 2; round++) { /* again: recomputes, no leak */
		double worst = 0.0;
		Trim_new_surface(ns, ts);
		CHECK_INT(Trim_error_number(), 0);
		CHECK(ts->surface.pt && ts->surface.pol && ts->surface.seg);
		CHECK(ext->normal != NULL);
		for (i = 1; i <= ts->npt && ext->normal; i++) {
			point_r3 p, n;
			trim_nurbs_point(
			    ns, ts->domain.pt[i].x, ts->domain.pt[i].y, &p);
			trim_nurbs_normal(
			    ns, ts->domain.pt[i].x, ts->domain.pt[i].y, &n);
			worst = fmax(worst, ts_dist(&p, &ts->surface.pt[i]));
			worst
			    = fmax(worst, ts_dist(&n, &ext->normal[i]) * 1e-3);
			CHECK_NEAR(ts_len(&ts->surface.pt[i]), 1.5, 1e-12);
		}
		CHECK_MSG(worst < 1e-12, "mapping differs by %g", worst);
		CHECK(memcmp(ts->surface.pol + 1, ts->domain.pol + 1,
		          (size_t)ts->npol * sizeof *ts->domain.pol)
		    == 0);
		CHECK(memcmp(ts->surface.seg + 1, ts->domain.seg + 1,
		          (size_t)ts->nseg * sizeof *ts->domain.seg)
		    == 0);
	}
	Trim_delete_surface(ts);
	ts_free(ns);
}

/* The largest distance between Trim_new_surface's points and normals
 * on ts and the evaluator's, normals weighted 1e-3. */
static double
mapping_error(const nurbs_surface *ns, Trimmed_surface_t *ts)
{
	trim_surface_ext *ext = trim_surface_ext_of(ts);
	double worst = 0.0;
	int i;
	Trim_new_surface((nurbs_surface *)ns, ts);
	if (Trim_error_number() != 0 || !ext || !ext->normal)
		return HUGE_VAL;
	for (i = 1; i <= ts->npt; i++) {
		const point_r2 *d = &ts->domain.pt[i];
		point_r3 p, n;
		trim_nurbs_point(ns, d->x, d->y, &p);
		trim_nurbs_normal(ns, d->x, d->y, &n);
		worst = fmax(worst, ts_dist(&p, &ts->surface.pt[i]));
		worst = fmax(worst, ts_dist(&n, &ext->normal[i]) * 1e-3);
	}
	return worst;
}

/* Degree 1 x 1 surfaces have a mapping of their own (the patch's four
 * corners blended): the same points and normals as the evaluator's, on
 * a grid and on points each alone on its row, over several spans of
 * uneven knots, with weights, at the domain's border and beyond it
 * (clamped), where an edge collapses (the normal's fallback), on flat
 * patches (one normal each) and on a planar one that folds over. */
/* A degree 1 x 1 surface in the plane z = 0.3 x + 0.2 y + 1 over a
 * ncpu x ncpv net with corners xy[0..2 ncpu ncpv - 1], weights 1. */
static nurbs_surface *
planar_net(int ncpu, int ncpv, const REAL *xy)
{
	nurbs_surface *s = ts_new(1, 1, ncpu, ncpv);
	int i;
	ts_clamped(s->ku, 1, ncpu, 0.0, 1.0);
	ts_clamped(s->kv, 1, ncpv, 0.0, 1.0);
	for (i = 0; i < ncpu * ncpv; i++) {
		s->cp[i + 1].x = xy[2 * i];
		s->cp[i + 1].y = xy[2 * i + 1];
		s->cp[i + 1].z = 0.3 * xy[2 * i] + 0.2 * xy[2 * i + 1] + 1.0;
		s->cp[i + 1].w = 1.0;
	}
	return s;
}

static void
mapping_degree_1_matches_evaluator(void)
{
	/* a planar quadrilateral, not a parallelogram: one normal */
	static const REAL quad[] = { 0, 0, 0.2, 1.1, 1.3, -0.1, 0.9, 0.8 };
	/* a dart (the corner (0.3, 0.3) inside the triangle of the three
	 * others): planar, but the map folds over, so S_s x S_t turns
	 * round inside and no one normal will do */
	static const REAL dart[] = { 0, 0, 0, 1, 1, 0, 0.3, 0.3 };
	nurbs_surface *surf[6];
	int k, i;
	srand(7);
	surf[0] = ts_bilinear();
	surf[1] = ts_random(1, 1, 5, 4, 1, 1);
	surf[2] = ts_random(1, 1, 3, 3, 1, 1);
	for (i = 1; i <= 3; i++) /* s = 0 collapses to one point */
		surf[2]->cp[i] = surf[2]->cp[1];
	surf[3] = planar_net(2, 2, quad);
	surf[4] = planar_net(2, 2, dart);
	surf[5] = ts_random(1, 1, 2, 3, 1, 1); /* folded: two flat patches */
	for (i = 1; i <= 6; i++) {
		surf[5]->cp[i].w = 1.0;
		surf[5]->cp[i].z = (i % 3 == 2) ? 0.7 : 0.0;
		surf[5]->cp[i].x = (i - 1) / 3;
		surf[5]->cp[i].y = 0.5 * ((i - 1) % 3);
	}
	Trim_error_clear();
	for (k = 0; k < 6; k++) {
		Trimmed_surface_t *grid = grid_tessellation(17, 1);
		Trimmed_surface_t *alone = grid_tessellation(9, 1);
		double eg, ea;
		for (i = 1; i <= alone->npt; i++) {
			alone->domain.pt[i].x = 1.3 * ts_rand() - 0.15;
			alone->domain.pt[i].y = 1.3 * ts_rand() - 0.15;
		}
		eg = mapping_error(surf[k], grid);
		ea = mapping_error(surf[k], alone);
		CHECK_MSG(eg < 1e-12 && ea < 1e-12,
		          "surface %d: mapping differs by %g (grid), %g "
		          "(points alone)", k, eg, ea);
		Trim_delete_surface(grid);
		Trim_delete_surface(alone);
		ts_free(surf[k]);
	}
}

/* A Trimmed_surface_t the program made itself gets points but no
 * normals (the library keeps those only for its own). */
static void
mapping_program_made_surface(void)
{
	nurbs_surface *ns = ts_wave(6, 0.2);
	Trimmed_surface_t *ts = grid_tessellation(17, 0);
	Trim_new_surface(ns, ts);
	CHECK(ts->surface.pt != NULL);
	CHECK(trim_surface_ext_of(ts) == NULL);
	/* Its OBJ normals are the mesh's: unit, close to the exact ones. */
	CHECK_INT(
	    Trim_save_obj_ex(ts, tmp_path("prog.obj"), TRIM_OBJ_NORMALS, 0), 0);
	{
		FILE *f = fopen(tmp_path("prog.obj"), "r");
		char line[256];
		int nvn = 0;
		while (f && fgets(line, sizeof line, f)) {
			point_r3 n, e;
			if (sscanf(line, "vn %lf %lf %lf", &n.x, &n.y, &n.z)
			    != 3)
				continue;
			nvn++;
			CHECK_NEAR(ts_len(&n), 1.0, 1e-12);
			trim_nurbs_normal(
			    ns, ts->domain.pt[nvn].x, ts->domain.pt[nvn].y, &e);
			CHECK_MSG(ts_dist(&n, &e) < 0.3,
			    "vn %g %g %g, exact %g %g %g", n.x, n.y, n.z, e.x,
			    e.y, e.z);
		}
		if (f)
			fclose(f);
		CHECK_INT(nvn, ts->npt);
	}
	Trim_delete_surface(ts); /* frees the arrays, not ts */
	free(ts);
	Trim_new_surface(ns, NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	ts_free(ns);
}

/* Parse an OBJ file back: counts and every number compared exactly. */
static int
obj_matches(const char *path, const Trimmed_surface_t *ts,
    const point_r3 *normal, int domain)
{
	FILE *f = fopen(path, "r");
	char line[512];
	int nv = 0, nvt = 0, nvn = 0, nf = 0, ok = f != NULL;
	while (ok && fgets(line, sizeof line, f)) {
		double a, b, c;
		if (sscanf(line, "v %lf %lf %lf", &a, &b, &c) == 3) {
			nv++;
			if (domain)
				ok &= a == ts->domain.pt[nv].x
				    && b == ts->domain.pt[nv].y && c == 0.0;
			else
				ok &= a == ts->surface.pt[nv].x
				    && b == ts->surface.pt[nv].y
				    && c == ts->surface.pt[nv].z;
		} else if (sscanf(line, "vt %lf %lf", &a, &b) == 2) {
			nvt++;
			ok &= a == ts->domain.pt[nvt].x
			    && b == ts->domain.pt[nvt].y;
		} else if (sscanf(line, "vn %lf %lf %lf", &a, &b, &c) == 3) {
			nvn++;
			ok &= a == normal[nvn].x && b == normal[nvn].y
			    && c == normal[nvn].z;
		} else if (line[0] == 'f') {
			const int *p = ts->domain.pol[++nf];
			int v[4] = { 0, 0, 0, 0 }, t[4], n[4], k;
			int got = sscanf(line,
			    "f %d/%d/%d %d/%d/%d %d/%d/%d "
			    "%d/%d/%d",
			    &v[0], &t[0], &n[0], &v[1], &t[1], &n[1], &v[2],
			    &t[2], &n[2], &v[3], &t[3], &n[3]);
			if (got < 9)
				got = 3
				    * sscanf(line, "f %d %d %d %d", &v[0],
				        &v[1], &v[2], &v[3]);
			for (k = 0; k < 4; k++)
				ok &= v[k] == p[k];
			ok &= got == (p[3] ? 12 : 9);
		}
	}
	if (f)
		fclose(f);
	return ok && nv == ts->npt && nf == ts->npol
	    && nvt == (domain || !normal ? 0 : ts->npt)
	    && nvn == (domain || !normal ? 0 : ts->npt);
}

/* Lines of an OBJ file that start with prefix (-1: unreadable). */
static int
obj_count(const char *path, const char *prefix)
{
	FILE *f = fopen(path, "r");
	char line[512];
	int n = 0;
	if (!f)
		return -1;
	while (fgets(line, sizeof line, f))
		n += strncmp(line, prefix, strlen(prefix)) == 0;
	fclose(f);
	return n;
}

/* A mesh read from a .m file has surface points but no domain: it saves
 * (with mesh normals), except for texture coordinates. */
static void
obj_of_a_read_mesh(void)
{
	Trimmed_surface_t *m = NULL;
	char path[4200];
	snprintf(path, sizeof path, "%s/data/cube.m",
	    getenv("TRIM_SRCDIR") ? getenv("TRIM_SRCDIR") : TRIM_SRCDIR);
	CHECK_INT(Trim_read_mesh_file(path, &m), 0);
	if (!m)
		return;
	CHECK(m->domain.pt == NULL);
	CHECK_INT(Trim_save_obj_ex(m, tmp_path("mesh.obj"), 0, 0), 0);
	CHECK_INT(obj_count(tmp_path("mesh.obj"), "v "), m->npt);
	CHECK_INT(obj_count(tmp_path("mesh.obj"), "f "), m->npol);
	CHECK_INT(
	    Trim_save_obj_ex(m, tmp_path("mesh.obj"), TRIM_OBJ_NORMALS, 0), 0);
	CHECK_INT(obj_count(tmp_path("mesh.obj"), "vn "), m->npt);
	CHECK_INT(Trim_save_obj_ex(m, tmp_path("mesh.obj"), TRIM_OBJ_TEXCOORDS,
	              0),
	    _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "texture coordinates");
	CHECK_INT(Trim_save_obj_ex(m, tmp_path("mesh.obj"), TRIM_OBJ_DOMAIN, 0),
	    _TRIM_ERR_GENERIC);
	Trim_delete_surface(m);
}

/* Files of tmpdir whose names contain ".tmp" (left-over temporaries). */
static int
temporaries_left(void)
{
	DIR *d = opendir(tmpdir);
	struct dirent *e;
	int n = 0;
	while (d && (e = readdir(d)))
		n += strstr(e->d_name, ".tmp") != NULL;
	if (d)
		closedir(d);
	return n;
}

static void
obj_reads_back_exactly(void)
{
	nurbs_surface *ns = ts_random(3, 3, 6, 6, 1, 1);
	Trimmed_surface_t *ts = grid_tessellation(9, 1);
	trim_surface_ext *ext = trim_surface_ext_of(ts);
	const char *p = tmp_path("out.obj");
	struct stat st6, st17;
	Trim_error_clear();
	Trim_new_surface(ns, ts);
	CHECK_INT(
	    Trim_save_obj_ex(ts, p, TRIM_OBJ_TEXCOORDS | TRIM_OBJ_NORMALS, 0),
	    0);
	CHECK(obj_matches(p, ts, ext->normal, 0));
	CHECK_INT(stat(p, &st17), 0);
	Trim_save_mbj(ts, (char *)tmp_path("out.mbj"));
	CHECK_INT(Trim_error_number(), 0);
	CHECK(obj_matches(tmp_path("out.mbj"), ts, NULL, 0));
	CHECK_INT(
	    Trim_save_obj_ex(ts, tmp_path("dom.obj"), TRIM_OBJ_DOMAIN, 0), 0);
	CHECK(obj_matches(tmp_path("dom.obj"), ts, NULL, 1));
	/* A shorter precision makes a smaller file that no longer matches. */
	CHECK_INT(
	    Trim_save_obj_ex(ts, p, TRIM_OBJ_TEXCOORDS | TRIM_OBJ_NORMALS, 6),
	    0);
	CHECK_INT(stat(p, &st6), 0);
	CHECK(st6.st_size < st17.st_size);
	CHECK(!obj_matches(p, ts, ext->normal, 0));
	CHECK_INT(temporaries_left(), 0);
	Trim_delete_surface(ts);
	ts_free(ns);
}

static int
file_is(const char *path, const char *text)
{
	char buf[256] = "";
	FILE *f = fopen(path, "r");
	size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
	if (f)
		fclose(f);
	buf[n] = '\0';
	return strcmp(buf, text) == 0;
}

static void
write_text(const char *path, const char *text)
{
	FILE *f = fopen(path, "w");
	if (f) {
		fputs(text, f);
		fclose(f);
	}
}

/* A failed save (bad tessellation, missing directory, the disk filling
 * up half-way) leaves the old file as it was and no temporary behind. */
static void
obj_save_is_atomic(void)
{
	nurbs_surface *ns = ts_wave(8, 0.3);
	Trimmed_surface_t *ts = grid_tessellation(60, 1);
	const char *p = tmp_path("keep.mbj");
	struct rlimit old, small;
	Trim_new_surface(ns, ts);
	write_text(p, "old contents\n");
	/* Nothing mapped yet in a fresh tessellation: refused. */
	{
		Trimmed_surface_t *empty = grid_tessellation(3, 1);
		Trim_save_mbj(empty, (char *)p);
		CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
		CHECK_CONTAINS(Trim_error_msg(), "Trim_new_surface");
		Trim_delete_surface(empty);
	}
	CHECK(file_is(p, "old contents\n"));
	Trim_save_mbj(ts, (char *)tmp_path("no/such/dir/x.mbj"));
	CHECK_INT(Trim_error_number(), _TRIM_ERR_FWRITE);
	CHECK_CONTAINS(Trim_error_msg(), "no/such/dir/x.mbj");
	/* The file system refuses to grow the file beyond 4 kB. */
	CHECK_INT(getrlimit(RLIMIT_FSIZE, &old), 0);
	small = old;
	small.rlim_cur = 4096;
	signal(SIGXFSZ, SIG_IGN);
	CHECK_INT(setrlimit(RLIMIT_FSIZE, &small), 0);
	Trim_save_mbj(ts, (char *)p);
	CHECK_INT(setrlimit(RLIMIT_FSIZE, &old), 0);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_FWRITE);
	CHECK(file_is(p, "old contents\n"));
	CHECK_INT(temporaries_left(), 0);
	/* And a good save replaces it. */
	Trim_error_clear();
	Trim_save_mbj(ts, (char *)p);
	CHECK_INT(Trim_error_number(), 0);
	CHECK(obj_matches(p, ts, NULL, 0));
	Trim_delete_surface(ts);
	ts_free(ns);
}

static void
bbox_of_tessellations(void)
{
	nurbs_surface *a = ts_sphere(1.0, 0, 0, 0), *b = ts_wave(6, 0.5);
	Trimmed_surface_t *ta = grid_tessellation(9, 1);
	Trimmed_surface_t *tb = grid_tessellation(9, 1);
	Trimmed_surface_t *list[3];
	Bbox_t bb;
	Trim_new_surface(a, ta);
	Trim_new_surface(b, tb);
	Trim_surface_bbox(ta, &bb);
	/* The 9 x 9 grid hits both poles and the equator at x = +-1. */
	CHECK_NEAR(bb.zmin, -1.0, 1e-15);
	CHECK_NEAR(bb.zmax, 1.0, 1e-15);
	CHECK_NEAR(bb.xmin, -1.0, 1e-15);
	CHECK_NEAR(bb.xmax, 1.0, 1e-15);
	list[0] = ta, list[1] = NULL, list[2] = tb;
	Trim_surface_list_bbox(list, 3, &bb);
	CHECK_NEAR(bb.xmin, -1.0, 1e-15);
	CHECK_NEAR(bb.zmax, 1.0, 1e-15);
	{
		Bbox_t wb;
		int i;
		double zmax = -1e9;
		Trim_surface_bbox(tb, &wb);
		for (i = 1; i <= tb->npt; i++)
			zmax = fmax(zmax, tb->surface.pt[i].z);
		CHECK(wb.zmax == zmax);
		CHECK(bb.ymax == fmax(1.0, wb.ymax));
	}
	Trim_error_clear();
	Trim_surface_list_bbox(list + 1, 1, &bb);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	Trim_delete_surface(ta);
	Trim_delete_surface(tb);
	ts_free(a);
	ts_free(b);
}

/* A mesh file's vertex that no face uses is not part of the surface:
 * the box (and so the view of the mesh) leaves it out.  With no faces
 * and no segments, every point counts. */
static void
bbox_leaves_out_unused_vertices(void)
{
	static const char text[] = "Vertex 1  0 0 0\n"
	                           "Vertex 2  1 0 0\n"
	                           "Vertex 3  1e6 -1e6 1e6\n"
	                           "Vertex 4  0 2 0\n"
	                           "Face 1  1 2 4\n";
	Trimmed_surface_t *m = NULL;
	FILE *f = fopen(tmp_path("stray.m"), "w");
	Bbox_t bb;
	CHECK(f != NULL);
	if (!f)
		return;
	fputs(text, f);
	fclose(f);
	CHECK_INT(Trim_read_mesh_file(tmp_path("stray.m"), &m), 0);
	if (!m)
		return;
	Trim_surface_bbox(m, &bb);
	CHECK(bb.xmin == 0.0 && bb.xmax == 1.0);
	CHECK(bb.ymin == 0.0 && bb.ymax == 2.0);
	CHECK(bb.zmin == 0.0 && bb.zmax == 0.0);
	m->npol = 0;
	m->nseg = 0;
	Trim_surface_bbox(m, &bb);
	CHECK(bb.xmax == 1e6 && bb.ymin == -1e6 && bb.zmax == 1e6);
	Trim_delete_surface(m);
}

int
main(void)
{
	const char *base = getenv("TMPDIR");
	snprintf(tmpdir, sizeof tmpdir, "%s/trim-eval-XXXXXX",
	    base && *base ? base : "/tmp");
	if (!mkdtemp(tmpdir)) {
		printf("Bail out! cannot make a temporary directory\n");
		return 1;
	}
	TL_RUN(params_round_trip_and_clamp);
	TL_RUN(mapping_evaluates_points_and_normals);
	TL_RUN(mapping_degree_1_matches_evaluator);
	TL_RUN(mapping_program_made_surface);
	TL_RUN(obj_reads_back_exactly);
	TL_RUN(obj_save_is_atomic);
	TL_RUN(obj_of_a_read_mesh);
	TL_RUN(bbox_of_tessellations);
	TL_RUN(bbox_leaves_out_unused_vertices);
	{
		const char *names[] = { "out.obj", "out.mbj", "dom.obj",
			"keep.mbj", "prog.obj", "mesh.obj", "stray.m" };
		size_t i;
		for (i = 0; i < sizeof names / sizeof names[0]; i++)
			unlink(tmp_path(names[i]));
		rmdir(tmpdir);
	}
	return tl_done();
}
