/* grid.c - uniform and adaptive (certified) tessellation grids.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Both kinds of grid contain every distinct knot value, so each cell lies
 * inside one knot span, where the surface is polynomial (or rational) and
 * its second derivatives have the bounds of bounds.c.
 *
 * Uniform grids: the knots split [0, 1] into spans; the nu - 1 cells are
 * dealt out to the spans one by one, each to the span whose cells are
 * currently the widest, which minimises the widest cell.  When a
 * direction has more distinct knots than nu allows, the knots win: nu
 * grows to (spans + 1); past _TRIM_MAXISO that is _TRIM_ERR_GRID.
 *
 * Adaptive grids: span I of u gets m_I equal cells, span J of v gets n_J,
 * and every cell must satisfy the FMM bound
 *     (h^2 Muu + 2 h k Muv + k^2 Mvv) / 8 <= SRT,   h = Lu_I / m_I,
 *                                                   k = Lv_J / n_J,
 * with the bounds of span (I, J).  The counts are found by splitting the
 * budget between the directions (2hk Muv <= (h^2 + k^2) Muv, then a share
 * theta of SRT to u and 1 - theta to v), which gives a feasible start,
 * and then alternately taking, for fixed counts in one direction, the
 * fewest counts in the other that keep every cell within SRT.  Each step
 * keeps the grid feasible; the best of a few shares theta wins.
 *
 * Planning is a fixed cost of every tessellation, so it takes shortcuts
 * that never change the plan: maxima of the bounds over blocks of
 * sub-rectangles, made once per table, pass over a whole block with one
 * test; each step's counts are worked out once per plan (shares often
 * meet the same ones); and a lower bound of the cells (every interval
 * needs h^2 Muu / 8 <= SRT) skips the table plan when it cannot beat
 * the span plan, and later shares once one reaches it.
 */
#include "config.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>

#include "core/bounds.h"
#include "core/error.h"
#include "core/grid.h"
#include "core/nurbs-eval.h"

/* Counts beyond this are "too many" however large they really are. */
#define COUNT_CAP 1000000

/* =====================================================================
 * Allocation and editing
 * =================================================================== */

int
trim_grid_alloc(Grid_par_t *g, int nu, int nv)
{
	memset(g, 0, sizeof *g);
	if (nu < 2 || nu > _TRIM_MAXISO || nv < 2 || nv > _TRIM_MAXISO)
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "grid of %d x %d iso-lines: each must be "
		    "in [2, %d]",
		    nu, nv, _TRIM_MAXISO);
	/* Exact sizes: the grid moves into the result surface, and room
	 * for _TRIM_MAXISO lines would be 4.8 KB per grid, most of the
	 * memory of a small mesh's grid and of its planning memo.
	 * Insertions grow the arrays (trim_grid_insert). */
	g->u = malloc(((size_t)nu + 1) * sizeof *g->u);
	g->v = malloc(((size_t)nv + 1) * sizeof *g->v);
	if (!g->u || !g->v) {
		trim_grid_clear(g);
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "out of memory for a grid");
	}
	g->nu = nu;
	g->nv = nv;
	return 0;
}

void
trim_grid_clear(Grid_par_t *g)
{
	if (!g)
		return;
	free(g->u);
	free(g->v);
	memset(g, 0, sizeof *g);
}

int
trim_grid_copy(Grid_par_t *dst, const Grid_par_t *src)
{
	int rc = trim_grid_alloc(dst, src->nu, src->nv);
	if (rc)
		return rc;
	memcpy(dst->u + 1, src->u + 1, (size_t)src->nu * sizeof *dst->u);
	memcpy(dst->v + 1, src->v + 1, (size_t)src->nv * sizeof *dst->v);
	dst->u[0] = dst->v[0] = 0.0;
	return 0;
}

int
trim_grid_insert(Grid_par_t *g, int dir, REAL x)
{
	REAL *a = dir ? g->v : g->u;
	int *n = dir ? &g->nv : &g->nu, lo = 1, hi = *n, i;
	if (!(x >= 0.0 && x <= 1.0))
		return trim_error_set(
		    _TRIM_ERR_GENERIC, "iso-value %.17g outside [0, 1]", x);
	while (hi - lo > 1) { /* a[lo] <= x <= a[hi] */
		int mid = (lo + hi) / 2;
		if (x < a[mid])
			hi = mid;
		else
			lo = mid;
	}
	if (a[lo] == x || a[hi] == x)
		return 0;
	if (*n >= _TRIM_MAXISO)
		return trim_error_set(_TRIM_ERR_GRID,
		    "cannot insert %s = %.17g: the grid "
		    "already has %d iso-lines (the maximum)",
		    dir ? "v" : "u", x, _TRIM_MAXISO);
	if (!(a = realloc(a, ((size_t)*n + 2) * sizeof *a)))
		return trim_error_set(_TRIM_ERR_GENERIC,
		    "out of memory for a grid of %d iso-lines", *n + 1);
	*(dir ? &g->v : &g->u) = a;
	for (i = *n; i >= hi; i--)
		a[i + 1] = a[i];
	a[hi] = x;
	(*n)++;
	return 0;
}

