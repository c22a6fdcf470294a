/* bench-tess.c - libtrim's trimmed tessellation against GLU's NURBS
 * tessellator, at matched achieved deviation (`make bench`).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * GLU runs headless in callback mode (GLU_NURBS_TESSELLATOR, no GL
 * context): the sampling matrices are loaded by hand and the vertices
 * come back through callbacks.  A second, bilinear "texture" surface
 * makes GLU report each vertex's (u, v), so both meshes are measured the
 * same way: the largest |S(bary(uv)) - bary(S(corners))| over edge
 * midpoints and centroids, S evaluated by libtrim in double precision.
 * This "interpolate uv and evaluate" deviation is an upper bound of the
 * geometric one and is what libtrim certifies.  For each case libtrim
 * runs at an SRT, and GLU's tolerance is searched for the coarsest one
 * whose achieved deviation is no larger than libtrim's; the times are
 * the best of several runs in this process, libtrim including the
 * mapping onto the surface.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <GL/glu.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#include "core/nurbs-eval.h"

#define RUNS 5

static double
now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* ------------------------------------------------------------------
 * A triangle soup in the domain (from GLU's strips and fans).
 * ---------------------------------------------------------------- */

struct soup {
	REAL (*uv)[2];
	int n, cap; /* vertices, three per triangle */
	/* the current primitive */
	GLenum type;
	REAL prim[2][2];
	int nprim;
	REAL cur_uv[2];
};

static struct soup soup;

static void
soup_push(const REAL *p)
{
	if (soup.n == soup.cap) {
		soup.cap = soup.cap ? 2 * soup.cap : 1 << 16;
		soup.uv = realloc(soup.uv, (size_t)soup.cap * sizeof *soup.uv);
		if (!soup.uv) {
			fprintf(stderr, "bench-tess: out of memory\n");
			exit(1);
		}
	}
	soup.uv[soup.n][0] = p[0];
	soup.uv[soup.n][1] = p[1];
	soup.n++;
}

static void
tri3(const REAL *a, const REAL *b, const REAL *c)
{
	soup_push(a);
	soup_push(b);
	soup_push(c);
}

static void GLAPIENTRY
cb_begin(GLenum type)
{
	soup.type = type;
	soup.nprim = 0;
}

static void GLAPIENTRY
cb_texcoord(GLfloat *t)
{
	soup.cur_uv[0] = t[0];
	soup.cur_uv[1] = t[1];
}

/* The vertex callback follows the texture one for the same vertex. */
static void GLAPIENTRY
cb_vertex(GLfloat *v)
{
	REAL *p = soup.cur_uv;
	(void)v;
	switch (soup.type) {
	case GL_TRIANGLES:
		if (soup.nprim < 2) {
			memcpy(soup.prim[soup.nprim++], p, sizeof soup.prim[0]);
			return;
		}
		tri3(soup.prim[0], soup.prim[1], p);
		soup.nprim = 0;
		return;
	case GL_TRIANGLE_FAN:
		if (soup.nprim < 2) {
			memcpy(soup.prim[soup.nprim++], p, sizeof soup.prim[0]);
			return;
		}
		tri3(soup.prim[0], soup.prim[1], p);
		memcpy(soup.prim[1], p, sizeof soup.prim[1]);
		return;
	case GL_TRIANGLE_STRIP:
	case GL_QUAD_STRIP:
		if (soup.nprim < 2) {
			memcpy(soup.prim[soup.nprim++], p, sizeof soup.prim[0]);
			return;
		}
		tri3(soup.prim[0], soup.prim[1], p);
		memcpy(soup.prim[0], soup.prim[1], sizeof soup.prim[0]);
		memcpy(soup.prim[1], p, sizeof soup.prim[1]);
		return;
	default:
		return; /* lines and points carry no area */
	}
}

static void GLAPIENTRY
cb_end(void)
{
	soup.nprim = 0;
}

/* ------------------------------------------------------------------
 * Feeding a Trimmed_nurbs_t to GLU.
 * ---------------------------------------------------------------- */

struct glu_input {
	int nku, nkv, su, sv; /* knot counts, orders */
	int ncpv;
	GLfloat *ku, *kv, *cp;
	GLfloat tex_k[4], tex_cp[16];
};

