/* triangulate.c - cutting the trims at the grid and refining the grid;
 * the domain mesh is assembled in triangulate-mesh.c.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Stages:
 *  1. cut: every trim segment is walked through the grid cells.  Which
 *     side of a grid vertex the segment passes is an exact orientation
 *     test, so the crossings come in the true order; each crossing gets
 *     the grid line's coordinate exactly and the other one rounded but
 *     clamped into the open grid edge it crosses (or is the grid vertex
 *     itself when the segment passes through it).  Consecutive points
 *     are then always in one closed cell.
 *  2. check: a grid edge met by the trims at more than one place, or a
 *     loop that meets no grid line, gets iso-lines inserted between the
 *     contacts (the guide's _TRIM_ERR_GRID rule, fixed locally instead of
 *     failing), one line for as many such gaps as it can split; repeat
 *     from 1, cutting again only the pieces of trim near the inserted
 *     lines.  The rounds are planned ahead from the trims' crossings
 *     with the new lines (before the first cut on a grid of few lines),
 *     so that the cut usually meets the final grid at once.
 *  3. mesh (triangulate-mesh.c): points on grid edges are shared by the
 *     two cells of the edge; cells with chains are clipped
 *     (triangulate-cell.c), cells without inherit active/removed from a
 *     neighbour, by flood fill.
 * Every stage is linear in grid cells plus trim points (sorting is by
 * buckets), so the whole is.
 */
#include "config.h"

#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/grid.h"
#include "core/predicates.h"
#include "core/triangulate-cut.h"

#define MAX_ROUNDS 40 /* grid refinement rounds before giving up */

/* Points closer than this to a grid line are moved onto it (trim points
 * and crossings alike), and a segment passing closer than this to a grid
 * vertex passes through it.  Exact predicates alone would keep the
 * topology right, but leave triangles of width 1e-17 where real data
 * puts a trim at 0.3 and a grid line at 0.30000000000000004.  The unit
 * square's grid lines are at least 1/_TRIM_MAXISO apart, so moving by
 * 1e-12 changes no decision that matters and the trims by far less than
 * any tolerance. */
#define SNAP 1e-12

struct tri_ctx {
	const struct trim_loops *loops;
	Grid_par_t *g;
	int maxiso; /* line limit per direction for the refinement */
	const REAL *U, *V; /* 0-based views of g->u, g->v */
	int nu, nv;
	int capu, capv;    /* room of g->u, g->v (entries, with [0]) */
	struct trim_rpt *rp;
	int nrp, caprp;
	int *loop_first, *loop_n; /* refined loops */
	int *rp_edge;             /* edge of each refined point, or -1 */
	int caprp_edge;
	struct trim_axis au, av;       /* lookups on U and V */
	/* For cutting again after a refinement round: where each trim
	 * point's piece starts in rp, a second buffer, and the grid the
	 * pieces were cut against. */
	int *pt_rp;               /* [loops->npts] */
	struct trim_rpt *rp2;
	int caprp2;
	REAL *old;                /* old U (onu values), then old V */
	int onu, onv, capold;
	int *rbuf;                /* recut_loops()'s tables */
	int caprbuf;
};

/* ------------------------------------------------------------------
 * Grid lookups.
 * ---------------------------------------------------------------- */

static void
axis_set(struct trim_axis *a, const REAL *X, int n)
{
	int b, k = 0, nb = 4 * n;
	int *lut = a->lut;
	a->X = X;
	a->n = n;
	if (nb + 1 > a->cap) {
		/* Room for a few more lines: the refinement rounds add
		 * some, and each would otherwise move the table. */
		int cap = nb + 1 + 64;
		lut = realloc(a->lut, (size_t)cap * sizeof *lut);
		if (!lut) {
			free(a->lut);
			a->lut = NULL;
			a->nb = a->cap = 0;
			return;
		}
		a->cap = cap;
	}
	a->lut = lut;
	a->nb = nb;
	/* Line k - 1 for the buckets from the last one's end up to line
	 * k's first, b >= X[k] nb: a fill by lines, not a search a bucket.
	 * Rounding here moves no answer, only the start of the search. */
	for (b = 0, k = 1; k < n; k++) {
		REAL t = X[k] * nb;
		int e = t > 0.0 ? (t < nb + 1 ? (int)t : nb + 1) : 0;
		if (e <= nb && (REAL)e < t)
			e++;
		while (b < e)
			lut[b++] = k - 1;
	}
	while (b <= nb)
		lut[b++] = n - 1;
}

