/* dedit-validate.c - finding what is wrong with a document's loops.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each loop is first reduced to its polygon without repeated consecutive
 * points (a NURBS loop: its sampled curve).  Point checks are linear.
 * For crossings, every segment goes into the cells of a uniform grid that
 * its bounding box covers; only segments sharing a cell are tested, and a
 * pair sharing several cells is tested in one of them only (the cell of
 * the lower-left corner of the overlap of their boxes).  With about
 * sqrt(n) x sqrt(n) cells and short segments, that is close to linear.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <glib/gi18n-lib.h>

#include "dedit-geom.h"
#include "dedit-validate.h"

typedef struct {
	const DeditLoop *loop;
	int m; /* points after removing repeats */
	point_r2 *p; /* [0..m-1] */
	int *src; /* index in loop->pts of each */
} Poly;

typedef struct {
	int poly, k; /* segment k of poly: p[k] -> p[(k + 1) % m] */
	double x0, y0, x1, y1;
} Seg;

typedef struct {
	GPtrArray *out;
	GHashTable *pair_count; /* (poly a, poly b) -> crossings reported */
	int crossings;
	const Poly *polys;
	gsize npolys;
} Report;

static void
problem_free(DeditProblem *p)
{
	g_free(p->message);
	g_free(p);
}

static DeditProblem *
add_problem(GPtrArray *out, DeditProblemKind kind, guint loop, int index,
    point_r2 where)
{
	DeditProblem *p = g_new0(DeditProblem, 1);

	p->kind = kind;
	p->loop = loop;
	p->index = index;
	p->other_index = -1;
	p->where = where;
	g_ptr_array_add(out, p);
	return p;
}

static void
make_poly(Poly *poly, const DeditLoop *l)
{
	poly->loop = l;
	poly->p = g_new(point_r2, MAX(l->nsamp, 1));
	poly->src = g_new(int, MAX(l->nsamp, 1));
	poly->m = 0;
	for (int i = 0; i < l->nsamp; i++) {
		point_r2 q = l->samp[i];
		if (poly->m > 0 && poly->p[poly->m - 1].x == q.x
		    && poly->p[poly->m - 1].y == q.y)
			continue;
		poly->p[poly->m] = q;
		poly->src[poly->m++] = l->samp_src[i];
	}
	while (poly->m > 1 && poly->p[0].x == poly->p[poly->m - 1].x
	    && poly->p[0].y == poly->p[poly->m - 1].y)
		poly->m--;
}

/* Too few points, an open NURBS curve. */
static void
check_points(GPtrArray *out, const Poly *poly)
{
	const DeditLoop *l = poly->loop;
	point_r2 at = l->npts > 0 ? l->pts[0] : (point_r2) { 0.0, 0.0 };

	if (poly->m < 3) {
		DeditProblem *p = add_problem(out, DEDIT_PROBLEM_TOO_FEW_POINTS,
		    l->id, l->npts > 0 ? 0 : -1, at);
		p->message = g_strdup_printf(
		    ngettext("Curve %u has only %d distinct point; a trimming "
		             "curve needs at least 3.",
		        "Curve %u has only %d distinct points; a trimming "
		        "curve needs at least 3.",
		        (unsigned long)poly->m),
		    l->id, poly->m);
	}
	if (l->kind == DEDIT_LOOP_NURBS) {
		point_r2 a = dedit_loop_nurbs_point(l, l->knots[l->deg]);
		point_r2 b = dedit_loop_nurbs_point(l, l->knots[l->npts]);
		if (hypot(a.x - b.x, a.y - b.y) > 1e-9) {
			DeditProblem *p = add_problem(out,
			    DEDIT_PROBLEM_NOT_CLOSED, l->id, l->npts - 1, b);
			p->message = g_strdup_printf(
			    _("Curve %u is not closed: it ends away from "
			      "where it starts."),
			    l->id);
		}
	}
}

/* Points outside the unit square: of the curve, and for a NURBS loop of
 * its control polygon too. */