/* =====================================================================
 * Uniform grids
 * =================================================================== */

/* Spread `cells` cells over the ns spans of breaks b (cells >= ns) and
 * write the iso-values to out[1..cells+1]. */
static void
spread(const REAL *b, int ns, int cells, int *m, REAL *out)
{
	int I, k, left = cells - ns, pos = 1;
	for (I = 0; I < ns; I++)
		m[I] = 1;
	for (; left > 0; left--) {
		int best = 0;
		for (I = 1; I < ns; I++)
			if ((b[I + 1] - b[I]) * m[best]
			    > (b[best + 1] - b[best]) * m[I])
				best = I;
		m[best]++;
	}
	for (I = 0; I < ns; I++)
		for (k = 0; k < m[I]; k++)
			out[pos++] = k == 0
			    ? b[I]
			    : b[I] + (b[I + 1] - b[I]) * k / m[I];
	out[pos] = 1.0;
}

static int
clamp_iso(int n)
{
	if (n < _TRIM_MINISO)
		n = _TRIM_MINISO;
	if (n > _TRIM_MAXISO)
		n = _TRIM_MAXISO;
	return n < 2 ? 2 : n;
}

static int
too_many_knots(int dir, int ns)
{
	return trim_error_set(_TRIM_ERR_GRID,
	    "the surface has %d distinct knot values in "
	    "%s: a grid through all of them needs more "
	    "than %d iso-lines",
	    ns + 1, dir ? "v" : "u", _TRIM_MAXISO);
}

/* The uniform grid through breaks bu[0..nsu], bv[0..nsv] (see
 * trim_grid_uniform). */
static int
uniform_grid(const REAL *bu, int nsu, const REAL *bv, int nsv, int nu, int nv,
    Grid_par_t *g)
{
	int m[_TRIM_MAXISO], st; /* cells per span: fewer than nu spans */
	nu = clamp_iso(nu);
	nv = clamp_iso(nv);
	if (nu < nsu + 1)
		nu = nsu + 1; /* the knots must be in */
	if (nv < nsv + 1)
		nv = nsv + 1;
	if (nu > _TRIM_MAXISO || nv > _TRIM_MAXISO)
		return too_many_knots(
		    nu > _TRIM_MAXISO ? 0 : 1, nu > _TRIM_MAXISO ? nsu : nsv);
	if ((st = trim_grid_alloc(g, nu, nv)) != 0)
		return st;
	spread(bu, nsu, nu - 1, m, g->u);
	spread(bv, nsv, nv - 1, m, g->v);
	return 0;
}

int
trim_grid_uniform(const nurbs_surface *nb, int nu, int nv, Grid_par_t *g)
{
	REAL *bu = NULL, *bv = NULL;
	int nsu = 0, nsv = 0, st;
	memset(g, 0, sizeof *g);
	if ((st = trim_nurbs_check(nb)) != 0)
		return st;
	bu = trim_bounds_breaks(nb, 0, &nsu);
	bv = trim_bounds_breaks(nb, 1, &nsv);
	if (!bu || !bv)
		st = trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	else
		st = uniform_grid(bu, nsu, bv, nsv, nu, nv, g);
	free(bu);
	free(bv);
	return st;
}

int
trim_grid_uniform_table(
    const struct trim_bounds *t, int nu, int nv, Grid_par_t *g)
{
	memset(g, 0, sizeof *g);
	return uniform_grid(t->bu, t->nsu, t->bv, t->nsv, nu, nv, g);
}

/* =====================================================================
 * Adaptive grids
 * =================================================================== */

/* The shares theta of SRT tried, the first the usual winner. */
static const REAL share[] = { 0.5, 0.1, 0.25, 0.4, 0.6, 0.75, 0.9 };
#define NSHARE ((int)(sizeof share / sizeof share[0]))

/* Intervals per block of the maxima of struct field_aid: a test
 * passes over more sub-rectangles in a long block, but fails more
 * often (its maxima are further above each one). */
static int
block_size(int n)
{
	return n >= 24 ? 4 : 8;
}

/* The blocks of n intervals. */
static int
block_count(int n)
{
	return (n + block_size(n) - 1) / block_size(n);
}

/* A bound rounded up to floats: what the block maxima keep (below). */
struct bound2f {
	float muu, muv, mvv;
};

