/* trim-mkexamples.c - writes the example surfaces and meshes of data/.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Usage: trim-mkexamples DIR.  Every example is built here from its
 * closed form and saved with the library's own writers, so the files are
 * exact (rational circles use the weight sqrt(2)/2 at full precision).
 * The output is committed in data/, so neither the build nor the tests
 * need to run this program; `make regen-examples` rewrites the files.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/nurbs-alloc.h"
#include "core/validate.h"

static const char *outdir;

static void
die(const char *what)
{
	fprintf(stderr, "trim-mkexamples: %s: %s\n", what, Trim_error_msg());
	exit(1);
}

static const char *
out_path(const char *name)
{
	static char buf[4096];
	snprintf(buf, sizeof buf, "%s/%s", outdir, name);
	return buf;
}

/* Clamped uniform knots k[1..ncp+deg+1] on [0, 1]. */
static void
clamped_knots(REAL *k, int deg, int ncp)
{
	int i, nk = ncp + deg + 1, spans = ncp - deg;
	for (i = 1; i <= nk; i++) {
		int j = i - deg - 1; /* 0 at the range's start */
		if (j < 0)
			j = 0;
		if (j > spans)
			j = spans;
		k[i] = (REAL)j / spans;
	}
}

/* The 9-point rational quadratic full circle: control directions and
 * weights, and its knots 0 0 0 .25 .25 .5 .5 .75 .75 1 1 1. */
static const REAL circ_x[9] = { 1, 1, 0, -1, -1, -1, 0, 1, 1 };
static const REAL circ_y[9] = { 0, 1, 1, 1, 0, -1, -1, -1, 0 };
static const REAL circ_knots[12] = { 0, 0, 0, .25, .25, .5, .5, .75, .75,
                                     1, 1, 1 };

static REAL
circ_w(int j)
{
	return j % 2 ? sqrt(0.5) : 1.0;
}

static nurbs_surface *
new_surface(const char *name, int degu, int degv, int ncpu, int ncpv)
{
	nurbs_surface *s = trim_nurbs_new(degu, degv, ncpu, ncpv);
	if (!s || trim_nurbs_set_name(s, name))
		die(name);
	return s;
}

static void
set_cp(nurbs_surface *s, int i, int j, REAL x, REAL y, REAL z, REAL w)
{
	point_r4 *p = &s->cp[(i - 1) * s->ncpv + j];
	/* Round-off dust such as cos(pi/2) = 6e-17, and -0, would only
	 * make the files harder to read. */
	if (fabs(z) < 1e-15)
		z = 0.0;
	p->x = x;
	p->y = y;
	p->z = z;
	p->w = w;
}

static void
save_db(const nurbs_surface *s)
{
	if (Trim_save_nurbs_file(out_path(s->name), s))
		die(s->name);
}

/* ---------------------------------------------------------------------
 * Surfaces
 * ------------------------------------------------------------------- */

/* The bilinear patch of FORMATS.md. */
static nurbs_surface *
make_plane(void)
{
	static const REAL y[3] = { 0, 0.5, 1 }, z[3] = { 0, 0.2, 0 };
	static const REAL kv[6] = { 0, 0, 0, 0.5, 1, 1 };
	nurbs_surface *s = new_surface("plane.db", 1, 1, 2, 3);
	int i, j;
	for (i = 1; i <= 2; i++)
		for (j = 1; j <= 3; j++)
			set_cp(s, i, j, i - 1, y[j - 1], z[j - 1], 1);
	clamped_knots(s->ku, 1, 2);
	memcpy(s->kv, kv, sizeof kv);
	return s;
}

/* A bicubic wave over the unit square: z = amp sin(2 pi x) cos(pi y) at
 * the control points of an n x n uniform clamped B-spline. */
static nurbs_surface *
make_wave(const char *name, int n, REAL amp)
{
	nurbs_surface *s = new_surface(name, 3, 3, n, n);
	int i, j;
	for (i = 1; i <= n; i++)
		for (j = 1; j <= n; j++) {
			REAL x = (REAL)(i - 1) / (n - 1);
			REAL y = (REAL)(j - 1) / (n - 1);
			set_cp(s, i, j, x, y,
			       amp * sin(2 * M_PI * x) * cos(M_PI * y), 1);
		}
	clamped_knots(s->ku, 3, n);
	clamped_knots(s->kv, 3, n);
	return s;
}