static void
glu_input_make(const nurbs_surface *s, struct glu_input *in)
{
	REAL k0u = s->ku[s->degu + 1], k1u = s->ku[s->ncpu + 1];
	REAL k0v = s->kv[s->degv + 1], k1v = s->kv[s->ncpv + 1];
	int i;
	in->nku = s->nku;
	in->ncpv = s->ncpv;
	in->nkv = s->nkv;
	in->su = s->degu + 1;
	in->sv = s->degv + 1;
	in->ku = malloc((size_t)s->nku * sizeof *in->ku);
	in->kv = malloc((size_t)s->nkv * sizeof *in->kv);
	in->cp = malloc((size_t)s->ncpu * s->ncpv * 4 * sizeof *in->cp);
	/* Knots mapped onto the unit square, libtrim's domain. */
	for (i = 0; i < s->nku; i++)
		in->ku[i] = (GLfloat)((s->ku[i + 1] - k0u) / (k1u - k0u));
	for (i = 0; i < s->nkv; i++)
		in->kv[i] = (GLfloat)((s->kv[i + 1] - k0v) / (k1v - k0v));
	for (i = 0; i < s->ncpu * s->ncpv; i++) {
		const point_r4 *p = &s->cp[i + 1];
		in->cp[4 * i] = (GLfloat)(p->x * p->w);
		in->cp[4 * i + 1] = (GLfloat)(p->y * p->w);
		in->cp[4 * i + 2] = (GLfloat)(p->z * p->w);
		in->cp[4 * i + 3] = (GLfloat)p->w;
	}
	/* The bilinear texture surface (u, v) -> (u, v). */
	in->tex_k[0] = in->tex_k[1] = 0.0f;
	in->tex_k[2] = in->tex_k[3] = 1.0f;
	for (i = 0; i < 4; i++) {
		in->tex_cp[2 * i] = (GLfloat)(i / 2);
		in->tex_cp[2 * i + 1] = (GLfloat)(i % 2);
	}
}

static void
glu_input_free(struct glu_input *in)
{
	free(in->ku);
	free(in->kv);
	free(in->cp);
}

/* A loop as GLU wants it: a NURBS trim (rational, 3 floats a point), or
 * a polyline as a degree-1 NURBS so that GLU may refine it (gluPwlCurve
 * is never refined).  GLU wants active regions counter-clockwise and
 * holes clockwise. */
static void
glu_loop(GLUnurbs *nb, const Trimming_curve_t *c, int reverse)
{
	int n, i, k;
	GLfloat *pts, *knots;
	if (c->nurbs) {
		const nurbs_curve *nc = c->nurbs;
		REAL k0 = nc->knot[nc->deg + 1], k1 = nc->knot[nc->ncp + 1];
		n = nc->ncp;
		pts = malloc((size_t)n * 3 * sizeof *pts);
		knots = malloc((size_t)nc->nk * sizeof *knots);
		for (i = 0; i < n; i++) {
			const point_r3 *p = &nc->cp[reverse ? n - i : i + 1];
			pts[3 * i] = (GLfloat)(p->x * p->z);
			pts[3 * i + 1] = (GLfloat)(p->y * p->z);
			pts[3 * i + 2] = (GLfloat)p->z;
		}
		for (i = 0; i < nc->nk; i++) {
			REAL kv = reverse ? k1 - (nc->knot[nc->nk - i] - k0)
			                  : nc->knot[i + 1];
			knots[i] = (GLfloat)((kv - k0) / (k1 - k0));
		}
		gluNurbsCurve(nb, nc->nk, knots, 3, pts, nc->deg + 1,
		              GLU_MAP1_TRIM_3);
	} else {
		n = c->num_vertices;
		while (n > 1 && c->vertices[n].x == c->vertices[1].x &&
		       c->vertices[n].y == c->vertices[1].y)
			n--;
		pts = malloc((size_t)(n + 1) * 2 * sizeof *pts);
		knots = malloc((size_t)(n + 3) * sizeof *knots);
		for (i = 0; i <= n; i++) {
			k = reverse ? n - (i % n) : i % n;
			if (reverse && k == n)
				k = 0;
			pts[2 * i] = (GLfloat)c->vertices[k + 1].x;
			pts[2 * i + 1] = (GLfloat)c->vertices[k + 1].y;
		}
		knots[0] = 0.0f;
		for (i = 0; i <= n; i++)
			knots[i + 1] = (GLfloat)i / (GLfloat)n;
		knots[n + 2] = 1.0f;
		gluNurbsCurve(nb, n + 3, knots, 2, pts, 2, GLU_MAP1_TRIM_2);
	}
	free(pts);
	free(knots);
}

