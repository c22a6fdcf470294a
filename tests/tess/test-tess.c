/* test-tess.c - the trimmed-domain triangulation on the example files and
 * on generated stress cases: validity (the checker), certified accuracy,
 * CRT, the error codes, the local grid refinement, linear growth.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <dirent.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#include "core/nurbs-eval.h"
#include "core/grid.h"
#include "core/surface.h"
#include "core/triangulate.h"
#include "core/trim-sample.h"
#include "eval/surfaces.h"
#include "testlib.h"
#include "tess/trees.h"

/* SRT levels, relative to the bounding-box diagonal. */
static const REAL srt_levels[] = { 1e-1, 1e-2, 1e-3, 1e-4 };
#define NLEVELS (int)(sizeof srt_levels / sizeof srt_levels[0])

/* Triangles sampled for accuracy at most (every k-th beyond). */
#define ACCURACY_SAMPLES 30000

static REAL
diagonal(nurbs_surface *s)
{
	Bbox_t b;
	Trim_nurbs_bbox(s, &b);
	return sqrt((b.xmax - b.xmin) * (b.xmax - b.xmin) +
	            (b.ymax - b.ymin) * (b.ymax - b.ymin) +
	            (b.zmax - b.zmin) * (b.zmax - b.zmin));
}

static REAL
dist3(const point_r3 *a, const point_r3 *b)
{
	return sqrt((a->x - b->x) * (a->x - b->x) +
	            (a->y - b->y) * (a->y - b->y) +
	            (a->z - b->z) * (a->z - b->z));
}

/* Largest |S(bary(uv)) - bary(S(corners))| over edge midpoints, the
 * centroid and three inner points of (a sample of) the triangles. */
static REAL
max_deviation(const nurbs_surface *s, const Trimmed_surface_t *ts)
{
	static const REAL w[7][3] = {
		{ .5, .5, 0 }, { 0, .5, .5 }, { .5, 0, .5 },
		{ 1. / 3, 1. / 3, 1. / 3 }, { 2. / 3, 1. / 6, 1. / 6 },
		{ 1. / 6, 2. / 3, 1. / 6 }, { 1. / 6, 1. / 6, 2. / 3 }
	};
	int stride = ts->npol / ACCURACY_SAMPLES + 1, t, k, j;
	REAL worst = 0.0;
	for (t = 1; t <= ts->npol; t += stride) {
		point_r3 S[3];
		const point_r2 *uv[3];
		for (j = 0; j < 3; j++) {
			uv[j] = &ts->domain.pt[ts->domain.pol[t][j]];
			trim_nurbs_point(s, uv[j]->x, uv[j]->y, &S[j]);
		}
		for (k = 0; k < 7; k++) {
			point_r3 p, l;
			REAL u = 0, v = 0;
			l.x = l.y = l.z = 0;
			for (j = 0; j < 3; j++) {
				u += w[k][j] * uv[j]->x;
				v += w[k][j] * uv[j]->y;
				l.x += w[k][j] * S[j].x;
				l.y += w[k][j] * S[j].y;
				l.z += w[k][j] * S[j].z;
			}
			trim_nurbs_point(s, u, v, &p);
			if (dist3(&p, &l) > worst)
				worst = dist3(&p, &l);
		}
	}
	return worst;
}

/* Consecutive CRT samples within CRT of each other on the surface. */
static int
crt_respected(const nurbs_surface *s, const Trimming_tree_t *tree, REAL crt)
{
	struct trim_loops L;
	int k, i, ok = 1;
	if (trim_sample_tree(s, tree, crt, &L))
		return 0;
	for (k = 0; k < L.nloops; k++) {
		const struct trim_loop *l = &L.loop[k];
		for (i = 0; i < l->n; i++) {
			const point_r2 *a = &L.pt[l->first + i];
			const point_r2 *b = &L.pt[l->first + (i + 1) % l->n];
			point_r3 pa, pb;
			trim_nurbs_point(s, a->x, a->y, &pa);
			trim_nurbs_point(s, b->x, b->y, &pb);
			if (dist3(&pa, &pb) > crt * (1 + 1e-9))
				ok = 0;
		}
	}
	trim_loops_clear(&L);
	return ok;
}

/* The grid's lines increase by more than the triangulation's snapping
 * distance (1e-12): two lines closer than that would make a row of
 * cells (and triangles) 1e-17 wide. */
static int
lines_apart(const REAL *x, int n)
{
	int i;
	for (i = 1; i < n; i++)
		if (!(x[i + 1] - x[i] > 1e-12))
			return 0;
	return 1;
}

/* The area the domain triangles cover (signed: counter-clockwise
 * positive). */
static REAL
domain_area(const Trimmed_surface_t *ts)
{
	REAL a = 0.0;
	int i;
	for (i = 1; i <= ts->npol; i++) {
		const point_r2 *p = &ts->domain.pt[ts->domain.pol[i][0]];
		const point_r2 *q = &ts->domain.pt[ts->domain.pol[i][1]];
		const point_r2 *r = &ts->domain.pt[ts->domain.pol[i][2]];
		a += 0.5 * ((q->x - p->x) * (r->y - p->y) -
		            (r->x - p->x) * (q->y - p->y));
	}
	return a;
}

/* Tessellate at one parameter set, check validity and accuracy.  Returns
 * the triangle count, -1 on failure (reported). */
static int
check_case(nurbs_surface *s, const Trimming_tree_t *tree, Trim_par_t *par,
           REAL srt, const char *what)
{
	Trimmed_nurbs_t tn;
	Trimmed_surface_t *ts = NULL;
	Trim_tess_report rep;
	REAL dev;
	int rc, n;
	tn.nurbs = s;
	if (tree)
		tn.tree = *tree;
	rc = tree ? Trim_triangulation_ex(&tn, par, &ts, &rep)
	          : Trim_nurbs_triangulation_ex(s, par, &ts, &rep);
	CHECK_MSG(rc == 0, "%s (srt %g): %s", what, srt, Trim_error_msg());
	Trim_tess_report_free(&rep);
	if (rc)
		return -1;
	rc = Trim_tess_check(ts, tree ? &tn : NULL);
	CHECK_MSG(rc == 0, "%s (srt %g): invalid mesh: %s", what, srt,
	          Trim_error_msg());
	CHECK_MSG(lines_apart(ts->grid->u, ts->grid->nu)
	              && lines_apart(ts->grid->v, ts->grid->nv),
	          "%s (srt %g): two grid lines within 1e-12", what, srt);
	dev = max_deviation(s, ts);
	CHECK_MSG(Trim_surface_bound(ts) >= 0.0, "%s: no bound", what);
	CHECK_MSG(dev <= Trim_surface_bound(ts) * (1 + 1e-9) + 1e-13,
	          "%s (srt %g): deviation %g above the certified bound %g",
	          what, srt, dev, Trim_surface_bound(ts));
	if (par->sub_type == _TRIM_ADAPTIVE)
		CHECK_MSG(dev <= srt * (1 + 1e-9) &&
		          Trim_surface_bound(ts) <= srt * (1 + 1e-9),
		          "%s: deviation %g / bound %g above SRT %g", what,
		          dev, Trim_surface_bound(ts), srt);
	if (tree)
		CHECK_MSG(crt_respected(s, tree, par->crt),
		          "%s: CRT %g not respected", what, par->crt);
	n = ts->npol;
	Trim_delete_surface(ts);
	return rc ? -1 : n;
}

/* All SRT levels (adaptive grid) and one uniform grid. */
static void
check_all_levels(nurbs_surface *s, const Trimming_tree_t *tree,
                 const char *what)
{
	REAL d = diagonal(s);
	Trim_par_t par;
	int k;
	for (k = 0; k < NLEVELS; k++) {
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, srt_levels[k] * d,
		                srt_levels[k] * d * 3, &par);
		check_case(s, tree, &par, srt_levels[k] * d, what);
	}
	Trim_set_params(_TRIM_UNIFORM, 9, 9, 0.0, d / 30, &par);
	check_case(s, tree, &par, -1.0, what);
}

/* SRT 1e-5 of the diagonal: grids beyond _TRIM_MAXISO lines, made of
 * sub-cells (grid.h), still certified and valid. */
static void
check_finest(nurbs_surface *s, const Trimming_tree_t *tree, const char *what)
{
	REAL d = diagonal(s);
	Trim_par_t par;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 1e-5 * d, 1e-3 * d, &par);
	check_case(s, tree, &par, 1e-5 * d, what);
}

/* ------------------------------------------------------------------
 * Surfaces.
 * ---------------------------------------------------------------- */

/* A height field z = amp sin(2 pi x) cos(pi y) of degree deg on an n x n
 * net over the unit square. */
static nurbs_surface *
height(int deg, int n, REAL amp)
{
	nurbs_surface *s = ts_new(deg, deg, n, n);
	int i, j;
	ts_clamped(s->ku, deg, n, 0.0, 1.0);
	ts_clamped(s->kv, deg, n, 0.0, 1.0);
	for (i = 1; i <= n; i++)
		for (j = 1; j <= n; j++) {
			REAL x = (REAL)(i - 1) / (n - 1), y = (REAL)(j - 1) / (n - 1);
			TS_CP(s, i, j).x = x;
			TS_CP(s, i, j).y = y;
			TS_CP(s, i, j).z = amp * sin(2 * M_PI * x) * cos(M_PI * y);
		}
	return s;
}