/* What planning precomputes on a field (below), once per table.  The
 * bound (h^2 Muu + 2 h k Muv + k^2 Mvv) / 8 of bounds.h, evaluated in
 * floating point, never decreases when Muu, Muv, Mvv or k grow (h, k
 * and the maxima are >= 0), so cells that fit the maxima of a block of
 * sub-rectangles at its widest k fit every one of them: one test passes
 * over the block.  The maxima are floats rounded up (half the memory of
 * doubles, the largest part of a small mesh's planning aid): still
 * >= every bound of the block, so a pass is still right, and a block
 * that would have passed in doubles and fails in floats only gets its
 * sub-rectangles tested one by one, which all fit: the plan is the
 * same.  The bounds are kept as seen from each direction (for v, Muu
 * and Mvv swap roles), row by row.  A NaN in a maximum counts as
 * infinite (it fits nothing). */
struct field_aid {
	int bs[2], nb[2]; /* block size and blocks of u, of v intervals */
	struct bound2f *blk[2]; /* [I * nb[1] + B]: max over J in block B of
	                      * M[I][J]; [J * nb[0] + A]: max over I in
	                      * block A of M[I][J] seen from v (Muu and Mvv
	                      * swapped, see oriented) */
	REAL *av; /* [J]: max over I of Muv + Mvv (a start's bound); the
	           * block that holds all these arrays */
	REAL *ruu, *rvv; /* [I]: L_I sqrt(max Muu over J); [J]: likewise
	                  * for Mvv (lengths L; see least_lines) */
	int tiny; /* a length below 1e-140: no lower bounds */
};

struct trim_grid_aid {
	struct field_aid span, rect;
};

/* What a plan works on: intervals of u and v (spans, or the table's
 * sub-rectangles), a bound for each pair, and their maxima. */
struct field {
	int nu, nv;
	const REAL *bu, *bv; /* breaks [0..nu], [0..nv] */
	const trim_bound2 *M; /* [I * nv + J] */
	const struct field_aid *aid;
};

/* The counts of one direction are a function of the other's (see
 * half_step), and the shares often meet the same counts: every input
 * met is kept with its output, at most two per share. */
#define MEMO (2 * NSHARE)
struct memo {
	int len[2]; /* entries that give u counts (0), v counts (1) */
	int *ent[2]; /* entry e: the input counts, then the output */
};

struct plan {
	const struct field *f;
	REAL srt;
	long limit; /* most lines a direction may have */
	long least; /* no plan on f has fewer cells (plan_least) */
	int *m, *n; /* cells per interval in u and in v */
	int *hint[2]; /* per u, v interval: the other's that decided last */
	REAL *k, *kmax; /* other direction's widths, and their block maxima */
	struct memo memo;
};

static void
aid_clear(struct field_aid *a)
{
	free(a->av);
}

/* x rounded up to a float; a NaN becomes infinite. */
static float
up_float(REAL x)
{
	float f;
	if (isnan(x) || x > (REAL)FLT_MAX)
		return HUGE_VALF;
	f = (float)x;
	return (REAL)f < x ? nextafterf(f, HUGE_VALF) : f;
}

static inline float
max_float(float a, float b)
{
	return a > b ? a : b;
}

/* acc = the larger of acc and m (rounded up), term by term. */
static void
bound2f_max(struct bound2f *acc, const trim_bound2 *m)
{
	acc->muu = max_float(acc->muu, up_float(m->muu));
	acc->muv = max_float(acc->muv, up_float(m->muv));
	acc->mvv = max_float(acc->mvv, up_float(m->mvv));
}

/* trim_bound_deviation() of a block's maxima: the same expression, so
 * never below the deviation of a bound that the maxima are >= to. */
static inline REAL
block_deviation(const struct bound2f *m, REAL h, REAL k)
{
	return (h * h * (REAL)m->muu + 2.0 * h * k * (REAL)m->muv
	           + k * k * (REAL)m->mvv)
	    / 8.0;
}

/* Bound m seen from direction dir: for v the roles of u and v swap. */
static inline void
oriented(const trim_bound2 *m, int dir, trim_bound2 *A)
{
	A->muu = dir ? m->mvv : m->muu;
	A->muv = m->muv;
	A->mvv = dir ? m->muu : m->mvv;
}

/* What aid_fill allocates for an nu x nv field: one block, the reals
 * first (the floats need no more alignment). */
static size_t
field_aid_bytes(int nu, int nv)
{
	size_t u = (size_t)nu, v = (size_t)nv;
	size_t nbu = (size_t)block_count(nu), nbv = (size_t)block_count(nv);
	return (u * nbv + v * nbu) * sizeof(struct bound2f)
	    + (2 * v + u) * sizeof(REAL);
}

