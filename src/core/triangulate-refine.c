/* triangulate-refine.c - stage 2 of the trim cut: the guide's rule
 * that a grid edge meets the trims at most once, fixed by inserting
 * iso-lines (as few as cover the gaps between contacts), round by round
 * after a cut, or planned ahead from the trims' crossings with the new
 * lines.  The cut itself and the entry are in triangulate.c.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/triangulate-ctx.h"

/* ------------------------------------------------------------------
 * Stage 2: the one-contact-per-edge rule, fixed by local refinement.
 * ---------------------------------------------------------------- */

/* Vertical edges (on u-line ku, between v-lines row, row+1) come first,
 * then horizontal ones. */
static int
point_edge(const struct tri_ctx *c, const struct trim_rpt *r)
{
	if (r->ku >= 0 && r->kv < 0)
		return r->ku * (c->nv - 1) + trim_line_below(&c->av, r->y);
	if (r->kv >= 0 && r->ku < 0)
		return c->nu * (c->nv - 1) + r->kv * (c->nu - 1) +
		       trim_line_below(&c->au, r->x);
	return -1;
}

struct contact {
	int edge;
	int id;
	REAL coord;
};

/* By edge, then coord, then id: ids grow along the loops, so this is
 * the order a stable sort by edge and coord gives (contacts equal in
 * all three are alike), whatever the sort. */
static int
contact_cmp(const void *a, const void *b)
{
	const struct contact *p = a, *q = b;
	if (p->edge != q->edge)
		return p->edge < q->edge ? -1 : 1;
	if (p->coord != q->coord)
		return p->coord < q->coord ? -1 : 1;
	return (p->id > q->id) - (p->id < q->id);
}

/* Sort n elements of sz bytes (at most 32) by cmp: few (the usual
 * case) in place by insertion, many by qsort.  Inlined, so that cmp is
 * too. */
static inline __attribute__((always_inline)) void
sort_few(void *base, int n, size_t sz,
         int (*cmp)(const void *, const void *))
{
	unsigned char t[32], *b = base, *e;
	int i, j;
	if (n > 32 || sz > sizeof t) {
		qsort(base, (size_t)n, sz, cmp);
		return;
	}
	for (i = 1; i < n; i++) {
		e = b + (size_t)i * sz;
		memcpy(t, e, sz);
		for (j = i; j > 0 && cmp(e - sz, t) > 0; j--, e -= sz)
			memcpy(e, e - sz, sz);
		memcpy(e, t, sz);
	}
}

static void
sort_contacts(struct contact *ct, int n)
{
	sort_few(ct, n, sizeof *ct, contact_cmp);
}

/* Domain segment of grid edge e. */
static void
edge_segment(const struct tri_ctx *c, int e, point_r2 seg[2])
{
	int nve = c->nu * (c->nv - 1);
	if (e < nve) {
		int ku = e / (c->nv - 1), row = e % (c->nv - 1);
		seg[0].x = seg[1].x = c->U[ku];
		seg[0].y = c->V[row];
		seg[1].y = c->V[row + 1];
	} else {
		int kv = (e - nve) / (c->nu - 1), col = (e - nve) % (c->nu - 1);
		seg[0].y = seg[1].y = c->V[kv];
		seg[0].x = c->U[col];
		seg[1].x = c->U[col + 1];
	}
}

struct insertion {
	int dir;
	REAL x;
};

/* Where a new iso-line must go: strictly between two contacts. */
struct gap {
	int dir;
	REAL lo, hi;
};

/* Array p of n entries of sz bytes and room for *cap, with room for one
 * more: p itself, or p moved to twice the room (64 at first); NULL out
 * of memory (p and *cap unchanged). */
static void *
room_for_one(void *p, int n, int *cap, size_t sz)
{
	int c = *cap ? 2 * *cap : 64;
	if (n < *cap)
		return p;
	if (!(p = realloc(p, (size_t)c * sz)))
		return NULL;
	*cap = c;
	return p;
}

