/* triangulate-cell.c - clipping one grid cell to the trims, and ear
 * clipping.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A cut cell holds chains: pieces of trim loops that run from a point of
 * the cell's boundary to another (or the same) one, with the active
 * region on their left.  The cell's active part is traced like a face of
 * a planar map: leave a chain at its end point, and take as the next
 * boundary piece the first one clockwise from the chain we came along,
 * among the chains that start there and the cell's own boundary (walked
 * counter-clockwise).  Every angle is compared with exact orientation
 * tests, so touching, tangent and collinear trims are decided right.
 */
#include "config.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/predicates.h"
#include "core/triangulate-cut.h"

/* A boundary point of a cell: its vertex and the direction of the cell
 * side that leaves it counter-clockwise (0 east, 1 north, 2 west, 3
 * south); the cell lies on the left of that direction. */
struct bpoint {
	int vid;
	int dir;
};

/* Scratch arrays of one cell, on the stack when small. */
#define SMALL 64

/* Polygons up to this size get the best-shaped ears, bigger ones the
 * first ears, so that no step is worse than linear per clipped ear. */
#define FAN_MAX 32

/* Polygons up to this size get the best fan from any vertex, bigger
 * ones the best from their extreme vertices (fan_candidates), the
 * search then linear.  On the examples' cut cells the extreme vertices'
 * best fan is as good as the best one (the same least and mean angles),
 * and on nurbs-trim's cells of 13 to 25 vertices (at CRT 1/120 of the
 * diagonal) the fan search costs half what it did. */
#define FAN_ALL 12

/* Height over longest side, and absolute height, below which a vertex
 * counts as on the line of its neighbours: well above the rounding of
 * coordinates in the unit square (1e-16), so that no such point is
 * missed, and the absolute one above the checker's distance to a trim
 * line (TRIM_CHECK_FLAT_TOL, 1e-14), so that an ear at a kept vertex
 * passes it.  A turn that small is no feature the triangulation resolves
 * (it snaps at 1e-12): the polygon without those vertices is taken to
 * be as simple as with them. */
#define FLAT_REL 1e-11
#define FLAT_ABS 1e-13

/* The least quality of a fan's worst triangle (below: no fan).  The
 * quality, area over the sum of the squared sides, is at most the
 * height over the longest side. */
#define FAN_LEAST_Q FLAT_REL

struct cell_work {
	struct bpoint *bp;
	int m;
	int side_first[4];
	int corner[4];            /* vertex ids of the corners */
	int edge[4];              /* grid edges of the sides */
	int *head, *traversed;    /* [m] */
	int nch;
	int *ch;                  /* chain indices */
	int *sbp, *ebp, *nxt, *used; /* [nch] */
	int *second;              /* [nch]: vertex of each chain's point 1 */
	int *poly;                /* the scratch's, while it does not move */
	int npoly;
	struct trim_cell_scratch *sc;
};

int
trim_tri_grow(struct trim_tri_out *out)
{
	int cap = out->cap ? 2 * out->cap : 1024;
	Polvert_t *t = realloc(out->tri, (size_t)cap * sizeof *t);
	if (!t) {
		out->failed = 1;
		return -1;
	}
	out->tri = t;
	out->cap = cap;
	return 0;
}

/* ------------------------------------------------------------------
 * Ear clipping with exact predicates.
 * ---------------------------------------------------------------- */

static int
same_pos(const point_r2 *a, const point_r2 *b)
{
	return a->x == b->x && a->y == b->y;
}

/* Whether p lies on the diagonal c a but for rounding: strictly between
 * its ends, at a height over it below the flat tolerances.  The exact
 * tests put such a p on one side, so the ear passes them; but the
 * diagonal grazes p, and a triangle of width 1e-17 is left between them
 * (three points of one trim line and a grid corner on it). */
static int
grazes(const point_r2 *c, const point_r2 *a, const point_r2 *p)
{
	double dx = a->x - c->x, dy = a->y - c->y;
	double px = p->x - c->x, py = p->y - c->y;
	double len2 = dx * dx + dy * dy, t = px * dx + py * dy;
	double h = dx * py - dy * px, rel = FLAT_REL * FLAT_REL * len2;
	double abs2 = FLAT_ABS * FLAT_ABS;
	if (!(t > 0.0 && t < len2))
		return 0;
	/* (h / |c a|)^2 against the larger tolerance squared */
	return h * h <= len2 * (rel > abs2 ? rel : abs2);
}

/* Whether vertex i of the linked polygon is an ear.  Other vertices at
 * the apex's position (the polygon touching itself there) are checked by
 * their edges: one pointing into the ear's angle means the diagonal
 * would cross it.  A diagonal that grazes a vertex makes no ear. */