/* Signed area of a loop's points (control polygon for NURBS trims, which
 * has the orientation of the curve for the convex loops used here). */
static REAL
loop_area(const Trimming_curve_t *c)
{
	REAL a = 0.0;
	int i, n = c->num_vertices;
	for (i = 1; i <= n; i++) {
		const point_r2 *p = &c->vertices[i];
		const point_r2 *q = &c->vertices[i < n ? i + 1 : 1];
		a += p->x * q->y - q->x * p->y;
	}
	return a / 2.0;
}

static void
glu_level(GLUnurbs *nb, const Trimming_tree_t *t)
{
	int i;
	for (i = 1; i <= t->ncurves; i++) {
		const Trimming_curve_t *c = &t->curves[i];
		int ccw = loop_area(c) > 0.0;
		gluBeginTrim(nb);
		glu_loop(nb, c, t->holes ? ccw : !ccw);
		gluEndTrim(nb);
		glu_level(nb, &c->sub);
	}
}

static void
glu_square(GLUnurbs *nb)
{
	static GLfloat pts[10] = { 0, 0, 1, 0, 1, 1, 0, 1, 0, 0 };
	static GLfloat knots[7] = { 0, 0, .25f, .5f, .75f, 1, 1 };
	gluBeginTrim(nb);
	gluNurbsCurve(nb, 7, knots, 2, pts, 2, GLU_MAP1_TRIM_2);
	gluEndTrim(nb);
}

static GLUnurbs *
glu_new(REAL tol)
{
	static const GLfloat id[16] = { 1, 0, 0, 0, 0, 1, 0, 0,
		                        0, 0, 1, 0, 0, 0, 0, 1 };
	static const GLint vp[4] = { 0, 0, 1, 1 };
	GLUnurbs *nb = gluNewNurbsRenderer();
	gluNurbsProperty(nb, GLU_NURBS_MODE, GLU_NURBS_TESSELLATOR);
	gluNurbsProperty(nb, GLU_AUTO_LOAD_MATRIX, GL_FALSE);
	gluLoadSamplingMatrices(nb, id, id, vp);
	gluNurbsProperty(nb, GLU_SAMPLING_METHOD, GLU_OBJECT_PARAMETRIC_ERROR);
	gluNurbsProperty(nb, GLU_PARAMETRIC_TOLERANCE, (GLfloat)tol);
	gluNurbsProperty(nb, GLU_SAMPLING_TOLERANCE, (GLfloat)tol);
	gluNurbsProperty(nb, GLU_DISPLAY_MODE, GLU_FILL);
	gluNurbsCallback(nb, GLU_NURBS_BEGIN, (void (*)(void))cb_begin);
	gluNurbsCallback(nb, GLU_NURBS_VERTEX, (void (*)(void))cb_vertex);
	gluNurbsCallback(nb, GLU_NURBS_TEXTURE_COORD,
	                 (void (*)(void))cb_texcoord);
	gluNurbsCallback(nb, GLU_NURBS_END, (void (*)(void))cb_end);
	return nb;
}

static void
glu_run(GLUnurbs *nb, struct glu_input *in, const Trimming_tree_t *tree)
{
	soup.n = 0;
	gluBeginSurface(nb);
	gluNurbsSurface(nb, 4, in->tex_k, 4, in->tex_k, 4, 2, in->tex_cp, 2,
	                2, GL_MAP2_TEXTURE_COORD_2);
	gluNurbsSurface(nb, in->nku, in->ku, in->nkv, in->kv, in->ncpv * 4, 4,
	                in->cp, in->su, in->sv, GL_MAP2_VERTEX_4);
	if (tree) {
		if (tree->holes)
			glu_square(nb);
		glu_level(nb, tree);
	}
	gluEndSurface(nb);
}

/* ------------------------------------------------------------------
 * Measuring.
 * ---------------------------------------------------------------- */

