/* bench-tess.c - libtrim's trimmed tessellation against GLU's NURBS
 * tessellator, at matched achieved deviation (`make bench`).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * GLU runs headless in callback mode (GLU_NURBS_TESSELLATOR, no GL
 * context): the sampling matrices are loaded by hand and the vertices
 * come back through callbacks.  A second, bilinear "texture" surface
 * makes GLU report each vertex's (u, v), so both meshes are measured the
 * same way (deviation.h): the interior deviation |S(bary(uv)) -
 * bary(S(corners))|, the boundary deviation (the exact trims mapped onto
 * the surface against the mesh's boundary edges; GLU's soup is welded
 * first) and the closest-point distance to the surface.  The search is
 * symmetric (bench-common.h): for each target accuracy (1e-2, 1e-3,
 * 1e-4 of the diagonal) both tools' parameters are searched, libtrim's
 * SRT and CRT (bench-common.h) and GLU's tolerance, each from 16 times
 * the target (CRT: 16 times the guide's default) down, for the cheapest
 * run whose deviation meets the target; a tool that cannot get there
 * prints n/a.  Both
 * produce the same output in fresh memory each run: libtrim a new mesh
 * with points and normals, GLU (normal callback on) a soup holding each
 * vertex's position and normal.  The first table matches on
 * max(interior, boundary), the second on max(closest, boundary), the
 * geometric error (a tool may follow the geometry but not the
 * parametrization).  Times are the best of several runs in this
 * process, libtrim including the mapping onto the surface.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/glu.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#include "bench-common.h"

/* ------------------------------------------------------------------
 * GLU's output: a triangle soup (from its strips and fans) of what a
 * program keeps of a tessellation, as libtrim's mesh holds it: each
 * vertex's position and normal, and its (u, v) for the measures.
 * ---------------------------------------------------------------- */

struct soup_vertex {
	REAL uv[2];
	GLfloat xyz[3], nrm[3];
};

struct soup {
	struct soup_vertex *v;
	int n, cap; /* vertices, three per triangle */
	/* the current primitive and vertex */
	GLenum type;
	struct soup_vertex prim[2], cur;
	int nprim;
};

static struct soup soup;

/* Each run's soup starts in fresh memory, as each libtrim run returns a
 * new mesh: neither tool reuses the last run's output buffers. */
static void
soup_reset(void)
{
	free(soup.v);
	soup.v = NULL;
	soup.n = soup.cap = 0;
}

static void
soup_push(const struct soup_vertex *p)
{
	if (soup.n == soup.cap) {
		soup.cap = soup.cap ? 2 * soup.cap : 1 << 12;
		soup.v = realloc(soup.v, (size_t)soup.cap * sizeof *soup.v);
		if (!soup.v) {
			fprintf(stderr, "bench-tess: out of memory\n");
			exit(1);
		}
	}
	soup.v[soup.n++] = *p;
}

static void
tri3(const struct soup_vertex *a, const struct soup_vertex *b,
     const struct soup_vertex *c)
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
	soup.cur.uv[0] = t[0];
	soup.cur.uv[1] = t[1];
}

static void GLAPIENTRY
cb_normal(GLfloat *n)
{
	memcpy(soup.cur.nrm, n, sizeof soup.cur.nrm);
}

/* The vertex callback follows the texture and normal ones of the same
 * vertex. */