/* The iso-values of the uniform grid the library makes for s. */
static Grid_par_t *
uniform_grid(nurbs_surface *s, int nu, int nv)
{
	Trim_par_t par;
	Trimmed_surface_t *ts = NULL;
	Grid_par_t *g = calloc(1, sizeof *g);
	Trim_set_params(_TRIM_UNIFORM, nu, nv, 0.0, 1.0, &par);
	if (Trim_nurbs_triangulation(s, &par, &ts) == 0) {
		*g = *ts->grid;
		g->u = malloc((size_t)(g->nu + 1) * sizeof *g->u);
		g->v = malloc((size_t)(g->nv + 1) * sizeof *g->v);
		memcpy(g->u, ts->grid->u, (size_t)(g->nu + 1) * sizeof *g->u);
		memcpy(g->v, ts->grid->v, (size_t)(g->nv + 1) * sizeof *g->v);
	}
	Trim_delete_surface(ts);
	return g;
}

static void
grid_free(Grid_par_t *g)
{
	free(g->u);
	free(g->v);
	free(g);
}

/* ------------------------------------------------------------------
 * Stress cases.
 * ---------------------------------------------------------------- */

static void
tess_untrimmed_counts(void)
{
	nurbs_surface *s = ts_bilinear();
	Trim_par_t par;
	Trimmed_surface_t *ts = NULL;
	Trim_set_params(_TRIM_UNIFORM, 5, 5, 0.0, 0.1, &par);
	CHECK_INT(Trim_nurbs_triangulation(s, &par, &ts), 0);
	if (ts) {
		CHECK_INT(ts->npol, 32);
		CHECK_INT(ts->npt, 25);
		CHECK_INT(ts->nseg, 56);
		CHECK_INT(ts->grid->nu, 5);
		CHECK_INT(Trim_tess_check(ts, NULL), 0);
	}
	Trim_delete_surface(ts);
	check_all_levels(s, NULL, "untrimmed bilinear");
	ts_free(s);
}

static int
point_at(const Trimmed_surface_t *ts, REAL x, REAL y)
{
	int i;
	for (i = 1; i <= ts->npt; i++)
		if (ts->domain.pt[i].x == x && ts->domain.pt[i].y == y)
			return i;
	return 0;
}

/* Trim_tess_check refuses ts against tn, saying msg. */
static void
check_refused(const Trimmed_surface_t *ts, const Trimmed_nurbs_t *tn,
              const char *msg)
{
	CHECK_INT(Trim_tess_check(ts, tn), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), msg);
}

/* The mesh of tree t on the unit plane with par (which must succeed);
 * tn holds the plane (freed by the caller) and t. */
static Trimmed_surface_t *
plane_mesh(Trimmed_nurbs_t *tn, const Trimming_tree_t *t, Trim_par_t *par)
{
	Trimmed_surface_t *ts = NULL;
	tn->nurbs = ts_bilinear();
	tn->tree = *t;
	CHECK_INT(Trim_triangulation(tn, par, &ts), 0);
	return ts;
}

/* The checker itself, on the active rectangle [0.1, 0.9] x [0.5, 0.9]
 * over a 3 x 3 grid: a triangle turned clockwise, and one made of the
 * three points of the rectangle's bottom side, the middle one an ulp
 * below it (counter-clockwise by the exact test, but flat). */
static void
tess_checker_finds_bad_triangles(void)
{
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trimmed_nurbs_t tn;
	Trim_par_t par;
	Trimmed_surface_t *ts;
	int a, m, b, k;
	tt_rect(&t, 0.1, 0.5, 0.9, 0.9);
	Trim_set_params(_TRIM_UNIFORM, 3, 3, 0.0, 1.0, &par);
	ts = plane_mesh(&tn, &t, &par);
	a = ts ? point_at(ts, 0.1, 0.5) : 0;
	m = ts ? point_at(ts, 0.5, 0.5) : 0;
	b = ts ? point_at(ts, 0.9, 0.5) : 0;
	CHECK(a && m && b);
	if (a && m && b) {
		CHECK_INT(Trim_tess_check(ts, &tn), 0);
		k = ts->domain.pol[1][1];
		ts->domain.pol[1][1] = ts->domain.pol[1][2];
		ts->domain.pol[1][2] = k;
		check_refused(ts, &tn, "clockwise");
		ts->domain.pol[1][0] = a;
		ts->domain.pol[1][1] = m;
		ts->domain.pol[1][2] = b;
		ts->domain.pt[m].y = nextafter(0.5, 0.0);
		check_refused(ts, &tn, "is flat");
	}
	Trim_delete_surface(ts);
	tt_free_level(&t);
	ts_free(tn.nurbs);
}