static void
check_outside(GPtrArray *out, const Poly *poly)
{
	const DeditLoop *l = poly->loop;
	int outside = 0, first = -1;

	for (int i = 0; i < poly->m; i++) {
		point_r2 q = poly->p[i];
		if (q.x < 0.0 || q.x > 1.0 || q.y < 0.0 || q.y > 1.0) {
			if (first < 0)
				first = i;
			outside++;
		}
	}
	/* The library also wants a NURBS curve's control points inside
	 * (the curve then is too, by the convex hull property). */
	int cp_first = -1;
	for (int i = 0; l->kind == DEDIT_LOOP_NURBS && i < l->npts; i++) {
		point_r2 q = l->pts[i];
		if (q.x < 0.0 || q.x > 1.0 || q.y < 0.0 || q.y > 1.0) {
			if (cp_first < 0)
				cp_first = i;
			outside++;
		}
	}
	if (outside > 0) {
		gboolean on_curve = first >= 0;
		DeditProblem *p = add_problem(out, DEDIT_PROBLEM_OUTSIDE_SQUARE,
		    l->id, on_curve ? poly->src[first] : cp_first,
		    on_curve ? poly->p[first] : l->pts[cp_first]);
		p->message = g_strdup_printf(
		    ngettext("Curve %u leaves the unit square (%d point "
		             "outside).",
		        "Curve %u leaves the unit square (%d points "
		        "outside).",
		        outside),
		    l->id, outside);
	}
}

/* For segments of one polygon that follow each other (s then t): do they
 * overlap more than in their shared point, i.e. does the polygon fold
 * back on itself? */
static gboolean
folds_back(point_r2 a, point_r2 b, point_r2 c)
{
	return dedit_geom_orient(a, b, c) == 0
	    && (c.x - b.x) * (a.x - b.x) + (c.y - b.y) * (a.y - b.y) > 0.0;
}

/* A curve passing through a vertex of another meets both segments at
 * that vertex: is this meeting of loops a and b such a repeat? */
static gboolean
already_reported(const Report *r, guint a, guint b, point_r2 at)
{
	for (guint i = r->out->len; i-- > 0;) {
		const DeditProblem *p = g_ptr_array_index(r->out, i);
		if (p->kind < DEDIT_PROBLEM_SELF_INTERSECTION)
			break; /* the point checks come first */
		guint other = p->other ? p->other : p->loop;
		if (p->loop == a && other == b
		    && fabs(p->where.x - at.x) <= 1e-12
		    && fabs(p->where.y - at.y) <= 1e-12)
			return TRUE;
	}
	return FALSE;
}

/* Report that segment lo meets segment hi at `at` (lo's polygon comes
 * first), unless the pair has had its share or this is a repeat. */
static void
report_meeting(Report *r, const Seg *lo, const Seg *hi, point_r2 at)
{
	gpointer key
	    = GSIZE_TO_POINTER((gsize)lo->poly * r->npolys + (gsize)hi->poly);
	int count = GPOINTER_TO_INT(g_hash_table_lookup(r->pair_count, key));
	const Poly *pl = &r->polys[lo->poly], *ph = &r->polys[hi->poly];

	if (count >= DEDIT_VALIDATE_MAX_PER_PAIR
	    || already_reported(r, pl->loop->id, ph->loop->id, at))
		return;
	g_hash_table_insert(r->pair_count, key, GINT_TO_POINTER(count + 1));
	r->crossings++;
	DeditProblemKind kind = lo->poly == hi->poly
	    ? DEDIT_PROBLEM_SELF_INTERSECTION
	    : DEDIT_PROBLEM_LOOPS_CROSS;
	DeditProblem *p
	    = add_problem(r->out, kind, pl->loop->id, pl->src[lo->k], at);
	p->other_index = ph->src[hi->k];
	if (kind == DEDIT_PROBLEM_LOOPS_CROSS) {
		p->other = ph->loop->id;
		p->message
		    = g_strdup_printf(_("Curves %u and %u cross or touch."),
		        pl->loop->id, ph->loop->id);
	} else
		p->message = g_strdup_printf(_("Curve %u crosses or touches "
		                               "itself."),
		    pl->loop->id);
}

