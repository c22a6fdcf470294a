/* test-deviation.c - the benchmarks' deviation measures (deviation.c)
 * against values worked out by hand.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Surfaces: the plane x = s, y = t, z = 0 and the parabolic cylinder
 * x = s, y = t, z = s^2 (Bezier, z control values 0 0 1).  On the latter
 * the triangle (0,0) (1,0) (0,1) is 1/4 off at its edge midpoints (the
 * nearest surface point of (1/2, y, 1/2) is at s = 4^(-1/3)), and its
 * distance to the surface is checked against a 1D search (the surface
 * does not depend on t); a chord of the parabola is at most 1/(4 sqrt 2)
 * from it; an n-gon inscribed in a circle of radius r misses it by
 * r (1 - cos(pi / n)).
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-ext.h>

#include "testlib.h"
#include "bench/deviation.h"

static REAL knots_u[7], knots_v[5];
static point_r4 cps[7];

/* z = amp s^2 (amp 0: the plane); degree 2 x 1, 3 x 2 points. */
static nurbs_surface
surface(REAL amp)
{
	static const REAL ku[7] = { 0, 0, 0, 0, 1, 1, 1 };
	static const REAL kv[5] = { 0, 0, 0, 1, 1 };
	nurbs_surface s;
	int i, j;
	memcpy(knots_u, ku, sizeof ku);
	memcpy(knots_v, kv, sizeof kv);
	for (i = 0; i < 3; i++)
		for (j = 0; j < 2; j++) {
			point_r4 *p = &cps[i * 2 + j + 1];
			p->x = i / 2.0;
			p->y = j;
			p->z = i == 2 ? amp : 0.0;
			p->w = 1.0;
		}
	memset(&s, 0, sizeof s);
	s.degu = 2, s.degv = 1, s.ncpu = 3, s.ncpv = 2;
	s.nku = 6, s.nkv = 4;
	s.ku = knots_u, s.kv = knots_v, s.cp = cps;
	return s;
}

/* Reference: distance from p to segment ab, the plain way. */
static REAL
ref_segment(const point_r3 *p, const point_r3 *a, const point_r3 *b)
{
	REAL best = HUGE_VAL;
	int i;
	for (i = 0; i <= 200000; i++) {
		REAL t = i / 200000.0, x = a->x + t * (b->x - a->x);
		REAL y = a->y + t * (b->y - a->y), z = a->z + t * (b->z - a->z);
		REAL d = sqrt((p->x - x) * (p->x - x) +
		              (p->y - y) * (p->y - y) +
		              (p->z - z) * (p->z - z));
		best = d < best ? d : best;
	}
	return best;
}

/* Reference: distance from (x, *, z) to z = s^2, by a scan. */
static REAL
ref_parabola(REAL x, REAL z)
{
	REAL best = HUGE_VAL;
	int i;
	for (i = 0; i <= 1000000; i++) {
		REAL s = i / 1000000.0;
		REAL d = sqrt((s - x) * (s - x) + (s * s - z) * (s * s - z));
		best = d < best ? d : best;
	}
	return best;
}

static void
test_segments(void)
{
	/* A 64-gon in a tilted plane; samples hit the edge midpoints. */
	enum { N = 64, NS = 1024 };
	static point_r3 a[N], b[N], p[NS + 1];
	REAL r = 0.7, want = r * (1.0 - cos(M_PI / N)), d;
	int k;
	for (k = 0; k < N; k++) {
		REAL t0 = 2 * M_PI * k / N, t1 = 2 * M_PI * (k + 1) / N;
		a[k].x = 0.3 + r * cos(t0), a[k].y = -0.2 + r * sin(t0) * 0.6;
		a[k].z = 0.5 + r * sin(t0) * 0.8;
		b[k].x = 0.3 + r * cos(t1), b[k].y = -0.2 + r * sin(t1) * 0.6;
		b[k].z = 0.5 + r * sin(t1) * 0.8;
	}
	for (k = 0; k < NS; k++) {
		REAL t = 2 * M_PI * k / NS;
		p[k].x = 0.3 + r * cos(t), p[k].y = -0.2 + r * sin(t) * 0.6;
		p[k].z = 0.5 + r * sin(t) * 0.8;
	}
	d = bench_points_to_segments(p, NS, a, b, N);
	CHECK_NEAR(d, want, 1e-12);
	/* A point far away (past the grid's shells) is still exact. */
	p[NS].x = 0.3, p[NS].y = -0.2, p[NS].z = 10.5;
	d = bench_points_to_segments(&p[NS], 1, a, b, N);
	want = HUGE_VAL;
	for (k = 0; k < N; k++)
		want = fmin(want, ref_segment(&p[NS], &a[k], &b[k]));
	CHECK_NEAR(d, want, 1e-9);
	CHECK(bench_points_to_segments(p, 1, a, b, 0) == HUGE_VAL);
}