static int
is_ear(const point_r2 *P, const int *prv, const int *nxt, int i)
{
	int a = prv[i], c = nxt[i], j;
	if (trim_orient2d_pt(&P[a], &P[i], &P[c]) <= 0)
		return 0;
	for (j = nxt[c]; j != a; j = nxt[j]) {
		const point_r2 *p = &P[j];
		if (same_pos(p, &P[i])) {
			int k, q[2] = { prv[j], nxt[j] };
			for (k = 0; k < 2; k++)
				if (trim_orient2d_pt(&P[a], &P[i], &P[q[k]]) >
				        0 &&
				    trim_orient2d_pt(&P[i], &P[c], &P[q[k]]) >
				        0)
					return 0;
			continue;
		}
		if (same_pos(p, &P[a]) || same_pos(p, &P[c]))
			continue;
		if (grazes(&P[c], &P[a], p))
			return 0;
		if (trim_orient2d_pt(&P[a], &P[i], p) >= 0 &&
		    trim_orient2d_pt(&P[i], &P[c], p) >= 0 &&
		    trim_orient2d_pt(&P[c], &P[a], p) >= 0)
			return 0;
	}
	return 1;
}

/* Shape of ear i for choosing among ears: area over the sum of the
 * squared sides (largest for equilateral), 0 when it is no ear.  Slivers
 * made of three nearly collinear trim points are avoided this way. */
static double
ear_quality(const point_r2 *P, const int *prv, const int *nxt, int i)
{
	const point_r2 *a = &P[prv[i]], *b = &P[i], *c = &P[nxt[i]];
	double area, l;
	if (!is_ear(P, prv, nxt, i))
		return 0.0;
	area = (b->x - a->x) * (c->y - a->y) - (c->x - a->x) * (b->y - a->y);
	l = (b->x - a->x) * (b->x - a->x) + (b->y - a->y) * (b->y - a->y) +
	    (c->x - b->x) * (c->x - b->x) + (c->y - b->y) * (c->y - b->y) +
	    (a->x - c->x) * (a->x - c->x) + (a->y - c->y) * (a->y - c->y);
	/* is_ear() proved the area positive; keep it positive here. */
	return area > 0.0 && l > 0.0 ? area / l : 1e-300;
}

static REAL
linked_area(const point_r2 *P, const int *nxt, int i)
{
	REAL area = 0.0;
	int k = i;
	do {
		int k2 = nxt[k];
		area += (P[k].x - P[i].x) * (P[k2].y - P[i].y) -
		        (P[k2].x - P[i].x) * (P[k].y - P[i].y);
		k = k2;
	} while (k != i);
	return area;
}

/* Clip the best-shaped ear until a triangle is left.  Ear qualities are
 * cached and recomputed for the two neighbours of a clipped ear (the
 * only vertices whose ear test can change for the worse), with a full
 * recomputation before giving up. */
static int
clip_linked(const point_r2 *P, const int *poly, int *prv, int *nxt, int n,
            double *q, struct trim_tri_out *out)
{
	int remaining = n, i = 0, k, fresh = 0;
	for (k = 0; k < n; k++)
		q[k] = ear_quality(P, prv, nxt, k);
	while (remaining > 3) {
		int best = -1, a, c;
		k = i;
		/* Big polygons take the first ear found (linear steps),
		 * small ones the best-shaped. */
		do {
			if (q[k] > 0.0 && (best < 0 || q[k] > q[best]))
				best = k;
			k = nxt[k];
		} while (k != i && !(remaining > FAN_MAX && best >= 0));
		if (best < 0) {
			if (fresh)
				return linked_area(P, nxt, i) == 0.0 ? 0 : -1;
			k = i;
			do {
				q[k] = ear_quality(P, prv, nxt, k);
				k = nxt[k];
			} while (k != i);
			fresh = 1;
			continue;
		}
		a = prv[best];
		c = nxt[best];
		if (trim_tri_push(out, poly[a], poly[best], poly[c]))
			return -1;
		nxt[a] = c;
		prv[c] = a;
		remaining--;
		fresh = 0;
		i = a;
		q[a] = ear_quality(P, prv, nxt, a);
		q[c] = ear_quality(P, prv, nxt, c);
	}
	if (trim_orient2d_pt(&P[prv[i]], &P[i], &P[nxt[i]]) > 0)
		return trim_tri_push(out, poly[prv[i]], poly[i], poly[nxt[i]]);
	return 0;
}

/* Fans: a polygon that is strictly star-shaped from one of its vertices
 * v (every edge not at v turns counter-clockwise around v) is the union
 * of the triangles from v to its edges.  Cut cells are nearly always of
 * this kind (a cell corner sees the whole trim chain), and a fan from a
 * well-placed vertex avoids the slivers that ear clipping leaves between
 * nearly collinear trim points. */
/* The quality of a fan triangle v a b is its area over the sum of its
 * squared sides, (a - v) x (b - v) / (|a - v|^2 + |b - a|^2 + |v - b|^2),
 * the sums taken x then y, side by side in that order (largest for
 * equilateral). */

/* The smallest of worst and the qualities of the fan triangles k0 ..
 * k1 - 1 from v (triangle k is v, v + k, v + k + 1, indices mod m), or
 * -1 if one of them is not counter-clockwise.  The caller only wants
 * values above beat (or, with tie, at least beat): once worst is no
 * such value, the rest is not looked at.  This is the inner loop of the
 * cell clipper: the differences to v are carried from one triangle to
 * the next, and a triangle's orientation is read off its area when the
 * orientation filter's error bound proves it, the predicate called only
 * when not.  A triangle's value depends on v and k alone, whatever
 * range it is computed in. */