/* Test one pair of segments and report a meeting. */
static void
test_pair(Report *r, const Seg *s, const Seg *t)
{
	const Poly *ps = &r->polys[s->poly], *pt = &r->polys[t->poly];
	point_r2 a = ps->p[s->k], b = ps->p[(s->k + 1) % ps->m];
	point_r2 c = pt->p[t->k], d = pt->p[(t->k + 1) % pt->m];
	gboolean meet;

	if (s->poly == t->poly && (t->k == (s->k + 1) % ps->m))
		meet = folds_back(a, b, d);
	else if (s->poly == t->poly && (s->k == (t->k + 1) % ps->m))
		meet = folds_back(c, d, b);
	else
		meet = dedit_geom_segments_meet(a, b, c, d);
	if (!meet || r->crossings >= DEDIT_VALIDATE_MAX_CROSSINGS)
		return;

	const Seg *lo = s->poly <= t->poly ? s : t, *hi = lo == s ? t : s;
	report_meeting(r, lo, hi, dedit_geom_meeting_point(a, b, c, d));
}

/* The grid: cells x cells over the box (x0, y0) + size. */
typedef struct {
	int cells;
	double x0, y0, sx, sy;
	int *start; /* [cells * cells + 1]: where each cell's list starts */
	int *items; /* segment numbers, cell by cell */
} Grid;

static int
cell_of(const Grid *g, double v, double v0, double s)
{
	int c = s > 0.0 ? (int)((v - v0) / s * g->cells) : 0;

	return CLAMP(c, 0, g->cells - 1);
}

/* Bucket the segments (a counting pass, then a filling pass). */
static void
grid_fill(Grid *g, const Seg *segs, int n)
{
	int ncell = g->cells * g->cells;
	int *fill = g_new0(int, ncell + 1);

	g->start = g_new0(int, ncell + 1);
	for (int pass = 0; pass < 2; pass++) {
		for (int i = 0; i < n; i++) {
			int cx0 = cell_of(g, segs[i].x0, g->x0, g->sx);
			int cx1 = cell_of(g, segs[i].x1, g->x0, g->sx);
			int cy0 = cell_of(g, segs[i].y0, g->y0, g->sy);
			int cy1 = cell_of(g, segs[i].y1, g->y0, g->sy);
			for (int cy = cy0; cy <= cy1; cy++)
				for (int cx = cx0; cx <= cx1; cx++) {
					int c = cy * g->cells + cx;
					if (pass == 0)
						g->start[c + 1]++;
					else
						g->items[g->start[c]
						    + fill[c]++]
						    = i;
				}
		}
		if (pass == 0) {
			for (int c = 0; c < ncell; c++)
				g->start[c + 1] += g->start[c];
			g->items = g_new(int, MAX(g->start[ncell], 1));
		}
	}
	g_free(fill);
}

static void
find_crossings(Report *r, const Seg *segs, int n)
{
	Grid g = { 0 };
	double x1 = -INFINITY, y1 = -INFINITY;

	g.x0 = g.y0 = INFINITY;
	for (int i = 0; i < n; i++) {
		g.x0 = fmin(g.x0, segs[i].x0);
		g.y0 = fmin(g.y0, segs[i].y0);
		x1 = fmax(x1, segs[i].x1);
		y1 = fmax(y1, segs[i].y1);
	}
	g.sx = x1 - g.x0;
	g.sy = y1 - g.y0;
	g.cells = CLAMP((int)ceil(sqrt((double)n)), 1, 512);
	grid_fill(&g, segs, n);
	for (int c = 0; c < g.cells * g.cells; c++) {
		for (int i = g.start[c]; i < g.start[c + 1]; i++) {
			for (int j = i + 1; j < g.start[c + 1]; j++) {
				const Seg *s = &segs[g.items[i]],
				          *t = &segs[g.items[j]];
				if (s->x1 < t->x0 || t->x1 < s->x0
				    || s->y1 < t->y0 || t->y1 < s->y0)
					continue;
				/* Test each pair in one cell only. */
				int cx = cell_of(
				    &g, fmax(s->x0, t->x0), g.x0, g.sx);
				int cy = cell_of(
				    &g, fmax(s->y0, t->y0), g.y0, g.sy);
				if (cy * g.cells + cx == c)
					test_pair(r, s, t);
			}
		}
	}
	g_free(g.start);
	g_free(g.items);
}