/* The maxima of the nu x nv bounds M; -1 when out of memory. */
static int
aid_fill(struct field_aid *a, int nu, int nv, const REAL *bu, const REAL *bv,
    const trim_bound2 *M)
{
	int I, J, bsu = block_size(nu), bsv = block_size(nv);
	int nbu = block_count(nu), nbv = block_count(nv);
	a->bs[0] = bsu;
	a->bs[1] = bsv;
	a->nb[0] = nbu;
	a->nb[1] = nbv;
	a->av = calloc(1, field_aid_bytes(nu, nv));
	if (!a->av)
		return -1;
	a->rvv = a->av + nv;
	a->ruu = a->rvv + nv;
	a->blk[0] = (struct bound2f *)(void *)(a->ruu + nu);
	a->blk[1] = a->blk[0] + (size_t)nu * (size_t)nbv;
	for (I = 0; I < nu; I++)
		for (J = 0; J < nv; J++) {
			const trim_bound2 *m = &M[I * nv + J];
			trim_bound2 t;
			oriented(m, 1, &t);
			bound2f_max(&a->blk[0][I * nbv + J / bsv], m);
			bound2f_max(&a->blk[1][J * nbu + I / bsu], &t);
			a->av[J] = trim_bound_max(a->av[J], m->mvv + m->muv);
			a->ruu[I] = trim_bound_max(a->ruu[I], m->muu);
			a->rvv[J] = trim_bound_max(a->rvv[J], m->mvv);
		}
	for (I = 0; I < nu; I++) {
		a->tiny |= !(bu[I + 1] - bu[I] >= 1e-140);
		a->ruu[I] = (bu[I + 1] - bu[I]) * sqrt(a->ruu[I]);
	}
	for (J = 0; J < nv; J++) {
		a->tiny |= !(bv[J + 1] - bv[J] >= 1e-140);
		a->rvv[J] = (bv[J + 1] - bv[J]) * sqrt(a->rvv[J]);
	}
	return 0;
}

struct trim_grid_aid *
trim_grid_aid_new(const struct trim_bounds *t)
{
	struct trim_grid_aid *a = calloc(1, sizeof *a);
	int S = t->sub;
	if (!a || aid_fill(&a->span, t->nsu, t->nsv, t->bu, t->bv, t->span) != 0
	    || aid_fill(
	           &a->rect, t->nsu * S, t->nsv * S, t->sbu, t->sbv, t->rect)
	        != 0) {
		trim_grid_aid_free(a);
		trim_error_set(_TRIM_ERR_GENERIC,
		    "out of memory for the plan maxima of a %d x %d table",
		    t->nsu * S, t->nsv * S);
		return NULL;
	}
	return a;
}

size_t
trim_grid_aid_bytes(const struct trim_bounds *t)
{
	return sizeof(struct trim_grid_aid) + field_aid_bytes(t->nsu, t->nsv)
	    + field_aid_bytes(t->nsu * t->sub, t->nsv * t->sub);
}

void
trim_grid_aid_free(struct trim_grid_aid *a)
{
	if (!a)
		return;
	aid_clear(&a->span);
	aid_clear(&a->rect);
	free(a);
}

/* Largest h with (h^2 a + 2 h k b + k^2 c) / 8 <= srt, 0 if none. */
static REAL
widest(REAL a, REAL b, REAL c, REAL k, REAL srt)
{
	REAL r = c * k * k - 8.0 * srt;
	if (!(r < 0.0))
		return 0.0;
	if (a > 0.0)
		return (-b * k + sqrt(b * b * k * k - a * r)) / a;
	if (b > 0.0 && k > 0.0)
		return -r / (2.0 * b * k);
	return HUGE_VAL;
}

/* Cells of width at most hmax over a length len, but at least 1. */
static int
cells_for(REAL len, REAL hmax)
{
	REAL c;
	int n;
	if (!(hmax > 0.0))
		return COUNT_CAP;
	c = len / hmax;
	if (c > COUNT_CAP)
		return COUNT_CAP;
	n = (int)c; /* ceil(c), without the call */
	n += n < c;
	return n < 1 ? 1 : n;
}

/* Whether c cells over len fit bound A against the width k. */
static int
fits(const trim_bound2 *A, REAL len, int c, REAL k, REAL srt)
{
	return trim_bound_deviation(A, len / c, k) <= srt;
}

/* The fewest cells (1..COUNT_CAP; COUNT_CAP when none fit) over len
 * that fit A against k.  Fitting only gets easier with more cells, so
 * an estimate c (from widest() when c < 1) is checked and moved to the
 * least count that fits (doubling steps, then halving: a poor estimate,
 * from rounding, cancellation or a stale count, stays cheap). */