static inline __attribute__((always_inline)) double
fan_quality(const point_r2 *P, int m, int v, int k0, int k1, double worst,
            double beat, int tie)
{
	/* trim_orient2d()'s bound, for the same determinant. */
	const double errbound = (3.0 + 16.0 * (DBL_EPSILON / 2)) *
	                        (DBL_EPSILON / 2);
	double vx = P[v].x, vy = P[v].y;
	int k, ia = v + k0 < m ? v + k0 : v + k0 - m; /* stepped mod m */
	double dxa = P[ia].x - vx, dya = P[ia].y - vy;
	double sxa = dxa * dxa, sya = dya * dya;
	for (k = k0; k < k1; k++) {
		int ib = ia + 1 < m ? ia + 1 : 0;
		const point_r2 *a = &P[ia], *b = &P[ib];
		double dxb = b->x - vx, dyb = b->y - vy;
		double l = dxa * dyb, r = dxb * dya, area = l - r;
		double ex = b->x - a->x, ey = b->y - a->y;
		double sxb = dxb * dxb, syb = dyb * dyb, len, q;
		if (!(area > errbound * (fabs(l) + fabs(r))) &&
		    trim_orient2d_pt(&P[v], a, b) <= 0)
			return -1.0;
		len = sxa + sya + ex * ex + ey * ey + sxb + syb;
		q = len > 0.0 ? area / len : 0.0;
		worst = q < worst ? q : worst;
		if (tie ? worst < beat : worst <= beat)
			return worst;
		ia = ib;
		dxa = dxb;
		dya = dyb;
		sxa = sxb;
		sya = syb;
	}
	return worst;
}

/* Candidate fan centres of a big polygon: the vertices extreme in x, y,
 * x + y and x - y (cell corners are among them when present).  Small
 * polygons try every vertex. */
static int
fan_candidates(const point_r2 *P, int m, int cand[8])
{
	REAL key0[4] = { P[0].x, P[0].y, P[0].x + P[0].y, P[0].x - P[0].y };
	REAL best[8]; /* the keys of the candidates so far */
	int k, j, n = 0;
	for (k = 0; k < 8; k++) {
		cand[k] = 0;
		best[k] = key0[k / 2];
	}
	for (k = 1; k < m; k++) {
		REAL key[4] = { P[k].x, P[k].y, P[k].x + P[k].y,
			        P[k].x - P[k].y };
		for (j = 0; j < 4; j++) {
			if (key[j] < best[2 * j])
				cand[2 * j] = k, best[2 * j] = key[j];
			if (key[j] > best[2 * j + 1])
				cand[2 * j + 1] = k, best[2 * j + 1] = key[j];
		}
	}
	for (k = 0; k < 8; k++) {
		for (j = 0; j < n && cand[j] != cand[k]; j++)
			;
		if (j == n)
			cand[n++] = cand[k];
	}
	return n;
}

/* A bound on what fan_quality() gives a triangle from one corner, from
 * q, what it gave the triangle from another, when that is no
 * orientation failure and the triangle is not tiny (its side a b at
 * least 1e-100 long, so no product underflows to matter): the areas are
 * within orient2d's error bound (at most 0.51 errbound len) of the true
 * one, the lengths within 8.1 eps of each other, so the two values lie
 * within 3.4e-16 + 2.2e-15 |q| of each other; the margin is four times
 * that.  HUGE_VAL when there is no bound, -1 when the triangle is not
 * counter-clockwise (from any corner: the predicate is exact). */
static double
other_corner_bound(double q, const point_r2 *a, const point_r2 *b)
{
	if (q == -1.0)
		return -1.0;
	if (!(fabs(b->x - a->x) >= 1e-100 || fabs(b->y - a->y) >= 1e-100))
		return HUGE_VAL;
	return q + 1e-14 * (1.0 + fabs(q));
}

/* The fan from the candidates cand[0..ncand-1] whose worst triangle is
 * best, the first candidate on ties, if any fan's worst triangle has a
 * quality above FAN_LEAST_Q.  Each candidate's first triangle bounds its
 * fan.  The candidate of the best bound is evaluated first, and the
 * others only as far as their bound and their triangles can still beat
 * it (which picks the fan a plain scan of the candidates in order
 * would, at a fraction of the triangles). */
static int
pick_fan(const point_r2 *P, int m, const int *cand, int ncand)
{
	double f[8], ub[8];
	double bq = FAN_LEAST_Q;
	int i, k, top = 0, best = -1;
	for (i = 0; i < ncand; i++)
		f[i] = ub[i] = fan_quality(P, m, cand[i], 1, 2, 1.0, -1.0, 0);
	for (i = 1; i < ncand; i++)
		if (ub[i] > ub[top])
			top = i;
	for (k = -1; k < ncand; k++) {
		int j = k < 0 ? top : k, tie;
		double q;
		if (k == top)
			continue;
		/* An earlier candidate wins a tie. */
		tie = best >= 0 && j < best;
		if (tie ? !(ub[j] >= bq) : !(ub[j] > bq))
			continue;
		q = fan_quality(P, m, cand[j], 2, m - 1, f[j], bq, tie);
		if (tie ? q >= bq : q > bq) {
			bq = q;
			best = j;
		}
	}
	return best < 0 ? -1 : cand[best];
}

