/* test-grid.c - certified second-derivative bounds, uniform and adaptive
 * grids.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-tess.h>

#include "core/bounds.h"
#include "core/grid.h"
#include "core/nurbs-eval.h"
#include "eval/surfaces.h"
#include "testlib.h"

/* Largest |S(bary) - bary(S(corners))| over a lattice of n x n
 * barycentric points of the domain triangle a b c. */
static double
triangle_deviation(const nurbs_surface *ns, const point_r2 *a,
    const point_r2 *b, const point_r2 *c, int n)
{
	point_r3 pa, pb, pc;
	double worst = 0.0;
	int i, j;
	trim_nurbs_point(ns, a->x, a->y, &pa);
	trim_nurbs_point(ns, b->x, b->y, &pb);
	trim_nurbs_point(ns, c->x, c->y, &pc);
	for (i = 0; i <= n; i++)
		for (j = 0; i + j <= n; j++) {
			double l1 = (double)i / n, l2 = (double)j / n;
			double l0 = 1.0 - l1 - l2;
			point_r3 s, q;
			trim_nurbs_point(ns, l0 * a->x + l1 * b->x + l2 * c->x,
			    l0 * a->y + l1 * b->y + l2 * c->y, &s);
			q.x = l0 * pa.x + l1 * pb.x + l2 * pc.x;
			q.y = l0 * pa.y + l1 * pb.y + l2 * pc.y;
			q.z = l0 * pa.z + l1 * pb.z + l2 * pc.z;
			worst = fmax(worst, ts_dist(&s, &q));
		}
	return worst;
}

/* Both triangulations of the cell (either diagonal), n-point lattice. */
static double
cell_deviation(
    const nurbs_surface *ns, double s0, double s1, double t0, double t1, int n)
{
	point_r2 a = { s0, t0 }, b = { s1, t0 }, c = { s1, t1 }, d = { s0, t1 };
	double w = triangle_deviation(ns, &a, &b, &c, n);
	w = fmax(w, triangle_deviation(ns, &a, &c, &d, n));
	w = fmax(w, triangle_deviation(ns, &a, &b, &d, n));
	return fmax(w, triangle_deviation(ns, &b, &c, &d, n));
}

static nurbs_surface *
test_surface(int k)
{
	switch (k) {
	case 0:
		return ts_wave(8, 0.3);
	case 1:
		return ts_sphere(1.0, 0.3, 0, 0);
	case 2:
		return ts_random(5, 5, 8, 7, 1, 1);
	case 3:
		return ts_random(3, 2, 9, 6, 0, 2); /* unclamped, rational */
	default:
		return ts_random(2, 4, 6, 8, 1, 2);
	}
}
#define NSURF 5

/* A random cell inside one knot span of ns. */
static void
random_cell(const nurbs_surface *ns, double r[4])
{
	int nsu, nsv, I, J;
	REAL *bu = trim_bounds_breaks(ns, 0, &nsu);
	REAL *bv = trim_bounds_breaks(ns, 1, &nsv);
	double a, b;
	I = (int)(ts_rand() * nsu);
	J = (int)(ts_rand() * nsv);
	a = ts_rand(), b = ts_rand();
	r[0] = bu[I] + (bu[I + 1] - bu[I]) * fmin(a, b);
	r[1] = bu[I] + (bu[I + 1] - bu[I]) * fmax(a, b);
	if (ts_rand() < 0.3) /* sometimes the whole span */
		r[0] = bu[I], r[1] = bu[I + 1];
	a = ts_rand(), b = ts_rand();
	r[2] = bv[J] + (bv[J + 1] - bv[J]) * fmin(a, b);
	r[3] = bv[J] + (bv[J + 1] - bv[J]) * fmax(a, b);
	if (ts_rand() < 0.3)
		r[2] = bv[J], r[3] = bv[J + 1];
	free(bu);
	free(bv);
}