static int
add_insertion(struct check_state *s, int dir, REAL x)
{
	struct insertion *p = room_for_one(s->ins, s->nins, &s->capins,
	                                   sizeof *p);
	if (!p)
		return -1;
	s->ins = p;
	s->ins[s->nins].dir = dir;
	s->ins[s->nins].x = x;
	s->nins++;
	return 0;
}

/* Count the contacts of every edge: a run of consecutive points on the
 * same edge (a trim running along it) is one contact.  Returns the
 * number of edges with more than one (usually none: then the scans for
 * them are skipped). */
static int
count_contacts(struct tri_ctx *c, struct check_state *s)
{
	int k, i, nbad = 0;
	for (i = 0; i < c->nrp; i++)
		c->rp_edge[i] = point_edge(c, &c->rp[i]);
	for (k = 0; k < c->loops->nloops; k++) {
		int f = c->loop_first[k], n = c->loop_n[k];
		const int *re = c->rp_edge + f;
		int pe = n > 0 ? re[n - 1] : -1;
		for (i = 0; i < n; i++) {
			int e = re[i];
			if (e >= 0 && e != pe && ++s->count[e] == 2)
				nbad++;
			pe = e;
		}
	}
	return nbad;
}

/* Contacts on bad edges, numbered, for placing the new iso-lines. */
static int
collect_bad(struct tri_ctx *c, struct check_state *s, int nbad)
{
	int k, i, id = 0, nct = 0;
	if (nbad == 0)
		return 0;
	for (i = 0; i < c->nrp; i++)
		if (c->rp_edge[i] >= 0 && s->count[c->rp_edge[i]] > 1)
			nct++;
	if (nct + 1 > s->capct) {
		free(s->ct);
		s->capct = nct + 1 + nct / 2;
		s->ct = malloc((size_t)s->capct * sizeof *s->ct);
		if (!s->ct) {
			s->capct = 0;
			return -1;
		}
	}
	for (k = 0; k < c->loops->nloops; k++) {
		int f = c->loop_first[k], n = c->loop_n[k];
		int pe = n > 0 ? c->rp_edge[f + n - 1] : -1; /* the last's */
		for (i = 0; i < n; pe = c->rp_edge[f + i], i++) {
			int e = c->rp_edge[f + i];
			const struct trim_rpt *r = &c->rp[f + i];
			if (e < 0 || s->count[e] <= 1)
				continue;
			if (e != pe)
				id++;
			s->ct[s->nct].edge = e;
			s->ct[s->nct].id = id;
			s->ct[s->nct].coord = r->ku >= 0 ? r->y : r->x;
			s->nct++;
		}
	}
	sort_contacts(s->ct, s->nct);
	return 0;
}

static int
add_gap(struct check_state *s, int dir, REAL lo, REAL hi)
{
	struct gap *p = room_for_one(s->gap, s->ngap, &s->capgap, sizeof *p);
	if (!p)
		return -1;
	s->gap = p;
	s->gap[s->ngap].dir = dir;
	s->gap[s->ngap].lo = lo;
	s->gap[s->ngap].hi = hi;
	s->ngap++;
	return 0;
}

/* The gaps of the sorted contacts s->ct: between consecutive ones on
 * one edge (and not of one run along it); an edge of a u-line (below
 * nve) needs a v-line and vice versa. */
static int
gaps_of_contacts(struct check_state *s, int nve)
{
	int i;
	for (i = 0; i + 1 < s->nct; i++) {
		const struct contact *a = &s->ct[i], *b = &s->ct[i + 1];
		if (a->edge != b->edge || a->id == b->id ||
		    !(a->coord < b->coord))
			continue;
		if (add_gap(s, a->edge < nve ? 1 : 0, a->coord, b->coord))
			return -1;
	}
	return 0;
}

/* The gaps between consecutive contacts of each bad edge, each of which
 * needs a new iso-line (a vertical edge a v-line, and vice versa). */