static int
try_fan(const point_r2 *P, const int *poly, int m, struct trim_tri_out *out)
{
	int v, best = -1, k, cand[8];
	double bq = FAN_LEAST_Q;
	if (m <= FAN_ALL) {
		/* Every vertex a candidate, in order (measured cheaper than
		 * pick_fan's order up to FAN_ALL), each fan v >= 2 first
		 * bounded by its last triangle, the first of fan v - 2 seen
		 * from another corner (HUGE_VAL: not computed). */
		double first[FAN_ALL];
		for (v = 0; v < m; v++) {
			double q;
			first[v] = HUGE_VAL;
			if (v >= 2 && !(other_corner_bound(first[v - 2], &P[v - 2],
			                                   &P[v]) > bq))
				continue;
			q = first[v] = fan_quality(P, m, v, 1, 2, 1.0, -1.0, 0);
			if (q > bq)
				q = fan_quality(P, m, v, 2, m - 1, q, bq, 0);
			if (q > bq) {
				bq = q;
				best = v;
			}
		}
	} else {
		best = pick_fan(P, m, cand, fan_candidates(P, m, cand));
	}
	if (best < 0)
		return 1;
	for (k = 1, v = best + 1 < m ? best + 1 : 0; k + 1 < m; k++) {
		int w = v + 1 < m ? v + 1 : 0;
		if (trim_tri_push(out, poly[best], poly[v], poly[w]))
			return -1;
		v = w;
	}
	return 0;
}

/* ------------------------------------------------------------------
 * Flat vertices.
 *
 * The points of one straight trim segment (a polyline side split to
 * meet the CRT, a cell side with trim points on it) are collinear but
 * for the rounding of their coordinates.  The exact tests then see a
 * turn of 1e-17, and three of them pass as a triangle of area 1e-19: a
 * degenerate one.  Such flat vertices are taken out first, the rest is
 * triangulated, and each run of them is put back by fanning the
 * triangle on its edge from the opposite corner, well off that edge.
 * ---------------------------------------------------------------- */

/* Whether b lies on segment a c but for rounding: a turn below the
 * tolerances, going on forward (no spike back), and no two of the three
 * at one position (the polygon touching itself: left to the exact
 * tests). */
static int
is_flat(const point_r2 *a, const point_r2 *b, const point_r2 *c)
{
	double ux = b->x - a->x, uy = b->y - a->y;
	double vx = c->x - b->x, vy = c->y - b->y;
	double area2 = fabs(ux * vy - vx * uy);
	double lu = ux * ux + uy * uy, lv = vx * vx + vy * vy;
	double wx = c->x - a->x, wy = c->y - a->y, l = wx * wx + wy * wy;
	/* Cheap exit, on both tests: the longest side squared is at most
	 * 2 (lu + lv). */
	if (area2 > 2.0 * FLAT_REL * (lu + lv) &&
	    area2 * area2 > FLAT_ABS * FLAT_ABS * 2.0 * (lu + lv))
		return 0;
	l = l > lu ? l : lu;
	l = l > lv ? l : lv;
	if (area2 > FLAT_REL * l && area2 * area2 > FLAT_ABS * FLAT_ABS * l)
		return 0;
	return lu > 0.0 && lv > 0.0 && ux * vx + uy * vy > 0.0;
}

/* Unlink the flat vertices from the cyclic list prv / nxt over
 * P[0 .. m-1], clearing their keep[], while more than three are left: a
 * vertex whose neighbour went is looked at again.  Returns how many are
 * left. */
static int
unlink_flats(const point_r2 *P, int m, int *prv, int *nxt,
             unsigned char *keep)
{
	int left = m, todo = m, i = 0;
	while (todo > 0 && left > 3) {
		int a = prv[i], c = nxt[i];
		if (is_flat(&P[a], &P[i], &P[c])) {
			nxt[a] = c;
			prv[c] = a;
			keep[i] = 0;
			left--;
			todo = left;
			i = a;
		} else {
			todo--;
			i = c;
		}
	}
	return left;
}

/* Whether edge a -> b of the reduced polygon had flat vertices taken out
 * (they are a + 1 .. b - 1, cyclically). */
static int
has_run(const int *nxt, const unsigned char *keep, int m, int a, int b)
{
	return keep[a] && nxt[a] == b && (a + 1 < m ? a + 1 : 0) != b;
}

/* Push triangle a b c (local indices, counter-clockwise) with the flat
 * runs of its edges put back: a run on a -> b is fanned from c, and the
 * two end triangles, which hold the other two edges, go the same way
 * (at most three levels, one per edge). */
static int
push_with_runs(const int *poly, const int *nxt, const unsigned char *keep,
               int m, int a, int b, int c, struct trim_tri_out *out)
{
	int r, f, prev;
	for (r = 0; r < 3 && !has_run(nxt, keep, m, a, b); r++) {
		int t = a;
		a = b;
		b = c;
		c = t;
	}
	if (r == 3)
		return trim_tri_push(out, poly[a], poly[b], poly[c]);
	for (prev = a;; prev = f) {
		f = prev + 1 < m ? prev + 1 : 0;
		if (push_with_runs(poly, nxt, keep, m, prev, f, c, out))
			return -1;
		if (f == b)
			return 0;
	}
}

/* ------------------------------------------------------------------
 * The polygon clipper.
 * ---------------------------------------------------------------- */