/* The rational quadratic circle, centre (0.5, 0.5), radius r. */
static void
circle(nurbs_curve *c, point_r3 cp[10], REAL kn[13], REAL r)
{
	static const REAL dx[9] = { 1, 1, 0, -1, -1, -1, 0, 1, 1 };
	static const REAL dy[9] = { 0, 1, 1, 1, 0, -1, -1, -1, 0 };
	static const REAL k[12] = { 0, 0, 0, .25, .25, .5, .5, .75, .75,
		                    1, 1, 1 };
	int i;
	for (i = 0; i < 9; i++) {
		cp[i + 1].x = 0.5 + r * dx[i];
		cp[i + 1].y = 0.5 + r * dy[i];
		cp[i + 1].z = i % 2 ? sqrt(0.5) : 1.0;
	}
	memcpy(kn + 1, k, sizeof k);
	c->deg = 2, c->ncp = 9, c->nk = 12;
	c->cp = cp, c->knot = kn;
}

static void
test_boundary_circle(void)
{
	enum { N = 48 };
	nurbs_surface s = surface(0.0);
	nurbs_curve nc;
	point_r3 cp[10];
	REAL kn[13], r = 0.4, want = r * (1.0 - cos(M_PI / N)), d;
	Trimming_curve_t tc[2];
	Trimming_tree_t tree;
	struct bench_mesh m;
	int k, nb = 0;
	circle(&nc, cp, kn, r);
	memset(tc, 0, sizeof tc);
	tc[1].nurbs = &nc;
	tree.holes = FALSE, tree.ncurves = 1, tree.curves = tc;
	bench_mesh_init(&m);
	bench_mesh_add_vertex(&m, 0.5, 0.5);
	for (k = 0; k < N; k++)
		bench_mesh_add_vertex(&m, 0.5 + r * cos(2 * M_PI * k / N),
		                      0.5 + r * sin(2 * M_PI * k / N));
	for (k = 0; k < N; k++)
		bench_mesh_add_tri(&m, 0, 1 + k, 1 + (k + 1) % N);
	bench_mesh_map(&m, &s);
	d = bench_dev_boundary(&s, &tree, &m, &nb);
	CHECK_INT(nb, N);
	CHECK_NEAR(d, want, 2e-3 * want);
	CHECK(d <= want * (1 + 1e-12));
	CHECK_NEAR(bench_dev_interior(&s, &m), 0.0, 1e-15);
	CHECK_NEAR(bench_dev_closest(&s, &m), 0.0, 1e-15);
	/* Drop a triangle: two boundary edges more, and the chord across
	 * the gap is now the mesh boundary there. */
	m.nt--;
	d = bench_dev_boundary(&s, &tree, &m, &nb);
	CHECK_INT(nb, N + 1);
	CHECK(d > want * 2);
	bench_mesh_free(&m);
}

/* The unit square as two triangles on z = s^2, the root a hole level
 * with no loops: the boundary is the square's image, and its edges
 * t = 0 and t = 1 are chords of the parabola. */
