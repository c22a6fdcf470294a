/* tess.c - Trim_triangulation, Trim_nurbs_triangulation and their
 * reporting extensions.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The pipeline: a grid (uniform through the knots, or the adaptive
 * certified grid), the trims sampled against CRT, the triangulation of
 * triangulate.c, and the result copied into a library-made
 * Trimmed_surface_t (1-based, as the guide wants) with its certified
 * bound: the largest bound of the grid cells that hold triangles.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <trim/trim-core.h>
#include <trim/trim-tess.h>

#include "core/bounds.h"
#include "core/error.h"
#include "core/grid.h"
#include "core/mesh-check.h"
#include "core/nurbs-eval.h"
#include "core/surface.h"
#include "core/trim-sample.h"
#include "core/triangulate.h"
#include "core/validate.h"

static double
now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* The larger of a and b as trim_bound_max() takes it for numbers (the
 * same expression: the same bits, signed zeros too), without its NaN
 * tests, for bounds known to hold no NaN. */
static inline REAL
plain_max1(REAL a, REAL b)
{
	return a > b ? a : b;
}

static inline void
plain_max(trim_bound2 *acc, const trim_bound2 *m)
{
	acc->muu = plain_max1(acc->muu, m->muu);
	acc->muv = plain_max1(acc->muv, m->muv);
	acc->mvv = plain_max1(acc->mvv, m->mvv);
}

/* NaN terms made infinite, as trim_bound_max() would make any maximum
 * they enter (and a cell's deviation from them is then infinite or
 * NaN, which trim_bound_max() makes infinite: the same bound). */
static void
no_nan(trim_bound2 *m)
{
	m->muu = isnan(m->muu) ? HUGE_VAL : m->muu;
	m->muv = isnan(m->muv) ? HUGE_VAL : m->muv;
	m->mvv = isnan(m->mvv) ? HUGE_VAL : m->mvv;
}

/* The bounds of one grid column: the table's sub-rectangles it covers in
 * u ([a0, a1]) reduced to one bound per sub-rectangle row in v, into
 * col[0..nvs-1], NaN terms made infinite.  Plain maxima unless the
 * table holds a NaN. */
static void
column_bounds(const struct trim_bounds *t, int a0, int a1, trim_bound2 *col)
{
	int nvs = t->nsv * t->sub, a, c;
	for (c = 0; c < nvs; c++)
		col[c] = t->rect[(size_t)a0 * (size_t)nvs + (size_t)c];
	if (!t->rect_nan) {
		for (a = a0 + 1; a <= a1; a++) {
			const trim_bound2 *r = &t->rect[(size_t)a * (size_t)nvs];
			for (c = 0; c < nvs; c++)
				plain_max(&col[c], &r[c]);
		}
		return;
	}
	for (a = a0 + 1; a <= a1; a++)
		for (c = 0; c < nvs; c++)
			trim_bound2_max(
			    &col[c], &t->rect[(size_t)a * (size_t)nvs + (size_t)c]);
	for (c = 0; c < nvs; c++)
		no_nan(&col[c]);
}

/* The largest bound of the used cells of grid column i (col holds no
 * NaN: see column_bounds). */
static REAL
column_used_bound(const Grid_par_t *g, int i, const int *rv,
                  const trim_bound2 *col, const unsigned char *cell_used)
{
	int ncol = g->nu - 1, nrow = g->nv - 1, j, c;
	REAL h = g->u[i + 2] - g->u[i + 1], b = 0.0;
	for (j = 0; j < nrow; j++) {
		trim_bound2 m = col[rv[2 * j]];
		if (!cell_used[j * ncol + i])
			continue;
		for (c = rv[2 * j] + 1; c <= rv[2 * j + 1]; c++)
			plain_max(&m, &col[c]);
		b = trim_bound_max(
		    trim_bound_deviation(&m, h, g->v[j + 2] - g->v[j + 1]), b);
	}
	return b;
}

static int
column_has_used(const Grid_par_t *g, int i, const unsigned char *cell_used)
{
	int ncol = g->nu - 1, j;
	for (j = 0; j < g->nv - 1; j++)
		if (cell_used[j * ncol + i])
			return 1;
	return 0;
}

/* Scratch of used_bound() on the stack when it fits (the usual
 * case): one bound per v sub-rectangle, then two ints per grid row and
 * per grid column. */
#define USED_STACK 160