static int
collect_gaps(struct tri_ctx *c, struct check_state *s)
{
	s->ngap = 0;
	return gaps_of_contacts(s, c->nu * (c->nv - 1));
}

/* By direction, then upper end, then lower end (a total order, so the
 * lines do not depend on the sort). */
static int
gap_cmp(const void *a, const void *b)
{
	const struct gap *p = a, *q = b;
	if (p->dir != q->dir)
		return p->dir - q->dir;
	if (p->hi != q->hi)
		return p->hi < q->hi ? -1 : 1;
	return (p->lo > q->lo) - (p->lo < q->lo);
}

static void
sort_gaps(struct gap *g, int n)
{
	sort_few(g, n, sizeof *g, gap_cmp);
}

/* Whether the gaps' common part (lo, hi) keeps at least half of gap g:
 * a line shared by gaps then stays as far from their contacts as half
 * the midpoint rule would put it, so sharing makes no thin cells. */
static int
keeps_half(REAL lo, REAL hi, const struct gap *g)
{
	return hi - lo >= 0.5 * (g->hi - g->lo);
}

/* One iso-line for as many gaps as it can split: the gaps sorted by
 * upper end, each line goes through the common part of the run of gaps
 * that the first of them overlaps (the greedy cover of intervals by
 * points, which needs the fewest lines), at its middle; a gap that would
 * shrink the common part below half its own or the first gap's width
 * starts a run of its own.  Lines the rounds do not need are cells and
 * triangles the mesh does not need. */
static int
stab_gaps(struct check_state *s)
{
	int i = 0, j;
	sort_gaps(s->gap, s->ngap);
	while (i < s->ngap) {
		const struct gap *first = &s->gap[i];
		REAL lo = first->lo, hi = first->hi;
		for (j = i + 1; j < s->ngap && s->gap[j].dir == first->dir &&
		                s->gap[j].lo < hi; j++) {
			REAL l = s->gap[j].lo > lo ? s->gap[j].lo : lo;
			if (!keeps_half(l, hi, &s->gap[j]) ||
			    !keeps_half(l, hi, first))
				break;
			lo = l;
		}
		if (add_insertion(s, first->dir, 0.5 * (lo + hi)))
			return -1;
		i = j;
	}
	return 0;
}

/* The new iso-lines of a round, from the bad edges' contacts. */
static int
plan_insertions(struct tri_ctx *c, struct check_state *s)
{
	return collect_gaps(c, s) || stab_gaps(s) ? -1 : 0;
}

/* Loops that meet no grid line lie inside one cell: cut them by a
 * u-line through their middle. */
static int
plan_loop_splits(struct tri_ctx *c, struct check_state *s)
{
	int k, i;
	for (k = 0; k < c->loops->nloops; k++) {
		int f = c->loop_first[k], n = c->loop_n[k], meets = 0;
		REAL lo = 2.0, hi = -1.0;
		for (i = 0; i < n && !meets; i++) {
			const struct trim_rpt *r = &c->rp[f + i];
			meets = r->ku >= 0 || r->kv >= 0;
			lo = r->x < lo ? r->x : lo;
			hi = r->x > hi ? r->x : hi;
		}
		if (n > 0 && !meets && lo < hi &&
		    add_insertion(s, 0, 0.5 * (lo + hi)))
			return -1;
	}
	return 0;
}

/* The n edges with more than one contact, as domain segments. */
static int
record_bad(struct tri_ctx *c, struct check_state *s, int nedges, int n)
{
	int e;
	s->nbad = 0;
	if (n + 1 > s->capbad) {
		free(s->bad_seg);
		s->capbad = n + 1;
		s->bad_seg = malloc((size_t)s->capbad * sizeof *s->bad_seg);
		if (!s->bad_seg) {
			s->capbad = 0;
			return -1;
		}
	}
	for (e = 0; e < nedges && s->nbad < n; e++)
		if (s->count[e] > 1)
			edge_segment(c, e, s->bad_seg[s->nbad++]);
	return 0;
}