static REAL
tri_deviation(const nurbs_surface *s, const REAL *a, const REAL *b,
              const REAL *c)
{
	static const REAL w[4][3] = { { .5, .5, 0 }, { 0, .5, .5 },
		                      { .5, 0, .5 }, { 1. / 3, 1. / 3, 1. / 3 } };
	const REAL *uv[3] = { a, b, c };
	point_r3 S[3];
	REAL worst = 0.0;
	int j, k;
	for (j = 0; j < 3; j++)
		trim_nurbs_point(s, uv[j][0], uv[j][1], &S[j]);
	for (k = 0; k < 4; k++) {
		REAL u = 0, v = 0, x = 0, y = 0, z = 0, d;
		point_r3 p;
		for (j = 0; j < 3; j++) {
			u += w[k][j] * uv[j][0];
			v += w[k][j] * uv[j][1];
			x += w[k][j] * S[j].x;
			y += w[k][j] * S[j].y;
			z += w[k][j] * S[j].z;
		}
		trim_nurbs_point(s, u, v, &p);
		d = sqrt((p.x - x) * (p.x - x) + (p.y - y) * (p.y - y) +
		         (p.z - z) * (p.z - z));
		worst = d > worst ? d : worst;
	}
	return worst;
}

static REAL
soup_deviation(const nurbs_surface *s)
{
	REAL worst = 0.0;
	int t;
	for (t = 0; t + 2 < soup.n; t += 3) {
		REAL d = tri_deviation(s, soup.uv[t], soup.uv[t + 1],
		                       soup.uv[t + 2]);
		worst = d > worst ? d : worst;
	}
	return worst;
}

static REAL
trim_deviation(const nurbs_surface *s, const Trimmed_surface_t *ts)
{
	REAL worst = 0.0, a[2], b[2], c[2];
	int t;
	for (t = 1; t <= ts->npol; t++) {
		const point_r2 *p = ts->domain.pt;
		const int *v = ts->domain.pol[t];
		REAL d;
		a[0] = p[v[0]].x, a[1] = p[v[0]].y;
		b[0] = p[v[1]].x, b[1] = p[v[1]].y;
		c[0] = p[v[2]].x, c[1] = p[v[2]].y;
		d = tri_deviation(s, a, b, c);
		worst = d > worst ? d : worst;
	}
	return worst;
}

struct result {
	int ntri;
	double ms;   /* best of RUNS */
	double cold; /* the first run (libtrim: bounds table not cached) */
	REAL dev;
};

/* libtrim: tessellation and mapping. */
static int
run_trim(Trimmed_nurbs_t *tn, nurbs_surface *s, Trim_par_t *par,
         struct result *r)
{
	int k;
	r->ms = 1e30;
	for (k = 0; k < RUNS; k++) {
		Trimmed_surface_t *ts = NULL;
		double t0 = now_ms(), t1;
		int rc = tn ? Trim_triangulation(tn, par, &ts)
		            : Trim_nurbs_triangulation(s, par, &ts);
		if (rc) {
			fprintf(stderr, "bench-tess: %s\n", Trim_error_msg());
			return -1;
		}
		Trim_new_surface(s, ts);
		t1 = now_ms() - t0;
		r->ms = t1 < r->ms ? t1 : r->ms;
		if (k == 0) {
			r->cold = t1;
			r->ntri = ts->npol;
			r->dev = trim_deviation(s, ts);
		}
		Trim_delete_surface(ts);
	}
	return 0;
}

static void
run_glu(struct glu_input *in, const Trimming_tree_t *tree,
        const nurbs_surface *s, REAL tol, struct result *r)
{
	int k;
	r->ms = 1e30;
	for (k = 0; k < RUNS; k++) {
		GLUnurbs *nb = glu_new(tol);
		double t0 = now_ms(), t1;
		glu_run(nb, in, tree);
		t1 = now_ms() - t0;
		gluDeleteNurbsRenderer(nb);
		r->ms = t1 < r->ms ? t1 : r->ms;
	}
	r->ntri = soup.n / 3;
	r->dev = soup_deviation(s);
}

/* The coarsest GLU tolerance (factor 2 steps) whose achieved deviation
 * is no larger than target. */
static void
match_glu(struct glu_input *in, const Trimming_tree_t *tree,
          const nurbs_surface *s, REAL target, struct result *best,
          REAL *tol_used)
{
	REAL tol = target * 16.0;
	int k;
	best->ntri = -1;
	for (k = 0; k < 14; k++, tol /= 2.0) {
		struct result r;
		run_glu(in, tree, s, tol, &r);
		*tol_used = tol;
		*best = r;
		if (r.dev <= target || r.ntri > 4000000)
			return;
	}
}