/* Largest certified bound over the cells that hold triangles, from the
 * bounds table: each column's sub-rectangles are reduced to one bound per
 * v sub-rectangle once (and kept for the next columns over the same
 * sub-rectangles), then each used cell takes the largest over its v
 * range (no patch extraction).  NaN when out of memory, infinite when a
 * bound is NaN: never certify what was not checked. */
static REAL
used_bound(const struct trim_bounds *t, const Grid_par_t *g,
           const unsigned char *cell_used)
{
	int ncol = g->nu - 1, nrow = g->nv - 1, nvs = t->nsv * t->sub, i;
	/* The ints of rv and ru, counted in bounds (after col, aligned). */
	size_t nr = ((2 * (size_t)(nrow + ncol) + 2) * sizeof(int) +
	             sizeof(trim_bound2) - 1) / sizeof(trim_bound2);
	trim_bound2 stack[USED_STACK], *col = stack;
	int *rv, *ru, a0 = -1, a1 = -1;
	REAL b = 0.0;
	if ((size_t)nvs + nr > USED_STACK &&
	    !(col = malloc(((size_t)nvs + nr) * sizeof *col)))
		return NAN;
	rv = (int *)(void *)(col + nvs);
	ru = rv + 2 * nrow + 1;
	trim_bounds_ranges(t, 1, g->v + 1, nrow, rv);
	trim_bounds_ranges(t, 0, g->u + 1, ncol, ru);
	for (i = 0; i < ncol; i++) {
		if (!column_has_used(g, i, cell_used))
			continue;
		if (ru[2 * i] != a0 || ru[2 * i + 1] != a1) {
			a0 = ru[2 * i];
			a1 = ru[2 * i + 1];
			column_bounds(t, a0, a1, col);
		}
		b = trim_bound_max(column_used_bound(g, i, rv, col, cell_used), b);
	}
	if (col != stack)
		free(col);
	return b;
}

/* Cut every cell of g into fu x fv equal sub-cells: the grid then has
 * more than _TRIM_MAXISO lines, which only the adaptive path makes, when
 * SRT needs it (grid.h, trim_grid_adaptive_refined).  Every triangle
 * lies in one sub-cell, so the certificate holds per sub-cell. */
static int
split_lines(REAL **x, int *n, int f)
{
	int m = (*n - 1) * f + 1, i, k;
	REAL *y = malloc((size_t)(m + 1) * sizeof *y);
	if (!y)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	y[0] = 0.0;
	for (i = 1; i < *n; i++)
		for (k = 0; k < f; k++)
			y[(i - 1) * f + k + 1] =
				(*x)[i] + ((*x)[i + 1] - (*x)[i]) * k / f;
	y[m] = (*x)[*n];
	free(*x);
	*x = y;
	*n = m;
	return 0;
}

/* Whether g cut into fu x fv sub-cells stays within the cell budget;
 * else _TRIM_ERR_SRT with the error set.  Checked before anything that
 * size is allocated: a heavy weight can ask for 10^4 lines a
 * direction. */
static int
within_cell_budget(const Grid_par_t *g, int fu, int fv, REAL srt)
{
	double nu = (double)(g->nu - 1) * fu + 1.0;
	double nv = (double)(g->nv - 1) * fv + 1.0;
	double cells = (nu - 1.0) * (nv - 1.0);
	if (cells <= TRIM_MAX_GRID_CELLS)
		return 0;
	return trim_error_set(_TRIM_ERR_SRT,
	                      "SRT %g too small: it needs a grid of %.0f x "
	                      "%.0f iso-lines, %.3g cells (at most %d)",
	                      srt, nu, nv, cells, TRIM_MAX_GRID_CELLS);
}

static int
subdivide_grid(Grid_par_t *g, int fu, int fv)
{
	int rc = fu > 1 ? split_lines(&g->u, &g->nu, fu) : 0;
	if (rc == 0 && fv > 1)
		rc = split_lines(&g->v, &g->nv, fv);
	return rc;
}

/* The adaptive grid for srt: the table's memo when it planned for this
 * srt before, else planned and remembered. */
static int
adaptive_grid(struct trim_bounds *t, REAL srt, Grid_par_t *g, int *fu,
              int *fv)
{
	int rc = trim_bounds_grid_get(t, srt, g, fu, fv);
	if (rc == 1)
		return 0;
	if (rc < 0)
		return _TRIM_ERR_GENERIC;
	rc = trim_grid_adaptive_refined(t, srt, g, fu, fv);
	if (rc == 0)
		trim_bounds_grid_put(t, srt, g, *fu, *fv);
	return rc;
}

