/* trees.h - trimming trees built by hand for the tessellation tests.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_TESTS_TESS_TREES_H
#define TRIM_TESTS_TESS_TREES_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-types.h>

/* Append a curve to a level (curves are 1-based); returns it, with an
 * empty subtree of the opposite flag. */
__attribute__((unused)) static Trimming_curve_t *
tt_add(Trimming_tree_t *t)
{
	Trimming_curve_t *c;
	t->curves = realloc(t->curves, (size_t)(t->ncurves + 2) * sizeof *c);
	if (t->ncurves == 0)
		memset(&t->curves[0], 0, sizeof t->curves[0]);
	c = &t->curves[++t->ncurves];
	memset(c, 0, sizeof *c);
	c->sub.holes = !t->holes;
	return c;
}

/* A polyline of n points xy[0..2n-1]. */
__attribute__((unused)) static Trimming_tree_t *
tt_poly(Trimming_tree_t *t, const REAL *xy, int n)
{
	Trimming_curve_t *c = tt_add(t);
	int i;
	c->num_vertices = n;
	c->vertices = calloc((size_t)n + 1, sizeof *c->vertices);
	for (i = 0; i < n; i++) {
		c->vertices[i + 1].x = xy[2 * i];
		c->vertices[i + 1].y = xy[2 * i + 1];
	}
	return &c->sub;
}

__attribute__((unused)) static Trimming_tree_t *
tt_rect(Trimming_tree_t *t, REAL x0, REAL y0, REAL x1, REAL y1)
{
	REAL xy[8] = { x0, y0, x1, y0, x1, y1, x0, y1 };
	return tt_poly(t, xy, 4);
}

/* A regular n-gon (polyline circle). */
__attribute__((unused)) static Trimming_tree_t *
tt_ngon(Trimming_tree_t *t, REAL cx, REAL cy, REAL r, int n, REAL phase)
{
	REAL *xy = malloc((size_t)n * 2 * sizeof *xy);
	Trimming_tree_t *sub;
	int i;
	for (i = 0; i < n; i++) {
		xy[2 * i] = cx + r * cos(2 * M_PI * i / n + phase);
		xy[2 * i + 1] = cy + r * sin(2 * M_PI * i / n + phase);
	}
	sub = tt_poly(t, xy, n);
	free(xy);
	return sub;
}

/* An exact rational quadratic circle (9 control points). */
__attribute__((unused)) static Trimming_tree_t *
tt_circle(Trimming_tree_t *t, REAL cx, REAL cy, REAL r)
{
	static const REAL u[9][3] = {
		{ 1, 0, 1 }, { 1, 1, M_SQRT1_2 }, { 0, 1, 1 },
		{ -1, 1, M_SQRT1_2 }, { -1, 0, 1 }, { -1, -1, M_SQRT1_2 },
		{ 0, -1, 1 }, { 1, -1, M_SQRT1_2 }, { 1, 0, 1 }
	};
	static const REAL k[13] = { 0, 0, 0, 0, .25, .25, .5, .5, .75, .75,
		                    1, 1, 1 };
	Trimming_curve_t *c = tt_add(t);
	nurbs_curve *n = calloc(1, sizeof *n);
	int i;
	n->deg = 2;
	n->ncp = 9;
	n->nk = 12;
	n->cp = calloc(10, sizeof *n->cp);
	n->knot = calloc(13, sizeof *n->knot);
	for (i = 0; i < 9; i++) {
		n->cp[i + 1].x = cx + r * u[i][0];
		n->cp[i + 1].y = cy + r * u[i][1];
		n->cp[i + 1].z = u[i][2];
	}
	for (i = 1; i <= 12; i++)
		n->knot[i] = k[i];
	c->nurbs = n;
	c->num_vertices = 9;
	c->vertices = calloc(10, sizeof *c->vertices);
	for (i = 1; i <= 9; i++) {
		c->vertices[i].x = n->cp[i].x;
		c->vertices[i].y = n->cp[i].y;
	}
	return &c->sub;
}

/* A NURBS loop of degree deg through n control points xyw[0..3n-1]
 * (x, y, weight), with knots k[0..n+deg] (ncp + deg + 1 of them). */
__attribute__((unused)) static Trimming_tree_t *
tt_nurbs(Trimming_tree_t *t, int deg, const REAL *xyw, int n, const REAL *k)
{
	Trimming_curve_t *c = tt_add(t);
	nurbs_curve *nc = calloc(1, sizeof *nc);
	int i;
	nc->deg = deg;
	nc->ncp = n;
	nc->nk = n + deg + 1;
	nc->cp = calloc((size_t)n + 1, sizeof *nc->cp);
	nc->knot = calloc((size_t)nc->nk + 1, sizeof *nc->knot);
	c->vertices = calloc((size_t)n + 1, sizeof *c->vertices);
	c->num_vertices = n;
	for (i = 0; i < n; i++) {
		nc->cp[i + 1].x = c->vertices[i + 1].x = xyw[3 * i];
		nc->cp[i + 1].y = c->vertices[i + 1].y = xyw[3 * i + 1];
		nc->cp[i + 1].z = xyw[3 * i + 2];
	}
	for (i = 0; i < nc->nk; i++)
		nc->knot[i + 1] = k[i];
	c->nurbs = nc;
	return &c->sub;
}

__attribute__((unused)) static void
tt_free_level(Trimming_tree_t *t)
{
	int i;
	for (i = 1; i <= t->ncurves; i++) {
		Trimming_curve_t *c = &t->curves[i];
		free(c->vertices);
		if (c->nurbs) {
			free(c->nurbs->cp);
			free(c->nurbs->knot);
			free(c->nurbs);
		}
		tt_free_level(&c->sub);
	}
	free(t->curves);
	t->curves = NULL;
	t->ncurves = 0;
}

#endif /* TRIM_TESTS_TESS_TREES_H */