/* Arrays for a polygon of n vertices, on the stack when small. */
struct clip_work {
	point_r2 *P, *RP;         /* positions: whole, reduced */
	double *q;                /* ear qualities */
	int *poly, *prv, *nxt;    /* vertex ids; their links */
	int *rloc, *rprv, *rnxt;  /* the reduced polygon: local indices */
	int *rtri;                /* its triangles, 3 local indices each */
	unsigned char *keep;      /* not flat */
	void *heap;
};

#define CLIP_BYTES(n)                                                     \
	((size_t)(n) * (2 * sizeof(point_r2) + sizeof(double) +           \
	                10 * sizeof(int) + 1))

static int
clip_work_init(struct clip_work *w, int n, void *stack, size_t stack_size)
{
	char *p = stack;
	w->heap = NULL;
	if (CLIP_BYTES(n) > stack_size) {
		p = w->heap = malloc(CLIP_BYTES(n));
		if (!p)
			return -1;
	}
	/* Widest types first, so that each part is aligned. */
	w->P = (point_r2 *)(void *)p;
	w->RP = w->P + n;
	w->q = (double *)(void *)(w->RP + n);
	w->poly = (int *)(void *)(w->q + n);
	w->prv = w->poly + n;
	w->nxt = w->prv + n;
	w->rloc = w->nxt + n;
	w->rprv = w->rloc + n;
	w->rnxt = w->rprv + n;
	w->rtri = w->rnxt + n;
	w->keep = (unsigned char *)(w->rtri + 3 * n);
	return 0;
}

static void
link_cycle(int *prv, int *nxt, int m)
{
	int i;
	for (i = 0; i < m; i++) {
		prv[i] = i ? i - 1 : m - 1;
		nxt[i] = i + 1 < m ? i + 1 : 0;
	}
}

/* Triangulate P[0 .. m-1], pushing the ids ids[]: the best fan, or ear
 * clipping when there is none. */
static int
fan_or_clip(const point_r2 *P, const int *ids, int m, int *prv, int *nxt,
            double *q, struct trim_tri_out *out)
{
	int rc = m >= 3 ? try_fan(P, ids, m, out) : 0;
	if (rc == 1) {
		link_cycle(prv, nxt, m);
		rc = clip_linked(P, ids, prv, nxt, m, q, out);
	}
	return rc;
}

/* Triangulate the polygon without its flat vertices (left of its m are
 * kept) and put them back.  Returns 0; 1 when that did not work out,
 * with nothing pushed (the caller triangulates the whole polygon); or
 * -1, out of memory. */
static int
clip_without_flats(const struct clip_work *w, int m, int left,
                   const point_r2 *pos, struct trim_tri_out *out)
{
	int t0 = out->ntri, k, i, ntri, start = 0;
	while (!w->keep[start])
		start++;
	for (k = 0, i = start; k == 0 || i != start; k++, i = w->nxt[i]) {
		w->rloc[k] = i;
		w->RP[k] = w->P[i];
	}
	if (fan_or_clip(w->RP, w->rloc, left, w->rprv, w->rnxt, w->q, out))
		goto undo;
	ntri = out->ntri - t0;
	for (k = 0; k < ntri; k++)
		for (i = 0; i < 3; i++)
			w->rtri[3 * k + i] = out->tri[t0 + 1 + k][i];
	out->ntri = t0;
	for (k = 0; k < ntri; k++)
		if (push_with_runs(w->poly, w->nxt, w->keep, m, w->rtri[3 * k],
		                   w->rtri[3 * k + 1], w->rtri[3 * k + 2], out))
			return -1;
	/* The runs were fanned from a corner that should be well off
	 * them; make sure. */
	for (k = t0 + 1; k <= out->ntri; k++)
		if (trim_orient2d_pt(&pos[out->tri[k][0]], &pos[out->tri[k][1]],
		                     &pos[out->tri[k][2]]) <= 0)
			goto undo;
	return 0;
undo:
	if (out->failed)
		return -1;
	out->ntri = t0;
	return 1;
}

int
trim_ear_clip(const point_r2 *pos, const int *poly_in, int n,
              struct trim_tri_out *out)
{
	unsigned char stack[CLIP_BYTES(SMALL)] __attribute__((aligned(16)));
	struct clip_work w;
	int i, m = 0, rc = 0, left;
	if (n < 3)
		return 0;
	if (clip_work_init(&w, n, stack, sizeof stack)) {
		out->failed = 1;
		return -1;
	}
	/* Drop consecutive repeats (cyclic). */
	for (i = 0; i < n; i++)
		if (m == 0 || w.poly[m - 1] != poly_in[i])
			w.poly[m++] = poly_in[i];
	while (m > 1 && w.poly[m - 1] == w.poly[0])
		m--;
	for (i = 0; i < m; i++)
		w.P[i] = pos[w.poly[i]];
	/* Nearly every cell has a fan; the others lose their flat
	 * vertices before ear clipping, which could otherwise clip the
	 * corners first and be left with three of them. */
	rc = m >= 3 ? try_fan(w.P, w.poly, m, out) : 0;
	if (rc == 1) {
		memset(w.keep, 1, (size_t)m);
		link_cycle(w.prv, w.nxt, m);
		left = unlink_flats(w.P, m, w.prv, w.nxt, w.keep);
		rc = left < m ? clip_without_flats(&w, m, left, pos, out) : 1;
	}
	if (rc == 1) {
		link_cycle(w.prv, w.nxt, m);
		rc = clip_linked(w.P, w.poly, w.prv, w.nxt, m, w.q, out);
	}
	free(w.heap);
	if (rc)
		out->failed = 1;
	return rc;
}