static int
make_grid(struct trim_bounds *t, const Trim_par_t *par, Grid_par_t *g)
{
	if (par->sub_type == _TRIM_UNIFORM)
		return trim_grid_uniform_table(t, par->sub_par.niso.nu,
		                               par->sub_par.niso.nv, g);
	if (par->sub_type == _TRIM_ADAPTIVE) {
		int fu, fv, rc;
		if (!(par->sub_par.srt > 0.0) || !isfinite(par->sub_par.srt))
			return trim_error_set(_TRIM_ERR_SRT,
			                      "SRT must be a positive number, "
			                      "not %g",
			                      par->sub_par.srt);
		rc = adaptive_grid(t, par->sub_par.srt, g, &fu, &fv);
		if (rc == 0)
			rc = within_cell_budget(g, fu, fv, par->sub_par.srt);
		if (rc == 0 && (fu > 1 || fv > 1))
			rc = subdivide_grid(g, fu, fv);
		return rc;
	}
	return trim_error_set(_TRIM_ERR_GENERIC, "unknown grid type %d",
	                      (int)par->sub_type);
}

/* Move the result's 1-based arrays into the surface. */
static void
fill_surface(Trimmed_surface_t *ts, struct trim_tri_result *res)
{
	ts->domain.pt = res->pt;
	ts->domain.seg = res->seg;
	ts->domain.pol = res->tri;
	ts->npt = res->npt;
	ts->nseg = res->nseg;
	ts->npol = res->ntri;
	res->pt = NULL;
	res->seg = NULL;
	res->tri = NULL;
}

static void
report_failure(Trim_tess_report *rep, struct trim_tri_result *res)
{
	if (!rep)
		return;
	rep->bound = -1.0;
	rep->nbad = res->nbad;
	rep->bad = res->bad;
	res->bad = NULL;
	res->nbad = 0;
}

static int
finish(const struct trim_bounds *bt, const Trim_par_t *par, REAL sample_crt,
       Grid_par_t *g, struct trim_tri_result *res, Trimmed_surface_t **tsurf,
       Trim_tess_report *rep)
{
	Trimmed_surface_t *ts = trim_surface_new();
	trim_surface_ext *ext;
	if (!ts)
		return _TRIM_ERR_GENERIC;
	ext = trim_surface_ext_of(ts);
	fill_surface(ts, res);
	if (!(ts->grid = malloc(sizeof *ts->grid))) {
		trim_surface_free(ts);
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	}
	*ts->grid = *g; /* the grid's arrays move into the surface */
	memset(g, 0, sizeof *g);
	ts->par = *par;
	if (par->sub_type == _TRIM_UNIFORM) {
		ts->par.sub_par.niso.nu = ts->grid->nu;
		ts->par.sub_par.niso.nv = ts->grid->nv;
	}
	ext->bound = used_bound(bt, ts->grid, res->cell_used);
	ext->ntrim_points = res->ntrim_points;
	ext->sample_crt = sample_crt;
	if (rep) {
		rep->bound = ext->bound;
		rep->iso_u = ts->grid->nu;
		rep->iso_v = ts->grid->nv;
		rep->ntrim_points = res->ntrim_points;
		rep->npt = ts->npt;
		rep->nseg = ts->nseg;
		rep->npol = ts->npol;
	}
	*tsurf = ts;
	return 0;
}

/* Area of the domain triangles, summed by blocks: a plain sum of 3e7
 * tiny areas drifts by some 1e-9, the check's tolerance; block sums
 * (256 triangles each) added up keep it near 1e-11 for the price of a
 * plain sum. */
#define AREA_BLOCK 256

static REAL
mesh_area(const struct trim_tri_result *res)
{
	REAL a = 0.0;
	int t = 1;
	while (t <= res->ntri) {
		int end = res->ntri - t < AREA_BLOCK ? res->ntri
		                                     : t + AREA_BLOCK - 1;
		REAL b = 0.0;
		for (; t <= end; t++) {
			const point_r2 *p = &res->pt[res->tri[t][0]];
			const point_r2 *q = &res->pt[res->tri[t][1]];
			const point_r2 *r = &res->pt[res->tri[t][2]];
			b += (q->x - p->x) * (r->y - p->y) -
			     (r->x - p->x) * (q->y - p->y);
		}
		a += b;
	}
	return a / 2.0;
}