/* A surface of revolution about z: the profile (r_i, z_i) with weights
 * pw_i (degree pdeg, knots pk) in u, the full circle in v. */
static nurbs_surface *
make_revolution(const char *name, int pdeg, int np, const REAL *r,
                const REAL *z, const REAL *pw, const REAL *pk)
{
	nurbs_surface *s = new_surface(name, pdeg, 2, np, 9);
	int i, j;
	for (i = 1; i <= np; i++)
		for (j = 1; j <= 9; j++)
			set_cp(s, i, j, r[i - 1] * circ_x[j - 1],
			       r[i - 1] * circ_y[j - 1], z[i - 1],
			       pw[i - 1] * circ_w(j - 1));
	memcpy(&s->ku[1], pk, (size_t)(np + pdeg + 1) * sizeof *pk);
	memcpy(&s->kv[1], circ_knots, sizeof circ_knots);
	return s;
}

/* The octant x, y, z >= 0 of the unit sphere: a quarter meridian from
 * the equator to the pole (u) swept by a quarter circle (v), both
 * rational quadratic.  Row u = 3 collapses into the pole (0, 0, 1). */
static nurbs_surface *
make_sphere(void)
{
	static const REAL px[3] = { 1, 1, 0 }, pz[3] = { 0, 1, 1 };
	static const REAL cx[3] = { 1, 1, 0 }, cy[3] = { 0, 1, 1 };
	nurbs_surface *s = new_surface("sphere.db", 2, 2, 3, 3);
	int i, j;
	for (i = 1; i <= 3; i++)
		for (j = 1; j <= 3; j++)
			set_cp(s, i, j, px[i - 1] * cx[j - 1],
			       px[i - 1] * cy[j - 1], pz[i - 1],
			       circ_w(i - 1) * circ_w(j - 1));
	clamped_knots(s->ku, 2, 3);
	clamped_knots(s->kv, 2, 3);
	return s;
}

static nurbs_surface *
make_cylinder(void)
{
	static const REAL r[2] = { 1, 1 }, z[2] = { 0, 2 }, w[2] = { 1, 1 };
	static const REAL k[4] = { 0, 0, 1, 1 };
	return make_revolution("cylinder.db", 1, 2, r, z, w, k);
}

static nurbs_surface *
make_vase(void)
{
	static const REAL r[7] = { 0.35, 0.8, 0.75, 0.3, 0.25, 0.45, 0.5 };
	static const REAL z[7] = { 0, 0.2, 0.8, 1.2, 1.5, 1.8, 2.0 };
	static const REAL w[7] = { 1, 1, 1, 1, 1, 1, 1 };
	static const REAL k[11] = { 0, 0, 0, 0, .25, .5, .75, 1, 1, 1, 1 };
	return make_revolution("vase.db", 3, 7, r, z, w, k);
}

/* ---------------------------------------------------------------------
 * Trimming loops
 * ------------------------------------------------------------------- */

static void
set_polyline(Trimming_curve_t *c, int n, const REAL *xy)
{
	int i;
	c->vertices = calloc((size_t)n + 1, sizeof *c->vertices);
	if (!c->vertices)
		die("polyline");
	c->num_vertices = n;
	for (i = 1; i <= n; i++) {
		c->vertices[i].x = xy[2 * i - 2];
		c->vertices[i].y = xy[2 * i - 1];
	}
}

/* A regular n-gon (or a star when r2 > 0: 2n points alternating between
 * radius r and r2) around (cx, cy). */
static void
set_ngon(Trimming_curve_t *c, REAL cx, REAL cy, REAL r, REAL r2, int n)
{
	REAL xy[2 * 64];
	int i, m = r2 > 0 ? 2 * n : n;
	for (i = 0; i < m; i++) {
		REAL a = M_PI / 2 + 2 * M_PI * i / m;
		REAL rr = r2 > 0 && i % 2 ? r2 : r;
		xy[2 * i] = cx + rr * cos(a);
		xy[2 * i + 1] = cy + rr * sin(a);
	}
	set_polyline(c, m, xy);
}

static void
set_rect(Trimming_curve_t *c, REAL x0, REAL y0, REAL x1, REAL y1)
{
	REAL xy[8] = { x0, y0, x1, y0, x1, y1, x0, y1 };
	set_polyline(c, 4, xy);
}