/* ------------------------------------------------------------------
 * Boundary points of a cell.
 * ---------------------------------------------------------------- */

static int
grow(void **p, int *cap, int need, size_t size)
{
	void *q;
	int c = *cap;
	if (need <= c)
		return 0;
	while (c < need)
		c = c ? 2 * c : 16;
	q = realloc(*p, (size_t)c * size);
	if (!q)
		return -1;
	*p = q;
	*cap = c;
	return 0;
}

/* Append the points of edge e in increasing (rev = 0) or decreasing
 * coordinate, after the side's corner. */
static int
put_side(const struct trim_cut *cut, struct bpoint *bp, int k, int corner,
         int e, int dir, int rev)
{
	int a = cut->edge_vstart[e], b = cut->edge_vstart[e + 1], v;
	bp[k].vid = corner;
	bp[k++].dir = dir;
	if (rev)
		for (v = b - 1; v >= a; v--, k++)
			bp[k].vid = v, bp[k].dir = dir;
	else
		for (v = a; v < b; v++, k++)
			bp[k].vid = v, bp[k].dir = dir;
	return k;
}

/* The frame of cell (i, j): its corners (grid vertex (i, j) has id
 * i * nv + j), its sides' grid edges, where each side starts in the
 * boundary (counter-clockwise from the lower-left corner) and its size
 * w->m, known from the edges' point counts. */
static void
build_frame(const struct trim_cut *cut, int i, int j, struct cell_work *w)
{
	const int *vs = cut->edge_vstart;
	int nv = cut->nv, nu = cut->nu, s, m = 0;
	w->corner[0] = i * nv + j;
	w->corner[1] = (i + 1) * nv + j;
	w->corner[2] = (i + 1) * nv + j + 1;
	w->corner[3] = i * nv + j + 1;
	w->edge[0] = cut->nve + j * (nu - 1) + i;      /* bottom */
	w->edge[1] = (i + 1) * (nv - 1) + j;           /* right */
	w->edge[2] = cut->nve + (j + 1) * (nu - 1) + i; /* top */
	w->edge[3] = i * (nv - 1) + j;                 /* left */
	for (s = 0; s < 4; s++) {
		w->side_first[s] = m;
		m += 1 + vs[w->edge[s] + 1] - vs[w->edge[s]];
	}
	w->m = m;
}

/* Vertex and side of boundary point k of the frame, without the
 * boundary (the inverse of find_bp()). */
static inline int
frame_vid(const struct trim_cut *cut, const struct cell_work *w, int k,
          int *side)
{
	int s = k >= w->side_first[2] ? (k >= w->side_first[3] ? 3 : 2)
	                              : (k >= w->side_first[1] ? 1 : 0);
	int o = k - w->side_first[s];
	*side = s;
	if (o == 0)
		return w->corner[s];
	return s < 2 ? cut->edge_vstart[w->edge[s]] + o - 1
	             : cut->edge_vstart[w->edge[s] + 1] - o;
}

/* The boundary of a frame, filled in place. */
static int
build_boundary(const struct trim_cut *cut, struct cell_work *w)
{
	struct trim_cell_scratch *sc = cut->scratch;
	int s, k = 0;
	if (grow(&sc->bp, &sc->capbp, w->m, sizeof *w->bp))
		return -1;
	w->bp = sc->bp;
	for (s = 0; s < 4; s++)
		k = put_side(cut, w->bp, k, w->corner[s], w->edge[s], s,
		             s >= 2);
	return 0;
}

/* ------------------------------------------------------------------
 * Tracing the active polygons.
 * ---------------------------------------------------------------- */

/* Refined point k (0 .. nseg) of a chain. */
static int
chain_rp(const struct trim_cut *cut, const struct trim_chain *c, int k)
{
	int f = cut->loop_first[c->loop], n = cut->loop_n[c->loop];
	int i = c->first - f + k; /* < 2 n: k <= nseg <= n */
	return f + (i >= n ? i - n : i);
}

/* Whether A lies on the ray from X in direction dir. */
static int
on_ray(const point_r2 *X, int dir, const point_r2 *A)
{
	switch (dir) {
	case 0: return A->y == X->y && A->x > X->x;
	case 1: return A->x == X->x && A->y > X->y;
	case 2: return A->y == X->y && A->x < X->x;
	default: return A->x == X->x && A->y < X->y;
	}
}

/* Compare the angles of directions X->A and X->B, measured
 * counter-clockwise from dir; both lie in the closed half-plane left of
 * dir.  Negative when A's angle is smaller. */
static int
angle_cmp(const point_r2 *X, int dir, const point_r2 *A, const point_r2 *B)
{
	int o = trim_orient2d_pt(X, A, B), a0, b0;
	if (o)
		return -o;
	a0 = on_ray(X, dir, A);
	b0 = on_ray(X, dir, B);
	return b0 - a0;
}