/* Every build checks the cheapest invariant: the triangles' area is the
 * area the trims bound.  Input whose loops touch or cross each other can
 * break it; better an error than a mesh with an overlap or a gap. */
static int
check_area(const struct trim_loops *loops, const struct trim_tri_result *res)
{
	REAL a = mesh_area(res), want = trim_tree_active_area(loops);
	int stray;
	if (fabs(a - want) <= TRIM_CHECK_AREA_TOL)
		return 0;
	if (trim_loops_find_stray(loops, &stray))
		return trim_error_set(_TRIM_ERR_GRID,
		                      "trimming curve %d lies outside curve %d, "
		                      "the one it is filed under in the tree "
		                      "(curves counted from 1 in file order)",
		                      stray + 1, loops->loop[stray].parent + 1);
	return trim_error_set(_TRIM_ERR_GRID,
	                      "no valid grid: the triangles cover %.12g, the "
	                      "trims bound %.12g (do trimming loops touch or "
	                      "cross each other?)", a, want);
}

/* A NURBS trim is sampled to a polygon up to CRT from the curve, so two
 * loops that pass closer than that may cross as polygons while the
 * curves do not; the triangulation then fails a cell or the area check
 * (not the refinement: no bad grid edges).  CRT bounds the spacing from
 * above, so sampling finer still keeps the guide's promise: such a
 * failure is tried again at CRT / 4, up to FINER_TRIES times (chord
 * errors 16, 256, 4096 times smaller).  Polylines are exact: crossing
 * ones are an error at any CRT. */
#define FINER_TRIES 3

static int
retry_finer(int rc, const struct trim_tri_result *res,
            const struct trim_loops *loops, int attempt)
{
	int i;
	if (rc != _TRIM_ERR_GRID || res->nbad > 0 || attempt >= FINER_TRIES)
		return 0;
	for (i = 0; i < loops->nloops; i++)
		if (loops->loop[i].curve && loops->loop[i].curve->nurbs)
			return 1;
	return 0;
}

/* The surface and the tree (NULL: none) a program built get the
 * reader's rules (validate.c), so that a bad knot or point is named, not
 * met later as a grid failure, and the sampler can count on them.  They
 * are stricter than the evaluator's (trim_nurbs_check, also asked for
 * its degree limit): a knot of full multiplicity inside the range
 * evaluates, but makes a surface of pieces that need not meet, and the
 * deviation bound would not see the gap between them.  0, or the error
 * code with the error set. */
static int
check_input(const nurbs_surface *nurbs, const Trimming_tree_t *tree)
{
	int rc;
	if ((rc = trim_nurbs_validate(nurbs, _TRIM_ERR_GENERIC)) != 0 ||
	    (rc = trim_nurbs_check(nurbs)) != 0)
		return rc;
	return tree ? trim_tree_validate(tree, _TRIM_ERR_GENERIC) : 0;
}

static int
tessellate(const nurbs_surface *nurbs, const Trimming_tree_t *tree,
           const Trim_par_t *par, Trimmed_surface_t **tsurf,
           Trim_tess_report *rep)
{
	double t0 = now_ms();
	Grid_par_t g;
	struct trim_loops loops;
	struct trim_tri_result res;
	struct trim_bounds *bt = NULL;
	REAL crt = par ? par->crt : 0.0;
	int rc, nu0 = 0, nv0 = 0, attempt;
	memset(&g, 0, sizeof g);
	memset(&loops, 0, sizeof loops);
	memset(&res, 0, sizeof res);
	if (rep)
		memset(rep, 0, sizeof *rep), rep->bound = -1.0;
	if (!tsurf)
		return trim_error_set(_TRIM_ERR_GENERIC, "tsurf is NULL");
	*tsurf = NULL;
	if (!nurbs || !par)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "no surface or no parameters");
	if ((rc = check_input(nurbs, tree)) != 0)
		return rc;
	if (!(bt = trim_bounds_shared(nurbs))) {
		rc = _TRIM_ERR_GENERIC;
		goto done;
	}
	for (attempt = 0;; attempt++, crt /= 4.0) {
		if ((rc = make_grid(bt, par, &g)) != 0)
			goto done;
		nu0 = g.nu;
		nv0 = g.nv;
		if (tree)
			rc = trim_sample_tree_table(nurbs, bt, tree, crt,
			                            &loops);
		else
			loops.root_holes = TRUE; /* untrimmed: the square */
		if (rc)
			goto done;
		/* Siblings' polygons that overlap may be NURBS trims
		 * passing closer than their chord error: retried finer. */
		rc = tree ? trim_loops_check_siblings(&loops) : 0;
		if (rc == 0)
			rc = trim_triangulate(&loops, &g, &res);
		if (rc == 0)
			rc = check_area(&loops, &res);
		if (!retry_finer(rc, &res, &loops, attempt))
			break;
		trim_tri_result_clear(&res);
		trim_loops_clear(&loops);
		trim_grid_clear(&g);
	}
	if (rep) {
		rep->trim_samples = loops.npts;
		rep->sample_crt = crt;
		rep->iso_u = g.nu;
		rep->iso_v = g.nv;
		rep->iso_added = g.nu - nu0 + g.nv - nv0;
	}
	if (rc) {
		report_failure(rep, &res);
		goto done;
	}
	rc = finish(bt, par, crt, &g, &res, tsurf, rep);