static int
by_kind_loop(gconstpointer pa, gconstpointer pb)
{
	const DeditProblem *a = *(DeditProblem *const *)pa;
	const DeditProblem *b = *(DeditProblem *const *)pb;

	if (a->kind != b->kind)
		return a->kind < b->kind ? -1 : 1;
	if (a->loop != b->loop)
		return a->loop < b->loop ? -1 : 1;
	if (a->other != b->other)
		return a->other < b->other ? -1 : 1;
	return (a->index > b->index) - (a->index < b->index);
}

/* Segments of every polygon with at least 3 points. */
static Seg *
collect_segments(const Poly *polys, int n, int *nsegs)
{
	int total = 0, k = 0;

	for (int i = 0; i < n; i++)
		total += polys[i].m >= 3 ? polys[i].m : 0;
	Seg *segs = g_new(Seg, MAX(total, 1));
	for (int i = 0; i < n; i++) {
		const Poly *p = &polys[i];
		for (int j = 0; j < p->m && p->m >= 3; j++) {
			point_r2 a = p->p[j], b = p->p[(j + 1) % p->m];
			segs[k++]
			    = (Seg) { i, j, fmin(a.x, b.x), fmin(a.y, b.y),
				      fmax(a.x, b.x), fmax(a.y, b.y) };
		}
	}
	*nsegs = total;
	return segs;
}

GPtrArray *
dedit_model_validate(const DeditModel *model)
{
	int n = dedit_model_n_loops(model), nsegs = 0;
	Poly *polys = g_new0(Poly, MAX(n, 1));
	Report r = { 0 };

	r.out = g_ptr_array_new_with_free_func((GDestroyNotify)problem_free);
	for (int i = 0; i < n; i++) {
		make_poly(&polys[i], dedit_model_loop_nth(model, i));
		check_points(r.out, &polys[i]);
		check_outside(r.out, &polys[i]);
	}
	Seg *segs = collect_segments(polys, n, &nsegs);
	r.polys = polys;
	r.npolys = (gsize)MAX(n, 1);
	r.pair_count = g_hash_table_new(g_direct_hash, g_direct_equal);
	if (nsegs > 0)
		find_crossings(&r, segs, nsegs);
	g_hash_table_unref(r.pair_count);
	g_free(segs);
	for (int i = 0; i < n; i++) {
		g_free(polys[i].p);
		g_free(polys[i].src);
	}
	g_free(polys);
	g_ptr_array_sort(r.out, by_kind_loop);
	return r.out;
}

gboolean
dedit_model_is_valid(const DeditModel *model)
{
	GPtrArray *problems = dedit_model_validate(model);
	gboolean ok = problems->len == 0;

	g_ptr_array_unref(problems);
	return ok;
}

/* Whether a problem keeps the document out of a .tree file (see
 * dedit_model_save_verdict). */
static gboolean
blocks_save(const DeditProblem *p)
{
	return p->kind == DEDIT_PROBLEM_TOO_FEW_POINTS
	    || p->kind == DEDIT_PROBLEM_NOT_CLOSED
	    || p->kind == DEDIT_PROBLEM_OUTSIDE_SQUARE;
}

DeditSaveVerdict
dedit_model_save_verdict(const DeditModel *model, char **why)
{
	GPtrArray *problems = dedit_model_validate(model);
	DeditSaveVerdict v = problems->len ? DEDIT_SAVE_WARN : DEDIT_SAVE_OK;

	*why = NULL;
	for (guint i = 0; i < problems->len; i++) {
		const DeditProblem *p = g_ptr_array_index(problems, i);

		if (blocks_save(p)) {
			*why = g_strdup(p->message);
			v = DEDIT_SAVE_REFUSED;
			break;
		}
	}
	g_ptr_array_unref(problems);
	return v;
}