/* The exact rational circle of centre (cx, cy) and radius r. */
static void
set_circle(Trimming_curve_t *c, REAL cx, REAL cy, REAL r)
{
	int j;
	c->nurbs = trim_curve_new(2, 9);
	if (!c->nurbs)
		die("circle");
	for (j = 1; j <= 9; j++) {
		c->nurbs->cp[j].x = cx + r * circ_x[j - 1];
		c->nurbs->cp[j].y = cy + r * circ_y[j - 1];
		c->nurbs->cp[j].z = circ_w(j - 1);
	}
	memcpy(&c->nurbs->knot[1], circ_knots, sizeof circ_knots);
	if (trim_curve_set_polygon(c))
		die("circle");
}

/* A closed cubic B-spline "blob": n points on a wobbly circle, the
 * first repeated at the end, with clamped uniform knots. */
static void
set_blob(Trimming_curve_t *c, REAL cx, REAL cy, REAL r, int n)
{
	int j;
	c->nurbs = trim_curve_new(3, n + 1);
	if (!c->nurbs)
		die("blob");
	for (j = 1; j <= n + 1; j++) {
		REAL a = 2 * M_PI * ((j - 1) % n) / n;
		REAL rr = r * (1 + 0.3 * sin(3 * a) + 0.1 * cos(2 * a));
		c->nurbs->cp[j].x = cx + rr * cos(a);
		c->nurbs->cp[j].y = cy + rr * sin(a);
		c->nurbs->cp[j].z = 1.0;
	}
	clamped_knots(c->nurbs->knot, 3, n + 1);
	if (trim_curve_set_polygon(c))
		die("blob");
}

static void
level(Trimming_tree_t *t, BOOL holes, int n)
{
	if (trim_tree_init(t, holes, n))
		die("tree");
}

static Trimmed_nurbs_t *
new_tnurbs(const nurbs_surface *s)
{
	Trimmed_nurbs_t *t = Trim_new_trimmed_nurbs_from(s);
	if (!t)
		die("tree");
	return t;
}

static void
save_tree(const char *name, Trimmed_nurbs_t *t)
{
	if (trim_nurbs_set_name(t->nurbs, name))
		die(name);
	if (Trim_save_trimmed_nurbs_file(out_path(name), t))
		die(name);
	Trim_free_trimmed_nurbs(t);
}

/* The wave with three polyline holes; the whole square is active. */
static void
make_wave_holes(const nurbs_surface *wave)
{
	static const REAL tri[6] = { 0.1, 0.1, 0.35, 0.12, 0.2, 0.35 };
	Trimmed_nurbs_t *t = new_tnurbs(wave);
	level(&t->tree, TRUE, 3);
	set_polyline(&t->tree.curves[1], 3, tri);
	set_rect(&t->tree.curves[2], 0.55, 0.1, 0.9, 0.4);
	set_ngon(&t->tree.curves[3], 0.5, 0.7, 0.2, 0, 24);
	save_tree("wave-holes.tree", t);
}

/* Four levels: an active octagon, two holes, islands in them, and a
 * hole inside an island. */
static void
make_islands(const nurbs_surface *wave)
{
	Trimmed_nurbs_t *t = new_tnurbs(wave);
	Trimming_curve_t *oct, *a, *b, *isl;
	level(&t->tree, FALSE, 1);
	oct = &t->tree.curves[1];
	set_ngon(oct, 0.5, 0.5, 0.48, 0, 8);
	level(&oct->sub, TRUE, 2);
	a = &oct->sub.curves[1];
	b = &oct->sub.curves[2];
	set_rect(a, 0.15, 0.28, 0.45, 0.72);
	level(&a->sub, FALSE, 1);
	isl = &a->sub.curves[1];
	set_ngon(isl, 0.3, 0.5, 0.13, 0, 4);
	level(&isl->sub, TRUE, 1);
	set_ngon(&isl->sub.curves[1], 0.3, 0.5, 0.05, 0, 3);
	set_ngon(b, 0.7, 0.5, 0.2, 0, 32);
	level(&b->sub, FALSE, 2);
	set_rect(&b->sub.curves[1], 0.62, 0.42, 0.68, 0.58);
	set_ngon(&b->sub.curves[2], 0.77, 0.5, 0.05, 0.025, 5);
	save_tree("islands.tree", t);
}

/* NURBS trims: an exact circle bounds the active disc, an exact circle
 * hole sits in it, and a polyline island in the hole. */
