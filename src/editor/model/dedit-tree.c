/* dedit-tree.c - containment of loops, and conversion between the
 * model's flat loop list and the library's trimming tree.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The tree is a function of the geometry: sort the loops by area, and
 * give each one the smallest larger loop that contains it as its parent.
 * For loops that do not cross, the loops around a given one form a chain
 * ordered by area, so the smallest of them is the direct parent.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <glib/gi18n-lib.h>

#include "dedit-error.h"
#include "dedit-geom.h"
#include "dedit-private.h"
#include "dedit-tree.h"

/* ==== Containment =================================================== */

gboolean
dedit_tree_loop_inside(const DeditLoop *a, const DeditLoop *b)
{
	if (a->nsamp < 3 || b->nsamp < 1)
		return FALSE;
	if (b->bmin.x < a->bmin.x || b->bmax.x > a->bmax.x
	    || b->bmin.y < a->bmin.y || b->bmax.y > a->bmax.y)
		return FALSE;
	/* The first point of b that is not on a's boundary decides. */
	for (int i = 0; i < b->nsamp; i++) {
		int r = dedit_geom_point_in_polygon(
		    b->samp[i], a->samp, a->nsamp);
		if (r != 0)
			return r > 0;
	}
	/* b runs along a's boundary: try the middles of its segments. */
	for (int i = 0; i < b->nsamp; i++) {
		point_r2 p = b->samp[i], q = b->samp[(i + 1) % b->nsamp];
		point_r2 m = { (p.x + q.x) / 2.0, (p.y + q.y) / 2.0 };
		int r = dedit_geom_point_in_polygon(m, a->samp, a->nsamp);
		if (r != 0)
			return r > 0;
	}
	return FALSE;
}

typedef struct {
	double area;
	int index;
} ByArea;

/* Larger area first; equal areas in list order, so the result does not
 * depend on the sort's stability. */
static int
by_area(const void *pa, const void *pb)
{
	const ByArea *a = pa, *b = pb;

	if (a->area != b->area)
		return a->area > b->area ? -1 : 1;
	return (a->index > b->index) - (a->index < b->index);
}

void
dedit_tree_build(DeditLoop *const *loops, int n, int *parent, int *depth)
{
	ByArea *sorted = g_new(ByArea, MAX(n, 1));
	int *order = g_new(int, MAX(n, 1));

	for (int i = 0; i < n; i++)
		sorted[i] = (ByArea) { loops[i]->area, i };
	qsort(sorted, (size_t)n, sizeof *sorted, by_area);
	for (int i = 0; i < n; i++)
		order[i] = sorted[i].index;
	g_free(sorted);
	for (int pos = 0; pos < n; pos++) {
		int b = order[pos];
		parent[b] = -1;
		depth[b] = 0;
		/* Going back from smaller to larger loops, the first one
		 * containing b is the smallest. */
		for (int j = pos - 1; j >= 0; j--) {
			int a = order[j];
			if (loops[a]->area > loops[b]->area
			    && dedit_tree_loop_inside(loops[a], loops[b])) {
				parent[b] = a;
				depth[b] = depth[a] + 1;
				break;
			}
		}
	}
	g_free(order);
}

/* ==== Surfaces ====================================================== */

gboolean
dedit_surface_check(const nurbs_surface *s, GError **error)
{
	const char *why = NULL;

	if (!s)
		why = _("there is no surface");
	else if (s->degu < 1 || s->degv < 1)
		why = _("a degree is less than 1");
	else if (s->ncpu <= s->degu || s->ncpv <= s->degv || s->ncpu > 100000
	    || s->ncpv > 100000 || (gint64)s->ncpu * s->ncpv > 10000000)
		why = _("the numbers of control points are not valid");
	else if (s->nku != s->ncpu + s->degu + 1
	    || s->nkv != s->ncpv + s->degv + 1)
		why = _("the numbers of knots do not match");
	else if (!s->ku || !s->kv || !s->cp)
		why = _("an array is missing");
	if (why) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("Not a valid NURBS surface: %s."), why);
		return FALSE;
	}
	return TRUE;
}