/* The bound is never below the sampled deviation, for whole cells,
 * random sub-triangles inside them, and from the table too. */
static void
grid_cell_bound_is_certified(void)
{
	int k, c, fails = 0;
	for (k = 0; k < NSURF; k++) {
		nurbs_surface *ns = test_surface(k);
		struct trim_bounds *t = trim_bounds_new(ns, 0);
		CHECK(t != NULL);
		for (c = 0; c < 40 && t; c++) {
			double r[4], exact, table, dev;
			trim_bound2 m;
			int i;
			random_cell(ns, r);
			exact
			    = trim_grid_cell_bound(ns, r[0], r[1], r[2], r[3]);
			trim_bounds_lookup(t, r[0], r[1], r[2], r[3], &m);
			table = trim_bound_deviation(
			    &m, r[1] - r[0], r[3] - r[2]);
			dev = cell_deviation(ns, r[0], r[1], r[2], r[3], 12);
			if (!(dev <= exact && dev <= table)) {
				fails++;
				printf("# surface %d cell [%g %g]x[%g %g]: "
				       "deviation "
				       "%g, bound %g, table %g\n",
				    k, r[0], r[1], r[2], r[3], dev, exact,
				    table);
			}
			for (i = 0; i < 5; i++) { /* random triangles inside */
				point_r2 p[3];
				int v;
				for (v = 0; v < 3; v++) {
					p[v].x
					    = r[0] + (r[1] - r[0]) * ts_rand();
					p[v].y
					    = r[2] + (r[3] - r[2]) * ts_rand();
				}
				dev = triangle_deviation(
				    ns, &p[0], &p[1], &p[2], 10);
				if (!(dev <= exact))
					fails++;
			}
		}
		trim_bounds_free(t);
		ts_free(ns);
	}
	CHECK_INT(fails, 0);
}

/* The bound of a bilinear patch covers its twist exactly: on any cell
 * its sampled deviation is within a factor 2 of the bound (and above
 * 0, so the test can fail). */
static void
grid_bilinear_bound_is_tight(void)
{
	nurbs_surface *ns = ts_bilinear();
	double b = trim_grid_cell_bound(ns, 0, 1, 0, 1);
	double dev = cell_deviation(ns, 0, 1, 0, 1, 40);
	CHECK(dev > 0.0);
	CHECK(dev <= b);
	CHECK_MSG(b <= 2.0 * dev, "bound %g, deviation %g", b, dev);
	ts_free(ns);
}