static void
tess_formats_example(void)
{
	nurbs_surface *s = height(3, 8, 0.2);
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	static const REAL tri[6] = { 0.4, 0.4, 0.6, 0.4, 0.5, 0.6 };
	sub = tt_rect(&t, 0.1, 0.1, 0.9, 0.9);
	tt_poly(sub, tri, 3);
	check_all_levels(s, &t, "square with triangle hole");
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_through_grid_vertices(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Grid_par_t *g = uniform_grid(s, 11, 11);
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	Trim_par_t par;
	CHECK(g->nu == 11 && g->nv == 11);
	if (g->nu == 11 && g->nv == 11) {
		const REAL *u = g->u, *v = g->v;
		REAL dia[8] = { u[2], v[6], u[6], v[2], u[10], v[6], u[6], v[10] };
		sub = tt_poly(&t, dia, 4);
		tt_rect(sub, u[5], v[5], u[7], v[7]); /* along grid lines */
		Trim_set_params(_TRIM_UNIFORM, 11, 11, 0.0, 0.05, &par);
		check_case(s, &t, &par, -1.0, "diamond through grid vertices");
		check_all_levels(s, &t, "diamond through grid vertices");
	}
	grid_free(g);
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_along_knot_lines(void)
{
	nurbs_surface *s = height(3, 8, 0.2); /* knots at k / 5 */
	Trimming_tree_t t = { TRUE, 0, NULL };
	static const REAL ell[12] = { 0.2, 0.2, 0.8, 0.2, 0.8, 0.4,
		                      0.4, 0.4, 0.4, 0.8, 0.2, 0.8 };
	tt_poly(&t, ell, 6);
	check_all_levels(s, &t, "L-shaped hole along knot lines");
	tt_free_level(&t);
	t.holes = FALSE;
	tt_rect(&t, 0.2, 0.2, 0.6, 0.8);
	check_all_levels(s, &t, "active rectangle on knot lines");
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_tangent_to_iso_lines(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t = { TRUE, 0, NULL };
	Trim_par_t par;
	Trimming_curve_t *c;
	/* NURBS circle touching u = 0.25, 0.75 and v = 0.25, 0.75. */
	tt_circle(&t, 0.5, 0.5, 0.25);
	Trim_set_params(_TRIM_UNIFORM, 5, 5, 0.0, 0.01, &par);
	check_case(s, &t, &par, -1.0, "circle tangent to four iso-lines");
	tt_free_level(&t);
	/* A 48-gon whose top vertex lies on v = 0.625 (9 x 9 grid). */
	tt_ngon(&t, 0.5, 0.425, 0.2, 48, 0.0);
	c = &t.curves[1];
	c->vertices[13].x = 0.5;
	c->vertices[13].y = 0.625;
	Trim_set_params(_TRIM_UNIFORM, 9, 9, 0.0, 0.05, &par);
	check_case(s, &t, &par, -1.0, "polygon touching an iso-line");
	check_all_levels(s, &t, "polygon touching an iso-line");
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_touching_the_border(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	static const REAL left[6] = { 0, 0.3, 0.2, 0.5, 0, 0.7 };
	static const REAL corner[6] = { 0.8, 0, 1, 0, 1, 0.2 };
	static const REAL outer[12] = { 0, 0.2, 0.5, 0, 1, 0.3, 1, 0.9,
		                        0.3, 1, 0, 0.8 };
	/* An active loop touching the border at points and along sides,
	 * and the whole square with holes. */
	sub = tt_poly(&t, outer, 6);
	tt_circle(sub, 0.5, 0.5, 0.2);
	check_all_levels(s, &t, "active loop touching the border");
	tt_free_level(&t);
	sub = tt_rect(&t, 0, 0, 1, 1);
	tt_ngon(sub, 0.5, 0.5, 0.3, 5, 0.0);
	check_all_levels(s, &t, "active loop on the border");
	tt_free_level(&t);
	t.holes = TRUE;
	tt_poly(&t, corner, 3);
	check_all_levels(s, &t, "hole in a corner");
	tt_free_level(&t);
	t.holes = TRUE;
	tt_poly(&t, left, 3);
	tt_rect(&t, 0.4, 0.8, 0.6, 1.0);
	check_all_levels(s, &t, "root holes on the border");
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_tiny_holes(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t = { TRUE, 0, NULL };
	Trim_tess_report rep;
	Trimmed_nurbs_t tn;
	Trimmed_surface_t *ts = NULL;
	Trim_par_t par;
	tt_circle(&t, 0.31, 0.43, 1e-4);
	tt_rect(&t, 0.7, 0.7, 0.7 + 1e-6, 0.7 + 1e-6);
	tt_ngon(&t, 0.123, 0.876, 3e-5, 7, 0.3);
	check_all_levels(s, &t, "tiny holes");
	/* A hole inside one cell is cut by inserted iso-lines. */
	tn.nurbs = s;
	tn.tree = t;
	Trim_set_params(_TRIM_UNIFORM, 3, 3, 0.0, 0.05, &par);
	CHECK_INT(Trim_triangulation_ex(&tn, &par, &ts, &rep), 0);
	CHECK(rep.iso_added > 0);
	Trim_tess_report_free(&rep);
	Trim_delete_surface(ts);
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_many_holes(void)
{
	nurbs_surface *s = height(3, 8, 0.2);
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	int i, j;
	sub = tt_rect(&t, 0.02, 0.02, 0.98, 0.98);
	for (i = 0; i < 10; i++)
		for (j = 0; j < 10; j++) {
			REAL cx = 0.05 + 0.1 * i, cy = 0.05 + 0.1 * j;
			if ((i + j) % 2)
				tt_ngon(sub, cx, cy, 0.025, 12, 0.1 * i);
			else
				tt_circle(sub, cx, cy, 0.025);
		}
	check_all_levels(s, &t, "10 x 10 holes");
	tt_free_level(&t);
	ts_free(s);
}

static int tess_rc(nurbs_surface *s, Trimming_tree_t *t, Trim_par_t *par,
                   Trim_tess_report *rep);

/* Loops touching each other (holes tangent to the outer loop): either a
 * valid mesh or _TRIM_ERR_GRID, never an invalid mesh. */
static void
tess_touching_loops(void)
{
	nurbs_surface *s = height(3, 8, 0.2);
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	Trim_tess_report rep;
	Trim_par_t par;
	int i, k, rc;
	sub = tt_rect(&t, 0.02, 0.02, 0.98, 0.98);
	for (i = 0; i < 10; i++) {
		tt_circle(sub, 0.05 + 0.1 * i, 0.05, 0.03);
		tt_ngon(sub, 0.05 + 0.1 * i, 0.95, 0.03, 12, 0.0);
	}
	for (k = 0; k < NLEVELS; k++) {
		REAL d = diagonal(s);
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, srt_levels[k] * d,
		                srt_levels[k] * d * 3, &par);
		rc = tess_rc(s, &t, &par, &rep);
		CHECK_MSG(rc == 0 || rc == _TRIM_ERR_GRID, "rc %d: %s", rc,
		          Trim_error_msg());
		Trim_tess_report_free(&rep);
	}
	tt_free_level(&t);
	ts_free(s);
}

/* Active rectangles 0.8 long and 2e-12 to 4e-11 high: points along the
 * bottom, none along the top but its ends, so the triangles are needles
 * of height down to 3e-13, thin but no rounding artefact: valid (the
 * checker's flat rule once refused them). */
static void
thinnest_slivers(void)
{
	static const REAL h[4] = { 2e-12, 4e-12, 1e-11, 4e-11 };
	nurbs_surface *s = ts_bilinear();
	Trim_par_t par;
	int k, n;
	for (k = 0; k < 8; k++) {
		Trimming_tree_t t = { FALSE, 0, NULL };
		tt_rect(&t, 0.1, 0.3, 0.9, 0.3 + h[k % 4]);
		n = k < 4 ? 3 : 9;
		Trim_set_params(_TRIM_UNIFORM, n, n, 0.0, 0.05, &par);
		CHECK(check_case(s, &t, &par, -1.0, "thinnest sliver") > 0);
		tt_free_level(&t);
	}
	ts_free(s);
}

static void
tess_thin_slivers(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	static const REAL sliver[8] = { 0.1, 0.3, 0.9, 0.3001, 0.9, 0.30012,
		                        0.1, 0.30001 };
	static const REAL needle[6] = { 0.15, 0.6, 0.85, 0.6000001, 0.15,
		                        0.6000003 };
	tt_poly(&t, sliver, 4);
	check_all_levels(s, &t, "thin active sliver");
	tt_free_level(&t);
	sub = tt_rect(&t, 0.05, 0.05, 0.95, 0.95);
	tt_poly(sub, needle, 3);
	check_all_levels(s, &t, "needle hole");
	tt_free_level(&t);
	ts_free(s);
	thinnest_slivers();
}

static void
tess_nested_islands(void)
{
	nurbs_surface *s = height(3, 8, 0.2);
	Trimming_tree_t t = { FALSE, 0, NULL }, *l1, *l2, *l3, *l4;
	l1 = tt_rect(&t, 0.05, 0.05, 0.95, 0.95);  /* active */
	l2 = tt_circle(l1, 0.5, 0.5, 0.4);         /* hole */
	l3 = tt_rect(l2, 0.25, 0.25, 0.75, 0.75);  /* island */
	l4 = tt_ngon(l3, 0.5, 0.5, 0.2, 16, 0.05); /* hole */
	tt_circle(l4, 0.5, 0.5, 0.1);              /* island */
	check_all_levels(s, &t, "islands five levels deep");
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_collapsed_edges(void)
{
	nurbs_surface *s = ts_sphere(1.0, 0, 0, 0);
	Trimming_tree_t t = { TRUE, 0, NULL };
	tt_circle(&t, 0.5, 0.5, 0.1);
	tt_rect(&t, 0.2, 0.0, 0.4, 0.3); /* touches the pole v = 0 */
	check_all_levels(s, &t, "sphere with poles");
	tt_free_level(&t);
	ts_free(s);
}

/* Loops whose points meet again a rounding away, or run back along
 * their own line.  Each used to give a mesh whose border skipped trim
 * points (the cell cut cannot trace a spike of width zero): now the
 * sampled loop keeps such a pair as one point and drops the spike, and
 * the mesh covers the square the loop bounds. */
static void
tess_loops_meeting_a_rounding_away(void)
{
	static const REAL square1[] = { 0.1, 0.1, 1, 0.9, 0.1, 1, 0.9, 0.9, 1,
		                        0.1, 0.9, 1, 0.1, 0.1, 1 };
	static const REAL knots1[] = { 0, 0, 0.25, 0.5, 0.75, 1, 1 };
	/* the last point is the first, 2.2e-17 lower */
	static const REAL repeat[] = { 0.1, 0.1, 0.9, 0.1, 0.9, 0.9,
		                       0.1, 0.9, 0.1, 0.099999999999999978 };
	/* down the left side past the start, and back up to it */
	static const REAL past[] = { 0.1, 0.1, 0.9, 0.1, 0.9, 0.9,
		                     0.1, 0.9, 0.1, 0.05 };
	/* out of the top side and back, in the middle of the loop */
	static const REAL out_and_back[] = { 0.1, 0.1, 0.9, 0.1, 0.9, 0.9,
		                             0.5, 0.9, 0.5, 0.97, 0.5, 0.9,
		                             0.1, 0.9 };
	/* a slanted side run on to (0.2, 0.2) and back to (0.4, 0.3): the
	 * legs' samples do not meet, and their directions differ by more
	 * than 1e-12 rad near the tip (found by a fuzzer) */
	static const REAL slanted[] = { 0.8, 0.5, 0.2, 0.2, 0.4, 0.3,
		                        0.3, 0.1, 0.7, 0.1, 0.7, 0.3 };
	static const REAL area[5] = { 0.64, 0.64, 0.64, 0.64, 0.1 };
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t[5] = { { FALSE, 0, NULL }, { FALSE, 0, NULL },
		                 { FALSE, 0, NULL }, { FALSE, 0, NULL },
		                 { FALSE, 0, NULL } };
	static const char *what[5] = {
		"degree 1 NURBS square (ends a rounding apart)",
		"polyline repeating its start a rounding away",
		"polyline running past its start and back",
		"polyline with a spike out and back",
		"polyline running back along a slanted side"
	};
	Trim_par_t par;
	int k;
	tt_nurbs(&t[0], 1, square1, 5, knots1);
	tt_poly(&t[1], repeat, 5);
	tt_poly(&t[2], past, 5);
	tt_poly(&t[3], out_and_back, 7);
	tt_poly(&t[4], slanted, 6);
	for (k = 0; k < 5; k++) {
		Trimmed_nurbs_t tn = { s, t[k] };
		Trimmed_surface_t *ts = NULL;
		check_all_levels(s, &t[k], what[k]);
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.01, 0.01, &par);
		CHECK_INT(Trim_triangulation(&tn, &par, &ts), 0);
		if (ts) /* the loop without its spike, no more, no less */
			CHECK_NEAR(domain_area(ts), area[k], 1e-12);
		Trim_delete_surface(ts);
		tt_free_level(&t[k]);
	}
	ts_free(s);
}

/* A trim segment on a cell's diagonal, whose line runs on through the
 * cell's corner (2/3, 1/3) a rounding off it: the cell's polygon has no
 * fan, and ear clipping took the diagonal from the segment's end to that
 * corner, which grazes the other end, leaving a triangle of width 1e-17
 * (found by a fuzzer). */
static void
tess_trim_on_a_cell_diagonal(void)
{
	static const REAL xy[] = { 1, 0.5, 0.875, 0.625, 0.75, 0.625,
		                   0.75, 0.75, 0.625, 0.75, 0.625, 0.625,
		                   0.5, 0.625, 0.5, 0.5, 0.375, 0.625,
		                   0.375, 0.5, 0.375, 0.25, 0.625, 0.125,
		                   1, 0.25 };
	nurbs_surface *s = ts_bilinear();
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trim_par_t par;
	tt_poly(&t, xy, 13);
	/* lines at thirds: the corner (2/3, 1/3) is on x + y = 1 */
	Trim_set_params(_TRIM_UNIFORM, 4, 4, 0.0, 0.5, &par);
	check_case(s, &t, &par, -1.0, "trim on a cell diagonal");
	check_all_levels(s, &t, "trim on a cell diagonal");
	tt_free_level(&t);
	ts_free(s);
}

/* A circle and a hole polygon inside it whose corners come within
 * 0.004 of it: at a coarse CRT the circle's polygon cuts a corner off
 * (its chord error is larger), the two loops cross as polygons, and
 * the area check failed.  The trims are now sampled again at CRT / 4
 * (and finer), which the guide allows: CRT bounds the spacing. */
static void
tess_loops_closer_than_chord_error(void)
{
	nurbs_surface *s = ts_bilinear();
	int k, finer = 0;
	for (k = 0; k < 16; k++) {
		Trimming_tree_t t = { FALSE, 0, NULL };
		Trim_tess_report rep;
		Trim_par_t par;
		REAL xy[8], a0 = M_PI / 2 * k / 16;
		int i;
		for (i = 0; i < 4; i++) {
			xy[2 * i] = 0.5 + 0.396 * cos(a0 + M_PI / 2 * i);
			xy[2 * i + 1] = 0.5 + 0.396 * sin(a0 + M_PI / 2 * i);
		}
		tt_poly(tt_circle(&t, 0.5, 0.5, 0.4), xy, 4);
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.05, 0.5, &par);
		CHECK_MSG(tess_rc(s, &t, &par, &rep) == 0, "rotation %d: %s",
		          k, Trim_error_msg());
		CHECK(rep.sample_crt == par.crt ||
		      rep.sample_crt == par.crt / 4 ||
		      rep.sample_crt == par.crt / 16 ||
		      rep.sample_crt == par.crt / 64);
		finer += rep.sample_crt < par.crt;
		Trim_tess_report_free(&rep);
		tt_free_level(&t);
	}
	/* the corners that fall between samples needed it */
	CHECK_MSG(finer > 0, "no rotation needed a finer CRT");
	ts_free(s);
}

static void
tess_degree_5_and_1(void)
{
	nurbs_surface *s5 = height(5, 9, 0.15), *s1 = height(1, 7, 0.1);
	Trimming_tree_t t = { TRUE, 0, NULL };
	tt_circle(&t, 0.45, 0.55, 0.2);
	tt_ngon(&t, 0.8, 0.2, 0.1, 9, 0.2);
	check_all_levels(s5, &t, "degree 5");
	check_all_levels(s1, &t, "degree 1");
	tt_free_level(&t);
	ts_free(s5);
	ts_free(s1);
}

/* ------------------------------------------------------------------
 * Example files.
 * ---------------------------------------------------------------- */

static int
has_suffix(const char *s, const char *suf)
{
	size_t n = strlen(s), m = strlen(suf);
	return n > m && strcmp(s + n - m, suf) == 0;
}

static void
tess_example_files(void)
{
	const char *dir = tl_srcpath("data");
	DIR *d = opendir(dir);
	struct dirent *e;
	int files = 0;
	CHECK(d != NULL);
	if (!d)
		return;
	while ((e = readdir(d)) != NULL) {
		char path[4096];
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		if (has_suffix(e->d_name, ".tree")) {
			Trimmed_nurbs_t *tn = NULL;
			CHECK_MSG(Trim_read_trimmed_nurbs_file(path, &tn) == 0,
			          "%s: %s", path, Trim_error_msg());
			if (tn) {
				check_all_levels(tn->nurbs, &tn->tree, path);
				check_finest(tn->nurbs, &tn->tree, path);
			}
			Trim_free_trimmed_nurbs(tn);
			files++;
		} else if (has_suffix(e->d_name, ".db")) {
			nurbs_surface *s = NULL;
			CHECK_MSG(Trim_read_nurbs_file(path, &s) == 0, "%s: %s",
			          path, Trim_error_msg());
			if (s) {
				check_all_levels(s, NULL, path);
				check_finest(s, NULL, path);
			}
			Trim_free_nurbs(s);
			files++;
		}
	}
	closedir(d);
	CHECK(files >= 2);
}

/* ------------------------------------------------------------------
 * Errors and refinement.
 * ---------------------------------------------------------------- */

static int
tess_rc(nurbs_surface *s, Trimming_tree_t *t, Trim_par_t *par,
        Trim_tess_report *rep)
{
	Trimmed_nurbs_t tn;
	Trimmed_surface_t *ts = NULL;
	int rc;
	tn.nurbs = s;
	tn.tree = *t;
	rc = Trim_triangulation_ex(&tn, par, &ts, rep);
	if (rc == 0)
		CHECK_INT(Trim_tess_check(ts, &tn), 0);
	else
		CHECK(ts == NULL);
	Trim_delete_surface(ts);
	return rc;
}

static void
tess_crt_and_srt_errors(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t = { TRUE, 0, NULL };
	Trim_tess_report rep;
	Trim_par_t par;
	tt_circle(&t, 0.5, 0.5, 0.3);
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 1e-2, 1e-9, &par);
	CHECK_INT(tess_rc(s, &t, &par, &rep), _TRIM_ERR_CRT);
	CHECK_CONTAINS(Trim_error_msg(), "2000000");
	Trim_tess_report_free(&rep);
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 1e-2, 0.0, &par);
	CHECK_INT(tess_rc(s, &t, &par, &rep), _TRIM_ERR_CRT);
	Trim_tess_report_free(&rep);
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 1e-13, 1e-2, &par);
	CHECK_INT(tess_rc(s, &t, &par, &rep), _TRIM_ERR_SRT);
	CHECK(rep.bound < 0);
	Trim_tess_report_free(&rep);
	tt_free_level(&t);
	ts_free(s);
}

/* A comb over [xa, xb]: a back from ybase to ylo and n teeth from
 * there up to yhi. */
static void
comb_in(Trimming_tree_t *t, int n, REAL xa, REAL xb, REAL ybase, REAL ylo,
        REAL yhi)
{
	REAL *xy = malloc((size_t)(4 * n + 3) * 2 * sizeof *xy);
	int i, k = 0;
	for (i = 0; i < n; i++) {
		REAL x0 = xa + (xb - xa) * i / n;
		REAL x1 = xa + (xb - xa) * (i + 0.5) / n;
		xy[k++] = x0, xy[k++] = ylo;
		xy[k++] = x0, xy[k++] = yhi;
		xy[k++] = x1, xy[k++] = yhi;
		xy[k++] = x1, xy[k++] = ylo;
	}
	xy[k++] = xb, xy[k++] = ylo;
	xy[k++] = xb, xy[k++] = ybase;
	xy[k++] = xa, xy[k++] = ybase;
	tt_poly(t, xy, k / 2);
	free(xy);
}

/* A comb: n teeth crossing the line v = 0.5 twice each. */
static void
comb(Trimming_tree_t *t, int n)
{
	comb_in(t, n, 0.1, 0.9, 0.2, 0.3, 0.7);
}

static void
tess_grid_refinement_and_error(void)
{
	nurbs_surface *s = height(3, 4, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trim_tess_report rep;
	Trim_par_t par;
	int k, on_lines = 1;
	/* 12 teeth on a 3 x 3 grid: fixed by inserting iso-lines. */
	comb(&t, 12);
	Trim_set_params(_TRIM_UNIFORM, 3, 3, 0.0, 0.05, &par);
	CHECK_INT(tess_rc(s, &t, &par, &rep), 0);
	CHECK(rep.iso_added >= 12);
	Trim_tess_report_free(&rep);
	tt_free_level(&t);
	/* 400 teeth need more than _TRIM_MAXISO lines: _TRIM_ERR_GRID with
	 * the offending edges reported on grid lines. */
	comb(&t, 400);
	Trim_set_params(_TRIM_UNIFORM, 3, 3, 0.0, 0.05, &par);
	CHECK_INT(tess_rc(s, &t, &par, &rep), _TRIM_ERR_GRID);
	CHECK(rep.nbad > 0 && rep.bad != NULL);
	for (k = 0; k < rep.nbad; k++)
		on_lines &= rep.bad[k][0].x == rep.bad[k][1].x ||
		            rep.bad[k][0].y == rep.bad[k][1].y;
	CHECK(on_lines);
	CHECK_CONTAINS(Trim_error_msg(), "more than once");
	Trim_tess_report_free(&rep);
	tt_free_level(&t);
	ts_free(s);
}

/* A grid that already has _TRIM_MAXISO lines (the guide's largest
 * uniform grid, or an adaptive grid near it) still gets the lines its
 * crossings need: the refinement may insert up to _TRIM_MAXISO lines a
 * direction, whatever the grid had.  It was capped at _TRIM_MAXISO in
 * all, so a comb inside one cell of a 300 x 300 grid failed, where a
 * finer grid (beyond 300 lines, in sub-cells) would have had room. */
static void
tess_refinement_beyond_a_full_grid(void)
{
	nurbs_surface *s = height(3, 4, 0.1);
	Grid_par_t *g = uniform_grid(s, _TRIM_MAXISO, _TRIM_MAXISO);
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trim_tess_report rep;
	Trim_par_t par;
	REAL u0 = g->u[150], u1 = g->u[151], hu = u1 - u0;
	REAL v0 = g->v[149], v1 = g->v[150], v2 = g->v[151];
	CHECK_INT(g->nu, _TRIM_MAXISO);
	/* 4 teeth inside one column, crossing the line v1 twice each. */
	comb_in(&t, 4, u0 + 0.2 * hu, u0 + 0.8 * hu, 0.5 * (v0 + v1),
	        v1 - 0.2 * (v1 - v0), v1 + 0.5 * (v2 - v1));
	Trim_set_params(_TRIM_UNIFORM, _TRIM_MAXISO, _TRIM_MAXISO, 0.0, 0.5,
	                &par);
	CHECK_INT(tess_rc(s, &t, &par, &rep), 0);
	CHECK_MSG(rep.iso_added >= 7, "%d lines inserted", rep.iso_added);
	Trim_tess_report_free(&rep);
	check_case(s, &t, &par, -1.0, "comb in one cell of a full grid");
	tt_free_level(&t);
	grid_free(g);
	ts_free(s);
}

/* Two rectangles crossing different v-lines where one u-line between
 * the crossings of each would do (x in (0.3, 0.6)): the refinement puts
 * one there, not one per rectangle, then one v-line between the two
 * rectangles' sides it made meet.  The midpoint rule took three. */
static void
tess_refinement_shares_lines(void)
{
	nurbs_surface *s = height(3, 4, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trim_tess_report rep;
	Trim_par_t par;
	Trimmed_nurbs_t tn;
	Trimmed_surface_t *ts = NULL;
	tt_rect(&t, 0.2, 0.2, 0.6, 0.45);  /* crosses v = 1/3 */
	tt_rect(&t, 0.3, 0.55, 0.7, 0.8);  /* crosses v = 2/3 */
	Trim_set_params(_TRIM_UNIFORM, 2, 4, 0.0, 0.5, &par);
	tn.nurbs = s;
	tn.tree = t;
	CHECK_INT(Trim_triangulation_ex(&tn, &par, &ts, &rep), 0);
	CHECK_INT(rep.iso_added, 2);
	if (ts) {
		CHECK_INT(ts->grid->nu, 3);
		CHECK(ts->grid->u[2] > 0.3 && ts->grid->u[2] < 0.6);
		CHECK_INT(ts->grid->nv, 5);
		CHECK_INT(Trim_tess_check(ts, &tn), 0);
	}
	Trim_delete_surface(ts);
	Trim_tess_report_free(&rep);
	tt_free_level(&t);
	ts_free(s);
}

/* Triangulate tree t on surface s over the uniform grid of nu x nv
 * lines with trims sampled at crt; the refinement rounds it took, or -1
 * on failure, and the lines of the final grid in *iso.  The mesh is
 * checked through the public path with the same grid. */
static int
tree_rounds(nurbs_surface *s, Trimming_tree_t *t, REAL crt, int nu, int nv,
            int *iso)
{
	struct trim_loops L;
	struct trim_tri_result res;
	Grid_par_t g;
	Trim_tess_report rep;
	Trim_par_t par;
	Trimmed_nurbs_t tn;
	Trimmed_surface_t *ts = NULL;
	int rounds = -1;
	if (trim_sample_tree(s, t, crt, &L) == 0 &&
	    trim_grid_uniform(s, nu, nv, &g) == 0) {
		if (trim_triangulate(&L, &g, &res) == 0)
			rounds = res.rounds;
		*iso = g.nu + g.nv;
		trim_tri_result_clear(&res);
		trim_grid_clear(&g);
		trim_loops_clear(&L);
	}
	Trim_set_params(_TRIM_UNIFORM, nu, nv, 0.0, crt, &par);
	tn.nurbs = s;
	tn.tree = *t;
	CHECK_INT(Trim_triangulation_ex(&tn, &par, &ts, &rep), 0);
	CHECK_INT(rep.iso_u + rep.iso_v, *iso);
	if (ts)
		CHECK_INT(Trim_tess_check(ts, &tn), 0);
	Trim_delete_surface(ts);
	Trim_tess_report_free(&rep);
	return rounds;
}

/* tree_rounds on circles of radii r[0..n-1] about the centre,
 * alternately active and holes. */
static int
rings_rounds(const REAL *r, int n, int nu, int nv, int *iso)
{
	nurbs_surface *s = height(3, 4, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL }, *level = &t;
	int k, rounds;
	for (k = 0; k < n; k++)
		level = tt_circle(level, 0.5, 0.5, r[k]);
	rounds = tree_rounds(s, &t, 0.05, nu, nv, iso);
	tt_free_level(&t);
	ts_free(s);
	return rounds;
}

/* The refinement's later rounds are planned from the trims' crossings
 * with the new lines, and a grid of few lines is planned whole before
 * the first cut.  Concentric rings need lines inserted in rounds: on a
 * 2 x 3 grid the cut meets them all at once (no round; two without the
 * plan), on a 4 x 5 grid, whose lines are too many to plan before the
 * first cut, the first round's (one round; two without).  The public
 * path gets the same grid, and a valid mesh. */
static void
tess_refinement_planned(void)
{
	static const REAL r[3] = { 0.45, 0.2, 0.1 };
	int iso = 0;
	CHECK_INT(rings_rounds(r, 3, 2, 3, &iso), 0);
	CHECK(iso > 2 + 3 + 4);
	CHECK_INT(rings_rounds(r, 3, 4, 5, &iso), 1);
	CHECK(iso > 4 + 5);
}

/* The planning scans a loop in chunks of points, each with its extent
 * and its last segment, and skips the chunks a line does not pass
 * through: the contacts must be those of a plain scan.  Here 32 points,
 * 16 on each side of the middle u-line of a 3 x 2 grid, cross it on the
 * segments 15-16 and 31-0, each the last segment of a chunk (of 4, 8 or
 * 16 points); with chunks of 4 or 8 the chunks in between are skipped,
 * and the scan must go on from the side they lie on.  The v-line
 * between the two crossings is planned: no round is needed, and the
 * grid gets that one line. */
static void
tess_refinement_planned_between_chunks(void)
{
	nurbs_surface *s = height(3, 4, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL };
	REAL xy[64];
	int i, iso = 0;
	for (i = 0; i < 16; i++) { /* down the left, up the right */
		xy[2 * i] = 0.3, xy[2 * i + 1] = 0.8 - 0.6 * i / 15.0;
		xy[2 * i + 32] = 0.7, xy[2 * i + 33] = 0.2 + 0.6 * i / 15.0;
	}
	tt_poly(&t, xy, 32);
	/* CRT beyond the patch: the polyline's points are the samples */
	CHECK_INT(tree_rounds(s, &t, 10.0, 3, 2, &iso), 0);
	CHECK_INT(iso, 3 + 3);
	tt_free_level(&t);
	ts_free(s);
}

/* Linear growth, by counts: as the grid is refined the triangles stay
 * within 2 per cell plus 3 per trim point, the trim points within the
 * samples plus the crossings with the grid lines, and the memory of the
 * result under 200 bytes per triangle. */
static void
tess_linear_growth(void)
{
	nurbs_surface *s = height(3, 8, 0.2);
	Trimming_tree_t t = { TRUE, 0, NULL };
	Trimmed_nurbs_t tn;
	int n, i, j;
	for (i = 0; i < 4; i++)
		for (j = 0; j < 4; j++)
			tt_circle(&t, 0.125 + 0.25 * i, 0.125 + 0.25 * j, 0.08);
	tn.nurbs = s;
	tn.tree = t;
	for (n = 0; n < 4; n++) {
		int iso = 25 << n;
		Trim_par_t par;
		Trimmed_surface_t *ts = NULL;
		Trim_tess_report rep;
		double cells;
		Trim_set_params(_TRIM_UNIFORM, iso, iso, 0.0, 0.01, &par);
		CHECK_INT(Trim_triangulation_ex(&tn, &par, &ts, &rep), 0);
		if (!ts)
			continue;
		cells = (double)(ts->grid->nu - 1) * (ts->grid->nv - 1);
		CHECK(ts->npol <= 2 * cells + 3.0 * rep.ntrim_points);
		/* each of 16 circles crosses each line at most twice */
		CHECK(rep.ntrim_points <=
		      rep.trim_samples + 2 * 16 * (rep.iso_u + rep.iso_v));
		CHECK(ts->npol >= 2 * cells * 0.5);
		Trim_tess_report_free(&rep);
		Trim_new_surface(s, ts);
		/* domain + surface points and normals, segments and
		 * polygons of both. */
		CHECK((ts->npt * (16.0 + 24 + 24) + 2.0 * ts->nseg * 8 +
		       2.0 * ts->npol * 16) / ts->npol < 200);
		Trim_delete_surface(ts);
	}
	tt_free_level(&t);
	ts_free(s);
}

/* A plane through the origin spanned by two orthogonal directions
 * (rotated, tilted), as a degree 2 x 1 patch with the middle row off
 * its thirds: unevenly parametrized along s, but S_s . S_t = 0. */
static nurbs_surface *
oblique_plane(void)
{
	static const REAL row[3] = { 0.0, 0.2, 1.0 }; /* s along e1 */
	const REAL e1[3] = { 0.6, 0.8, 0.0 }, e2[3] = { -0.48, 0.36, 0.8 };
	nurbs_surface *s = ts_new(2, 1, 3, 2);
	int i, j;
	ts_clamped(s->ku, 2, 3, 0.0, 1.0);
	ts_clamped(s->kv, 1, 2, 0.0, 1.0);
	for (i = 0; i < 3; i++)
		for (j = 0; j < 2; j++) {
			point_r4 *c = &s->cp[i * 2 + j + 1];
			c->x = 2.0 * row[i] * e1[0] + 1.5 * j * e2[0];
			c->y = 2.0 * row[i] * e1[1] + 1.5 * j * e2[1];
			c->z = 2.0 * row[i] * e1[2] + 1.5 * j * e2[2];
		}
	return s;
}

/* The sampler's bounds, which let it skip evaluations, must hold:
 * |S(a) - S(b)| <= lip_s |ds| + lip_t |dt| and <= the metric
 * sqrt(lip_s^2 ds^2 + 2 lip_st |ds dt| + lip_t^2 dt^2) for random
 * pairs, near and far, on polynomial, rational, unclamped and C0
 * surfaces; lip_st is at most lip_s lip_t, and 0 on a plane, where the
 * metric is exact along the directions of constant speed. */
static void
tess_lipschitz_bound(void)
{
	nurbs_surface *s[7];
	int k, i, ok = 1, tight = 0;
	s[0] = ts_wave(6, 0.3);
	s[1] = ts_sphere(2.0, 1.0, 0.0, -1.0);
	s[2] = ts_octant();
	s[3] = ts_random(3, 2, 7, 6, 1, 1);
	s[4] = ts_random(2, 3, 6, 7, 0, 1);
	s[5] = ts_random(3, 3, 8, 8, 1, 3);
	s[6] = oblique_plane();
	for (k = 0; k < 7; k++) {
		REAL lip[3], worst = 0.0;
		trim_sample_lipschitz(s[k], lip);
		CHECK(lip[0] > 0.0 && lip[1] > 0.0);
		CHECK(lip[2] >= 0.0 && lip[2] <= lip[0] * lip[1]);
		for (i = 0; i < 4000; i++) {
			REAL r = i % 2 ? 1e-3 : 1.0; /* near, or anywhere */
			REAL ax = ts_rand(), ay = ts_rand(), bound, d, dx, dy;
			REAL bx = ax + r * (ts_rand() - 0.5);
			REAL by = ay + r * (ts_rand() - 0.5);
			point_r3 pa, pb;
			bx = bx < 0.0 ? 0.0 : (bx > 1.0 ? 1.0 : bx);
			by = by < 0.0 ? 0.0 : (by > 1.0 ? 1.0 : by);
			trim_nurbs_point(s[k], ax, ay, &pa);
			trim_nurbs_point(s[k], bx, by, &pb);
			dx = fabs(ax - bx);
			dy = fabs(ay - by);
			bound = lip[0] * dx + lip[1] * dy;
			d = dist3(&pa, &pb);
			ok &= d <= bound * (1.0 + 1e-9) + 1e-15;
			bound = sqrt(lip[0] * lip[0] * dx * dx +
			             2.0 * lip[2] * dx * dy +
			             lip[1] * lip[1] * dy * dy);
			ok &= d <= bound * (1.0 + 1e-9) + 1e-15;
			if (bound > 0.0 && d / bound > worst)
				worst = d / bound;
		}
		/* and not uselessly loose: some pair gets within 10x */
		tight += worst > 0.1;
	}
	CHECK(ok);
	CHECK_INT(tight, 7);
	{
		/* The plane: no cross term, and along t (speed 1.5
		 * everywhere) the metric is the distance. */
		REAL lip[3];
		point_r3 pa, pb;
		trim_sample_lipschitz(s[6], lip);
		CHECK_NEAR(lip[2], 0.0, 1e-12);
		trim_nurbs_point(s[6], 0.3, 0.1, &pa);
		trim_nurbs_point(s[6], 0.3, 0.9, &pb);
		CHECK_NEAR(lip[1] * 0.8, dist3(&pa, &pb), 1e-12);
	}
	for (k = 0; k < 7; k++)
		ts_free(s[k]);
}

/* A folded plane: degree 1 x 1, the v direction broken at v = 0.5 into
 * two planes of slope +-0.4 (as nurbs-trim.tree), constant speeds. */
static nurbs_surface *
folded_plane(void)
{
	static const REAL z[3] = { 0.0, 0.2, 0.0 };
	nurbs_surface *s = ts_new(1, 1, 2, 3);
	int i, j;
	ts_clamped(s->ku, 1, 2, 0.0, 1.0);
	ts_clamped(s->kv, 1, 3, 0.0, 1.0);
	for (i = 0; i < 2; i++)
		for (j = 0; j < 3; j++) {
			point_r4 *c = &s->cp[i * 3 + j + 1];
			c->x = i;
			c->y = 0.5 * j;
			c->z = z[j];
		}
	return s;
}

/* The largest relative spread of the domain steps along each side of
 * loop pt[0..n-1] (the sides run between the corners c[0..nc-1], which
 * the loop passes in some order); 1 when a corner is missing. */
static double
side_step_spread(const point_r2 *pt, int n, const REAL *c, int nc)
{
	double worst = 0.0, lo = HUGE_VAL, hi = 0.0;
	int i, corners = 0;
	for (i = 0; i <= n; i++) {
		const point_r2 *p = &pt[i % n];
		int k, corner = 0;
		for (k = 0; k < nc; k++)
			corner |= p->x == c[2 * k] && p->y == c[2 * k + 1];
		if (corner || i == n) {
			if (hi > 0.0)
				worst = fmax(worst, (hi - lo) / hi);
			lo = HUGE_VAL, hi = 0.0;
			corners += corner && i < n;
		}
		if (i < n) {
			const point_r2 *q = &pt[(i + 1) % n];
			double d = hypot(q->x - p->x, q->y - p->y);
			lo = fmin(lo, d), hi = fmax(hi, d);
		}
	}
	return corners == nc ? worst : 1.0;
}

/* The exact metric the length probes use instead of evaluating: found
 * on planes at constant speeds, folded or not, with the metric of the
 * surface (distances along straight domain steps within a span match
 * it); not on a plane at uneven speed, a curved patch or a rational
 * one. */
static void
tess_exact_metric(void)
{
	nurbs_surface *fold = folded_plane(), *obl = oblique_plane();
	nurbs_surface *wave = ts_wave(6, 0.3);
	nurbs_surface *sph = ts_sphere(2.0, 1.0, 0.0, -1.0);
	REAL m[3];
	point_r3 pa, pb;
	CHECK(trim_sample_exact_metric(fold, m));
	CHECK_NEAR(m[0], 1.0, 1e-12);
	CHECK_NEAR(m[1], 0.0, 1e-12);
	CHECK_NEAR(m[2], 1.16, 1e-12);
	trim_nurbs_point(fold, 0.1, 0.6, &pa);
	trim_nurbs_point(fold, 0.7, 0.9, &pb);
	CHECK_NEAR(sqrt(m[0] * 0.36 + 2.0 * m[1] * 0.18 + m[2] * 0.09),
	           dist3(&pa, &pb), 1e-12);
	CHECK(!trim_sample_exact_metric(obl, m));
	CHECK(!trim_sample_exact_metric(wave, m));
	CHECK(!trim_sample_exact_metric(sph, m));
	{ /* a polyline's sides in equal domain steps, across the fold
	   * too: measured in the metric, not by surface chords */
		static const REAL xy[6] = { 0.2, 0.3, 0.8, 0.3, 0.5, 0.8 };
		Trimming_tree_t t = { FALSE, 0, NULL };
		struct trim_loops L;
		tt_poly(&t, xy, 3);
		CHECK_INT(trim_sample_tree(fold, &t, 0.1, &L), 0);
		CHECK_INT(L.nloops, 1);
		CHECK(L.npts > 12);
		CHECK_MSG(side_step_spread(L.pt + L.loop[0].first, L.loop[0].n,
		                           xy, 3) < 1e-9,
		          "%g", side_step_spread(L.pt + L.loop[0].first,
		                                 L.loop[0].n, xy, 3));
		trim_loops_clear(&L);
		tt_free_level(&t);
	}
	ts_free(fold);
	ts_free(obl);
	ts_free(wave);
	ts_free(sph);
}

/* The arc-length bound that lets the sampler skip a segment's length
 * probes must hold: a fine polyline along random segments (short and
 * long) is never longer, on smooth, rational, C1 and C0 surfaces; it is
 * tight on short segments; and it refuses segments across a knot line
 * where the surface is only C0 (there the derivative jumps). */
static void
tess_arc_bound(void)
{
	nurbs_surface *s[5];
	int k, i, j, ok = 1, finite = 0, tight = 0;
	s[0] = ts_wave(6, 0.3);
	s[1] = ts_random(3, 3, 8, 8, 1, 1);
	s[2] = ts_random(3, 2, 7, 6, 0, 2); /* C1 in u, C0 in v */
	s[3] = ts_random(1, 1, 4, 5, 1, 1); /* C0 at every knot */
	s[4] = ts_sphere(2.0, 1.0, 0.0, -1.0);
	for (k = 0; k < 5; k++) {
		for (i = 0; i < 300; i++) {
			REAL r = i % 3 == 0 ? 0.3 : (i % 3 == 1 ? 0.03 : 0.003);
			point_r2 a = { ts_rand(), ts_rand() }, b;
			point_r3 p0, p1;
			REAL len = 0.0, bound;
			b.x = fmin(1.0, fmax(0.0, a.x + r * (ts_rand() - 0.5)));
			b.y = fmin(1.0, fmax(0.0, a.y + r * (ts_rand() - 0.5)));
			bound = trim_sample_arc_bound(s[k], &a, &b);
			if (!(bound < HUGE_VAL))
				continue;
			finite++;
			trim_nurbs_point(s[k], a.x, a.y, &p0);
			for (j = 1; j <= 2000; j++) {
				REAL t = j / 2000.0;
				trim_nurbs_point(s[k], a.x + (b.x - a.x) * t,
				                 a.y + (b.y - a.y) * t, &p1);
				len += dist3(&p0, &p1);
				p0 = p1;
			}
			ok &= len <= bound * (1.0 + 1e-9) + 1e-12;
			tight += r < 0.01 && len > 0.0 && bound < 1.01 * len;
		}
	}
	CHECK(ok);
	CHECK(finite > 800);
	CHECK(tight > 100);
	/* across the degree 1 surface's interior knot lines: refused */
	for (i = s[3]->degu + 2; i <= s[3]->ncpu; i++) {
		const REAL *ku = s[3]->ku;
		REAL x = (ku[i] - ku[2]) / (ku[s[3]->ncpu + 1] - ku[2]);
		point_r2 a = { x - 0.01, 0.5 }, b = { x + 0.01, 0.5 };
		point_r2 c = { x + 0.001, 0.5 }, d = { x + 0.002, 0.5 };
		CHECK(!(trim_sample_arc_bound(s[3], &a, &b) < HUGE_VAL));
		/* and accepted within a span, up to the knot line */
		CHECK(trim_sample_arc_bound(s[3], &c, &d) < HUGE_VAL);
	}
	for (k = 0; k < 5; k++)
		ts_free(s[k]);
}

/* Trim points are mapped by their own evaluator (not the row cache of
 * the grid points): every point and normal must agree with the plain
 * evaluators, on rational surfaces and near collapsed edges too. */
static void
tess_mapping_of_trim_points(void)
{
	nurbs_surface *s[3];
	int k, i, ndirect = 0;
	s[0] = ts_sphere(1.5, 0.0, 0.0, 0.0);
	s[1] = ts_random(3, 2, 7, 6, 1, 1);
	s[2] = ts_random(4, 3, 9, 7, 0, 1);
	for (k = 0; k < 3; k++) {
		Trimming_tree_t t = { TRUE, 0, NULL };
		Trimmed_nurbs_t tn;
		Trimmed_surface_t *ts = NULL;
		Trim_par_t par;
		REAL worst = 0.0;
		tt_circle(&t, 0.4, 0.5, 0.3);
		tt_circle(&t, 0.8, 0.03, 0.02); /* by the v = 0 edge */
		tn.nurbs = s[k];
		tn.tree = t;
		Trim_set_params(_TRIM_UNIFORM, 20, 20, 0.0, 0.02, &par);
		CHECK_INT(Trim_triangulation(&tn, &par, &ts), 0);
		if (ts) {
			const point_r3 *nrm;
			Trim_new_surface(s[k], ts);
			nrm = trim_surface_ext_of(ts)->normal;
			CHECK(nrm != NULL);
			for (i = 1; nrm && i <= ts->npt; i++) {
				const point_r2 *d = &ts->domain.pt[i];
				point_r3 p, n;
				trim_nurbs_point(s[k], d->x, d->y, &p);
				trim_nurbs_normal(s[k], d->x, d->y, &n);
				worst = fmax(worst,
				             dist3(&p, &ts->surface.pt[i]));
				worst = fmax(worst, 1e-3 * dist3(&n, &nrm[i]));
				ndirect += d->y != 0.0 && d->y != 1.0;
			}
			CHECK_MSG(worst < 1e-12, "surface %d: mapping differs "
			          "by %g", k, worst);
			Trim_delete_surface(ts);
		}
		tt_free_level(&t);
		ts_free(s[k]);
	}
	CHECK(ndirect > 0);
}

/* The adaptive grid is remembered per surface and SRT: tessellating at
 * SRT a, b, then a again gives the first result exactly, b its own. */
static void
tess_grid_memo(void)
{
	char path[4096];
	Trimmed_nurbs_t *tn = NULL;
	Trimmed_surface_t *ts[3] = { NULL, NULL, NULL };
	REAL srt[3] = { 2e-3, 5e-3, 2e-3 };
	int k, same;
	snprintf(path, sizeof path, "%s", tl_srcpath("data/islands.tree"));
	CHECK_INT(Trim_read_trimmed_nurbs_file(path, &tn), 0);
	if (!tn)
		return;
	for (k = 0; k < 3; k++) {
		Trim_par_t par;
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, srt[k], srt[k], &par);
		CHECK_INT(Trim_triangulation(tn, &par, &ts[k]), 0);
	}
	if (ts[0] && ts[1] && ts[2]) {
		const Grid_par_t *a = ts[0]->grid, *c = ts[2]->grid;
		same = a->nu == c->nu && a->nv == c->nv &&
		       memcmp(a->u + 1, c->u + 1, a->nu * sizeof *a->u) == 0 &&
		       memcmp(a->v + 1, c->v + 1, a->nv * sizeof *a->v) == 0 &&
		       ts[0]->npol == ts[2]->npol &&
		       memcmp(ts[0]->domain.pol + 1, ts[2]->domain.pol + 1,
		              (size_t)ts[0]->npol * sizeof(Polvert_t)) == 0;
		CHECK(same);
		CHECK(ts[1]->grid->nu < a->nu || ts[1]->grid->nv < a->nv);
	}
	for (k = 0; k < 3; k++)
		Trim_delete_surface(ts[k]);
	Trim_free_trimmed_nurbs(tn);
}

static void
tess_bad_arguments(void)
{
	nurbs_surface *s = height(3, 4, 0.1);
	Trimmed_surface_t *ts = (Trimmed_surface_t *)1;
	Trim_par_t par;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.01, 0.01, &par);
	CHECK_INT(Trim_triangulation(NULL, &par, &ts), _TRIM_ERR_GENERIC);
	CHECK(ts == NULL);
	CHECK_INT(Trim_nurbs_triangulation(s, NULL, &ts), _TRIM_ERR_GENERIC);
	CHECK(Trim_surface_bound(NULL) < 0);
	Trim_tess_report_free(NULL);
	ts_free(s);
}

/* A tree a program built is held to the reader's rules: a bad knot,
 * point or weight, or an open loop, is named with its curve's place in
 * the tree, where it used to pass (decreasing knots) or end as a grid
 * failure that blamed the trims' topology. */
static void
tess_bad_tree_values(void)
{
	static const REAL circle_knots_decreasing[] = {
		0, 0, 0, .25, .6, .5, .5, .75, .75, 1, 1, 1
	};
	static const struct {
		const char *what, *msg;
	} cases[] = {
		{ "decreasing knot",
		  "trimming curve 1.1: knot 6 (0.5) is less than knot 5 (0.6)" },
		{ "NaN knot", "trimming curve 1.1: knot 7 is not finite" },
		{ "NaN point", "trimming curve 1.1: control point 3 (nan" },
		{ "point outside", "control point 3 (5, " },
		{ "negative weight", "control point 2 has weight -1" },
		{ "open loop", "trimming curve 1.1 is not closed" },
		{ "polyline point outside", "trimming curve 2: point 2 (1.5, " },
		{ "knot of full multiplicity inside",
		  "knot 7 (0.5) is repeated 3 times inside" },
	};
	nurbs_surface *s = height(3, 4, 0.1);
	Trim_par_t par;
	size_t k;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.01, 0.05, &par);
	for (k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		Trimming_tree_t t = { FALSE, 0, NULL };
		Trimmed_nurbs_t tn;
		Trimmed_surface_t *ts = NULL;
		nurbs_curve *c;
		Trimming_curve_t *poly;
		tt_circle(tt_rect(&t, 0.1, 0.1, 0.9, 0.9), 0.5, 0.5, 0.2);
		tt_rect(&t, 0.92, 0.1, 0.98, 0.9);
		c = t.curves[1].sub.curves[1].nurbs;
		poly = &t.curves[2];
		switch (k) {
		case 0:
			memcpy(c->knot + 1, circle_knots_decreasing,
			       sizeof circle_knots_decreasing);
			break;
		case 1: c->knot[7] = NAN; break;
		case 2: c->cp[3].x = NAN; break;
		case 3: c->cp[3].x = 5.0; break;
		case 4: c->cp[2].z = -1.0; break;
		case 5: c->cp[9].y += 0.01; break;
		case 6: poly->vertices[2].x = 1.5; break;
		default: c->knot[5] = 0.5; break; /* 0.5 three times */
		}
		tn.nurbs = s;
		tn.tree = t;
		CHECK_INT(Trim_triangulation(&tn, &par, &ts), _TRIM_ERR_GENERIC);
		CHECK_MSG(ts == NULL, "%s: a tessellation", cases[k].what);
		CHECK_MSG(strstr(Trim_error_msg(), cases[k].msg) != NULL,
		          "%s: \"%s\" does not say \"%s\"", cases[k].what,
		          Trim_error_msg(), cases[k].msg);
		tt_free_level(&t);
	}
	ts_free(s);
}