static void
ctx_grid(struct tri_ctx *c)
{
	c->U = c->g->u + 1;
	c->V = c->g->v + 1;
	c->nu = c->g->nu;
	c->nv = c->g->nv;
	axis_set(&c->au, c->U, c->nu);
	axis_set(&c->av, c->V, c->nv);
}

/* Insert iso-value x into direction dir of the grid, keeping it sorted
 * (no-op when a line lies within SNAP of it: the midpoints planned for
 * two edges can differ by an ulp, and two lines that close would make a
 * row of cells 1e-17 wide; the one line splits both edges' contacts,
 * which lie much further apart).  _TRIM_ERR_GRID beyond c->maxiso
 * lines: the guide's _TRIM_MAXISO, or for a grid already cut into
 * sub-cells beyond that, its own count plus _TRIM_MAXISO. */
static int
grid_insert(struct tri_ctx *c, int dir, REAL x)
{
	REAL **a = dir ? &c->g->v : &c->g->u, *p;
	int *n = dir ? &c->g->nv : &c->g->nu, k, j;
	int *cap = dir ? &c->capv : &c->capu;
	k = trim_index_below(*a + 1, *n, x);
	if (x - (*a)[k + 1] <= SNAP || (k + 1 < *n && (*a)[k + 2] - x <= SNAP))
		return 0;
	if (*n >= c->maxiso || !(x > 0.0 && x < 1.0))
		return _TRIM_ERR_GRID;
	if (*n + 2 > *cap) {
		p = realloc(*a, (size_t)(*n + 2) * sizeof *p);
		if (!p)
			return _TRIM_ERR_GRID;
		*a = p;
		*cap = *n + 2;
	}
	p = *a;
	for (j = *n; j > k + 1; j--)
		p[j + 1] = p[j];
	p[k + 2] = x;
	(*n)++;
	return 0;
}

/* ------------------------------------------------------------------
 * Stage 1: cutting the loops at the grid lines.
 * ---------------------------------------------------------------- */

static int __attribute__((noinline))
grow_rp(struct tri_ctx *c)
{
	/* First room for the trim points and a quarter more for the
	 * crossings, which is usually enough: small cases stay small and
	 * big ones rarely copy. */
	int cap = c->caprp ? 2 * c->caprp
	                   : c->loops->npts + c->loops->npts / 4 + 64;
	struct trim_rpt *p = realloc(c->rp, (size_t)cap * sizeof *p);
	if (!p)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "out of memory cutting trims");
	c->rp = p;
	c->caprp = cap;
	return 0;
}

static inline int
push_rp(struct tri_ctx *c, REAL x, REAL y, int ku, int kv)
{
	if (c->nrp == c->caprp && grow_rp(c))
		return _TRIM_ERR_GENERIC;
	c->rp[c->nrp].x = x;
	c->rp[c->nrp].y = y;
	c->rp[c->nrp].ku = ku;
	c->rp[c->nrp].kv = kv;
	c->nrp++;
	return 0;
}

/* Clamp x into the open interval (lo, hi), which holds the exact value.
 * A value already inside is returned as it is (the usual case), without
 * the two nextafter() calls the clamp needs. */
static REAL
clamp_open(REAL x, REAL lo, REAL hi)
{
	REAL l, h;
	if (x > lo && x < hi)
		return x;
	l = nextafter(lo, hi), h = nextafter(hi, lo);
	return x < l ? l : (x > h ? h : x);
}

/* The next iso-line index moving in direction s from a point on line
 * on (or -1) whose coordinate has trim_line_below() = below. */
static int
next_line(int below, int on, int s)
{
	if (on >= 0)
		return on + s;
	return s > 0 ? below + 1 : below;
}

/* Which line segment P->Q meets first when both the u-line x = ux and
 * the v-line y = vy lie ahead (sxy: product of its direction signs):
 * 1 the u-line, 2 the v-line, 3 both at once (through the grid vertex,
 * or within SNAP of it). */
static int
first_line(const struct trim_rpt *P, const struct trim_rpt *Q, REAL ux,
           REAL vy, int sxy)
{
	REAL dx = Q->x - P->x, dy = Q->y - P->y;
	REAL det = dx * (vy - P->y) - dy * (ux - P->x);
	int o;
	if (fabs(det) <= SNAP * sqrt(dx * dx + dy * dy))
		return 3;
	o = trim_orient2d(P->x, P->y, Q->x, Q->y, ux, vy) * sxy;
	return o > 0 ? 1 : (o < 0 ? 2 : 3);
}