static double
bbox_diagonal(const nurbs_surface *ns)
{
	double lo[3] = { 1e300, 1e300, 1e300 },
	       hi[3] = { -1e300, -1e300, -1e300 };
	int i;
	for (i = 1; i <= ns->ncpu * ns->ncpv; i++) {
		const double x[3] = { ns->cp[i].x, ns->cp[i].y, ns->cp[i].z };
		int c;
		for (c = 0; c < 3; c++)
			lo[c] = fmin(lo[c], x[c]), hi[c] = fmax(hi[c], x[c]);
	}
	return sqrt((hi[0] - lo[0]) * (hi[0] - lo[0])
	    + (hi[1] - lo[1]) * (hi[1] - lo[1])
	    + (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

/* Every knot value (mapped to the unit square) is a grid line. */
static int
grid_has_knots(const nurbs_surface *ns, const Grid_par_t *g)
{
	int n, i, j, ok = 1;
	for (int dir = 0; dir < 2; dir++) {
		REAL *b = trim_bounds_breaks(ns, dir, &n);
		const REAL *a = dir ? g->v : g->u;
		int na = dir ? g->nv : g->nu;
		for (i = 0; i <= n; i++) {
			int found = 0;
			for (j = 1; j <= na; j++)
				found |= a[j] == b[i];
			ok &= found;
		}
		free(b);
	}
	return ok;
}

static int
grid_is_sorted(const Grid_par_t *g)
{
	int i,
	    ok = g->u[1] == 0.0 && g->v[1] == 0.0 && g->u[g->nu] == 1.0
	    && g->v[g->nv] == 1.0;
	for (i = 1; i < g->nu; i++)
		ok &= g->u[i] < g->u[i + 1];
	for (i = 1; i < g->nv; i++)
		ok &= g->v[i] < g->v[i + 1];
	return ok;
}

/* Surfaces for SRT down to 1e-5 of the diagonal within _TRIM_MAXISO
 * lines: a gentle bicubic wave, a sphere octant, a degree 5 graph. */
static nurbs_surface *
gentle_surface(int k)
{
	switch (k) {
	case 0:
		return ts_wave(8, 0.02);
	case 1:
		return ts_octant();
	default:
		return ts_graph(5, 4, 9, 8, 0.3);
	}
}

/* Max sampled deviation over the cells of g (every `stride`-th cell). */
static double
grid_deviation(const nurbs_surface *ns, const Grid_par_t *g, int stride)
{
	double worst = 0.0;
	int i, j, c = 0;
	for (i = 1; i < g->nu; i++)
		for (j = 1; j < g->nv; j++)
			if (c++ % stride == 0)
				worst = fmax(worst,
				    cell_deviation(ns, g->u[i], g->u[i + 1],
				        g->v[j], g->v[j + 1], 6));
	return worst;
}

/* Adaptive grids keep every cell within SRT, sampled, for SRT from
 * 1e-1 to 1e-5 of the diagonal; the reported grid bound is <= SRT.  The
 * wavier surfaces may need more than _TRIM_MAXISO lines at the finest
 * levels: then _TRIM_ERR_SRT is the right answer. */
static void
check_adaptive(const nurbs_surface *ns, const char *what, int may_fail)
{
	double diag = bbox_diagonal(ns);
	int e;
	for (e = 1; e <= 5; e++) {
		double srt = diag * pow(10.0, -e), worst, bound;
		Grid_par_t g;
		int st = trim_grid_adaptive(ns, srt, &g);
		if (st == _TRIM_ERR_SRT && may_fail && e >= 3) {
			CHECK_CONTAINS(Trim_error_msg(), "iso-lines");
			printf(
			    "# %s srt %.1e: %s\n", what, srt, Trim_error_msg());
			continue;
		}
		CHECK_MSG(
		    st == 0, "%s srt %g: %s", what, srt, Trim_error_msg());
		if (st != 0)
			continue;
		CHECK(grid_is_sorted(&g));
		CHECK(grid_has_knots(ns, &g));
		bound = trim_grid_bound(ns, &g);
		CHECK_MSG(bound <= srt, "bound %g > srt %g", bound, srt);
		worst = grid_deviation(ns, &g, e >= 4 ? 7 : 1);
		CHECK_MSG(worst <= srt, "%s: deviation %g > srt %g", what,
		    worst, srt);
		printf("# %s srt %.1e: %d x %d lines, bound/srt %.2f, "
		       "sampled/srt %.2f\n",
		    what, srt, g.nu, g.nv, bound / srt, worst / srt);
		trim_grid_clear(&g);
	}
}

static void
grid_adaptive_meets_srt(void)
{
	char name[32];
	int k;
	for (k = 0; k < 3; k++) {
		nurbs_surface *ns = gentle_surface(k);
		snprintf(name, sizeof name, "gentle %d", k);
		check_adaptive(ns, name, 0);
		ts_free(ns);
	}
	for (k = 0; k < NSURF; k++) {
		nurbs_surface *ns = test_surface(k);
		snprintf(name, sizeof name, "surface %d", k);
		check_adaptive(ns, name, 1);
		ts_free(ns);
	}
}

/* A tiny SRT is refused with the count it would need. */
static void
grid_adaptive_refuses_tiny_srt(void)
{
	nurbs_surface *ns = ts_wave(8, 0.3);
	Grid_par_t g;
	CHECK_INT(trim_grid_adaptive(ns, 1e-9, &g), _TRIM_ERR_SRT);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_SRT);
	CHECK_CONTAINS(Trim_error_msg(), "iso-lines");
	CHECK(g.u == NULL && g.v == NULL);
	CHECK_INT(trim_grid_adaptive(ns, 0.0, &g), _TRIM_ERR_SRT);
	CHECK_INT(trim_grid_adaptive(ns, NAN, &g), _TRIM_ERR_SRT);
	ts_free(ns);
}

/* A linearly parametrised plane needs no lines beyond its knots. */
static void
grid_adaptive_flat_needs_only_knots(void)
{
	nurbs_surface *ns = ts_graph(3, 4, 9, 8, 0.0);
	Grid_par_t g;
	int nsu, nsv;
	REAL *bu = trim_bounds_breaks(ns, 0, &nsu);
	REAL *bv = trim_bounds_breaks(ns, 1, &nsv);
	CHECK_INT(trim_grid_adaptive(ns, 1e-9, &g), 0);
	CHECK_INT(g.nu, nsu + 1);
	CHECK_INT(g.nv, nsv + 1);
	trim_grid_clear(&g);
	free(bu);
	free(bv);
	ts_free(ns);
}

/* Uniform grids: exactly as many lines as asked when the knots fit, all
 * knots in, as even as possible; more lines only when knots force it. */
static void
grid_uniform_contains_knots(void)
{
	nurbs_surface *ns = ts_random(3, 2, 12, 5, 1, 2);
	Grid_par_t g;
	int nsu, nsv, i;
	REAL *bu = trim_bounds_breaks(ns, 0, &nsu);
	REAL *bv = trim_bounds_breaks(ns, 1, &nsv);
	CHECK_INT(trim_grid_uniform(ns, 40, 30, &g), 0);
	CHECK_INT(g.nu, 40);
	CHECK_INT(g.nv, 30);
	CHECK(grid_is_sorted(&g));
	CHECK(grid_has_knots(ns, &g));
	/* Evenness: no cell wider than the widest span's share. */
	for (i = 1; i < g.nu; i++)
		CHECK(g.u[i + 1] - g.u[i] <= 2.5 / 39);
	trim_grid_clear(&g);
	/* Fewer lines asked than knots: the knots win. */
	CHECK_INT(trim_grid_uniform(ns, 3, 2, &g), 0);
	CHECK_INT(g.nu, nsu + 1);
	CHECK_INT(g.nv, nsv + 1 > 2 ? nsv + 1 : 2);
	CHECK(grid_has_knots(ns, &g));
	trim_grid_clear(&g);
	/* Clamped to _TRIM_MAXISO. */
	CHECK_INT(trim_grid_uniform(ns, 100000, -5, &g), 0);
	CHECK_INT(g.nu, _TRIM_MAXISO);
	CHECK_INT(g.nv, nsv + 1 > 2 ? nsv + 1 : 2);
	trim_grid_clear(&g);
	free(bu);
	free(bv);
	ts_free(ns);
}

/* The uniform grid from a bounds table's breaks is the one from the
 * surface, bit for bit (the tessellator uses the table's). */
static int
same_grid(const Grid_par_t *a, const Grid_par_t *b)
{
	return a->nu == b->nu && a->nv == b->nv
	    && memcmp(a->u + 1, b->u + 1, (size_t)a->nu * sizeof *a->u) == 0
	    && memcmp(a->v + 1, b->v + 1, (size_t)a->nv * sizeof *a->v) == 0;
}

static void
grid_uniform_table_is_uniform(void)
{
	static const int size[][2] = { { 40, 30 }, { 3, 2 }, { 100000, -5 },
		{ 7, 300 } };
	int k, n;
	for (k = 0; k < 4; k++) {
		nurbs_surface *ns = ts_random(1 + k, 3 - k / 2, 9 + 5 * k,
		    4 + 3 * k, k % 2, 1 + k % 3);
		struct trim_bounds *t = trim_bounds_new(ns, 0);
		CHECK(t != NULL);
		for (n = 0; t && n < 4; n++) {
			Grid_par_t a, b;
			CHECK_INT(trim_grid_uniform(ns, size[n][0], size[n][1],
			              &a),
			    0);
			CHECK_INT(trim_grid_uniform_table(t, size[n][0],
			              size[n][1], &b),
			    0);
			CHECK(same_grid(&a, &b));
			trim_grid_clear(&a);
			trim_grid_clear(&b);
		}
		trim_bounds_free(t);
		ts_free(ns);
	}
}

/* Increasing lines: every other a break of the table's (the exact
 * doubles, where the ranges must not step into the next interval), the
 * others random, and 0 and 1. */
static int
mixed_lines(const struct trim_bounds *t, int dir, REAL *x, int max)
{
	const REAL *b = dir ? t->sbv : t->sbu;
	int nb = (dir ? t->nsv : t->nsu) * t->sub, i, n = 1;
	x[0] = 0.0;
	for (i = 1; i < nb && n < max - 2; i++) {
		REAL r = b[i - 1] + (b[i] - b[i - 1]) * ts_rand();
		if (r > x[n - 1] && r < b[i] && ts_rand() < 0.7)
			x[n++] = r;
		if (ts_rand() < 0.6)
			x[n++] = b[i];
	}
	x[n] = 1.0;
	return n; /* intervals */
}

/* The ranges of a grid's intervals found by one walk are those of the
 * search per interval. */
static void
grid_ranges_walk_is_search(void)
{
	int k, dir, i, same = 1;
	for (k = 0; k < 6; k++) {
		nurbs_surface *ns = ts_random(1 + k % 3, 2, 6 + 4 * k, 5 + k,
		    k % 2, 1 + k % 2);
		struct trim_bounds *t = trim_bounds_new(ns, 0);
		CHECK(t != NULL);
		for (dir = 0; t && dir < 2; dir++) {
			REAL x[400];
			int r[800], n = mixed_lines(t, dir, x, 400);
			trim_bounds_ranges(t, dir, x, n, r);
			for (i = 0; i < n; i++) {
				int lo, hi;
				trim_bounds_range(t, dir, x[i], x[i + 1], &lo,
				    &hi);
				same &= lo == r[2 * i] && hi == r[2 * i + 1];
			}
		}
		trim_bounds_free(t);
		ts_free(ns);
	}
	CHECK(same);
}

/* A surface whose bounds overflow into NaN (control points near the
 * largest double, of both signs) certifies nothing: the tessellation's
 * bound is infinite, never a number, on the table's path for NaN. */
static void
grid_nan_bounds_certify_nothing(void)
{
	nurbs_surface *ns = ts_random(3, 3, 6, 6, 1, 1);
	struct trim_bounds *t;
	Trimmed_surface_t *ts = NULL;
	Trim_par_t par;
	int i;
	for (i = 1; i <= 36; i++) {
		ns->cp[i].x = (i % 2 ? 1.7e308 : -1.7e308) * ts_rand();
		ns->cp[i].w = 1.0;
	}
	t = trim_bounds_new(ns, 0);
	CHECK(t != NULL);
	CHECK(t && t->rect_nan);
	Trim_set_params(_TRIM_UNIFORM, 9, 7, 0.0, 0.1, &par);
	CHECK_INT(Trim_nurbs_triangulation(ns, &par, &ts), 0);
	CHECK(ts && Trim_surface_bound(ts) == HUGE_VAL);
	if (ts)
		Trim_delete_surface(ts);
	trim_bounds_free(t);
	ts_free(ns);
}

static void
grid_uniform_too_many_knots(void)
{
	nurbs_surface *ns = ts_random(1, 1, 400, 3, 1, 1);
	Grid_par_t g;
	CHECK_INT(trim_grid_uniform(ns, 10, 10, &g), _TRIM_ERR_GRID);
	CHECK_CONTAINS(Trim_error_msg(), "400 distinct knot values");
	CHECK(g.u == NULL);
	CHECK_INT(trim_grid_adaptive(ns, 0.1, &g), _TRIM_ERR_GRID);
	CHECK_CONTAINS(Trim_error_msg(), "400 x 3 distinct knot values");
	CHECK(g.u == NULL);
	CHECK(trim_grid_bound(ns, &g) == HUGE_VAL);
	ts_free(ns);
}

static void
grid_insert_keeps_order(void)
{
	Grid_par_t g;
	int i;
	CHECK_INT(trim_grid_alloc(&g, 2, 2), 0);
	g.u[1] = g.v[1] = 0.0;
	g.u[2] = g.v[2] = 1.0;
	CHECK_INT(trim_grid_insert(&g, 0, 0.5), 0);
	CHECK_INT(trim_grid_insert(&g, 0, 0.25), 0);
	CHECK_INT(trim_grid_insert(&g, 0, 0.5), 0); /* already there */
	CHECK_INT(trim_grid_insert(&g, 1, 0.75), 0);
	CHECK_INT(g.nu, 4);
	CHECK_INT(g.nv, 3);
	CHECK(g.u[2] == 0.25 && g.u[3] == 0.5 && g.v[2] == 0.75);
	CHECK(grid_is_sorted(&g));
	CHECK_INT(trim_grid_insert(&g, 0, 1.5), _TRIM_ERR_GENERIC);
	for (i = 0; g.nu < _TRIM_MAXISO; i++)
		CHECK_INT(trim_grid_insert(&g, 0, ts_rand()), 0);
	CHECK(grid_is_sorted(&g));
	CHECK_INT(trim_grid_insert(&g, 0, 0.123456789), _TRIM_ERR_GRID);
	CHECK_INT(g.nu, _TRIM_MAXISO);
	trim_grid_clear(&g);
	CHECK_INT(trim_grid_alloc(&g, 1, 5), _TRIM_ERR_GENERIC);
}

/* =====================================================================
 * The adaptive plan against a straightforward reference
 * =================================================================== */

/* The plan of grid.c written the plain way, to check its shortcuts
 * (block maxima, the memo of half-steps, hints, lower bounds that skip
 * the table plan or later shares).  On a field of nu x nv intervals
 * with bounds M[I * nv + J], for each share theta of SRT: v starts with
 * the cells its largest Muv + Mvv needs within (1 - theta) SRT, then
 * twice, u gets for each interval the fewest cells that fit every
 * sub-rectangle along it at v's widths, and v likewise.  The fewest
 * cells that fit are found by plain search here. */
#define REF_CAP 1000000
static const double ref_share[] = { 0.5, 0.1, 0.25, 0.4, 0.6, 0.75, 0.9 };

struct ref_field {
	int nu, nv;
	const REAL *bu, *bv;
	const trim_bound2 *M;
};

static int
ref_fits(const trim_bound2 *A, double len, int c, double k, double srt)
{
	return trim_bound_deviation(A, len / c, k) <= srt;
}

/* The least c in [1, REF_CAP] that fits, or REF_CAP: doubling, then
 * bisection (fitting only gets easier with more cells). */
static int
ref_least(const trim_bound2 *A, double len, double k, double srt)
{
	int lo = 0, hi = 1;
	while (!ref_fits(A, len, hi, k, srt)) {
		if (hi >= REF_CAP)
			return REF_CAP;
		lo = hi;
		hi = hi > REF_CAP / 2 ? REF_CAP : 2 * hi;
	}
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (ref_fits(A, len, mid, k, srt))
			hi = mid;
		else
			lo = mid;
	}
	return hi;
}

/* Counts out[] of direction dir (0: u) from the other's counts in[]. */
static void
ref_step(
    const struct ref_field *f, int dir, const int *in, int *out, double srt)
{
	int n = dir ? f->nv : f->nu, no = dir ? f->nu : f->nv, I, J;
	const REAL *b = dir ? f->bv : f->bu, *o = dir ? f->bu : f->bv;
	for (I = 0; I < n; I++) {
		out[I] = 1;
		for (J = 0; J < no; J++) {
			const trim_bound2 *m
			    = dir ? &f->M[J * f->nv + I] : &f->M[I * f->nv + J];
			trim_bound2 A = *m;
			int c;
			if (dir)
				A.muu = m->mvv, A.mvv = m->muu;
			c = ref_least(&A, b[I + 1] - b[I],
			    (o[J + 1] - o[J]) / in[J], srt);
			out[I] = c > out[I] ? c : out[I];
		}
	}
}

/* v's start for share theta (as grid.c: NaN bounds as infinite). */
static void
ref_start(const struct ref_field *f, double theta, double srt, int *n)
{
	int I, J;
	for (J = 0; J < f->nv; J++) {
		double av = 0.0, len = f->bv[J + 1] - f->bv[J], hmax, c;
		for (I = 0; I < f->nu; I++) {
			double s
			    = f->M[I * f->nv + J].mvv + f->M[I * f->nv + J].muv;
			av = isnan(s) ? HUGE_VAL : fmax(av, s);
		}
		hmax = sqrt(8.0 * srt * (1 - theta) / av);
		c = hmax > 0.0 ? ceil(len / hmax) : REF_CAP;
		n[J] = c > REF_CAP ? REF_CAP : c < 1.0 ? 1 : (int)c;
	}
}

static long
ref_sum(const int *c, int n)
{
	long s = 0;
	while (n-- > 0)
		s += c[n];
	return s;
}

/* The best share on f: its cells (-1: none within _TRIM_MAXISO lines)
 * and counts bm, bn. */
static long
ref_field_plan(const struct ref_field *f, double srt, int *bm, int *bn)
{
	int *m = malloc((size_t)(f->nu + f->nv) * sizeof *m), *n = m + f->nu;
	long best = -1;
	size_t s;
	for (s = 0; s < sizeof ref_share / sizeof ref_share[0]; s++) {
		long lu, lv;
		ref_start(f, ref_share[s], srt, n);
		ref_step(f, 0, n, m, srt);
		ref_step(f, 1, m, n, srt);
		ref_step(f, 0, n, m, srt);
		ref_step(f, 1, m, n, srt);
		lu = ref_sum(m, f->nu) + 1;
		lv = ref_sum(n, f->nv) + 1;
		if (lu <= _TRIM_MAXISO && lv <= _TRIM_MAXISO
		    && (best < 0 || (lu - 1) * (lv - 1) < best)) {
			best = (lu - 1) * (lv - 1);
			memcpy(bm, m, (size_t)f->nu * sizeof *m);
			memcpy(bn, n, (size_t)f->nv * sizeof *n);
		}
	}
	free(m);
	return best;
}

/* Whether grid line list a[1..na] is breaks b[0..nb] cut into c[]. */
static int
ref_same_lines(const REAL *a, int na, const REAL *b, int nb, const int *c)
{
	int I, k, pos = 1;
	if (na != ref_sum(c, nb) + 1)
		return 0;
	for (I = 0; I < nb; I++)
		for (k = 0; k < c[I]; k++, pos++)
			if (a[pos]
			    != (k == 0 ? b[I]
			               : b[I] + (b[I + 1] - b[I]) * k / c[I]))
				return 0;
	return a[pos] == 1.0;
}

/* Whether g (status st) is the reference plan of table t at srt: the
 * span plan, or the table plan when it has strictly fewer cells. */
static int
ref_agrees(const struct trim_bounds *t, double srt, int st, const Grid_par_t *g)
{
	struct ref_field f[2] = {
		{ t->nsu, t->nsv, t->bu, t->bv, t->span },
		{ t->nsu * t->sub, t->nsv * t->sub, t->sbu, t->sbv, t->rect },
	};
	int nf = t->sub > 1 && f[1].nu < _TRIM_MAXISO && f[1].nv < _TRIM_MAXISO
	    ? 2
	    : 1;
	int i, win = -1, ok;
	long best = -1;
	int *c[2];
	for (i = 0; i < 2; i++)
		c[i] = malloc((size_t)(f[i].nu + f[i].nv) * sizeof *c[i]);
	for (i = 0; i < nf; i++) {
		int *m = malloc((size_t)(f[i].nu + f[i].nv) * sizeof *m);
		long cells = ref_field_plan(&f[i], srt, m, m + f[i].nu);
		if (cells >= 0 && (best < 0 || cells < best)) {
			best = cells;
			win = i;
			memcpy(
			    c[i], m, (size_t)(f[i].nu + f[i].nv) * sizeof *m);
		}
		free(m);
	}
	if (win < 0)
		ok = st == _TRIM_ERR_SRT;
	else
		ok = st == 0
		    && ref_same_lines(g->u, g->nu, f[win].bu, f[win].nu, c[win])
		    && ref_same_lines(
		        g->v, g->nv, f[win].bv, f[win].nv, c[win] + f[win].nu);
	free(c[0]);
	free(c[1]);
	return ok;
}

/* The adaptive grid is the reference plan exactly, on surfaces with
 * few and many spans, rational and not, flat and bent, over SRT from
 * 1e-1 to 1e-5 of the diagonal (also planned without the table's
 * precomputed maxima). */
static void
grid_adaptive_plan_is_reference(void)
{
	nurbs_surface *s[] = { test_surface(0), test_surface(1),
		test_surface(3), test_surface(4), gentle_surface(1),
		gentle_surface(2), ts_graph(3, 4, 9, 8, 0.0),
		ts_random(3, 3, 40, 12, 1, 1) };
	size_t k;
	int e, bad = 0, planned = 0;
	for (k = 0; k < sizeof s / sizeof s[0]; k++) {
		struct trim_bounds *t = trim_bounds_new(s[k], 0);
		double diag = bbox_diagonal(s[k]);
		CHECK(t != NULL);
		for (e = 0; t && e <= 12; e++) {
			double srt = diag * pow(10.0, -1.0 - e / 3.0);
			struct trim_grid_aid *aid = t->aid;
			Grid_par_t g, h;
			int st = trim_grid_adaptive_table(t, srt, &g), st2;
			t->aid = NULL; /* planned with maxima of its own */
			st2 = trim_grid_adaptive_table(t, srt, &h);
			t->aid = aid;
			if (!ref_agrees(t, srt, st, &g)
			    || !ref_agrees(t, srt, st2, &h)) {
				bad++;
				printf(
				    "# surface %zu srt %g: not the reference "
				    "plan\n",
				    k, srt);
			}
			planned += st == 0;
			trim_grid_clear(&g);
			trim_grid_clear(&h);
		}
		trim_bounds_free(t);
		ts_free(s[k]);
	}
	CHECK_INT(bad, 0);
	CHECK(planned > 50); /* most levels fit: the comparison is real */
}

int
main(void)
{
	TL_RUN(grid_cell_bound_is_certified);
	TL_RUN(grid_bilinear_bound_is_tight);
	TL_RUN(grid_adaptive_meets_srt);
	TL_RUN(grid_adaptive_refuses_tiny_srt);
	TL_RUN(grid_adaptive_flat_needs_only_knots);
	TL_RUN(grid_adaptive_plan_is_reference);
	TL_RUN(grid_uniform_contains_knots);
	TL_RUN(grid_uniform_table_is_uniform);
	TL_RUN(grid_uniform_too_many_knots);
	TL_RUN(grid_ranges_walk_is_search);
	TL_RUN(grid_nan_bounds_certify_nothing);
	TL_RUN(grid_insert_keeps_order);
	return tl_done();
}