static int
least_cells(const trim_bound2 *A, REAL len, REAL k, REAL srt, int c)
{
	int lo, hi, d = 1; /* lo does not fit (0: none below), hi fits */
	if (c < 1)
		c = cells_for(len, widest(A->muu, A->muv, A->mvv, k, srt));
	if (fits(A, len, c, k, srt)) {
		for (hi = c;; hi = lo, d *= 2) {
			lo = hi - d < 1 ? 0 : hi - d;
			if (lo == 0 || !fits(A, len, lo, k, srt))
				break;
		}
	} else {
		for (lo = c;; lo = hi, d *= 2) {
			if (lo >= COUNT_CAP)
				return COUNT_CAP;
			hi = lo > COUNT_CAP - d ? COUNT_CAP : lo + d;
			if (fits(A, len, hi, k, srt))
				break;
		}
	}
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (fits(A, len, mid, k, srt))
			hi = mid;
		else
			lo = mid;
	}
	return hi;
}

/* Sub-rectangle J along interval I of direction dir, seen from dir
 * (for v, Muu and Mvv swapped).  Read in place rather than from a
 * transposed copy: the copy cost as much memory as the table. */
static inline void
along(const struct field *f, int dir, int I, int J, trim_bound2 *A)
{
	oriented(dir ? &f->M[J * f->nv + I] : &f->M[I * f->nv + J], dir, A);
}

/* The fewest cells for interval I of direction dir (0: u) such that
 * every sub-rectangle along it fits, given the widths pl->k of the
 * other direction: the largest of their least counts.  The one that
 * decided last time is asked first; then each block whose maxima fit
 * the count so far is passed over with one test, and in the others
 * each sub-rectangle that fits it (most do). */
static int
fewest(const struct plan *pl, int dir, int I)
{
	const struct field *f = pl->f;
	const struct field_aid *a = f->aid;
	int nother = dir ? f->nu : f->nv, nb = a->nb[!dir], bs = a->bs[!dir];
	const struct bound2f *blk = &a->blk[dir][I * nb];
	const REAL *b = dir ? f->bv : f->bu, *k = pl->k;
	REAL len = b[I + 1] - b[I], srt = pl->srt, h;
	int *hint = &pl->hint[dir][I], best = 1, B, J;
	trim_bound2 A;
	if (*hint >= 0) { /* estimate: the count it gave last time */
		along(f, dir, I, *hint, &A);
		best = least_cells(
		    &A, len, k[*hint], srt, (dir ? pl->n : pl->m)[I]);
	}
	h = len / best;
	for (B = 0; B < nb; B++) {
		int J1 = B * bs + bs < nother ? B * bs + bs : nother;
		if (nb > 1
		    && block_deviation(&blk[B], h, pl->kmax[B]) <= srt)
			continue;
		for (J = B * bs; J < J1; J++) {
			int c;
			along(f, dir, I, J, &A);
			if (trim_bound_deviation(&A, h, k[J]) <= srt)
				continue;
			c = least_cells(&A, len, k[J], srt, 0);
			if (c > best) {
				best = c;
				h = len / best;
				*hint = J;
			}
		}
	}
	return best;
}

static long
total(const int *c, int n)
{
	long s = 0;
	int i;
	for (i = 0; i < n; i++)
		s += c[i];
	return s;
}

/* The cell widths across the intervals of the other direction than
 * dir, which stay fixed while dir's counts are chosen, and their
 * maxima over blocks. */
static void
widths(const struct plan *pl, int dir)
{
	const struct field *f = pl->f;
	const REAL *o = dir ? f->bu : f->bv;
	const int *cnt = dir ? pl->m : pl->n;
	int J, n = dir ? f->nu : f->nv, bs = f->aid->bs[!dir];
	for (J = 0; J < n; J++) {
		pl->k[J] = (o[J + 1] - o[J]) / cnt[J];
		if (J % bs == 0 || pl->k[J] > pl->kmax[J / bs])
			pl->kmax[J / bs] = pl->k[J];
	}
}

/* The counts of direction dir (0: u) from those of the other: the
 * fewest for each interval; worked out once per input (the memo). */
static void
half_step(struct plan *pl, int dir)
{
	const struct field *f = pl->f;
	int nin = dir ? f->nu : f->nv, nout = dir ? f->nv : f->nu, e, I;
	const int *in = dir ? pl->m : pl->n;
	int *out = dir ? pl->n : pl->m, *ent = pl->memo.ent[dir];
	size_t row = (size_t)nin + (size_t)nout;
	for (e = 0; e < pl->memo.len[dir]; e++, ent += row)
		if (memcmp(ent, in, (size_t)nin * sizeof *in) == 0) {
			memcpy(out, ent + nin, (size_t)nout * sizeof *out);
			return;
		}
	widths(pl, dir);
	for (I = 0; I < nout; I++)
		out[I] = fewest(pl, dir, I);
	if (pl->memo.len[dir] < MEMO) {
		pl->memo.len[dir]++;
		memcpy(ent, in, (size_t)nin * sizeof *in);
		memcpy(ent + nin, out, (size_t)nout * sizeof *out);
	}
}

/* Run the plan for one share theta; returns the line counts.  A start
 * gives v a share 1 - theta of SRT (each interval's count from its
 * largest bound: feasible whatever u does); the u counts follow from
 * it, and so on, two rounds. */
