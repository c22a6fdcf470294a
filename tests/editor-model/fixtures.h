/* fixtures.h - small surfaces, loops and trees for the editor model's
 * tests, and ways to compare documents (header only).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_TESTS_EDITOR_MODEL_FIXTURES_H
#define TRIM_TESTS_EDITOR_MODEL_FIXTURES_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <glib.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "editor/model/dedit-model.h"

/* A bilinear patch over [0,1]^2 (degree 1 x 1, 2 x 2 control points),
 * every array its own allocation as the library's readers make them. */
__attribute__((unused)) static nurbs_surface *
fx_plane(void)
{
	nurbs_surface *s = g_new0(nurbs_surface, 1);
	s->name = g_strdup("plane.db");
	s->degu = s->degv = 1;
	s->ncpu = s->ncpv = 2;
	s->nku = s->nkv = 4;
	s->ku = g_new0(REAL, 5);
	s->kv = g_new0(REAL, 5);
	s->ku[3] = s->ku[4] = s->kv[3] = s->kv[4] = 1.0;
	s->cp = g_new0(point_r4, 5);
	for (int i = 0; i < 2; i++)
		for (int j = 0; j < 2; j++) {
			point_r4 *p = &s->cp[i * 2 + j + 1];
			p->x = i;
			p->y = j;
			p->z = 0.1 * i * j;
			p->w = 1.0;
		}
	return s;
}

__attribute__((unused)) static void
fx_free_surface(nurbs_surface *s)
{
	g_free(s->name);
	g_free(s->ku);
	g_free(s->kv);
	g_free(s->cp);
	g_free(s);
}

/* A new empty document on the plane. */
__attribute__((unused)) static DeditModel *
fx_model(void)
{
	nurbs_surface *s = fx_plane();
	DeditModel *m = dedit_model_new_from_surface(s, NULL);
	fx_free_surface(s);
	return m;
}

/* The axis-aligned square [x0, x1] x [y0, y1] as 4 points. */
__attribute__((unused)) static void
fx_square(point_r2 out[4], double x0, double y0, double x1, double y1)
{
	out[0] = (point_r2) { x0, y0 };
	out[1] = (point_r2) { x1, y0 };
	out[2] = (point_r2) { x1, y1 };
	out[3] = (point_r2) { x0, y1 };
}

__attribute__((unused)) static guint
fx_add_square(DeditModel *m, double x0, double y0, double x1, double y1)
{
	point_r2 p[4];
	guint id = 0;
	fx_square(p, x0, y0, x1, y1);
	if (!dedit_model_add_polyline(m, p, 4, &id, NULL))
		return 0;
	return id;
}

/* A closed quadratic NURBS circle-like loop: 9 control points on the
 * square around (cx, cy) with half-side r, the corners weighted
 * sqrt(2)/2 (the classic exact circle). */
__attribute__((unused)) static guint
fx_add_circle(DeditModel *m, double cx, double cy, double r)
{
	static const double ux[9] = { 1, 1, 0, -1, -1, -1, 0, 1, 1 };
	static const double uy[9] = { 0, 1, 1, 1, 0, -1, -1, -1, 0 };
	static const double kn[12]
	    = { 0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1 };
	point_r2 p[9];
	double w[9];
	guint id = 0;
	for (int i = 0; i < 9; i++) {
		p[i] = (point_r2) { cx + r * ux[i], cy + r * uy[i] };
		w[i] = i % 2 ? sqrt(0.5) : 1.0;
	}
	if (!dedit_model_add_nurbs(m, 2, 9, p, w, 12, kn, &id, NULL))
		return 0;
	return id;
}

/* The document as .tree text, by the library's writer (NULL when it
 * refuses, e.g. invalid geometry). */
__attribute__((unused)) static char *
fx_tree_text(DeditModel *m)
{
	Trimmed_nurbs_t *t = dedit_model_to_trimmed_nurbs(m);
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	int rc = Trim_write_trimmed_nurbs(f, t);
	fclose(f);
	dedit_model_free_trimmed_nurbs(t);
	if (rc != 0) {
		free(buf);
		return NULL;
	}
	char *out = g_strdup(buf);
	free(buf);
	return out;
}

/* Deep comparison of two trimming trees (1-based arrays). */
__attribute__((unused)) static int
fx_tree_equal(const Trimming_tree_t *a, const Trimming_tree_t *b)
{
	if (a->holes != b->holes || a->ncurves != b->ncurves)
		return 0;
	for (int i = 1; i <= a->ncurves; i++) {
		const Trimming_curve_t *x = &a->curves[i], *y = &b->curves[i];
		if (x->num_vertices != y->num_vertices
		    || !x->nurbs != !y->nurbs)
			return 0;
		for (int j = 1; j <= x->num_vertices; j++)
			if (x->vertices[j].x != y->vertices[j].x
			    || x->vertices[j].y != y->vertices[j].y)
				return 0;
		if (x->nurbs) {
			const nurbs_curve *p = x->nurbs, *q = y->nurbs;
			if (p->deg != q->deg || p->ncp != q->ncp
			    || p->nk != q->nk)
				return 0;
			for (int j = 1; j <= p->ncp; j++)
				if (p->cp[j].x != q->cp[j].x
				    || p->cp[j].y != q->cp[j].y
				    || p->cp[j].z != q->cp[j].z)
					return 0;
			for (int j = 1; j <= p->nk; j++)
				if (p->knot[j] != q->knot[j])
					return 0;
		}
		if (!fx_tree_equal(&x->sub, &y->sub))
			return 0;
	}
	return 1;
}

/* A frozen copy of a document's state, for "identical to before":
 * its tree (deep-compared) and its loop ids in order. */
typedef struct {
	Trimmed_nurbs_t *t;
	GArray *ids;
} FxState;

__attribute__((unused)) static FxState
fx_state(DeditModel *m)
{
	FxState s = { dedit_model_to_trimmed_nurbs(m),
		g_array_new(FALSE, FALSE, sizeof(guint)) };
	for (int i = 0; i < dedit_model_n_loops(m); i++)
		g_array_append_val(s.ids, dedit_model_loop_nth(m, i)->id);
	return s;
}

__attribute__((unused)) static int
fx_state_is(DeditModel *m, const FxState *s)
{
	FxState now = fx_state(m);
	int eq = fx_tree_equal(&now.t->tree, &s->t->tree)
	    && now.ids->len == s->ids->len
	    && (now.ids->len == 0
	        || memcmp(now.ids->data, s->ids->data,
	               now.ids->len * sizeof(guint))
	            == 0);
	dedit_model_free_trimmed_nurbs(now.t);
	g_array_unref(now.ids);
	return eq;
}

__attribute__((unused)) static void
fx_state_free(FxState *s)
{
	dedit_model_free_trimmed_nurbs(s->t);
	g_array_unref(s->ids);
}

#endif /* TRIM_TESTS_EDITOR_MODEL_FIXTURES_H */