nurbs_surface *
dedit_surface_copy(const nurbs_surface *s)
{
	nurbs_surface *c = g_new0(nurbs_surface, 1);
	size_t ncp = (size_t)s->ncpu * (size_t)s->ncpv;

	*c = *s;
	c->name = g_strdup(s->name ? s->name : "");
	c->ku = dedit_memdup(s->ku, (gsize)(s->nku + 1) * sizeof *s->ku);
	c->kv = dedit_memdup(s->kv, (gsize)(s->nkv + 1) * sizeof *s->kv);
	c->cp = dedit_memdup(s->cp, (gsize)(ncp + 1) * sizeof *s->cp);
	return c;
}

void
dedit_surface_free(nurbs_surface *s)
{
	if (!s)
		return;
	g_free(s->name);
	g_free(s->ku);
	g_free(s->kv);
	g_free(s->cp);
	g_free(s);
}

gboolean
dedit_surface_equal(const nurbs_surface *a, const nurbs_surface *b)
{
	size_t ncp = (size_t)a->ncpu * (size_t)a->ncpv;

	if (a->degu != b->degu || a->degv != b->degv || a->ncpu != b->ncpu
	    || a->ncpv != b->ncpv || a->nku != b->nku || a->nkv != b->nkv)
		return FALSE;
	if (g_strcmp0(a->name ? a->name : "", b->name ? b->name : "") != 0)
		return FALSE;
	/* Element 0 is unused: compare from 1. */
	return memcmp(a->ku + 1, b->ku + 1, (size_t)a->nku * sizeof *a->ku) == 0
	    && memcmp(a->kv + 1, b->kv + 1, (size_t)a->nkv * sizeof *a->kv) == 0
	    && memcmp(a->cp + 1, b->cp + 1, ncp * sizeof *a->cp) == 0;
}

/* ==== Export ======================================================== */

/* Fill curve from loop: vertices (the polyline, or the control polygon
 * of a NURBS loop) and the NURBS record, 1-based. */
static void
export_curve(Trimming_curve_t *curve, const DeditLoop *loop)
{
	int n = loop->npts;

	curve->num_vertices = n;
	curve->vertices = g_new0(point_r2, n + 1);
	memcpy(curve->vertices + 1, loop->pts, (size_t)n * sizeof *loop->pts);
	curve->nurbs = NULL;
	if (loop->kind != DEDIT_LOOP_NURBS)
		return;
	nurbs_curve *nc = g_new0(nurbs_curve, 1);
	nc->deg = loop->deg;
	nc->ncp = n;
	nc->nk = loop->nknots;
	nc->cp = g_new0(point_r3, n + 1);
	for (int i = 0; i < n; i++) {
		nc->cp[i + 1].x = loop->pts[i].x;
		nc->cp[i + 1].y = loop->pts[i].y;
		nc->cp[i + 1].z = loop->w[i];
	}
	nc->knot = g_new0(REAL, loop->nknots + 1);
	memcpy(
	    nc->knot + 1, loop->knots, (size_t)loop->nknots * sizeof *nc->knot);
	curve->nurbs = nc;
}

/* Level holding the children of loop `of` (-1: the roots).  first_child
 * and next_sibling give the children in list order. */
static void
export_level(Trimming_tree_t *level, DeditLoop *const *loops, int of,
    const int *first_child, const int *next_sibling, gboolean holes)
{
	int count = 0, k = 0;

	for (int c = first_child[of + 1]; c >= 0; c = next_sibling[c])
		count++;
	level->holes = holes ? TRUE : FALSE;
	level->ncurves = count;
	level->curves = count ? g_new0(Trimming_curve_t, count + 1) : NULL;
	for (int c = first_child[of + 1]; c >= 0; c = next_sibling[c]) {
		Trimming_curve_t *curve = &level->curves[++k];
		export_curve(curve, loops[c]);
		export_level(
		    &curve->sub, loops, c, first_child, next_sibling, !holes);
	}
}

