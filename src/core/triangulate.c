/* triangulate.c - cutting the trims at the grid, and the entry that
 * runs the stages; the grid's refinement is in triangulate-refine.c,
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
 *  2. check (triangulate-refine.c): a grid edge met by the trims at more
 *     than one place, or a loop that meets no grid line, gets iso-lines
 *     inserted between the contacts (the guide's _TRIM_ERR_GRID rule,
 *     fixed locally instead of failing), one line for as many such gaps
 *     as it can split; repeat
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
#include "core/triangulate-ctx.h"

#define MAX_ROUNDS 40 /* grid refinement rounds before giving up */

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

void
trim_tri_ctx_grid(struct tri_ctx *c)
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
 * lines: the grid's own count plus _TRIM_MAXISO, so that a grid which
 * already has _TRIM_MAXISO lines (or more, in sub-cells) has the same
 * room as a coarse one. */
int
trim_tri_grid_insert(struct tri_ctx *c, int dir, REAL x)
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
	c->maxiso = (g->nu > g->nv ? g->nu : g->nv) + _TRIM_MAXISO;
	trim_tri_ctx_grid(c);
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
	trim_tri_plan_grid(c, s);
	for (round = 0;; round++) {
		if (round == 0 ? cut_loops(c) : recut_loops(c))
			return _TRIM_ERR_GENERIC;
		if (edge_room(c))
			return _TRIM_ERR_GENERIC;
		if (round == MAX_ROUNDS)
			return trim_tri_fail_grid(s, res, round);
		if (save_grid(c))
			return _TRIM_ERR_GENERIC;
		rc = trim_tri_check_round(c, s, round < 4);
		if (rc == 0)
			break;
		if (rc == _TRIM_ERR_GRID)
			return trim_tri_fail_grid(s, res, round + 1);
		if (rc != 1)
			return rc;
		trim_tri_plan_rounds(c, s);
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
	trim_tri_check_free(s);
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
