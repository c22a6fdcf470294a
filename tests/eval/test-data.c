/* test-data.c - evaluation and certified grids on the example files of
 * data/ (read with the library's readers).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/bounds.h"
#include "core/grid.h"
#include "core/nurbs-eval.h"
#include "eval/surfaces.h"
#include "testlib.h"

static const char *const files[] = {
	"data/plane.db",
	"data/wave.db",
	"data/sphere.db",
	"data/cylinder.db",
	"data/vase.db",
	"data/baseline.db",
	"data/wave-holes.tree",
	"data/nurbs-trim.tree",
};
#define NFILES (sizeof files / sizeof files[0])

/* The surface of a .db or .tree file; *tn holds the .tree (freed by the
 * caller), NULL for a .db. */
static nurbs_surface *
load(const char *rel, Trimmed_nurbs_t **tn)
{
	const char *path = tl_srcpath(rel);
	nurbs_surface *ns = NULL;
	*tn = NULL;
	if (strstr(rel, ".tree")) {
		if (Trim_read_trimmed_nurbs_file(path, tn) != 0)
			return NULL;
		return (*tn)->nurbs;
	}
	return Trim_read_nurbs_file(path, &ns) == 0 ? ns : NULL;
}

static void
unload(nurbs_surface *ns, Trimmed_nurbs_t *tn)
{
	if (tn)
		Trim_free_trimmed_nurbs(tn);
	else
		Trim_free_nurbs(ns);
}

static double
diagonal(nurbs_surface *ns)
{
	Bbox_t bb;
	Trim_nurbs_bbox(ns, &bb);
	return sqrt((bb.xmax - bb.xmin) * (bb.xmax - bb.xmin)
	    + (bb.ymax - bb.ymin) * (bb.ymax - bb.ymin)
	    + (bb.zmax - bb.zmin) * (bb.zmax - bb.zmin));
}

/* Largest |S(bary) - bary(S(corners))| on both diagonal splits of the
 * cell, over a lattice of n x n barycentric points per triangle. */
static double
cell_deviation(
    const nurbs_surface *ns, double s0, double s1, double t0, double t1, int n)
{
	const double cs[4][2]
	    = { { s0, t0 }, { s1, t0 }, { s1, t1 }, { s0, t1 } };
	static const int tri[4][3]
	    = { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 1, 3 }, { 1, 2, 3 } };
	point_r3 c[4];
	double worst = 0.0;
	int k, i, j;
	for (k = 0; k < 4; k++)
		trim_nurbs_point(ns, cs[k][0], cs[k][1], &c[k]);
	for (k = 0; k < 4; k++)
		for (i = 0; i <= n; i++)
			for (j = 0; i + j <= n; j++) {
				double l1 = (double)i / n, l2 = (double)j / n;
				double l0 = 1 - l1 - l2;
				const int *v = tri[k];
				point_r3 p, q;
				trim_nurbs_point(ns,
				    l0 * cs[v[0]][0] + l1 * cs[v[1]][0]
				        + l2 * cs[v[2]][0],
				    l0 * cs[v[0]][1] + l1 * cs[v[1]][1]
				        + l2 * cs[v[2]][1],
				    &p);
				q.x = l0 * c[v[0]].x + l1 * c[v[1]].x
				    + l2 * c[v[2]].x;
				q.y = l0 * c[v[0]].y + l1 * c[v[1]].y
				    + l2 * c[v[2]].y;
				q.z = l0 * c[v[0]].z + l1 * c[v[1]].z
				    + l2 * c[v[2]].z;
				worst = fmax(worst, ts_dist(&p, &q));
			}
	return worst;
}

/* Every example loads, and for SRT = 1e-1 .. 1e-5 of its diagonal the
 * adaptive grid is certified (bound <= SRT) and the sampled deviation
 * of its cells (all of them, or every 13th at the finest levels) is
 * within SRT; or, when that would take more than _TRIM_MAXISO lines,
 * _TRIM_ERR_SRT says how many. */
