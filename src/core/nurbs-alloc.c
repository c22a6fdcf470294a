/* nurbs-alloc.c - constructors and destructors of surfaces, curves and
 * trimming trees.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Arrays are 1-based (trim-types.h), so an array of n items holds n + 1
 * elements.  Destructors walk trees recursively: the readers cap the
 * depth at TRIM_MAX_TREE_DEPTH, so the recursion is bounded.
 */
#include "config.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/error.h"
#include "core/nurbs-alloc.h"

/* Injected allocation failure for tests: the countdown reaches zero at
 * the failing call.  Thread-local so parallel tests cannot interfere. */
static _Thread_local long fail_countdown;
static _Thread_local long alloc_count;

long
trim_mem_fail_at(long n)
{
	long done = alloc_count;
	fail_countdown = n > 0 ? n : 0;
	alloc_count = 0;
	return done;
}

static int
injected_failure(void)
{
	alloc_count++;
	if (fail_countdown > 0 && --fail_countdown == 0)
		return 1;
	return 0;
}

void *
trim_mem_alloc(size_t n, size_t size)
{
	if (size && n > SIZE_MAX / size)
		return NULL;
	if (injected_failure())
		return NULL;
	return malloc(n * size != 0 ? n * size : 1);
}

void *
trim_mem_calloc(size_t n, size_t size)
{
	if (injected_failure())
		return NULL;
	return calloc(n ? n : 1, size ? size : 1);
}

void *
trim_mem_realloc(void *p, size_t n, size_t size)
{
	if (size && n > SIZE_MAX / size)
		return NULL;
	if (injected_failure())
		return NULL;
	return realloc(p, n * size != 0 ? n * size : 1);
}

static int
no_memory(const char *what)
{
	return trim_error_set(_TRIM_ERR_GENERIC, "out of memory for %s", what);
}

/* Check a degree and a control point count; 0 or the error set. */
static int
check_counts(const char *dir, int deg, int ncp)
{
	if (deg < 1 || deg > TRIM_MAX_DEGREE)
		return trim_error_set(_TRIM_ERR_GENERIC, "degree%s %d is "
		                      "outside [1, %d]", dir, deg,
		                      TRIM_MAX_DEGREE);
	if (ncp <= deg || ncp > TRIM_MAX_CP)
		return trim_error_set(_TRIM_ERR_GENERIC, "degree %d%s needs "
		                      "from %d to %d control points, not %d",
		                      deg, dir, deg + 1, TRIM_MAX_CP, ncp);
	return 0;
}

nurbs_surface *
trim_nurbs_new(int degu, int degv, int ncpu, int ncpv)
{
	nurbs_surface *s;

	if (check_counts(" in u", degu, ncpu) || check_counts(" in v", degv,
	                                                       ncpv))
		return NULL;
	if ((long long)ncpu * ncpv > TRIM_MAX_CP) {
		trim_error_set(_TRIM_ERR_GENERIC, "%d x %d control points are "
		               "more than the limit %d", ncpu, ncpv,
		               TRIM_MAX_CP);
		return NULL;
	}
	s = trim_mem_calloc(1, sizeof *s);
	if (!s)
		return no_memory("a surface"), NULL;
	s->degu = degu;
	s->degv = degv;
	s->ncpu = ncpu;
	s->ncpv = ncpv;
	s->nku = ncpu + degu + 1;
	s->nkv = ncpv + degv + 1;
	s->name = trim_mem_calloc(1, 1);
	s->ku = trim_mem_calloc((size_t)s->nku + 1, sizeof *s->ku);
	s->kv = trim_mem_calloc((size_t)s->nkv + 1, sizeof *s->kv);
	s->cp = trim_mem_calloc((size_t)ncpu * (size_t)ncpv + 1, sizeof *s->cp);
	if (!s->name || !s->ku || !s->kv || !s->cp) {
		trim_nurbs_free(s);
		return no_memory("a surface's control points"), NULL;
	}
	return s;
}