static void
make_nurbs_trim(const nurbs_surface *plane)
{
	static const REAL tri[6] = { 0.45, 0.45, 0.55, 0.45, 0.5, 0.55 };
	Trimmed_nurbs_t *t = new_tnurbs(plane);
	Trimming_curve_t *outer, *hole;
	level(&t->tree, FALSE, 1);
	outer = &t->tree.curves[1];
	set_circle(outer, 0.5, 0.5, 0.45);
	level(&outer->sub, TRUE, 1);
	hole = &outer->sub.curves[1];
	set_circle(hole, 0.5, 0.5, 0.2);
	level(&hole->sub, FALSE, 1);
	set_polyline(&hole->sub.curves[1], 3, tri);
	save_tree("nurbs-trim.tree", t);
}

/* Shoelace area of a polyline / of a finely sampled NURBS loop. */
static REAL
loop_area(const Trimming_curve_t *c)
{
	REAL a = 0, x0, y0, x1, y1;
	int i, n = 200000;
	if (!c->nurbs) {
		for (i = 1; i <= c->num_vertices; i++) {
			const point_r2 *p = &c->vertices[i];
			const point_r2 *q = &c->vertices[i % c->num_vertices
			                                 + 1];
			a += p->x * q->y - q->x * p->y;
		}
		return fabs(a) / 2;
	}
	for (i = 0; i < n; i++) {
		const nurbs_curve *k = c->nurbs;
		REAL lo = k->knot[k->deg + 1], hi = k->knot[k->ncp + 1];
		trim_curve_eval_at(k, lo + (hi - lo) * i / n, &x0, &y0);
		trim_curve_eval_at(k, lo + (hi - lo) * (i + 1) / n, &x1, &y1);
		a += x0 * y1 - x1 * y0;
	}
	return fabs(a) / 2;
}

/* The test surface of the baselines: bicubic 8 x 8, amplitude 0.3,
 * outer square, circle hole r = 0.2 with an r = 0.08 island, a 10-point
 * star hole, a closed cubic blob hole. */
static void
make_baseline(void)
{
	nurbs_surface *s = make_wave("baseline.db", 8, 0.3);
	Trimmed_nurbs_t *t = new_tnurbs(s);
	Trimming_curve_t *sq, *circle;
	REAL area;
	level(&t->tree, FALSE, 1);
	sq = &t->tree.curves[1];
	set_rect(sq, 0, 0, 1, 1);
	level(&sq->sub, TRUE, 3);
	circle = &sq->sub.curves[1];
	set_circle(circle, 0.3, 0.32, 0.2);
	level(&circle->sub, FALSE, 1);
	set_circle(&circle->sub.curves[1], 0.3, 0.32, 0.08);
	set_ngon(&sq->sub.curves[2], 0.74, 0.3, 0.16, 0.07, 5);
	set_blob(&sq->sub.curves[3], 0.55, 0.76, 0.12, 8);
	area = 1 - loop_area(circle) + loop_area(&circle->sub.curves[1])
	       - loop_area(&sq->sub.curves[2]) - loop_area(&sq->sub.curves[3]);
	printf("baseline.tree: trimmed domain area %.9f (star %.9f, blob "
	       "%.9f)\n", area, loop_area(&sq->sub.curves[2]),
	       loop_area(&sq->sub.curves[3]));
	save_tree("baseline.tree", t);
	save_db(s);
	trim_nurbs_free(s);
}

/* ---------------------------------------------------------------------
 * Meshes
 * ------------------------------------------------------------------- */

static FILE *
open_mesh(const char *name)
{
	FILE *f = fopen(out_path(name), "w");
	if (!f) {
		perror(name);
		exit(1);
	}
	return f;
}

static void
close_mesh(FILE *f, const char *name)
{
	if (fclose(f) != 0) {
		perror(name);
		exit(1);
	}
}

static const int cube_v[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 },
                                  { 0, 1, 0 }, { 0, 0, 1 }, { 1, 0, 1 },
                                  { 1, 1, 1 }, { 0, 1, 1 } };
/* The six sides, counter-clockwise seen from outside. */
static const int cube_q[6][4] = { { 1, 4, 3, 2 }, { 5, 6, 7, 8 },
                                  { 1, 2, 6, 5 }, { 2, 3, 7, 6 },
                                  { 3, 4, 8, 7 }, { 4, 1, 5, 8 } };