Trimmed_nurbs_t *
dedit_tree_export(const nurbs_surface *surface, DeditLoop *const *loops, int n,
    const int *parent, gboolean outside_active)
{
	Trimmed_nurbs_t *t = g_new0(Trimmed_nurbs_t, 1);
	/* first_child[p + 1] for parent p (-1 for roots). */
	int *first_child = g_new(int, n + 1);
	int *next_sibling = g_new(int, MAX(n, 1));

	for (int i = 0; i <= n; i++)
		first_child[i] = -1;
	/* Backwards, so prepending keeps the list order. */
	for (int i = n - 1; i >= 0; i--) {
		next_sibling[i] = first_child[parent[i] + 1];
		first_child[parent[i] + 1] = i;
	}
	t->nurbs = dedit_surface_copy(surface);
	export_level(
	    &t->tree, loops, -1, first_child, next_sibling, outside_active);
	g_free(first_child);
	g_free(next_sibling);
	return t;
}

static void
free_level(Trimming_tree_t *level)
{
	for (int i = 1; i <= level->ncurves && level->curves; i++) {
		Trimming_curve_t *c = &level->curves[i];
		g_free(c->vertices);
		if (c->nurbs) {
			g_free(c->nurbs->cp);
			g_free(c->nurbs->knot);
			g_free(c->nurbs);
		}
		free_level(&c->sub);
	}
	g_free(level->curves);
}

void
dedit_tree_free_trimmed(Trimmed_nurbs_t *tnurbs)
{
	if (!tnurbs)
		return;
	dedit_surface_free(tnurbs->nurbs);
	free_level(&tnurbs->tree);
	g_free(tnurbs);
}

/* ==== Import ======================================================== */

static DeditLoop *
import_curve(const Trimming_curve_t *c, guint id, GError **error)
{
	if (!c->nurbs) {
		int n = c->num_vertices;
		if (n < 0 || (n > 0 && !c->vertices)) {
			g_set_error(error, DEDIT_MODEL_ERROR,
			    DEDIT_MODEL_ERROR_INVALID,
			    _("A polyline trim has %d points."), n);
			return NULL;
		}
		/* Drop a closing point that repeats the first one. */
		if (n > 1 && c->vertices[1].x == c->vertices[n].x
		    && c->vertices[1].y == c->vertices[n].y)
			n--;
		return dedit_loop_new_polyline(id, c->vertices + 1, n);
	}
	const nurbs_curve *nc = c->nurbs;
	if (nc->ncp < 1 || nc->ncp > 1000000 || !nc->cp || !nc->knot
	    || nc->nk != nc->ncp + nc->deg + 1) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("A NURBS trim has inconsistent counts."));
		return NULL;
	}
	point_r2 *pts = g_new(point_r2, nc->ncp);
	double *w = g_new(double, nc->ncp);
	for (int i = 0; i < nc->ncp; i++) {
		pts[i].x = nc->cp[i + 1].x;
		pts[i].y = nc->cp[i + 1].y;
		w[i] = nc->cp[i + 1].z;
	}
	DeditLoop *loop = dedit_loop_new_nurbs(
	    id, nc->deg, nc->ncp, pts, w, nc->nk, nc->knot + 1, error);
	g_free(pts);
	g_free(w);
	return loop;
}

static gboolean
import_level(const Trimming_tree_t *tree, int parent, int level, guint *next_id,
    GPtrArray *loops, GArray *file_parent, GError **error)
{
	if (level > 100000 || tree->ncurves < 0
	    || (tree->ncurves > 0 && !tree->curves)) {
		g_set_error(error, DEDIT_MODEL_ERROR, DEDIT_MODEL_ERROR_INVALID,
		    _("The trimming tree is malformed."));
		return FALSE;
	}
	for (int i = 1; i <= tree->ncurves; i++) {
		const Trimming_curve_t *c = &tree->curves[i];
		DeditLoop *loop = import_curve(c, (*next_id)++, error);
		if (!loop)
			return FALSE;
		int me = (int)loops->len;
		g_ptr_array_add(loops, loop);
		g_array_append_val(file_parent, parent);
		if (!import_level(&c->sub, me, level + 1, next_id, loops,
		        file_parent, error))
			return FALSE;
	}
	return TRUE;
}

gboolean
dedit_tree_import(const Trimming_tree_t *tree, guint *next_id, GPtrArray *loops,
    GArray *file_parent, GError **error)
{
	return import_level(tree, -1, 0, next_id, loops, file_parent, error);
}
