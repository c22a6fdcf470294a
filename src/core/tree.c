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

/* ------------------------------------------------------------------
 * Siblings inside siblings.
 *
 * Loops of one level of the tree must lie side by side: a loop inside
 * a sibling is the sibling's hole (or island) and belongs a level
 * deeper.  Two nested siblings both count as active (or both as
 * holes), so they would be triangulated on top of each other with the
 * area check none the wiser (the tree's area counts both, as the
 * overlapping triangles do).  Crossing loops are the area check's; here
 * a loop is inside a sibling when its bounding box is and a point of
 * it lies in the sibling's region (exact winding).  Siblings are swept
 * by the left sides of their boxes, so a level of many side by side
 * loops costs little more than sorting them.
 * ---------------------------------------------------------------- */

struct loop_box {
	REAL x0, y0, x1, y1;
	int loop, parent;
};

static int
box_cmp(const void *a, const void *b)
{
	const struct loop_box *p = a, *q = b;
	if (p->parent != q->parent)
		return p->parent < q->parent ? -1 : 1;
	if (p->x0 != q->x0)
		return p->x0 < q->x0 ? -1 : 1;
	return (p->loop > q->loop) - (p->loop < q->loop);
}

static void
loop_bbox(const struct trim_loops *loops, int k, struct loop_box *b)
{
	const struct trim_loop *l = &loops->loop[k];
	const point_r2 *p = loops->pt + l->first;
	int i;
	b->x0 = b->x1 = p[0].x;
	b->y0 = b->y1 = p[0].y;
	for (i = 1; i < l->n; i++) {
		b->x0 = p[i].x < b->x0 ? p[i].x : b->x0;
		b->x1 = p[i].x > b->x1 ? p[i].x : b->x1;
		b->y0 = p[i].y < b->y0 ? p[i].y : b->y0;
		b->y1 = p[i].y > b->y1 ? p[i].y : b->y1;
	}
	b->loop = k;
	b->parent = l->parent;
}

static int
box_inside(const struct loop_box *in, const struct loop_box *out)
{
	return in->x0 >= out->x0 && in->x1 <= out->x1 && in->y0 >= out->y0 &&
	       in->y1 <= out->y1;
}

/* Point k (0 to 3) of a few spread along loop l, to test its side of
 * another loop by: the next is tried when one lies on that loop. */
#define SPREAD_POINTS 4

static const point_r2 *
spread_point(const struct trim_loops *loops, const struct trim_loop *l,
             int k)
{
	return loops->pt + l->first + k * (l->n / SPREAD_POINTS);
}

/* How many of the active regions of loop `out` and its subtree cover
 * p: +1 for each loop around p that bounds an active region, -1 for
 * each hole; 1 when p lies in out's active part (or -1 in a hole's
 * removed part), 0 when a hole of out (or an island of a hole of out)
 * takes it back.  *on: p lies on one of the loops (then no answer). */
static int
subtree_cover(const struct trim_loops *loops, int out, const point_r2 *p,
              int *on)
{
	int k = out, c = 0;
	do {
		const struct trim_loop *l = &loops->loop[k];
		if (l->n >= 3 &&
		    trim_tree_winding(loops->pt + l->first, l->n, p, on) != 0)
			c += l->active_inside ? 1 : -1;
		if (*on)
			return 0;
		k++;
	} while (k < loops->nloops &&
	         loops->loop[k].depth > loops->loop[out].depth);
	return c;
}

/* Whether loop `in` lies in the region of its sibling `out` (inside
 * out, and not in one of its holes, nor in an island of one of them,
 * which takes the region over again), judged by the first of a few of
 * its points (spread along it) that lies on no loop of out's subtree:
 * loops that do not cross are on one side of each other, touching
 * aside.  A sibling in a sibling's hole belongs elsewhere in the tree,
 * but overlaps nothing, so it is left to tessellate as it always did. */
static int
loop_inside(const struct trim_loops *loops, int in, int out)
{
	const struct trim_loop *l = &loops->loop[in];
	int k;
	for (k = 0; k < SPREAD_POINTS; k++) {
		int on = 0;
		int c = subtree_cover(loops, out, spread_point(loops, l, k),
		                      &on);
		if (!on)
			return c != 0;
	}
	return 0;
}

static int
nested_error(int inner, int outer)
{
	return trim_error_set(_TRIM_ERR_GRID,
	                      "trimming curve %d lies inside curve %d, which "
	                      "is on the same level of the tree (curves "
	                      "counted from 1 in file order): a curve inside "
	                      "another belongs to the level below it",
	                      inner + 1, outer + 1);
}

/* Sibling pairs of boxes b[0..n-1] (sorted by box_cmp) where one box
 * holds the other: tested exactly.  live[] holds the earlier siblings
 * whose box still reaches the current left side. */
static int
check_sorted_siblings(const struct trim_loops *loops,
                      const struct loop_box *b, int n, int *live)
{
	int i, k, nlive = 0;
	for (i = 0; i < n; i++) {
		int keep = 0;
		if (i > 0 && b[i].parent != b[i - 1].parent)
			nlive = 0;
		for (k = 0; k < nlive; k++) {
			const struct loop_box *a = &b[live[k]];
			if (a->x1 < b[i].x0)
				continue; /* left behind for good */
			live[keep++] = live[k];
			if (box_inside(&b[i], a) &&
			    loop_inside(loops, b[i].loop, a->loop))
				return nested_error(b[i].loop, a->loop);
			if (box_inside(a, &b[i]) &&
			    loop_inside(loops, a->loop, b[i].loop))
				return nested_error(a->loop, b[i].loop);
		}
		nlive = keep;
		live[nlive++] = i;
	}
	return 0;
}

int
trim_loops_check_siblings(const struct trim_loops *loops)
{
	struct loop_box *b;
	int *live, k, n = 0, rc;
	/* In pre-order a loop without an earlier sibling comes right
	 * after its parent: when every loop does, there is no pair. */
	for (k = 1; k < loops->nloops && loops->loop[k].parent == k - 1; k++)
		;
	if (k >= loops->nloops)
		return 0;
	b = malloc((size_t)loops->nloops * sizeof *b);
	live = malloc((size_t)loops->nloops * sizeof *live);
	if (!b || !live) {
		free(b);
		free(live);
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	}
	for (k = 0; k < loops->nloops; k++)
		if (loops->loop[k].n >= 3)
			loop_bbox(loops, k, &b[n++]);
	qsort(b, (size_t)n, sizeof *b, box_cmp);
	rc = check_sorted_siblings(loops, b, n, live);
	free(b);
	free(live);
	return rc;
}

/* A loop with a point (of a few spread along it, the first that lies on
 * neither loop) outside its parent: its index into *child, 1; else 0.
 * Only asked once the area check has failed (a child's test costs its
 * parent's size). */
int
trim_loops_find_stray(const struct trim_loops *loops, int *child)
{
	int k, i;
	for (k = 0; k < loops->nloops; k++) {
		const struct trim_loop *l = &loops->loop[k], *par;
		if (l->parent < 0 || l->n < 3)
			continue;
		par = &loops->loop[l->parent];
		if (par->n < 3)
			continue;
		for (i = 0; i < SPREAD_POINTS; i++) {
			int on = 0, w = trim_tree_winding(
			                loops->pt + par->first, par->n,
			                spread_point(loops, l, i), &on);
			if (on)
				continue;
			if (w == 0) {
				*child = k;
				return 1;
			}
			break;
		}
	}
	return 0;
}