static void
test_square_parabola(void)
{
	nurbs_surface s = surface(1.0);
	Trimming_tree_t tree = { TRUE, 0, NULL };
	struct bench_mesh m;
	REAL want = 0.25 / sqrt(2.0), d;
	int nb = 0;
	bench_mesh_init(&m);
	bench_mesh_add_vertex(&m, 0, 0);
	bench_mesh_add_vertex(&m, 1, 0);
	bench_mesh_add_vertex(&m, 1, 1);
	bench_mesh_add_vertex(&m, 0, 1);
	bench_mesh_add_tri(&m, 0, 1, 2);
	bench_mesh_add_tri(&m, 0, 2, 3);
	bench_mesh_map(&m, &s);
	d = bench_dev_boundary(&s, &tree, &m, &nb);
	CHECK_INT(nb, 4);
	CHECK_NEAR(d, want, 1e-6);
	bench_mesh_free(&m);
}

/* The triangle (0,0) (1,0) (0,1) on z = s^2. */
static void
test_interior_closest(void)
{
	nurbs_surface s = surface(1.0);
	struct bench_mesh m;
	REAL x = pow(0.25, 1.0 / 3.0), su = 0, sv = 0;
	REAL mid = sqrt((x - .5) * (x - .5) + (x * x - .5) * (x * x - .5));
	REAL want = fmax(ref_parabola(0.5, 0.5),
	                 ref_parabola(1.0 / 3, 1.0 / 3));
	point_r3 q = { 0.5, 0.3, 0.5 };
	bench_mesh_init(&m);
	bench_mesh_add_vertex(&m, 0, 0);
	bench_mesh_add_vertex(&m, 1, 0);
	bench_mesh_add_vertex(&m, 0, 1);
	bench_mesh_add_tri(&m, 0, 1, 2);
	bench_mesh_map(&m, &s);
	CHECK_NEAR(bench_dev_interior(&s, &m), 0.25, 1e-14);
	/* The centroid is the farthest of the samples. */
	CHECK_NEAR(bench_dev_closest(&s, &m), want, 1e-9);
	CHECK_NEAR(ref_parabola(0.5, 0.5), mid, 1e-9);
	CHECK(bench_dev_closest(&s, &m) < bench_dev_interior(&s, &m));
	/* The foot of (0.5, 0.3, 0.5): s = 4^(-1/3), t = 0.3. */
	CHECK_NEAR(bench_closest_point(&s, &q, 0.5, 0.3, &su, &sv), mid, 1e-12);
	CHECK_NEAR(su, x, 1e-8);
	CHECK_NEAR(sv, 0.3, 1e-12);
	bench_mesh_free(&m);
}

/* Two triangles whose shared edge is off by 1e-7 (GLU's seams). */
static void
test_weld(void)
{
	nurbs_surface s = surface(0.0);
	Trimming_tree_t tree = { TRUE, 0, NULL };
	struct bench_mesh m;
	int nb = 0;
	bench_mesh_init(&m);
	bench_mesh_add_vertex(&m, 0, 0);
	bench_mesh_add_vertex(&m, 1, 0);
	bench_mesh_add_vertex(&m, 1, 1);
	bench_mesh_add_vertex(&m, 1e-7, 1e-7);
	bench_mesh_add_vertex(&m, 1, 1 - 1e-7);
	bench_mesh_add_vertex(&m, 0, 1);
	bench_mesh_add_tri(&m, 0, 1, 2);
	bench_mesh_add_tri(&m, 3, 4, 5);
	bench_mesh_map(&m, &s);
	bench_dev_boundary(&s, &tree, &m, &nb);
	CHECK_INT(nb, 6);
	bench_mesh_weld(&m, 2e-6);
	CHECK_INT(m.nv, 4);
	bench_mesh_map(&m, &s);
	CHECK_NEAR(bench_dev_boundary(&s, &tree, &m, &nb), 0.0, 1e-15);
	CHECK_INT(nb, 4);
	CHECK_INT(m.tri[1][0], 0);
	CHECK_INT(m.tri[1][1], 2);
	bench_mesh_free(&m);
}

int
main(void)
{
	TL_RUN(test_segments);
	TL_RUN(test_boundary_circle);
	TL_RUN(test_square_parabola);
	TL_RUN(test_interior_closest);
	TL_RUN(test_weld);
	return tl_done();
}