/* Emit the crossings of segment P->Q with the grid, in order. */
static int
cut_segment_lines(struct tri_ctx *c, const struct trim_rpt *P,
                  const struct trim_rpt *Q, const int below[2])
{
	const REAL *U = c->U, *V = c->V;
	int sx = (Q->x > P->x) - (Q->x < P->x), sy = (Q->y > P->y) - (Q->y < P->y);
	int iu = sx ? next_line(below[0], P->ku, sx) : 0;
	int iv = sy ? next_line(below[1], P->kv, sy) : 0;
	for (;;) {
		int uok = sx > 0 ? iu < c->nu && U[iu] < Q->x
		                 : sx < 0 && iu >= 0 && U[iu] > Q->x;
		int vok = sy > 0 ? iv < c->nv && V[iv] < Q->y
		                 : sy < 0 && iv >= 0 && V[iv] > Q->y;
		int kind, rc; /* 1: u-line first, 2: v-line first, 3: both */
		if (!uok && !vok)
			return 0;
		kind = uok ? 1 : 2;
		if (uok && vok)
			kind = first_line(P, Q, U[iu], V[iv], sx * sy);
		if (kind == 3) {
			rc = push_rp(c, U[iu], V[iv], iu, iv);
			iu += sx;
			iv += sy;
		} else if (kind == 1) {
			REAL y = P->y;
			int kv = P->kv;
			if (sy) {
				y = P->y + (U[iu] - P->x) *
				               ((Q->y - P->y) / (Q->x - P->x));
				kv = sy > 0 ? iv - 1 : iv + 1; /* behind */
				if (fabs(y - V[kv]) <= SNAP) {
					y = V[kv];
				} else if (fabs(y - V[iv]) <= SNAP) {
					y = V[iv]; /* at the vertex ahead */
					kv = iv;
					iv += sy;
				} else {
					y = sy > 0 ? clamp_open(y, V[iv - 1], V[iv])
					           : clamp_open(y, V[iv], V[iv + 1]);
					kv = -1;
				}
			}
			rc = push_rp(c, U[iu], y, iu, kv);
			iu += sx;
		} else {
			REAL x = P->x;
			int ku = P->ku;
			if (sx) {
				x = P->x + (V[iv] - P->y) *
				               ((Q->x - P->x) / (Q->y - P->y));
				ku = sx > 0 ? iu - 1 : iu + 1; /* behind */
				if (fabs(x - U[ku]) <= SNAP) {
					x = U[ku];
				} else if (fabs(x - U[iu]) <= SNAP) {
					x = U[iu]; /* at the vertex ahead */
					ku = iu;
					iu += sx;
				} else {
					x = sx > 0 ? clamp_open(x, U[iu - 1], U[iu])
					           : clamp_open(x, U[iu], U[iu + 1]);
					ku = -1;
				}
			}
			rc = push_rp(c, x, V[iv], ku, iv);
			iv += sy;
		}
		if (rc)
			return rc;
	}
}

/* cut_segment_lines(), or nothing for a segment between two points
 * inside one cell (most segments of finely sampled trims), where it
 * would find no line ahead before Q either way.  (Below the first line
 * trim_line_below() says 0 too, and there the search would not agree.) */
static inline int
cut_segment(struct tri_ctx *c, const struct trim_rpt *P,
            const struct trim_rpt *Q, const int below[2], const int qbelow[2])
{
	if (P->ku < 0 && P->kv < 0 && Q->ku < 0 && Q->kv < 0 &&
	    below[0] == qbelow[0] && below[1] == qbelow[1] &&
	    (below[0] > 0 || (P->x >= c->U[0] && Q->x >= c->U[0])) &&
	    (below[1] > 0 || (P->y >= c->V[0] && Q->y >= c->V[0])))
		return 0;
	return cut_segment_lines(c, P, Q, below);
}

/* The grid line within SNAP of x, or -1; *below gets trim_line_below(x). */
static int
snap_line(const struct trim_axis *a, REAL x, int *below)
{
	const REAL *X = a->X;
	int n = a->n, k = trim_line_below(a, x);
	*below = k;
	if (x - X[k] <= SNAP)
		return k;
	if (k + 1 < n && X[k + 1] - x <= SNAP)
		return k + 1;
	return -1;
}

/* Point p snapped to the grid lines near it; below[] gets the lines at
 * or below its coordinates, for cut_segment. */