static void
data_adaptive_grids_meet_srt(void)
{
	size_t f;
	for (f = 0; f < NFILES; f++) {
		Trimmed_nurbs_t *tn;
		nurbs_surface *ns = load(files[f], &tn);
		double diag;
		int e;
		CHECK_MSG(ns != NULL, "%s: %s", files[f], Trim_error_msg());
		if (!ns)
			continue;
		diag = diagonal(ns);
		for (e = 1; e <= 5; e++) {
			double srt = diag * pow(10.0, -e), worst = 0.0, bound;
			Grid_par_t g;
			int i, j, c = 0, st = trim_grid_adaptive(ns, srt, &g);
			if (st == _TRIM_ERR_SRT) {
				printf("# %s srt %.1e: %s\n", files[f], srt,
				    Trim_error_msg());
				CHECK(e >= 4); /* coarse levels always fit */
				continue;
			}
			CHECK_INT(st, 0);
			if (st)
				continue;
			bound = trim_grid_bound(ns, &g);
			for (i = 1; i < g.nu; i++)
				for (j = 1; j < g.nv; j++)
					if (e < 4 || c++ % 13 == 0)
						worst = fmax(worst,
						    cell_deviation(ns, g.u[i],
						        g.u[i + 1], g.v[j],
						        g.v[j + 1], 5));
			CHECK_MSG(bound <= srt && worst <= srt,
			    "%s srt %g: bound %g sampled %g", files[f], srt,
			    bound, worst);
			printf("# %s srt %.1e: %d x %d, bound/srt %.2f, "
			       "sampled/srt %.2f\n",
			    files[f], srt, g.nu, g.nv, bound / srt,
			    worst / srt);
			trim_grid_clear(&g);
		}
		unload(ns, tn);
	}
}

/* Where SRT = 1e-5 of the diagonal needs more than _TRIM_MAXISO lines,
 * the refined grid (cells cut into fu x fv sub-cells) is certified and
 * its sampled sub-cells are within SRT. */
static void
data_refined_grids_meet_srt(void)
{
	size_t f;
	for (f = 0; f < NFILES; f++) {
		Trimmed_nurbs_t *tn;
		nurbs_surface *ns = load(files[f], &tn);
		struct trim_bounds *t = ns ? trim_bounds_new(ns, 0) : NULL;
		double srt, worst = 0.0, bound;
		Grid_par_t g;
		int fu, fv, i, j, c = 0, st;
		CHECK(t != NULL);
		if (!t) {
			unload(ns, tn);
			continue;
		}
		srt = diagonal(ns) * 1e-5;
		st = trim_grid_adaptive_refined(t, srt, &g, &fu, &fv);
		CHECK_MSG(st == 0, "%s: %s", files[f], Trim_error_msg());
		if (st == 0) {
			bound = trim_grid_bound_refined(t, &g, fu, fv);
			for (i = 1; i < g.nu; i++)
				for (j = 1; j < g.nv; j++) {
					double hs = (g.u[i + 1] - g.u[i]) / fu;
					double ht = (g.v[j + 1] - g.v[j]) / fv;
					int a = (int)(ts_rand() * fu),
					    b = (int)(ts_rand() * fv);
					if (c++ % 13 != 0)
						continue;
					worst = fmax(worst,
					    cell_deviation(ns, g.u[i] + a * hs,
					        g.u[i] + (a + 1) * hs,
					        g.v[j] + b * ht,
					        g.v[j] + (b + 1) * ht, 4));
				}
			CHECK_MSG(bound <= srt && worst <= srt,
			    "%s: bound %g sampled %g srt %g", files[f], bound,
			    worst, srt);
			printf("# %s srt %.1e: %d x %d cells of %d x %d, "
			       "bound/srt "
			       "%.2f, sampled/srt %.2f\n",
			    files[f], srt, g.nu, g.nv, fu, fv, bound / srt,
			    worst / srt);
			trim_grid_clear(&g);
		}
		trim_bounds_free(t);
		unload(ns, tn);
	}
}

/* The exact shapes: the sphere octant and the cylinder. */
static void
data_exact_shapes(void)
{
	Trimmed_nurbs_t *tn;
	nurbs_surface *s = load("data/sphere.db", &tn);
	nurbs_surface *c = load("data/cylinder.db", &tn);
	double ws = 0.0, wc = 0.0;
	int i, j;
	CHECK(s && c);
	for (i = 0; s && c && i <= 40; i++)
		for (j = 0; j <= 40; j++) {
			point_r3 p, n;
			trim_nurbs_point(s, i / 40.0, j / 40.0, &p);
			ws = fmax(ws, fabs(ts_len(&p) - 1.0));
			trim_nurbs_normal(s, i / 40.0, j / 40.0, &n);
			CHECK_NEAR(ts_len(&n), 1.0, 1e-13);
			/* The normal is radial (either orientation). */
			CHECK(fabs(fabs(p.x * n.x + p.y * n.y + p.z * n.z) - 1)
			    < 1e-9);
			trim_nurbs_point(c, i / 40.0, j / 40.0, &p);
			wc = fmax(wc, fabs(hypot(p.x, p.y) - 1.0));
		}
	CHECK_MSG(ws <= 1e-12, "sphere radius error %g", ws);
	CHECK_MSG(wc <= 1e-12, "cylinder radius error %g", wc);
	Trim_free_nurbs(s);
	Trim_free_nurbs(c);
}

int
main(void)
{
	TL_RUN(data_adaptive_grids_meet_srt);
	TL_RUN(data_refined_grids_meet_srt);
	TL_RUN(data_exact_shapes);
	return tl_done();
}