static void
plan_run(struct plan *pl, REAL theta, long *lu, long *lv)
{
	const struct field *f = pl->f;
	int round, J;
	for (J = 0; J < f->nv; J++)
		pl->n[J] = cells_for(f->bv[J + 1] - f->bv[J],
		    sqrt(8.0 * pl->srt * (1 - theta) / f->aid->av[J]));
	for (round = 0; round < 2; round++) {
		half_step(pl, 0);
		half_step(pl, 1);
	}
	*lu = total(pl->m, f->nu) + 1;
	*lv = total(pl->n, f->nv) + 1;
}

/* Iso-values of intervals b[0..ns] cut into c[I] equal cells. */
static void
place(const REAL *b, int ns, const int *c, REAL *out)
{
	int I, k, pos = 1;
	for (I = 0; I < ns; I++)
		for (k = 0; k < c[I]; k++)
			out[pos++] = k == 0
			    ? b[I]
			    : b[I] + (b[I + 1] - b[I]) * k / c[I];
	out[pos] = 1.0;
}

/* Cells intervals need at least, given r[I] = L_I sqrt(max Muu) of
 * each (or Mvv): each cell's bound has a term h^2 Muu / 8 <= SRT of its
 * own, so L_I / h >= r[I] / sqrt(8 SRT) (a hair less against
 * rounding).  0 (no bound) where a tiny SRT could underflow. */
static long
least_lines(const REAL *r, int n, REAL srt)
{
	REAL q = sqrt(8.0 * srt);
	long s = 0;
	int I;
	if (!(srt >= 1e-300))
		return 0;
	for (I = 0; I < n; I++) {
		REAL c = r[I] / q * (1.0 - 1e-9);
		int m;
		if (!(c <= COUNT_CAP))
			return COUNT_CAP;
		m = (int)c; /* ceil(c) */
		m += m < c;
		s += m < 1 ? 1 : m;
		if (s > COUNT_CAP)
			return COUNT_CAP;
	}
	return s;
}

/* No plan on f that fits has fewer cells than this (see least_lines;
 * a plan's last counts fit every sub-rectangle). */
static long
plan_least(const struct field *f, REAL srt)
{
	if (f->aid->tiny)
		return 0;
	return least_lines(f->aid->ruu, f->nu, srt)
	    * least_lines(f->aid->rvv, f->nv, srt);
}

/* The best plan over a few shares: cells (lines - 1 product) in *cells,
 * or -1 with the smallest need in need[2] when none fits. */
struct choice {
	long cells, need[2];
	int *bm, *bn; /* the counts of the best plan */
};

static void
plan_best(struct plan *pl, struct choice *ch)
{
	const struct field *f = pl->f;
	long lu, lv;
	int i;
	ch->cells = -1;
	ch->need[0] = ch->need[1] = 0;
	for (i = 0; i < NSHARE; i++) {
		plan_run(pl, share[i], &lu, &lv);
		if (lu <= pl->limit && lv <= pl->limit
		    && (ch->cells < 0 || (lu - 1) * (lv - 1) < ch->cells)) {
			ch->cells = (lu - 1) * (lv - 1);
			memcpy(ch->bm, pl->m, (size_t)f->nu * sizeof *ch->bm);
			memcpy(ch->bn, pl->n, (size_t)f->nv * sizeof *ch->bn);
		}
		if (i == 0
		    || (lu > lv ? lu : lv) < (ch->need[0] > ch->need[1]
		               ? ch->need[0]
		               : ch->need[1]))
			ch->need[0] = lu, ch->need[1] = lv;
		/* Later shares cannot do better than the least. */
		if (ch->cells >= 0 && ch->cells <= pl->least)
			break;
	}
}

/* A plan on field f with its scratch: counts, best counts, hints and
 * the memo (ints), widths (reals).  Returns -1 when out of memory. */
static int
plan_init(struct plan *pl, struct choice *ch, const struct field *f, REAL srt,
    long limit, long least)
{
	size_t n = (size_t)f->nu + (size_t)f->nv, i;
	size_t nk = (size_t)(f->nu > f->nv ? f->nu : f->nv);
	int *buf = malloc((3 + 2 * MEMO) * n * sizeof *buf);
	REAL *rbuf = malloc(2 * nk * sizeof *rbuf);
	if (!buf || !rbuf) {
		free(buf);
		free(rbuf);
		return -1;
	}
	memset(pl, 0, sizeof *pl);
	pl->f = f;
	pl->srt = srt;
	pl->limit = limit;
	pl->least = least;
	pl->m = buf;
	pl->n = buf + f->nu;
	ch->bm = buf + n;
	ch->bn = ch->bm + f->nu;
	pl->hint[0] = buf + 2 * n;
	pl->hint[1] = pl->hint[0] + f->nu;
	for (i = 0; i < n; i++)
		pl->hint[0][i] = -1;
	pl->memo.ent[0] = buf + 3 * n;
	pl->memo.ent[1] = pl->memo.ent[0] + MEMO * n;
	pl->k = rbuf;
	pl->kmax = rbuf + nk;
	return 0;
}