/* Cells holding more trim points than this are cut by iso-lines through
 * their middle (while _TRIM_MAXISO allows), which keeps the polygons of
 * cut cells small and their triangulation linear overall. */
#define DENSE_CELL 200

/* Room in the grid arrays for all of a round's insertions at once, so
 * that trim_tri_grid_insert() moves each array once a round, not once a
 * line.  Failing is harmless: it then grows them itself. */
static void
grid_reserve(struct tri_ctx *c, const struct check_state *s)
{
	int i, add[2] = { 0, 0 }, dir;
	for (i = 0; i < s->nins; i++)
		add[s->ins[i].dir != 0]++;
	for (dir = 0; dir < 2; dir++) {
		REAL **a = dir ? &c->g->v : &c->g->u, *p;
		int need = (dir ? c->g->nv : c->g->nu) + add[dir] + 1;
		int *cap = dir ? &c->capv : &c->capu;
		if (!add[dir] || need <= *cap)
			continue;
		p = realloc(*a, (size_t)need * sizeof *p);
		if (p) {
			*a = p;
			*cap = need;
		}
	}
}

/* The trim points inside each cell (count[row * (nu - 1) + col]): a run
 * of consecutive points off the lines lies in one cell (the cut makes
 * it so), whose lookup the run's first point does for all. */
static void
count_cell_points(const struct tri_ctx *c, int *count)
{
	int ncol = c->nu - 1, k, i;
	for (k = 0; k < c->loops->nloops; k++) {
		const struct trim_rpt *r = c->rp + c->loop_first[k];
		int cell = -1;
		for (i = 0; i < c->loop_n[k]; i++) {
			if (r[i].ku >= 0 || r[i].kv >= 0) {
				cell = -1;
				continue;
			}
			if (cell < 0)
				cell = trim_line_below(&c->av, r[i].y) * ncol +
				       trim_line_below(&c->au, r[i].x);
			count[cell]++;
		}
	}
}

/* Optional refinement of dense cells: returns 1 when lines went in. */
static int
refine_dense(struct tri_ctx *c, struct check_state *s)
{
	int ncol = c->nu - 1, ncells = ncol * (c->nv - 1), i, added = 0;
	int nin = 0;
	int *count;
	/* No cell can be dense with few points in all (the usual case). */
	for (i = 0; i < c->nrp; i++)
		nin += c->rp[i].ku < 0 && c->rp[i].kv < 0;
	if (nin <= DENSE_CELL)
		return 0;
	count = calloc((size_t)ncells + 1, sizeof *count);
	if (!count)
		return 0;
	count_cell_points(c, count);
	s->nins = 0;
	for (i = 0; i < ncells; i++) {
		int cu = i % ncol, cv = i / ncol;
		if (count[i] <= DENSE_CELL)
			continue;
		if (add_insertion(s, 0, 0.5 * (c->U[cu] + c->U[cu + 1])) ||
		    add_insertion(s, 1, 0.5 * (c->V[cv] + c->V[cv + 1])))
			break;
	}
	free(count);
	grid_reserve(c, s);
	for (i = 0; i < s->nins; i++) {
		int n = s->ins[i].dir ? c->g->nv : c->g->nu;
		if (n < c->maxiso &&
		    trim_tri_grid_insert(c, s->ins[i].dir, s->ins[i].x) == 0 &&
		    n < (s->ins[i].dir ? c->g->nv : c->g->nu))
			added = 1;
	}
	trim_tri_ctx_grid(c); /* the arrays may have moved */
	return added;
}

/* The lines planned in s->ins into the grid, in one move of its arrays;
 * 0 when all went in, else trim_tri_grid_insert()'s error (the lines
 * before the one refused are in). */
static int
insert_lines(struct tri_ctx *c, struct check_state *s)
{
	int i, rc = 0;
	grid_reserve(c, s);
	for (i = 0; i < s->nins && rc == 0; i++)
		rc = trim_tri_grid_insert(c, s->ins[i].dir, s->ins[i].x);
	trim_tri_ctx_grid(c);
	return rc;
}