int
trim_nurbs_set_name(nurbs_surface *nurbs, const char *name)
{
	size_t n = strlen(name ? name : "");
	char *copy = trim_mem_alloc(n + 1, 1);
	if (!copy)
		return no_memory("a surface name");
	memcpy(copy, name ? name : "", n + 1);
	free(nurbs->name);
	nurbs->name = copy;
	return 0;
}

nurbs_surface *
trim_nurbs_copy(const nurbs_surface *src)
{
	nurbs_surface *s;
	if (!src)
		return trim_error_set(_TRIM_ERR_GENERIC, "no surface to copy"),
		       NULL;
	s = trim_nurbs_new(src->degu, src->degv, src->ncpu, src->ncpv);
	if (!s)
		return NULL;
	if (trim_nurbs_set_name(s, src->name)) {
		trim_nurbs_free(s);
		return NULL;
	}
	memcpy(s->ku, src->ku, ((size_t)s->nku + 1) * sizeof *s->ku);
	memcpy(s->kv, src->kv, ((size_t)s->nkv + 1) * sizeof *s->kv);
	memcpy(s->cp, src->cp,
	       ((size_t)s->ncpu * (size_t)s->ncpv + 1) * sizeof *s->cp);
	return s;
}

void
trim_nurbs_free(nurbs_surface *s)
{
	if (!s)
		return;
	free(s->name);
	free(s->ku);
	free(s->kv);
	free(s->cp);
	free(s);
}

nurbs_curve *
trim_curve_new(int deg, int ncp)
{
	nurbs_curve *c;
	if (check_counts("", deg, ncp))
		return NULL;
	c = trim_mem_calloc(1, sizeof *c);
	if (!c)
		return no_memory("a trimming curve"), NULL;
	c->deg = deg;
	c->ncp = ncp;
	c->nk = ncp + deg + 1;
	c->cp = trim_mem_calloc((size_t)ncp + 1, sizeof *c->cp);
	c->knot = trim_mem_calloc((size_t)c->nk + 1, sizeof *c->knot);
	if (!c->cp || !c->knot) {
		trim_curve_free(c);
		return no_memory("a trimming curve"), NULL;
	}
	return c;
}

nurbs_curve *
trim_curve_copy(const nurbs_curve *src)
{
	nurbs_curve *c = trim_curve_new(src->deg, src->ncp);
	if (!c)
		return NULL;
	memcpy(c->cp, src->cp, ((size_t)c->ncp + 1) * sizeof *c->cp);
	memcpy(c->knot, src->knot, ((size_t)c->nk + 1) * sizeof *c->knot);
	return c;
}

void
trim_curve_free(nurbs_curve *c)
{
	if (!c)
		return;
	free(c->cp);
	free(c->knot);
	free(c);
}

int
trim_tree_init(Trimming_tree_t *tree, BOOL holes, int ncurves)
{
	int i;
	tree->holes = holes ? TRUE : FALSE;
	tree->ncurves = 0;
	tree->curves = NULL;
	if (ncurves < 0 || ncurves > TRIM_MAX_CURVES)
		return trim_error_set(_TRIM_ERR_GENERIC, "%d curves on one "
		                      "level: outside [0, %d]", ncurves,
		                      TRIM_MAX_CURVES);
	if (ncurves == 0)
		return 0;
	tree->curves = trim_mem_calloc((size_t)ncurves + 1,
	                               sizeof *tree->curves);
	if (!tree->curves)
		return no_memory("a trimming tree");
	tree->ncurves = ncurves;
	for (i = 1; i <= ncurves; i++)
		tree->curves[i].sub.holes = !tree->holes;
	return 0;
}

static void
curve_clear(Trimming_curve_t *c)
{
	free(c->vertices);
	c->vertices = NULL;
	c->num_vertices = 0;
	trim_curve_free(c->nurbs);
	c->nurbs = NULL;
	trim_tree_clear(&c->sub);
}

void
trim_tree_clear(Trimming_tree_t *tree)
{
	int i;
	if (!tree)
		return;
	if (tree->curves)
		for (i = 1; i <= tree->ncurves; i++)
			curve_clear(&tree->curves[i]);
	free(tree->curves);
	tree->curves = NULL;
	tree->ncurves = 0;
}

