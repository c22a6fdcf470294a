/* tree.c - trimming-tree walk, nesting queries and areas.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>

#include "core/error.h"
#include "core/predicates.h"
#include "core/tree.h"

struct walk_state {
	trim_tree_visit_fn fn;
	void *data;
	int next_index;
};

static int
walk_level(const Trimming_tree_t *t, int depth, int parent,
           struct walk_state *st)
{
	int i, rc;
	if (depth > TRIM_TREE_MAX_DEPTH)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "trimming tree deeper than %d levels",
		                      TRIM_TREE_MAX_DEPTH);
	if (t->ncurves < 0 || (t->ncurves > 0 && !t->curves))
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "malformed trimming tree level "
		                      "(%d curves)", t->ncurves);
	for (i = 1; i <= t->ncurves; i++) {
		const Trimming_curve_t *c = &t->curves[i];
		int index = st->next_index++;
		/* A level of holes bounds holes; anything else bounds
		 * active regions. */
		if (st->fn) {
			rc = st->fn(c, index, depth, parent, !t->holes,
			            st->data);
			if (rc)
				return rc;
		}
		rc = walk_level(&c->sub, depth + 1, index, st);
		if (rc)
			return rc;
	}
	return 0;
}

int
trim_tree_walk(const Trimming_tree_t *tree, trim_tree_visit_fn fn,
               void *data)
{
	struct walk_state st = { fn, data, 0 };
	if (!tree)
		return trim_error_set(_TRIM_ERR_GENERIC, "no trimming tree");
	return walk_level(tree, 0, -1, &st);
}

static int
count_visit(const Trimming_curve_t *c, int index, int depth, int parent,
            int active_inside, void *data)
{
	int *maxdepth = data;
	if (depth + 1 > *maxdepth)
		*maxdepth = depth + 1;
	return 0;
}

int
trim_tree_count(const Trimming_tree_t *tree)
{
	struct walk_state st = { count_visit, NULL, 0 };
	int maxdepth = 0;
	st.data = &maxdepth;
	if (!tree || walk_level(tree, 0, -1, &st))
		return -1;
	return st.next_index;
}

int
trim_tree_depth(const Trimming_tree_t *tree)
{
	struct walk_state st = { count_visit, NULL, 0 };
	int maxdepth = 0;
	st.data = &maxdepth;
	if (!tree || walk_level(tree, 0, -1, &st))
		return -1;
	return maxdepth;
}

/* Whether p lies on the closed segment ab, given orient(a, b, p) == 0. */
static int
on_segment(const point_r2 *a, const point_r2 *b, const point_r2 *p)
{
	REAL xlo = a->x < b->x ? a->x : b->x, xhi = a->x < b->x ? b->x : a->x;
	REAL ylo = a->y < b->y ? a->y : b->y, yhi = a->y < b->y ? b->y : a->y;
	return p->x >= xlo && p->x <= xhi && p->y >= ylo && p->y <= yhi;
}

int
trim_tree_winding(const point_r2 *pt, int n, const point_r2 *p,
                  int *on_boundary)
{
	int i, w = 0, o;
	if (on_boundary)
		*on_boundary = 0;
	for (i = 0; i < n; i++) {
		const point_r2 *a = &pt[i], *b = &pt[i + 1 < n ? i + 1 : 0];
		if (a->y <= p->y) {
			if (b->y > p->y) {
				o = trim_orient2d_pt(a, b, p);
				if (o > 0)
					w++;
				else if (o == 0 && on_boundary)
					*on_boundary = 1;
			} else if (b->y == p->y && a->y == p->y &&
			           on_boundary && on_segment(a, b, p))
				*on_boundary = 1;
		} else if (b->y <= p->y) {
			o = trim_orient2d_pt(a, b, p);
			if (o < 0)
				w--;
			else if (o == 0 && on_boundary)
				*on_boundary = 1;
		}
	}
	return w;
}

int
trim_tree_point_active(const struct trim_loops *loops, const point_r2 *p)
{
	int k, best = -1, bestdepth = -1, on;
	for (k = 0; k < loops->nloops; k++) {
		const struct trim_loop *l = &loops->loop[k];
		if (l->n < 3 || l->depth <= bestdepth)
			continue;
		if (trim_tree_winding(loops->pt + l->first, l->n, p, &on)) {
			best = k;
			bestdepth = l->depth;
		}
		if (on)
			return -1;
	}
	if (best < 0)
		return loops->root_holes ? 1 : 0;
	return loops->loop[best].active_inside;
}

REAL
trim_polygon_area(const point_r2 *pt, int n)
{
	REAL a = 0.0;
	int i;
	/* Relative to the first point, which keeps cancellation small. */
	for (i = 1; i + 1 < n; i++)
		a += (pt[i].x - pt[0].x) * (pt[i + 1].y - pt[0].y) -
		     (pt[i + 1].x - pt[0].x) * (pt[i].y - pt[0].y);
	return a / 2.0;
}

REAL
trim_tree_active_area(const struct trim_loops *loops)
{
	REAL a = loops->root_holes ? 1.0 : 0.0;
	int k;
	for (k = 0; k < loops->nloops; k++) {
		const struct trim_loop *l = &loops->loop[k];
		if (l->n >= 3)
			a += trim_polygon_area(loops->pt + l->first, l->n);
	}
	return a;
}