/* One round of stage 2: returns 0 when the grid is valid, 1 when
 * iso-lines were inserted, or an error code. */
int
trim_tri_check_round(struct tri_ctx *c, struct check_state *s, int dense)
{
	int nedges = c->nu * (c->nv - 1) + c->nv * (c->nu - 1), rc = 0;
	int nbad;
	if (nedges + 1 > s->capcount) {
		/* Kept from round to round: the rounds add few lines. */
		free(s->count);
		s->capcount = nedges + 1 + nedges / 4;
		s->count = calloc((size_t)s->capcount, sizeof *s->count);
		if (!s->count)
			s->capcount = 0;
	} else {
		memset(s->count, 0, (size_t)(nedges + 1) * sizeof *s->count);
	}
	s->nct = 0;
	s->nins = 0;
	if (!s->count)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	nbad = count_contacts(c, s);
	if (record_bad(c, s, nedges, nbad) || collect_bad(c, s, nbad) ||
	    plan_insertions(c, s) || plan_loop_splits(c, s))
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	if (s->nins == 0) {
		rc = s->nbad ? _TRIM_ERR_GRID : 0;
		if (rc == 0 && dense && refine_dense(c, s))
			rc = 1;
		return rc;
	}
	return insert_lines(c, s) ? _TRIM_ERR_GRID : 1;
}

/* ------------------------------------------------------------------
 * Planning before the cut.  Which edges of a line the trims meet twice
 * follows from the crossings of that line alone, and the lines a round
 * inserts can only make bad edges of their own (the contacts on the
 * other lines stay, their edges only split).  So the rounds' lines are
 * found first, by scans of the sampled trims along each line, and the
 * loops are cut once, against the planned grid; the check after the
 * cut confirms the plan, and goes on by rounds where the plan stopped
 * (a crossing near a grid vertex, which the cut's snapping decides; a
 * loop inside one cell; the budget).
 * ---------------------------------------------------------------- */

#define PLAN_ROUNDS 8          /* planned rounds */
#define PLAN_BUDGET (1L << 20) /* point tests a triangulation */

static int
push_contact(struct check_state *s, int edge, int id, REAL coord)
{
	struct contact *p = room_for_one(s->ct, s->nct, &s->capct, sizeof *p);
	if (!p)
		return -1;
	s->ct = p;
	s->ct[s->nct].edge = edge;
	s->ct[s->nct].id = id;
	s->ct[s->nct].coord = coord;
	s->nct++;
	return 0;
}

/* A contact at coord along a line whose perpendicular lines are a, on
 * the edge between the line below coord and the next (edges numbered
 * along the one line); run: it continues the last one (a trim along the
 * line).  -1 within 2 SNAP of a grid vertex (no plan then) or out of
 * memory. */
static int
plan_contact(struct check_state *s, const struct trim_axis *a, REAL coord,
             int run)
{
	int k = trim_line_below(a, coord);
	if (coord - a->X[k] <= 2 * SNAP ||
	    (k + 1 < a->n && a->X[k + 1] - coord <= 2 * SNAP))
		return -1;
	return push_contact(s, k,
	                    run && s->nct > 0 ? s->ct[s->nct - 1].id : s->nct,
	                    coord);
}

/* Which side of x coordinate a is: -1, 1, or 0 within 2 SNAP (where the
 * cut puts the point on the line). */
static inline int
plan_side(REAL a, REAL x)
{
	return a < x - 2 * SNAP ? -1 : (a > x + 2 * SNAP ? 1 : 0);
}

/* Planning scans the loops in chunks of this many points, each with its
 * extent (and its last segment's end): a line skips every chunk it does
 * not pass through, which is most of a loop. */
#define PLAN_CHUNK 8