static void
plan_fini(struct plan *pl)
{
	free(pl->m);
	free(pl->k);
}

/* Plan on one field; the grid is written when this plan has fewer cells
 * than *best (then updated). */
static int
plan_field(
    const struct field *f, REAL srt, long *best, long need[2], Grid_par_t *g)
{
	struct plan pl;
	struct choice ch;
	long least = plan_least(f, srt);
	if (*best >= 0 && least >= *best)
		return 0; /* even its least cannot win */
	if (plan_init(&pl, &ch, f, srt, _TRIM_MAXISO, least) != 0)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	plan_best(&pl, &ch);
	if (ch.cells < 0 && need[0] == 0)
		need[0] = ch.need[0], need[1] = ch.need[1];
	if (ch.cells >= 0 && (*best < 0 || ch.cells < *best)) {
		*best = ch.cells;
		trim_grid_clear(g);
		if (trim_grid_alloc(g, (int)total(ch.bm, f->nu) + 1,
		        (int)total(ch.bn, f->nv) + 1)
		    != 0) {
			plan_fini(&pl);
			return Trim_error_state()->number;
		}
		place(f->bu, f->nu, ch.bm, g->u);
		place(f->bv, f->nv, ch.bn, g->v);
	}
	plan_fini(&pl);
	return 0;
}

/* The table's maxima, or new ones in *own (freed by the caller) for a
 * table made without them. */
static const struct trim_grid_aid *
table_aid(const struct trim_bounds *t, struct trim_grid_aid **own)
{
	*own = NULL;
	if (t->aid)
		return t->aid;
	return *own = trim_grid_aid_new(t);
}

/* Two plans: equal cells per knot span, and equal cells per
 * sub-rectangle of the table (denser where the surface bends more
 * within a span, but with the sub-rectangle breaks as lines).  The one
 * with fewer cells wins; the second is not even tried when its least
 * (every sub-rectangle break a line) cannot. */
int
trim_grid_adaptive_table(const struct trim_bounds *t, REAL srt, Grid_par_t *g)
{
	struct trim_grid_aid *own;
	const struct trim_grid_aid *aid;
	long best = -1, need[2] = { 0, 0 };
	int st;
	memset(g, 0, sizeof *g);
	if (!(srt > 0.0) || !isfinite(srt))
		return trim_error_set(
		    _TRIM_ERR_SRT, "SRT %g is not a positive number", srt);
	if (t->nsu + 1 > _TRIM_MAXISO || t->nsv + 1 > _TRIM_MAXISO)
		return too_many_knots(t->nsu + 1 > _TRIM_MAXISO ? 0 : 1,
		    t->nsu + 1 > _TRIM_MAXISO ? t->nsu : t->nsv);
	if (!(aid = table_aid(t, &own)))
		return Trim_error_state()->number;
	{
		struct field fs
		    = { t->nsu, t->nsv, t->bu, t->bv, t->span, &aid->span };
		struct field fr = { t->nsu * t->sub, t->nsv * t->sub, t->sbu,
			t->sbv, t->rect, &aid->rect };
		st = plan_field(&fs, srt, &best, need, g);
		if (!st && t->sub > 1 && fr.nu < _TRIM_MAXISO
		    && fr.nv < _TRIM_MAXISO)
			st = plan_field(&fr, srt, &best, need, g);
	}
	trim_grid_aid_free(own);
	if (st) {
		trim_grid_clear(g);
		return st;
	}
	if (best < 0)
		return trim_error_set(_TRIM_ERR_SRT,
		    "SRT %g needs %ld x %ld iso-lines, more "
		    "than %d in a direction",
		    srt, need[0], need[1], _TRIM_MAXISO);
	return 0;
}

int
trim_grid_adaptive(const nurbs_surface *nb, REAL srt, Grid_par_t *g)
{
	struct trim_bounds *t;
	int st;
	memset(g, 0, sizeof *g);
	if (!(srt > 0.0) || !isfinite(srt))
		return trim_error_set(
		    _TRIM_ERR_SRT, "SRT %g is not a positive number", srt);
	t = trim_bounds_new(nb, 0);
	if (!t)
		return Trim_error_state()->number;
	st = trim_grid_adaptive_table(t, srt, g);
	trim_bounds_free(t);
	return st;
}

/* =====================================================================
 * Bounds of cells and grids
 * =================================================================== */