/* Room for n more polygon vertices (out of line: rarely taken). */
static int __attribute__((noinline))
poly_grow(struct cell_work *w, int n)
{
	struct trim_cell_scratch *sc = w->sc;
	if (grow((void **)&sc->poly, &sc->cappoly, w->npoly + n,
	         sizeof *sc->poly))
		return -1;
	w->poly = sc->poly;
	return 0;
}

static inline int
poly_push(struct cell_work *w, int vid)
{
	if (w->npoly >= w->sc->cappoly && poly_grow(w, 1))
		return -1;
	w->poly[w->npoly++] = vid;
	return 0;
}

/* Append chain c's points first .. first + nseg - 1 (cyclic in its
 * loop) to the polygon. */
static inline int
push_chain(const struct trim_cut *cut, struct cell_work *w,
           const struct trim_chain *c)
{
	int r = c->first, s;
	int end = cut->loop_first[c->loop] + cut->loop_n[c->loop];
	if (w->npoly + c->nseg > w->sc->cappoly && poly_grow(w, c->nseg))
		return -1;
	for (s = 0; s < c->nseg; s++) {
		w->poly[w->npoly++] = cut->rp_vid[r];
		r = r + 1 < end ? r + 1 : cut->loop_first[c->loop];
	}
	return 0;
}

/* The boundary point of vertex vid, or -1.  Each side holds its corner
 * and then its edge's vertices (ids contiguous per edge, increasing on
 * the bottom and right sides, decreasing on the others), and no id
 * appears twice, so the index follows from the id. */
static int
find_bp(const struct trim_cut *cut, const struct cell_work *w, int vid)
{
	int s;
	for (s = 0; s < 4; s++) {
		int a = cut->edge_vstart[w->edge[s]];
		int b = cut->edge_vstart[w->edge[s] + 1];
		if (vid == w->corner[s])
			return w->side_first[s];
		if (vid >= a && vid < b)
			return w->side_first[s] + 1 +
			       (s < 2 ? vid - a : b - 1 - vid);
	}
	return -1;
}

/* At boundary point k, arrived from the point ref: the chain to take
 * next (local index), or -1 for the cell boundary. */
static int
choose_next(const struct trim_cut *cut, const struct cell_work *w, int k,
            const point_r2 *ref, int q0)
{
	const point_r2 *X, *best;
	int dir, e, choice = -1;
	if (w->head[k] < 0)
		return -1; /* no chain starts here: on along the boundary */
	X = &cut->pos[w->bp[k].vid];
	best = &cut->pos[w->bp[k + 1 < w->m ? k + 1 : 0].vid];
	dir = w->bp[k].dir;
	for (e = w->head[k]; e >= 0; e = w->nxt[e]) {
		const point_r2 *A;
		if (w->used[e] && e != q0)
			continue;
		A = &cut->pos[w->second[e]];
		/* Largest angle below the one we came from; on a tie a
		 * chain wins over the cell boundary it runs along. */
		if (angle_cmp(X, dir, A, ref) < 0 &&
		    angle_cmp(X, dir, A, best) >= 0) {
			choice = e;
			best = A;
		}
	}
	return choice;
}

/* Trace the polygon that starts with chain q0. */
static int
trace(const struct trim_cut *cut, struct cell_work *w, int q0)
{
	int q = q0, steps = 0, limit = 4 * (w->m + w->nch) + 16, k;
	w->npoly = 0;
	for (;;) {
		const struct trim_chain *c = &cut->chain[w->ch[q]];
		const point_r2 *ref;
		w->used[q] = 1;
		if (push_chain(cut, w, c))
			return -1;
		k = w->ebp[q];
		ref = &cut->pos[cut->rp_vid[chain_rp(cut, c, c->nseg - 1)]];
		for (;;) {
			int next;
			if (++steps > limit)
				return -1;
			next = choose_next(cut, w, k, ref, q0);
			if (next == q0)
				return 0;
			if (next >= 0) {
				q = next;
				break;
			}
			if (poly_push(w, w->bp[k].vid))
				return -1;
			w->traversed[k] = 1;
			ref = &cut->pos[w->bp[k].vid];
			k = k + 1 < w->m ? k + 1 : 0;
		}
	}
}

static int
setup_chains(const struct trim_cut *cut, int cell, struct cell_work *w)
{
	int a = cut->cell_chain_start[cell], b = cut->cell_chain_start[cell + 1];
	int q;
	w->nch = b - a;
	if (grow((void **)&w->sc->ints, &w->sc->capints,
	         2 * w->m + 6 * w->nch + 1, sizeof *w->sc->ints))
		return -1;
	w->head = w->sc->ints;
	w->sbp = w->head + 2 * w->m;
	w->traversed = w->head + w->m;
	w->ebp = w->sbp + w->nch;
	w->nxt = w->sbp + 2 * w->nch;
	w->used = w->sbp + 3 * w->nch;
	w->ch = w->sbp + 4 * w->nch;
	w->second = w->sbp + 5 * w->nch;
	for (q = 0; q < w->m; q++)
		w->head[q] = -1, w->traversed[q] = 0;
	for (q = 0; q < w->nch; q++) {
		const struct trim_chain *c;
		w->ch[q] = cut->chain_order[a + q];
		c = &cut->chain[w->ch[q]];
		w->sbp[q] = find_bp(cut, w, cut->rp_vid[c->first]);
		w->second[q] = cut->rp_vid[chain_rp(cut, c, 1)];
		w->ebp[q] = find_bp(cut, w,
		                    cut->rp_vid[chain_rp(cut, c, c->nseg)]);
		if (w->sbp[q] < 0 || w->ebp[q] < 0)
			return -1;
		w->used[q] = 0;
		w->nxt[q] = w->head[w->sbp[q]];
		w->head[w->sbp[q]] = q;
	}
	return 0;
}