/* Trim_tess_check holds the tree it samples to the reader's rules, as
 * the tessellation does: a NURBS trim whose knot count does not match
 * is named by its place, not read past its knots. */
static void
tess_check_validates_the_tree(void)
{
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trimmed_nurbs_t tn;
	Trim_par_t par;
	Trimmed_surface_t *ts;
	nurbs_curve *c;
	tt_circle(tt_rect(&t, 0.1, 0.1, 0.9, 0.9), 0.5, 0.5, 0.2);
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.05, 0.05, &par);
	ts = plane_mesh(&tn, &t, &par);
	CHECK_INT(Trim_tess_check(ts, &tn), 0);
	c = t.curves[1].sub.curves[1].nurbs;
	c->nk++;
	check_refused(ts, &tn, "trimming curve 1.1");
	c->nk--;
	c->knot[6] = NAN;
	check_refused(ts, &tn, "knot 6 is not finite");
	Trim_delete_surface(ts);
	tt_free_level(&t);
	ts_free(tn.nurbs);
}

/* A surface a program built is held to the reader's rules too: a knot
 * of full multiplicity inside its range (a surface of two pieces that
 * need not meet, whose gap no deviation bound sees) is refused by both
 * tessellations, naming the knot, though the evaluator still takes it. */
static void
tess_surface_of_two_pieces_refused(void)
{
	nurbs_surface *s = height(3, 8, 0.1);
	Trimmed_surface_t *ts = NULL;
	Trimmed_nurbs_t tn;
	Trim_par_t par;
	point_r3 p;
	int i;
	for (i = 5; i <= 8; i++)
		s->ku[i] = 0.5; /* 0.5 four times, degree 3 */
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.01, 0.05, &par);
	CHECK_INT(Trim_nurbs_triangulation(s, &par, &ts), _TRIM_ERR_GENERIC);
	CHECK(ts == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "knots in u: knot 8 (0.5) is "
	                                 "repeated 4 times inside");
	tn.nurbs = s;
	tn.tree.holes = TRUE;
	tn.tree.ncurves = 0;
	tn.tree.curves = NULL;
	CHECK_INT(Trim_triangulation(&tn, &par, &ts), _TRIM_ERR_GENERIC);
	CHECK(ts == NULL);
	Trim_nurbs_eval(s, 0.25, 0.5, &p, NULL, NULL);
	CHECK(isfinite(p.x) && isfinite(p.y) && isfinite(p.z));
	ts_free(s);
}