static int
curve_copy(Trimming_curve_t *dst, const Trimming_curve_t *src)
{
	size_t n = (size_t)src->num_vertices;
	if (src->vertices && n > 0) {
		dst->vertices = trim_mem_alloc(n + 1, sizeof *dst->vertices);
		if (!dst->vertices)
			return no_memory("a trimming curve");
		memcpy(dst->vertices, src->vertices,
		       (n + 1) * sizeof *dst->vertices);
		dst->num_vertices = src->num_vertices;
	}
	if (src->nurbs && !(dst->nurbs = trim_curve_copy(src->nurbs)))
		return _TRIM_ERR_GENERIC;
	return trim_tree_copy(&dst->sub, &src->sub);
}

int
trim_tree_copy(Trimming_tree_t *dst, const Trimming_tree_t *src)
{
	int i;
	if (trim_tree_init(dst, src->holes, src->ncurves))
		return _TRIM_ERR_GENERIC;
	for (i = 1; i <= src->ncurves; i++)
		if (curve_copy(&dst->curves[i], &src->curves[i])) {
			trim_tree_clear(dst);
			return _TRIM_ERR_GENERIC;
		}
	return 0;
}

int
trim_curve_set_polygon(Trimming_curve_t *curve)
{
	const nurbs_curve *c = curve->nurbs;
	int i;
	free(curve->vertices);
	curve->vertices = NULL;
	curve->num_vertices = 0;
	if (!c)
		return 0;
	curve->vertices = trim_mem_alloc((size_t)c->ncp + 1,
	                                 sizeof *curve->vertices);
	if (!curve->vertices)
		return no_memory("a trimming curve's polygon");
	curve->vertices[0].x = curve->vertices[0].y = 0.0;
	for (i = 1; i <= c->ncp; i++) {
		curve->vertices[i].x = c->cp[i].x;
		curve->vertices[i].y = c->cp[i].y;
	}
	curve->num_vertices = c->ncp;
	return 0;
}

/* ---------------------------------------------------------------------
 * Public constructors and destructors
 * ------------------------------------------------------------------- */

void
Trim_free_nurbs(nurbs_surface *nurbs)
{
	trim_nurbs_free(nurbs);
}

void
Trim_free_trimmed_nurbs(Trimmed_nurbs_t *tnurbs)
{
	if (!tnurbs)
		return;
	trim_nurbs_free(tnurbs->nurbs);
	trim_tree_clear(&tnurbs->tree);
	free(tnurbs);
}

Trimmed_nurbs_t *
Trim_copy_trimmed_nurbs(const Trimmed_nurbs_t *src)
{
	Trimmed_nurbs_t *t;
	if (!src || !src->nurbs)
		return trim_error_set(_TRIM_ERR_GENERIC, "no trimmed surface "
		                      "to copy"), NULL;
	t = trim_mem_calloc(1, sizeof *t);
	if (!t)
		return no_memory("a trimmed surface"), NULL;
	t->nurbs = trim_nurbs_copy(src->nurbs);
	if (!t->nurbs || trim_tree_copy(&t->tree, &src->tree)) {
		Trim_free_trimmed_nurbs(t);
		return NULL;
	}
	return t;
}

Trimmed_nurbs_t *
Trim_new_trimmed_nurbs_from(const nurbs_surface *nurbs)
{
	Trimmed_nurbs_t *t;
	if (!nurbs)
		return trim_error_set(_TRIM_ERR_GENERIC, "no surface"), NULL;
	t = trim_mem_calloc(1, sizeof *t);
	if (!t)
		return no_memory("a trimmed surface"), NULL;
	t->nurbs = trim_nurbs_copy(nurbs);
	if (!t->nurbs) {
		free(t);
		return NULL;
	}
	/* holes = TRUE with no loops: the whole unit square is active. */
	t->tree.holes = TRUE;
	return t;
}