#ifdef TRIM_ENABLE_CHECKS
	/* Debug builds verify every tessellation they hand out. */
	if (rc == 0 && trim_tess_check(*tsurf, &loops) != 0) {
		fprintf(stderr, "libtrim: invalid tessellation: %s\n",
		        Trim_error_msg());
		trim_surface_free(*tsurf);
		*tsurf = NULL;
		rc = _TRIM_ERR_GENERIC;
	}
#endif
done:
	if (rep)
		rep->ms = now_ms() - t0;
	trim_tri_result_clear(&res);
	trim_loops_clear(&loops);
	trim_grid_clear(&g);
	trim_bounds_release(bt);
	return rc;
}

int
Trim_triangulation_ex(Trimmed_nurbs_t *tnurbs, Trim_par_t *par,
                      Trimmed_surface_t **tsurf, Trim_tess_report *report)
{
	if (!tnurbs) {
		if (tsurf)
			*tsurf = NULL;
		if (report)
			memset(report, 0, sizeof *report), report->bound = -1;
		return trim_error_set(_TRIM_ERR_GENERIC, "tnurbs is NULL");
	}
	return tessellate(tnurbs->nurbs, &tnurbs->tree, par, tsurf, report);
}

int
Trim_nurbs_triangulation_ex(nurbs_surface *nurbs, Trim_par_t *par,
                            Trimmed_surface_t **tsurf,
                            Trim_tess_report *report)
{
	return tessellate(nurbs, NULL, par, tsurf, report);
}

int
Trim_triangulation(Trimmed_nurbs_t *tnurbs, Trim_par_t *par,
                   Trimmed_surface_t **tsurf)
{
	return Trim_triangulation_ex(tnurbs, par, tsurf, NULL);
}

int
Trim_nurbs_triangulation(nurbs_surface *nurbs, Trim_par_t *par,
                         Trimmed_surface_t **tsurf)
{
	return tessellate(nurbs, NULL, par, tsurf, NULL);
}

void
Trim_tess_report_free(Trim_tess_report *report)
{
	if (!report)
		return;
	free(report->bad);
	memset(report, 0, sizeof *report);
}

REAL
Trim_surface_bound(const Trimmed_surface_t *tsurf)
{
	const trim_surface_ext *ext = trim_surface_ext_of(tsurf);
	return ext ? ext->bound : -1.0;
}

int
Trim_tess_check(const Trimmed_surface_t *tsurf, const Trimmed_nurbs_t *tnurbs)
{
	struct trim_loops loops;
	int rc;
	memset(&loops, 0, sizeof loops);
	if (!tsurf)
		return trim_error_set(_TRIM_ERR_GENERIC, "tsurf is NULL");
	if (tnurbs) {
		/* the loops the tessellation was made from, of a surface and
		 * a tree held to the rules tessellate() holds them to */
		const trim_surface_ext *ext = trim_surface_ext_of(tsurf);
		REAL crt = ext && ext->sample_crt > 0.0 ? ext->sample_crt
		                                        : tsurf->par.crt;
		if ((rc = check_input(tnurbs->nurbs, &tnurbs->tree)) != 0)
			return rc;
		rc = trim_sample_tree(tnurbs->nurbs, &tnurbs->tree, crt,
		                      &loops);
		if (rc)
			return rc;
	} else
		loops.root_holes = TRUE;
	rc = trim_tess_check(tsurf, &loops);
	trim_loops_clear(&loops);
	return rc;
}