static int
chunks_of(int n)
{
	return (n + PLAN_CHUNK - 1) / PLAN_CHUNK;
}

/* The contacts of one loop with line x of direction dir (0: u = x):
 * its points on the line, and the crossings of its segments, in the
 * loop's order; cbox: the extents of its chunks.  A chunk the line
 * misses by 4 SNAP has its points, and the next chunk's first, on one
 * side beyond 2 SNAP: no contact, no crossing, and the scan goes on
 * from that side.  Inlined for each direction: the inner loop of the
 * planning. */
static inline __attribute__((always_inline)) int
loop_contacts(struct tri_ctx *c, struct check_state *s, int dir, REAL x,
              const point_r2 *pt, int n, const REAL (*cbox)[4])
{
	const struct trim_axis *a = dir ? &c->au : &c->av;
	int i, i0, sp = plan_side(dir ? pt[0].y : pt[0].x, x), on = 0;
	for (i0 = 0; i0 < n; i0 += PLAN_CHUNK, cbox++) {
		const REAL *b = *cbox + 2 * dir;
		int end = i0 + PLAN_CHUNK < n ? i0 + PLAN_CHUNK : n;
		if (x < b[0] - 4 * SNAP || x > b[1] + 4 * SNAP) {
			sp = x < b[0] ? 1 : -1;
			on = 0;
			continue;
		}
		for (i = i0; i < end; i++) {
			const point_r2 *p = &pt[i];
			const point_r2 *q = &pt[i + 1 < n ? i + 1 : 0];
			REAL qa = dir ? q->y : q->x;
			int sq = plan_side(qa, x);
			if (sp == 0 && plan_contact(s, a, dir ? p->x : p->y, on))
				return -1;
			on = sp == 0;
			if (sp * sq < 0) {
				REAL pa = dir ? p->y : p->x;
				REAL pb = dir ? p->x : p->y, qb = dir ? q->x : q->y;
				REAL y = pb + (x - pa) * ((qb - pb) / (qa - pa));
				if (plan_contact(s, a, y, 0))
					return -1;
			}
			sp = sq;
		}
	}
	return 0;
}

/* Grow box b (x min, x max, y min, y max) by p. */
static void
box_add(REAL b[4], const point_r2 *p)
{
	b[0] = p->x < b[0] ? p->x : b[0];
	b[1] = p->x > b[1] ? p->x : b[1];
	b[2] = p->y < b[2] ? p->y : b[2];
	b[3] = p->y > b[3] ? p->y : b[3];
}

static void
box_empty(REAL b[4])
{
	b[0] = b[2] = HUGE_VAL;
	b[1] = b[3] = -HUGE_VAL;
}

/* The extents, once a triangulation: s->box[k] of loop k, then the
 * loops' chunks in order (each with the point after it).  -1 out of
 * memory. */
static int
loop_boxes(struct tri_ctx *c, struct check_state *s)
{
	const struct trim_loops *L = c->loops;
	size_t nbox = (size_t)L->nloops + 1;
	REAL (*cb)[4];
	int k, i;
	if (s->box)
		return 0;
	for (k = 0; k < L->nloops; k++)
		nbox += (size_t)chunks_of(L->loop[k].n);
	if (!(s->box = malloc(nbox * sizeof *s->box)))
		return -1;
	cb = s->box + L->nloops;
	for (k = 0; k < L->nloops; k++) {
		const point_r2 *pt = L->pt + L->loop[k].first;
		int n = L->loop[k].n;
		box_empty(s->box[k]);
		for (i = 0; i < n; i++) {
			if (i % PLAN_CHUNK == 0)
				box_empty(*cb);
			box_add(s->box[k], &pt[i]);
			box_add(*cb, &pt[i]);
			if (i % PLAN_CHUNK == PLAN_CHUNK - 1 || i == n - 1)
				box_add(*cb++, &pt[i + 1 < n ? i + 1 : 0]);
		}
	}
	return 0;
}

/* The contacts of line x of direction dir with the loops it passes
 * through (within 4 SNAP of their extent). */