/* Tessellating t must fail with code and a message holding msg, and
 * no offending grid edges (the trims are at fault, not the grid). */
static void
expect_refused(nurbs_surface *s, Trimming_tree_t *t, Trim_par_t *par,
               int code, const char *msg)
{
	Trim_tess_report rep;
	CHECK_INT(tess_rc(s, t, par, &rep), code);
	CHECK_CONTAINS(Trim_error_msg(), msg);
	CHECK_INT(rep.nbad, 0);
	Trim_tess_report_free(&rep);
}

/* Loops of one level lie side by side: one inside a sibling would be
 * triangulated on top of it, so it is refused by name (either order,
 * touching or not); a loop in the mouth of a C-shaped sibling is
 * inside its box, not inside it, and tessellates.  So does a loop in a
 * hole of a sibling (misfiled, but overlapping nothing), while one in
 * an island of that hole overlaps the island and is refused. */
static void
tess_nested_siblings_refused(void)
{
	static const REAL c_shape[16] = { 0.1, 0.1, 0.6, 0.1, 0.6, 0.2,
		                          0.2, 0.2, 0.2, 0.8, 0.6, 0.8,
		                          0.6, 0.9, 0.1, 0.9 };
	static const REAL boxes[3][2][4] = {
		{ { 0.1, 0.1, 0.9, 0.9 }, { 0.3, 0.3, 0.6, 0.6 } },
		{ { 0.3, 0.3, 0.6, 0.6 }, { 0.1, 0.1, 0.9, 0.9 } },
		{ { 0.1, 0.1, 0.9, 0.9 }, { 0.1, 0.1, 0.4, 0.4 } },
	};
	static const char *const said[3] = { "curve 2 lies inside curve 1",
		                             "curve 1 lies inside curve 2",
		                             "curve 2 lies inside curve 1" };
	nurbs_surface *s = height(3, 6, 0.1);
	Trim_tess_report rep;
	Trim_par_t par;
	int k, holes;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.01, 0.05, &par);
	for (holes = 0; holes < 2; holes++)
		for (k = 0; k < 3; k++) {
			Trimming_tree_t t = { holes, 0, NULL };
			const REAL(*b)[4] = boxes[k];
			tt_rect(&t, b[0][0], b[0][1], b[0][2], b[0][3]);
			tt_rect(&t, b[1][0], b[1][1], b[1][2], b[1][3]);
			expect_refused(s, &t, &par, _TRIM_ERR_GRID, said[k]);
			tt_free_level(&t);
		}
	{
		Trimming_tree_t t = { FALSE, 0, NULL };
		tt_poly(&t, c_shape, 8);
		tt_rect(&t, 0.3, 0.3, 0.55, 0.7);
		CHECK_INT(tess_rc(s, &t, &par, &rep), 0);
		Trim_tess_report_free(&rep);
		tt_free_level(&t);
	}
	for (k = 0; k < 2; k++) {
		Trimming_tree_t t = { FALSE, 0, NULL }, *hole;
		hole = tt_rect(tt_rect(&t, 0.05, 0.05, 0.95, 0.95), 0.2, 0.2,
		               0.8, 0.8);
		if (k)
			tt_rect(hole, 0.3, 0.3, 0.7, 0.7); /* an island */
		tt_rect(&t, 0.4, 0.4, 0.6, 0.6);
		if (k) {
			expect_refused(s, &t, &par, _TRIM_ERR_GRID,
			               "curve 4 lies inside curve 1");
		} else {
			CHECK_INT(tess_rc(s, &t, &par, &rep), 0);
			Trim_tess_report_free(&rep);
		}
		tt_free_level(&t);
	}
	ts_free(s);
}