static REAL
diagonal(nurbs_surface *s)
{
	Bbox_t b;
	Trim_nurbs_bbox(s, &b);
	return sqrt((b.xmax - b.xmin) * (b.xmax - b.xmin) +
	            (b.ymax - b.ymin) * (b.ymax - b.ymin) +
	            (b.zmax - b.zmin) * (b.zmax - b.zmin));
}

static void
bench_file(const char *name, REAL rel)
{
	char path[4096];
	Trimmed_nurbs_t *tn = NULL;
	struct glu_input in;
	struct result lib, glu;
	Trim_par_t par;
	REAL d, tol = 0.0;
	snprintf(path, sizeof path, "%s/data/%s",
	         getenv("TRIM_SRCDIR") ? getenv("TRIM_SRCDIR") : TRIM_SRCDIR,
	         name);
	if (Trim_read_trimmed_nurbs_file(path, &tn)) {
		printf("%-18s %8g  cannot read: %s\n", name, rel,
		       Trim_error_msg());
		return;
	}
	d = diagonal(tn->nurbs);
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, rel * d, rel * d, &par);
	if (run_trim(tn, tn->nurbs, &par, &lib) == 0) {
		glu_input_make(tn->nurbs, &in);
		match_glu(&in, &tn->tree, tn->nurbs, lib.dev, &glu, &tol);
		glu_input_free(&in);
		printf("%-18s %8g | %8d %9.3f %9.3f %9.2e | %8d %9.3f %9.2e "
		       "%8.1e | %6.2f\n",
		       name, rel, lib.ntri, lib.ms, lib.cold, lib.dev,
		       glu.ntri, glu.ms, glu.dev, tol,
		       glu.ms > 0 ? lib.ms / glu.ms : 0.0);
	}
	Trim_free_trimmed_nurbs(tn);
}

/* The 50k-triangle case the editor needs under 10 ms. */
static void
bench_50k(const char *name)
{
	char path[4096];
	Trimmed_nurbs_t *tn = NULL;
	Trim_par_t par;
	struct result r;
	int n = 100;
	snprintf(path, sizeof path, "%s/data/%s",
	         getenv("TRIM_SRCDIR") ? getenv("TRIM_SRCDIR") : TRIM_SRCDIR,
	         name);
	if (Trim_read_trimmed_nurbs_file(path, &tn))
		return;
	for (;;) {
		Trim_set_params(_TRIM_UNIFORM, n, n, 0.0,
		                diagonal(tn->nurbs) / 300, &par);
		if (run_trim(tn, tn->nurbs, &par, &r) || r.ntri >= 50000 ||
		    n >= 290)
			break;
		n += 10;
	}
	printf("50k: %s uniform %dx%d: %d triangles in %.3f ms "
	       "(tessellation + mapping, best of %d; first run %.3f ms)\n",
	       name, n, n, r.ntri, r.ms, RUNS, r.cold);
	Trim_free_trimmed_nurbs(tn);
}

int
main(void)
{
	static const char *files[] = { "baseline.tree", "wave-holes.tree",
		                       "islands.tree", "nurbs-trim.tree" };
	static const REAL rels[] = { 1e-2, 1e-3, 1e-4 };
	size_t f, k;
	printf("libtrim vs GLU NURBS tessellator (GLU_OBJECT_PARAMETRIC_ERROR)"
	       " at matched deviation\n"
	       "deviation = max |S(bary(uv)) - bary(S(corners))|, SRT and "
	       "CRT relative to the bbox diagonal\n"
	       "%-18s %8s | %8s %9s %9s %9s | %8s %9s %9s %8s | %6s\n",
	       "case", "srt", "trim tri", "trim ms", "1st ms", "trim dev",
	       "glu tri", "glu ms", "glu dev", "glu tol", "ratio");
	for (f = 0; f < sizeof files / sizeof files[0]; f++)
		for (k = 0; k < sizeof rels / sizeof rels[0]; k++)
			bench_file(files[f], rels[k]);
	printf("ratio = libtrim time / GLU time (lower is better for "
	       "libtrim); ms = best of %d runs, 1st ms = the first run of\n"
	       "the case (the bounds table of a surface is cached by its "
	       "contents, so later runs and SRTs reuse it)\n", RUNS);
	bench_50k("baseline.tree");
	free(soup.uv);
	return 0;
}