static inline __attribute__((always_inline)) int
line_contacts(struct tri_ctx *c, struct check_state *s, int dir, REAL x)
{
	const struct trim_loops *L = c->loops;
	const REAL (*cb)[4] = (const REAL (*)[4])s->box + L->nloops;
	int k;
	for (k = 0; k < L->nloops; cb += chunks_of(L->loop[k].n), k++) {
		const REAL *b = s->box[k] + 2 * dir;
		if (L->loop[k].n >= 3 && x >= b[0] - 4 * SNAP &&
		    x <= b[1] + 4 * SNAP &&
		    loop_contacts(c, s, dir, x, L->pt + L->loop[k].first,
		                  L->loop[k].n, cb))
			return -1;
	}
	return 0;
}

/* The gaps of line x of direction dir with the trims (added to s->gap);
 * -1 when there is no plan to be had. */
static int
line_gaps(struct tri_ctx *c, struct check_state *s, int dir, REAL x)
{
	if (dir ? line_contacts(c, s, 1, x) : line_contacts(c, s, 0, x))
		return -1;
	sort_contacts(s->ct, s->nct);
	/* edges are numbered per line: a u-line's need v-lines */
	return gaps_of_contacts(s, dir ? 0 : INT_MAX);
}

/* The rounds after the lines s->ins went in: their gaps, the lines for
 * those, and so on, while the plan holds and the budget allows. */
void
trim_tri_plan_rounds(struct tri_ctx *c, struct check_state *s)
{
	long budget = PLAN_BUDGET;
	int round, i;
	if (loop_boxes(c, s))
		return;
	for (round = 0; round < PLAN_ROUNDS && s->nins > 0; round++) {
		budget -= (long)s->nins * c->loops->npts;
		if (budget < 0)
			return;
		s->ngap = 0;
		for (i = 0; i < s->nins; i++) {
			s->nct = 0;
			if (line_gaps(c, s, s->ins[i].dir, s->ins[i].x))
				return;
		}
		s->nins = 0;
		if (stab_gaps(s) || insert_lines(c, s))
			return;
	}
}

/* A grid of few lines is planned whole before the first cut: scanning
 * the trims along each line costs less than a round.  On bigger grids
 * the first round's cut and check find the bad edges (at a cost that
 * does not grow with the lines), and the rounds after it are planned. */
#define PLAN_FIRST_LINES 8

void
trim_tri_plan_grid(struct tri_ctx *c, struct check_state *s)
{
	int i;
	if (c->nu + c->nv > PLAN_FIRST_LINES)
		return;
	s->nins = 0;
	for (i = 0; i < c->nu + c->nv; i++)
		if (add_insertion(s, i >= c->nu,
		                  i < c->nu ? c->U[i] : c->V[i - c->nu]))
			return;
	trim_tri_plan_rounds(c, s);
}

/* Hand the bad edges (recorded in the coordinates of the grid they were
 * found in) to the caller. */
int
trim_tri_fail_grid(struct check_state *s, struct trim_tri_result *res,
                   int rounds)
{
	res->bad = s->bad_seg ? s->bad_seg : malloc(sizeof *res->bad);
	res->nbad = s->nbad;
	s->bad_seg = NULL;
	s->capbad = 0;
	return trim_error_set(_TRIM_ERR_GRID,
	                      "no valid grid: %d grid edge%s still meet%s the "
	                      "trimming curves more than once after %d "
	                      "refinement round%s (which insert at most %d "
	                      "iso-lines a direction)",
	                      s->nbad, s->nbad == 1 ? "" : "s",
	                      s->nbad == 1 ? "s" : "", rounds,
	                      rounds == 1 ? "" : "s", _TRIM_MAXISO);
}

void
trim_tri_check_free(struct check_state *s)
{
	free(s->ins);
	free(s->gap);
	free(s->box);
	free(s->count);
	free(s->ct);
	free(s->bad_seg);
}