static void
classify(const struct tri_ctx *c, const point_r2 *p, struct trim_rpt *r,
         int below[2])
{
	r->ku = snap_line(&c->au, p->x, &below[0]);
	r->kv = snap_line(&c->av, p->y, &below[1]);
	r->x = r->ku >= 0 ? c->U[r->ku] : p->x;
	r->y = r->kv >= 0 ? c->V[r->kv] : p->y;
}

static int
cut_loops(struct tri_ctx *c)
{
	const struct trim_loops *L = c->loops;
	int k, i;
	c->nrp = 0;
	for (k = 0; k < L->nloops; k++) {
		const struct trim_loop *l = &L->loop[k];
		struct trim_rpt first, P, Q;
		int bfirst[2], bp[2], bq[2];
		c->loop_first[k] = c->nrp;
		c->loop_n[k] = 0;
		if (l->n < 3)
			continue;
		classify(c, &L->pt[l->first], &first, bfirst);
		P = first;
		bp[0] = bfirst[0], bp[1] = bfirst[1];
		for (i = 0; i < l->n; i++) {
			c->pt_rp[l->first + i] = c->nrp;
			if (push_rp(c, P.x, P.y, P.ku, P.kv))
				return _TRIM_ERR_GENERIC;
			if (i + 1 < l->n) {
				classify(c, &L->pt[l->first + i + 1], &Q, bq);
			} else {
				Q = first;
				bq[0] = bfirst[0], bq[1] = bfirst[1];
			}
			if (cut_segment(c, &P, &Q, bp, bq))
				return _TRIM_ERR_GENERIC;
			P = Q;
			bp[0] = bq[0], bp[1] = bq[1];
		}
		c->loop_n[k] = c->nrp - c->loop_first[k];
	}
	return 0;
}

/* ------------------------------------------------------------------
 * Stage 1 again, after a refinement round: only the pieces of trim
 * (a trim point and the crossings up to the next one) that come within
 * SNAP of an inserted line are cut again; every other piece met no new
 * line and no snapping decision near one, so cutting it again would
 * give the same points, and it is copied with its line indices
 * renumbered.  A round then costs the copy, not the cut.
 * ---------------------------------------------------------------- */

/* Keep the grid the current pieces were cut against. */
static int
save_grid(struct tri_ctx *c)
{
	int need = c->nu + c->nv;
	if (need > c->capold) {
		REAL *p = realloc(c->old, (size_t)need * sizeof *p);
		if (!p)
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "out of memory");
		c->old = p;
		c->capold = need;
	}
	memcpy(c->old, c->U, (size_t)c->nu * sizeof *c->old);
	memcpy(c->old + c->nu, c->V, (size_t)c->nv * sizeof *c->old);
	c->onu = c->nu;
	c->onv = c->nv;
	return 0;
}

/* map[k]: the new index of old line k.  The old lines are all still
 * there, in order. */
static void
line_map(const REAL *old, int on, const REAL *X, int n, int *map)
{
	int k, j = 0;
	for (k = 0; k < on; k++) {
		while (j < n && X[j] < old[k])
			j++;
		map[k] = j;
	}
}

/* Buckets of [0, 1] (nb of them, plus one for 1 itself) near an
 * inserted line: cnt[b] counts the marked buckets among 0..b, so an
 * interval's test is two lookups. */
static void
mark_new(const REAL *old, int on, const REAL *X, int n, int nb, int *cnt)
{
	int k, j = 0, b;
	memset(cnt, 0, (size_t)(nb + 1) * sizeof *cnt);
	for (k = 0; k < n; k++) {
		int b0, b1;
		while (j < on && old[j] < X[k])
			j++;
		if (j < on && old[j] == X[k])
			continue;
		b0 = (int)((X[k] - 2 * SNAP) * nb);
		b1 = (int)((X[k] + 2 * SNAP) * nb);
		b0 = b0 < 0 ? 0 : b0;
		b1 = b1 > nb ? nb : b1;
		for (b = b0; b <= b1; b++)
			cnt[b] = 1;
	}
	for (b = 1; b <= nb; b++)
		cnt[b] += cnt[b - 1];
}

/* Whether a marked bucket meets [lo, hi] (trims lie in [0, 1]; anything
 * else counts as near, to be cut again). */
static inline int
new_line_near(const int *cnt, int nb, REAL lo, REAL hi)
{
	int bl, bh;
	if (!(lo >= 0.0 && hi <= 1.0))
		return 1;
	bl = (int)(lo * nb);
	bh = (int)(hi * nb);
	return cnt[bh] - (bl > 0 ? cnt[bl - 1] : 0) > 0;
}