/* The unit cube as 12 triangles, ids 1..8 and 1..12. */
static void
make_cube(void)
{
	FILE *f = open_mesh("cube.m");
	int i, k = 0;
	fprintf(f, "# cube.m - the unit cube, 8 vertices, 12 triangles "
	        "(trim examples)\n");
	for (i = 0; i < 8; i++)
		fprintf(f, "Vertex %d  %d %d %d\n", i + 1, cube_v[i][0],
		        cube_v[i][1], cube_v[i][2]);
	for (i = 0; i < 6; i++) {
		const int *q = cube_q[i];
		fprintf(f, "Face %d  %d %d %d\n", ++k, q[0], q[1], q[2]);
		fprintf(f, "Face %d  %d %d %d\n", ++k, q[0], q[2], q[3]);
	}
	close_mesh(f, "cube.m");
}

/* A regular tetrahedron with sparse vertex and face ids. */
static void
make_tetra(void)
{
	static const int id[4] = { 10, 20, 35, 47 }, fid[4] = { 100, 205,
	                                                        311, 402 };
	static const int face[4][3] = { { 0, 2, 1 }, { 0, 1, 3 },
	                                { 1, 2, 3 }, { 2, 0, 3 } };
	static const int p[4][3] = { { 1, 1, 1 }, { 1, -1, -1 },
	                             { -1, 1, -1 }, { -1, -1, 1 } };
	FILE *f = open_mesh("tetra.m");
	int i;
	fprintf(f, "# tetra.m - a regular tetrahedron with sparse ids "
	        "(trim examples)\n#\n");
	for (i = 0; i < 4; i++)
		fprintf(f, "Vertex %d  %d %d %d\n", id[i], p[i][0], p[i][1],
		        p[i][2]);
	for (i = 0; i < 4; i++)
		fprintf(f, "Face %d  %d %d %d\n", fid[i], id[face[i][0]],
		        id[face[i][1]], id[face[i][2]]);
	close_mesh(f, "tetra.m");
}

/* The cube as six quads, with the attributes real files carry: vertex
 * normals, a face colour, sharp edges and corner normals. */
static void
make_cube_quads(void)
{
	FILE *f = open_mesh("cube-quads.m");
	REAL s = 1 / sqrt(3.0);
	int i;
	fprintf(f, "# cube-quads.m - the unit cube as 6 quads, with "
	        "attributes (trim examples)\n");
	for (i = 0; i < 8; i++)
		fprintf(f, "Vertex %d  %d %d %d {normal=(%.17g %.17g %.17g)}\n",
		        i + 1, cube_v[i][0], cube_v[i][1], cube_v[i][2],
		        (2 * cube_v[i][0] - 1) * s, (2 * cube_v[i][1] - 1) * s,
		        (2 * cube_v[i][2] - 1) * s);
	for (i = 0; i < 6; i++)
		fprintf(f, "Face %d  %d %d %d %d%s\n", i + 1, cube_q[i][0],
		        cube_q[i][1], cube_q[i][2], cube_q[i][3],
		        i == 1 ? " {rgb=(1 0 0) material=\"top\"}" : "");
	for (i = 0; i < 4; i++)
		fprintf(f, "Edge %d %d {sharp}\n", cube_q[1][i],
		        cube_q[1][(i + 1) % 4]);
	fprintf(f, "Corner 5 2 {normal=(0 0 1)}\n");
	close_mesh(f, "cube-quads.m");
}

int
main(int argc, char **argv)
{
	nurbs_surface *plane, *wave;
	if (argc != 2) {
		fprintf(stderr, "usage: trim-mkexamples DIR\n");
		return 2;
	}
	outdir = argv[1];
	plane = make_plane();
	wave = make_wave("wave.db", 7, 0.15);
	save_db(plane);
	save_db(wave);
	{
		nurbs_surface *s[3] = { make_sphere(), make_cylinder(),
		                        make_vase() };
		int i;
		for (i = 0; i < 3; i++) {
			save_db(s[i]);
			trim_nurbs_free(s[i]);
		}
	}
	make_wave_holes(wave);
	make_islands(wave);
	make_nurbs_trim(plane);
	make_baseline();
	make_cube();
	make_tetra();
	make_cube_quads();
	trim_nurbs_free(plane);
	trim_nurbs_free(wave);
	return 0;
}