static void GLAPIENTRY
cb_vertex(GLfloat *v)
{
	const struct soup_vertex *p = &soup.cur;
	memcpy(soup.cur.xyz, v, sizeof soup.cur.xyz);
	if (soup.nprim < 2) {
		soup.prim[soup.nprim++] = *p;
		return;
	}
	switch (soup.type) {
	case GL_TRIANGLES:
		tri3(&soup.prim[0], &soup.prim[1], p);
		soup.nprim = 0;
		return;
	case GL_TRIANGLE_FAN:
		tri3(&soup.prim[0], &soup.prim[1], p);
		soup.prim[1] = *p;
		return;
	case GL_TRIANGLE_STRIP:
	case GL_QUAD_STRIP:
		tri3(&soup.prim[0], &soup.prim[1], p);
		soup.prim[0] = soup.prim[1];
		soup.prim[1] = *p;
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
	gluNurbsCallback(nb, GLU_NURBS_NORMAL, (void (*)(void))cb_normal);
	gluNurbsCallback(nb, GLU_NURBS_TEXTURE_COORD,
	                 (void (*)(void))cb_texcoord);
	gluNurbsCallback(nb, GLU_NURBS_END, (void (*)(void))cb_end);
	return nb;
}

static void
glu_run(GLUnurbs *nb, struct glu_input *in, const Trimming_tree_t *tree)
{
	soup_reset();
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
 * GLU's side of the match.
 * ---------------------------------------------------------------- */

/* GLU's soup as a welded mesh (seams differ by ~7e-7 in uv). */
static void
soup_mesh(struct bench_mesh *m)
{
	int i;
	bench_mesh_clear(m);
	for (i = 0; i < soup.n; i++)
		bench_mesh_add_vertex(m, soup.v[i].uv[0], soup.v[i].uv[1]);
	for (i = 0; i + 2 < soup.n; i += 3)
		bench_mesh_add_tri(m, i, i + 1, i + 2);
	bench_mesh_weld(m, 2e-6);
}

struct glu_ctx {
	struct glu_input in;
	const Trimming_tree_t *tree;
};

/* One GLU run at tolerance tol (the renderer's set-up not timed). */
static double
glu_once(void *ctx, REAL tol, struct bench_mesh *m, int *ntri)
{
	struct glu_ctx *c = ctx;
	GLUnurbs *nb = glu_new(tol);
	double t0 = bench_now_ms(), t1;
	glu_run(nb, &c->in, c->tree);
	t1 = bench_now_ms() - t0;
	gluDeleteNurbsRenderer(nb);
	if (m) {
		*ntri = soup.n / 3;
		soup_mesh(m);
	}
	return t1;
}

static void
bench_file(const char *name, REAL rel, enum bench_match how,
           struct bench_mesh *m, struct bench_tally *tally)
{
	Trimmed_nurbs_t *tn = NULL;
	struct bench_run lib, glu;
	struct glu_ctx c;
	REAL target, diag;
	if (bench_read(name, &tn)) {
		tally->cases++; /* a case with no run */
		return;
	}
	diag = bench_diagonal(tn->nurbs);
	target = rel * diag;
	bench_trim_match(tn, target, how, m, &lib);
	/* GLU's ladder: tolerance 16 target, then halved, while under 4M
	 * triangles. */
	glu_input_make(tn->nurbs, &c.in);
	c.tree = &tn->tree;
	bench_ladder(glu_once, &c, tn, 16.0 * target, 14, target, how,
	             4000000, 1e5, BENCH_RUNS, m, &glu);
	bench_trim_pair(tn, &lib, glu_once, &c, &glu);
	glu_input_free(&c.in);
	bench_print_row(name, rel, diag, "libtrim", "crt", &lib, NULL);
	bench_print_row(NULL, rel, diag, "glu", "tol", &glu, &lib);
	bench_tally_add(tally, name, rel, &lib, &glu);
	fflush(stdout);
	Trim_free_trimmed_nurbs(tn);
}

/* The 50k-triangle case the editor needs under 10 ms. */
static void
bench_50k(const char *name)
{
	Trimmed_nurbs_t *tn = NULL;
	Trim_par_t par;
	struct bench_run r;
	int n = 100;
	if (bench_read(name, &tn))
		return;
	for (;;) {
		Trim_set_params(_TRIM_UNIFORM, n, n, 0.0,
		                bench_diagonal(tn->nurbs) / 300, &par);
		if (bench_trim_time(tn, &par, BENCH_RUNS, &r) ||
		    r.ntri >= 50000 || n >= 290)
			break;
		n += 10;
	}
	printf("50k: %s uniform %dx%d: %d triangles in %.3f ms "
	       "(tessellation + mapping, best of %d; first run %.3f ms)\n",
	       name, n, n, r.ntri, r.ms, BENCH_RUNS, r.cold);
	Trim_free_trimmed_nurbs(tn);
}

int
main(void)
{
	static const char *files[] = { "baseline.tree", "wave-holes.tree",
		                       "islands.tree", "nurbs-trim.tree" };
	static const REAL rels[] = { 1e-2, 1e-3, 1e-4 };
	struct bench_mesh m;
	/* the goal: at least as fast as GLU */
	struct bench_tally tally = { .goal = 1.0 };
	size_t f, k;
	int h;
	bench_mesh_init(&m);
	for (h = BENCH_MATCH_UV; h <= BENCH_MATCH_GEOM; h++) {
		bench_print_header("GLU NURBS tessellator "
		                   "(GLU_OBJECT_PARAMETRIC_ERROR)",
		                   (enum bench_match)h);
		for (f = 0; f < sizeof files / sizeof files[0]; f++)
			for (k = 0; k < sizeof rels / sizeof rels[0]; k++)
				bench_file(files[f], rels[k],
				           (enum bench_match)h, &m, &tally);
		bench_tally_print(&tally, "GLU");
	}
	bench_print_legend("GLU", "tolerance = target x 16, 8, 4, ...");
	bench_50k("baseline.tree");
	bench_mesh_free(&m);
	soup_reset();
	return 0;
}