struct recut {
	const struct trim_rpt *old;
	const int *mapu, *mapv, *cntu, *cntv;
	int nbu, nbv;
};

/* The end point of the last piece cut again, classified: the next
 * piece starts there, so its classification is reused. */
struct recut_end {
	const point_r2 *q; /* NULL when the last piece was copied */
	struct trim_rpt Q;
	int bq[2];
};

/* Piece of trim segment p -> q, old points old[a .. b-1], into c->rp. */
static int
recut_piece(struct tri_ctx *c, const struct recut *r, const point_r2 *p,
            const point_r2 *q, int a, int b, struct recut_end *e)
{
	struct trim_rpt P;
	int bp[2], k;
	if (!new_line_near(r->cntu, r->nbu, p->x < q->x ? p->x : q->x,
	                   p->x < q->x ? q->x : p->x) &&
	    !new_line_near(r->cntv, r->nbv, p->y < q->y ? p->y : q->y,
	                   p->y < q->y ? q->y : p->y)) {
		for (k = a; k < b; k++) {
			const struct trim_rpt *o = &r->old[k];
			if (push_rp(c, o->x, o->y,
			            o->ku >= 0 ? r->mapu[o->ku] : -1,
			            o->kv >= 0 ? r->mapv[o->kv] : -1))
				return _TRIM_ERR_GENERIC;
		}
		e->q = NULL;
		return 0;
	}
	if (e->q == p) {
		P = e->Q;
		bp[0] = e->bq[0], bp[1] = e->bq[1];
	} else {
		classify(c, p, &P, bp);
	}
	classify(c, q, &e->Q, e->bq);
	e->q = q;
	if (push_rp(c, P.x, P.y, P.ku, P.kv))
		return _TRIM_ERR_GENERIC;
	return cut_segment(c, &P, &e->Q, bp, e->bq);
}

static int
recut_loops_with(struct tri_ctx *c, const struct recut *r)
{
	const struct trim_loops *L = c->loops;
	int k, i;
	c->nrp = 0;
	for (k = 0; k < L->nloops; k++) {
		const struct trim_loop *l = &L->loop[k];
		int end = c->loop_first[k] + c->loop_n[k];
		struct recut_end e = { NULL, { 0 }, { 0, 0 } };
		c->loop_first[k] = c->nrp;
		c->loop_n[k] = 0;
		if (l->n < 3)
			continue;
		for (i = 0; i < l->n; i++) {
			int g = l->first + i, a = c->pt_rp[g];
			int b = i + 1 < l->n ? c->pt_rp[g + 1] : end;
			c->pt_rp[g] = c->nrp;
			if (recut_piece(c, r, &L->pt[g],
			                &L->pt[i + 1 < l->n ? g + 1 : l->first],
			                a, b, &e))
				return _TRIM_ERR_GENERIC;
		}
		c->loop_n[k] = c->nrp - c->loop_first[k];
	}
	return 0;
}