/* A hole filed under an active loop it lies outside of fails the area
 * check, which then names it. */
static void
tess_stray_child_named(void)
{
	nurbs_surface *s = height(3, 6, 0.1);
	Trimming_tree_t t = { FALSE, 0, NULL };
	Trim_par_t par;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.01, 0.05, &par);
	tt_rect(tt_rect(&t, 0.1, 0.1, 0.4, 0.4), 0.6, 0.6, 0.7, 0.7);
	expect_refused(s, &t, &par, _TRIM_ERR_GRID,
	               "trimming curve 2 lies outside curve 1, the one it "
	               "is filed under");
	tt_free_level(&t);
	ts_free(s);
}

/* A heavy weight asks an adaptive grid of some 10^4 lines a direction
 * at the guide's default SRT: refused at once by the cell budget,
 * naming the grid it would take, not tried in gigabytes. */
static void
tess_grid_cell_budget(void)
{
	nurbs_surface *s = ts_new(2, 2, 3, 3);
	Trimmed_surface_t *ts = NULL;
	Trim_par_t par;
	int i, j;
	ts_clamped(s->ku, 2, 3, 0.0, 1.0);
	ts_clamped(s->kv, 2, 3, 0.0, 1.0);
	for (i = 1; i <= 3; i++)
		for (j = 1; j <= 3; j++) {
			TS_CP(s, i, j).x = 0.5 * (i - 1);
			TS_CP(s, i, j).y = 0.5 * (j - 1);
		}
	TS_CP(s, 2, 2).w = 1000.0;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.00375, 0.05, &par);
	CHECK_INT(Trim_nurbs_triangulation(s, &par, &ts), _TRIM_ERR_SRT);
	CHECK(ts == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "cells (at most 16777216)");
	/* A coarser SRT fits, and its mesh is within the budget. */
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, 0.2, 0.05, &par);
	CHECK_INT(Trim_nurbs_triangulation(s, &par, &ts), 0);
	CHECK(ts && ts->npol > 0 && ts->npol <= 2 * TRIM_MAX_GRID_CELLS);
	Trim_delete_surface(ts);
	ts_free(s);
}