/* A cell's work area over the caller's scratch. */
static void
work_init(const struct trim_cut *cut, struct cell_work *w)
{
	/* The rest is set by build_boundary() and setup_chains(). */
	w->sc = cut->scratch;
	w->poly = w->sc->poly;
	w->npoly = 0;
}

void
trim_cell_scratch_free(struct trim_cell_scratch *s)
{
	free(s->bp);
	free(s->ints);
	free(s->poly);
	memset(s, 0, sizeof *s);
}

/* The usual cut cell: one chain, from one boundary point to another.
 * Its polygon is the one trace() gives (the chain, then the boundary
 * from the chain's end on to its start, where the chain is taken: the
 * same two angle tests decide that), without the chain tables.  Returns
 * 1 when the cell is not of this kind or the angles refuse the chain
 * (trace() then decides), else what trim_cut_cell() returns. */
static int
single_chain(const struct trim_cut *cut, int cell, struct cell_work *w,
             struct trim_tri_out *out, int side_status[4])
{
	const struct trim_chain *c =
	    &cut->chain[cut->chain_order[cut->cell_chain_start[cell]]];
	int sbp = find_bp(cut, w, cut->rp_vid[c->first]);
	int ebp = find_bp(cut, w, cut->rp_vid[chain_rp(cut, c, c->nseg)]);
	int m = w->m, k, s, walk, dir, side;
	const point_r2 *X, *A, *ref, *best;
	if (sbp < 0 || ebp < 0 || sbp == ebp)
		return 1;
	X = &cut->pos[frame_vid(cut, w, sbp, &dir)];
	A = &cut->pos[cut->rp_vid[chain_rp(cut, c, 1)]];
	ref = &cut->pos[frame_vid(cut, w, sbp > 0 ? sbp - 1 : m - 1, &side)];
	best = &cut->pos[frame_vid(cut, w, sbp + 1 < m ? sbp + 1 : 0, &side)];
	if (!(angle_cmp(X, dir, A, ref) < 0 && angle_cmp(X, dir, A, best) >= 0))
		return 1;
	walk = sbp > ebp ? sbp - ebp : sbp - ebp + m; /* ebp .. sbp - 1 */
	if (push_chain(cut, w, c) ||
	    (w->npoly + walk > w->sc->cappoly && poly_grow(w, walk)))
		return -1;
	for (k = ebp, s = 0; s < walk; s++) {
		w->poly[w->npoly++] = frame_vid(cut, w, k, &side);
		k = k + 1 < m ? k + 1 : 0;
	}
	if (trim_ear_clip(cut->pos, w->poly, w->npoly, out))
		return -1;
	for (s = 0; s < 4; s++) {
		int d = w->side_first[s] - ebp;
		side_status[s] = (d < 0 ? d + m : d) < walk ? 1 : 2;
	}
	return 0;
}

int
trim_cut_cell(const struct trim_cut *cut, int cell, struct trim_tri_out *out,
              int side_status[4])
{
	struct cell_work w;
	int i = cell % cut->ncol, j = cell / cut->ncol, q, s;
	work_init(cut, &w);
	build_frame(cut, i, j, &w);
	if (cut->cell_chain_start[cell + 1] - cut->cell_chain_start[cell] == 1 &&
	    (q = single_chain(cut, cell, &w, out, side_status)) != 1) {
		if (q)
			out->failed = 1;
		return q;
	}
	if (build_boundary(cut, &w) || setup_chains(cut, cell, &w)) {
		out->failed = 1;
		return -1;
	}
	for (q = 0; q < w.nch; q++) {
		if (w.used[q])
			continue;
		if (trace(cut, &w, q) ||
		    trim_ear_clip(cut->pos, w.poly, w.npoly, out)) {
			out->failed = 1;
			return -1;
		}
	}
	for (s = 0; s < 4; s++)
		side_status[s] = w.traversed[w.side_first[s]] ? 1 : 2;
	return 0;
}

int
trim_cut_full_cell(const struct trim_cut *cut, int cell,
                   struct trim_tri_out *out)
{
	struct cell_work w;
	int i = cell % cut->ncol, j = cell / cut->ncol, k, rc;
	work_init(cut, &w);
	build_frame(cut, i, j, &w);
	if (build_boundary(cut, &w) || poly_grow(&w, w.m)) {
		out->failed = 1;
		return -1;
	}
	for (k = 0; k < w.m; k++)
		w.poly[k] = w.bp[k].vid;
	w.npoly = w.m;
	rc = trim_ear_clip(cut->pos, w.poly, w.npoly, out);
	if (rc)
		out->failed = 1;
	return rc;
}