/* Cut the loops against the refined grid, reusing the old pieces. */
static int
recut_loops(struct tri_ctx *c)
{
	struct recut r;
	struct trim_rpt *old = c->rp;
	int oldcap = c->caprp, rc, nbu = 4 * c->nu, nbv = 4 * c->nv, *buf;
	int need = c->onu + c->onv + nbu + nbv + 2;
	if (need > c->caprbuf) {
		/* Kept for the next round, with room for its lines. */
		free(c->rbuf);
		c->caprbuf = need + 256;
		c->rbuf = malloc((size_t)c->caprbuf * sizeof *c->rbuf);
		if (!c->rbuf) {
			c->caprbuf = 0;
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "out of memory");
		}
	}
	buf = c->rbuf;
	r.old = old;
	r.mapu = buf;
	r.mapv = buf + c->onu;
	r.cntu = buf + c->onu + c->onv;
	r.cntv = r.cntu + nbu + 1;
	r.nbu = nbu;
	r.nbv = nbv;
	line_map(c->old, c->onu, c->U, c->nu, buf);
	line_map(c->old + c->onu, c->onv, c->V, c->nv, buf + c->onu);
	mark_new(c->old, c->onu, c->U, c->nu, nbu, buf + c->onu + c->onv);
	mark_new(c->old + c->onu, c->onv, c->V, c->nv, nbv,
	         buf + c->onu + c->onv + nbu + 1);
	c->rp = c->rp2;
	c->caprp = c->caprp2;
	rc = recut_loops_with(c, &r);
	c->rp2 = old;
	c->caprp2 = oldcap;
	return rc;
}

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
	unsigned char t[32], *b = base;
	int i, j;
	if (n > 32 || sz > sizeof t) {
		qsort(base, (size_t)n, sz, cmp);
		return;
	}
	for (i = 1; i < n; i++) {
		memcpy(t, b + (size_t)i * sz, sz);
		for (j = i; j > 0 && cmp(b + (size_t)(j - 1) * sz, t) > 0; j--)
			memcpy(b + (size_t)j * sz, b + (size_t)(j - 1) * sz, sz);
		memcpy(b + (size_t)j * sz, t, sz);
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

struct check_state {
	int *count;             /* contacts per edge */
	int capcount;           /* room of count */
	struct contact *ct;     /* contacts on bad edges */
	int nct, capct;         /* kept from round to round, as are */
	int capbad;             /* bad_seg and ins */
	struct insertion *ins;
	int nins, capins;
	struct gap *gap;
	int ngap, capgap;
	REAL (*box)[4]; /* the loops' extents, for planning */
	int nbad;
	point_r2 (*bad_seg)[2]; /* the bad edges, as domain segments */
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
		for (i = 0; i < n; i++) {
			int e = c->rp_edge[f + i];
			int pe = c->rp_edge[f + (i + n - 1) % n];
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

/* The gaps of the sorted contacts s->ct[from..]: between consecutive
 * ones on one edge (and not of one run along it); an edge of a u-line
 * (below nve) needs a v-line and vice versa. */
static int
gaps_of_contacts(struct check_state *s, int from, int nve)
{
	int i;
	for (i = from; i + 1 < s->nct; i++) {
		const struct contact *a = &s->ct[i], *b = &s->ct[i + 1];
		if (a->edge != b->edge || a->id == b->id || !(a->coord < b->coord))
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
	return gaps_of_contacts(s, 0, c->nu * (c->nv - 1));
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
 * that grid_insert() moves each array once a round, not once a line.
 * Failing is harmless: grid_insert() then grows them itself. */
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
	int ncol = c->nu - 1, ncells = ncol * (c->nv - 1), i, added = 0, nin = 0;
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
		    grid_insert(c, s->ins[i].dir, s->ins[i].x) == 0 &&
		    n < (s->ins[i].dir ? c->g->nv : c->g->nu))
			added = 1;
	}
	ctx_grid(c); /* the arrays may have moved */
	return added;
}

/* One round of stage 2: returns 0 when the grid is valid, 1 when
 * iso-lines were inserted, or an error code. */
static int
check_round(struct tri_ctx *c, struct check_state *s, int dense)
{
	int nedges = c->nu * (c->nv - 1) + c->nv * (c->nu - 1), i, rc = 0;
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
	grid_reserve(c, s);
	for (i = 0; i < s->nins; i++)
		if (grid_insert(c, s->ins[i].dir, s->ins[i].x))
			return _TRIM_ERR_GRID;
	ctx_grid(c);
	return 1;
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
 * the edge e0 + the line below coord; run: it continues the last one (a
 * trim along the line).  -1 within 2 SNAP of a grid vertex (no plan
 * then) or out of memory. */
static int
plan_contact(struct check_state *s, const struct trim_axis *a, int e0,
             REAL coord, int run)
{
	int k = trim_line_below(a, coord);
	if (coord - a->X[k] <= 2 * SNAP ||
	    (k + 1 < a->n && a->X[k + 1] - coord <= 2 * SNAP))
		return -1;
	return push_contact(s, e0 + k,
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

/* The contacts of one loop with line x of direction dir (0: u = x),
 * edges numbered from e0: its points on the line, and the crossings of
 * its segments.  Inlined for each direction: the inner loop of the
 * planning. */
static inline __attribute__((always_inline)) int
loop_contacts(struct tri_ctx *c, struct check_state *s, int dir, REAL x,
              int e0, const point_r2 *pt, int n)
{
	const struct trim_axis *a = dir ? &c->au : &c->av;
	int i, sp = plan_side(dir ? pt[0].y : pt[0].x, x), on = 0;
	for (i = 0; i < n; i++) {
		const point_r2 *p = &pt[i], *q = &pt[i + 1 < n ? i + 1 : 0];
		REAL qa = dir ? q->y : q->x;
		int sq = plan_side(qa, x);
		if (sp == 0 &&
		    plan_contact(s, a, e0, dir ? p->x : p->y, on))
			return -1;
		on = sp == 0;
		if (sp * sq < 0) {
			REAL pa = dir ? p->y : p->x;
			REAL pb = dir ? p->x : p->y, qb = dir ? q->x : q->y;
			if (plan_contact(s, a, e0,
			                 pb + (x - pa) * ((qb - pb) / (qa - pa)),
			                 0))
				return -1;
		}
		sp = sq;
	}
	return 0;
}

/* Each loop's extent in x and y, once a triangulation (s->box[k]: x
 * min, x max, y min, y max): a line meets only the loops it passes
 * through.  -1 out of memory. */
static int
loop_boxes(struct tri_ctx *c, struct check_state *s)
{
	const struct trim_loops *L = c->loops;
	int k, i;
	if (s->box)
		return 0;
	s->box = malloc(((size_t)L->nloops + 1) * sizeof *s->box);
	if (!s->box)
		return -1;
	for (k = 0; k < L->nloops; k++) {
		const point_r2 *pt = L->pt + L->loop[k].first;
		REAL *b = s->box[k];
		b[0] = b[2] = HUGE_VAL;
		b[1] = b[3] = -HUGE_VAL;
		for (i = 0; i < L->loop[k].n; i++) {
			b[0] = pt[i].x < b[0] ? pt[i].x : b[0];
			b[1] = pt[i].x > b[1] ? pt[i].x : b[1];
			b[2] = pt[i].y < b[2] ? pt[i].y : b[2];
			b[3] = pt[i].y > b[3] ? pt[i].y : b[3];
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
	int k;
	for (k = 0; k < L->nloops; k++) {
		const REAL *b = s->box[k] + 2 * dir;
		if (L->loop[k].n >= 3 && x >= b[0] - 4 * SNAP &&
		    x <= b[1] + 4 * SNAP &&
		    loop_contacts(c, s, dir, x, 0, L->pt + L->loop[k].first,
		                  L->loop[k].n))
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
	return gaps_of_contacts(s, 0, dir ? 0 : INT_MAX);
}

/* The lines planned in s->ins into the grid; 0 when all went in. */
static int
insert_planned(struct tri_ctx *c, struct check_state *s)
{
	int i, rc = 0;
	grid_reserve(c, s);
	for (i = 0; i < s->nins && rc == 0; i++)
		rc = grid_insert(c, s->ins[i].dir, s->ins[i].x);
	ctx_grid(c);
	return rc;
}

/* The rounds after the lines s->ins went in: their gaps, the lines for
 * those, and so on, while the plan holds and the budget allows. */
static void
plan_rounds(struct tri_ctx *c, struct check_state *s)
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
		if (stab_gaps(s) || insert_planned(c, s))
			return;
	}
}

/* A grid of few lines is planned whole before the first cut: scanning
 * the trims along each line costs less than a round.  On bigger grids
 * the first round's cut and check find the bad edges (at a cost that
 * does not grow with the lines), and the rounds after it are planned. */
#define PLAN_FIRST_LINES 8

static void
plan_grid(struct tri_ctx *c, struct check_state *s)
{
	int i;
	if (c->nu + c->nv > PLAN_FIRST_LINES)
		return;
	s->nins = 0;
	for (i = 0; i < c->nu + c->nv; i++)
		if (add_insertion(s, i >= c->nu,
		                  i < c->nu ? c->U[i] : c->V[i - c->nu]))
			return;
	plan_rounds(c, s);
}

/* Hand the bad edges (recorded in the coordinates of the grid they were
 * found in) to the caller. */
static int
fail_grid(struct check_state *s, struct trim_tri_result *res, int rounds)
{
	res->bad = s->bad_seg ? s->bad_seg : malloc(sizeof *res->bad);
	res->nbad = s->nbad;
	s->bad_seg = NULL;
	s->capbad = 0;
	return trim_error_set(_TRIM_ERR_GRID,
	                      "no valid grid: %d grid edge%s still meet%s the "
	                      "trimming curves more than once after %d "
	                      "refinement round%s (at most %d iso-lines)",
	                      s->nbad, s->nbad == 1 ? "" : "s",
	                      s->nbad == 1 ? "s" : "", rounds,
	                      rounds == 1 ? "" : "s", _TRIM_MAXISO);
}

/* ------------------------------------------------------------------
 * Entry point.
 * ---------------------------------------------------------------- */

/* The context over grid g, with the loop tables; -1 out of memory. */
static int
ctx_init(struct tri_ctx *c, const struct trim_loops *loops, Grid_par_t *g)
{
	memset(c, 0, sizeof *c);
	c->loops = loops;
	c->g = g;
	c->capu = g->nu + 1;
	c->capv = g->nv + 1;
	c->maxiso = _TRIM_MAXISO;
	if (g->nu > _TRIM_MAXISO || g->nv > _TRIM_MAXISO)
		c->maxiso = (g->nu > g->nv ? g->nu : g->nv) + _TRIM_MAXISO;
	ctx_grid(c);
	/* loop_n lives in loop_first's block. */
	c->loop_first = malloc(2 * ((size_t)loops->nloops + 1) * sizeof(int));
	c->loop_n = c->loop_first ? c->loop_first + loops->nloops + 1 : NULL;
	c->pt_rp = malloc((size_t)(loops->npts + 1) * sizeof(int));
	return c->loop_first && c->pt_rp ? 0 : -1;
}

/* Room for the edge of every cut point (every entry is set again each
 * round, so the old array serves while it is big enough). */
static int
edge_room(struct tri_ctx *c)
{
	if (c->nrp + 1 <= c->caprp_edge)
		return 0;
	free(c->rp_edge);
	c->caprp_edge = c->nrp + 1 + c->nrp / 4;
	c->rp_edge = malloc((size_t)c->caprp_edge * sizeof *c->rp_edge);
	if (c->rp_edge)
		return 0;
	c->caprp_edge = 0;
	return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
}

/* Stages 1 and 2: cut, check, refine until the grid is valid (planned
 * ahead where it can be).  0, or the error (set). */
static int
refine(struct tri_ctx *c, struct check_state *s, struct trim_tri_result *res)
{
	int round, rc;
	plan_grid(c, s);
	for (round = 0;; round++) {
		if (round == 0 ? cut_loops(c) : recut_loops(c))
			return _TRIM_ERR_GENERIC;
		if (edge_room(c))
			return _TRIM_ERR_GENERIC;
		if (round == MAX_ROUNDS)
			return fail_grid(s, res, round);
		if (save_grid(c))
			return _TRIM_ERR_GENERIC;
		rc = check_round(c, s, round < 4);
		if (rc == 0)
			break;
		if (rc == _TRIM_ERR_GRID)
			return fail_grid(s, res, round + 1);
		if (rc != 1)
			return rc;
		plan_rounds(c, s);
	}
	res->rounds = round;
	return 0;
}

/* Free the refinement's scratch (before the mesh's arrives, or at the
 * end). */
static void
drop_scratch(struct tri_ctx *c)
{
	free(c->rp2);
	free(c->pt_rp);
	free(c->old);
	free(c->rbuf);
	c->rp2 = NULL;
	c->pt_rp = NULL;
	c->old = NULL;
	c->rbuf = NULL;
}

static void
ctx_free(struct tri_ctx *c, struct check_state *s)
{
	drop_scratch(c);
	free(c->rp);
	free(c->loop_first);
	free(c->rp_edge);
	free(c->au.lut);
	free(c->av.lut);
	free(s->ins);
	free(s->gap);
	free(s->box);
	free(s->count);
	free(s->ct);
	free(s->bad_seg);
}

int
trim_triangulate(const struct trim_loops *loops, Grid_par_t *g,
                 struct trim_tri_result *res)
{
	struct tri_ctx c;
	struct check_state s;
	int rc;
	memset(res, 0, sizeof *res);
	memset(&s, 0, sizeof s);
	if (!g || g->nu < 2 || g->nv < 2 || !g->u || !g->v)
		return trim_error_set(_TRIM_ERR_GENERIC, "invalid grid");
	if (ctx_init(&c, loops, g))
		rc = trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	else
		rc = refine(&c, &s, res);
	if (rc == 0) {
		struct trim_refined r = { c.loops, c.U, c.V, c.nu, c.nv,
			                  c.rp, c.nrp, c.loop_first, c.loop_n,
			                  c.rp_edge, &c.au, &c.av };
		drop_scratch(&c);
		rc = trim_tri_build_mesh(&r, res);
	}
	ctx_free(&c, &s);
	return rc;
}

void
trim_tri_result_clear(struct trim_tri_result *res)
{
	free(res->pt);
	free(res->tri);
	free(res->seg);
	free(res->cell_used);
	free(res->bad);
	memset(res, 0, sizeof *res);
}