int
main(void)
{
	TL_RUN(tess_untrimmed_counts);
	TL_RUN(tess_checker_finds_bad_triangles);
	TL_RUN(tess_formats_example);
	TL_RUN(tess_through_grid_vertices);
	TL_RUN(tess_along_knot_lines);
	TL_RUN(tess_tangent_to_iso_lines);
	TL_RUN(tess_touching_the_border);
	TL_RUN(tess_tiny_holes);
	TL_RUN(tess_many_holes);
	TL_RUN(tess_touching_loops);
	TL_RUN(tess_thin_slivers);
	TL_RUN(tess_nested_islands);
	TL_RUN(tess_collapsed_edges);
	TL_RUN(tess_loops_meeting_a_rounding_away);
	TL_RUN(tess_trim_on_a_cell_diagonal);
	TL_RUN(tess_loops_closer_than_chord_error);
	TL_RUN(tess_degree_5_and_1);
	TL_RUN(tess_example_files);
	TL_RUN(tess_crt_and_srt_errors);
	TL_RUN(tess_grid_refinement_and_error);
	TL_RUN(tess_refinement_shares_lines);
	TL_RUN(tess_refinement_beyond_a_full_grid);
	TL_RUN(tess_refinement_planned);
	TL_RUN(tess_refinement_planned_between_chunks);
	TL_RUN(tess_linear_growth);
	TL_RUN(tess_lipschitz_bound);
	TL_RUN(tess_exact_metric);
	TL_RUN(tess_arc_bound);
	TL_RUN(tess_mapping_of_trim_points);
	TL_RUN(tess_grid_memo);
	TL_RUN(tess_bad_arguments);
	TL_RUN(tess_bad_tree_values);
	TL_RUN(tess_surface_of_two_pieces_refused);
	TL_RUN(tess_check_validates_the_tree);
	TL_RUN(tess_nested_siblings_refused);
	TL_RUN(tess_grid_cell_budget);
	TL_RUN(tess_stray_child_named);
	return tl_done();
}