void
trim_grid_cell_derivs(
    const nurbs_surface *nb, REAL s0, REAL s1, REAL t0, REAL t1, trim_bound2 *b)
{
	if (trim_bounds_rect_exact(nb, s0, s1, t0, t1, b) != 0)
		b->muu = b->muv = b->mvv = HUGE_VAL;
}

REAL
trim_grid_cell_bound(
    const nurbs_surface *nb, REAL s0, REAL s1, REAL t0, REAL t1)
{
	trim_bound2 b;
	trim_grid_cell_derivs(nb, s0, s1, t0, t1, &b);
	return trim_bound_deviation(&b, fabs(s1 - s0), fabs(t1 - t0));
}

REAL
trim_grid_bound_table(const struct trim_bounds *t, const Grid_par_t *g)
{
	/* Cells not subdivided (x / 1 is exactly x). */
	return trim_grid_bound_refined(t, g, 1, 1);
}

REAL
trim_grid_bound(const nurbs_surface *nb, const Grid_par_t *g)
{
	struct trim_bounds *t = trim_bounds_new(nb, 0);
	REAL worst;
	if (!t)
		return HUGE_VAL;
	worst = trim_grid_bound_table(t, g);
	trim_bounds_free(t);
	return worst;
}

/* =====================================================================
 * Refined grids: beyond _TRIM_MAXISO lines
 * =================================================================== */

/* Smallest factor f such that cutting span I into ceil(c[I] / f) cells
 * gives at most _TRIM_MAXISO lines; the reduced counts go to c. */
static int
reduce_counts(int *c, int n, int *f)
{
	int k, I;
	long lines;
	for (k = 1; k <= TRIM_GRID_MAX_REFINE; k++) {
		for (lines = 1, I = 0; I < n; I++)
			lines += (c[I] + k - 1) / k;
		if (lines <= _TRIM_MAXISO)
			break;
	}
	if (k > TRIM_GRID_MAX_REFINE)
		return -1;
	for (I = 0; I < n; I++)
		c[I] = (c[I] + k - 1) / k;
	*f = k;
	return 0;
}

/* The span-level plan with no line limit, reduced by factors. */
static int
refine_plan(
    const struct trim_bounds *t, REAL srt, Grid_par_t *g, int *fu, int *fv)
{
	struct trim_grid_aid *own;
	const struct trim_grid_aid *aid = table_aid(t, &own);
	struct field fs = { t->nsu, t->nsv, t->bu, t->bv, t->span,
		aid ? &aid->span : NULL };
	struct plan pl;
	struct choice ch;
	int st = 0;
	if (!aid)
		return Trim_error_state()->number;
	if (plan_init(&pl, &ch, &fs, srt, COUNT_CAP, plan_least(&fs, srt))
	    != 0) {
		trim_grid_aid_free(own);
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	}
	plan_best(&pl, &ch);
	if (ch.cells < 0 || reduce_counts(ch.bm, t->nsu, fu) != 0
	    || reduce_counts(ch.bn, t->nsv, fv) != 0)
		st = trim_error_set(_TRIM_ERR_SRT,
		    "SRT %g would need more than %d cells in a direction "
		    "(%d iso-lines, each cell cut into at most %d)",
		    srt, _TRIM_MAXISO * TRIM_GRID_MAX_REFINE, _TRIM_MAXISO,
		    TRIM_GRID_MAX_REFINE);
	else if ((st = trim_grid_alloc(g, (int)total(ch.bm, t->nsu) + 1,
	              (int)total(ch.bn, t->nsv) + 1))
	    == 0) {
		place(t->bu, t->nsu, ch.bm, g->u);
		place(t->bv, t->nsv, ch.bn, g->v);
	}
	plan_fini(&pl);
	trim_grid_aid_free(own);
	return st;
}

int
trim_grid_adaptive_refined(
    const struct trim_bounds *t, REAL srt, Grid_par_t *g, int *fu, int *fv)
{
	int st = trim_grid_adaptive_table(t, srt, g);
	*fu = *fv = 1;
	if (st != _TRIM_ERR_SRT || !(srt > 0.0) || !isfinite(srt))
		return st;
	Trim_error_clear();
	st = refine_plan(t, srt, g, fu, fv);
	if (st)
		*fu = *fv = 1;
	return st;
}

REAL
trim_grid_bound_refined(
    const struct trim_bounds *t, const Grid_par_t *g, int fu, int fv)
{
	REAL worst = 0.0;
	int i, j;
	for (i = 1; i < g->nu; i++)
		for (j = 1; j < g->nv; j++) {
			trim_bound2 m;
			REAL d;
			trim_bounds_lookup(
			    t, g->u[i], g->u[i + 1], g->v[j], g->v[j + 1], &m);
			d = trim_bound_deviation(&m,
			    (g->u[i + 1] - g->u[i]) / fu,
			    (g->v[j + 1] - g->v[j]) / fv);
			if (d > worst)
				worst = d;
		}
	return worst;
}
