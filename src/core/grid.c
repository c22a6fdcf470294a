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
 */
#include "config.h"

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
	/* Room for _TRIM_MAXISO lines, so that insertions never move. */
	g->u = malloc((_TRIM_MAXISO + 1) * sizeof *g->u);
	g->v = malloc((_TRIM_MAXISO + 1) * sizeof *g->v);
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

int
trim_grid_uniform(const nurbs_surface *nb, int nu, int nv, Grid_par_t *g)
{
	REAL *bu = NULL, *bv = NULL;
	int *m = NULL, nsu = 0, nsv = 0, st;
	memset(g, 0, sizeof *g);
	if ((st = trim_nurbs_check(nb)) != 0)
		return st;
	bu = trim_bounds_breaks(nb, 0, &nsu);
	bv = trim_bounds_breaks(nb, 1, &nsv);
	m = malloc((size_t)(nb->ncpu + nb->ncpv + 2) * sizeof *m);
	if (!bu || !bv || !m) {
		st = trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
		goto done;
	}
	nu = clamp_iso(nu);
	nv = clamp_iso(nv);
	if (nu < nsu + 1)
		nu = nsu + 1; /* the knots must be in */
	if (nv < nsv + 1)
		nv = nsv + 1;
	if (nu > _TRIM_MAXISO || nv > _TRIM_MAXISO) {
		st = too_many_knots(
		    nu > _TRIM_MAXISO ? 0 : 1, nu > _TRIM_MAXISO ? nsu : nsv);
		goto done;
	}
	if ((st = trim_grid_alloc(g, nu, nv)) != 0)
		goto done;
	spread(bu, nsu, nu - 1, m, g->u);
	spread(bv, nsv, nv - 1, m, g->v);
done:
	free(bu);
	free(bv);
	free(m);
	return st;
}

/* =====================================================================
 * Adaptive grids
 * =================================================================== */

/* What a plan works on: intervals of u and v (spans, or the table's
 * sub-rectangles) and a bound for each pair. */
struct field {
	int nu, nv;
	const REAL *bu, *bv; /* breaks [0..nu], [0..nv] */
	const trim_bound2 *M; /* [I * nv + J] */
};

struct plan {
	const struct field *f;
	REAL srt;
	long limit; /* most lines a direction may have */
	int *m, *n; /* cells per interval in u and in v */
	REAL *au, *av; /* see start_bounds */
	REAL *k; /* cell widths of the other direction, see widths */
};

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
	if (!(hmax > 0.0))
		return COUNT_CAP;
	c = ceil(len / hmax);
	if (c > COUNT_CAP)
		return COUNT_CAP;
	return c < 1.0 ? 1 : (int)c;
}

/* The fewest cells for interval I of direction dir (0: u) given the
 * counts of the other direction, checked against rounding. */
static int
fewest(const struct plan *pl, int dir, int I)
{
	const struct field *f = pl->f;
	int nother = dir ? f->nu : f->nv, J, best = 1;
	const REAL *b = dir ? f->bv : f->bu;
	REAL len = b[I + 1] - b[I], h = len;
	for (J = 0; J < nother; J++) {
		const trim_bound2 *M
		    = dir ? &f->M[J * f->nv + I] : &f->M[I * f->nv + J];
		int c;
		REAL k = pl->k[J];
		/* For v, the same problem with the roles swapped. */
		trim_bound2 sw = { M->mvv, M->muv, M->muu };
		const trim_bound2 *A = dir ? &sw : M;
		/* Cells of width h (the most so far) already meet this
		 * sub-rectangle's bound: it cannot raise the count, so skip
		 * the square root.  Most are skipped; the plan is the same. */
		if (trim_bound_deviation(A, h, k) <= pl->srt)
			continue;
		c = cells_for(len, widest(A->muu, A->muv, A->mvv, k, pl->srt));
		while (c < COUNT_CAP
		    && trim_bound_deviation(A, len / c, k) > pl->srt)
			c++;
		if (c > best) {
			best = c;
			h = len / c;
		}
	}
	return best;
}

/* A feasible start: a share theta of SRT for u, 1 - theta for v.  Each
 * interval's count follows from its largest bound (au, av). */
static void
start(const struct plan *pl, REAL theta)
{
	const struct field *f = pl->f;
	int I, J;
	for (I = 0; I < f->nu; I++)
		pl->m[I] = cells_for(f->bu[I + 1] - f->bu[I],
		    sqrt(8.0 * pl->srt * theta / pl->au[I]));
	for (J = 0; J < f->nv; J++)
		pl->n[J] = cells_for(f->bv[J + 1] - f->bv[J],
		    sqrt(8.0 * pl->srt * (1 - theta) / pl->av[J]));
}

/* The largest bound a start must meet along each interval: Muu + Muv
 * over a u interval's sub-rectangles, Mvv + Muv over a v interval's (a
 * NaN counts as infinite, as it would in cells_for). */
static void
start_bounds(const struct field *f, REAL *au, REAL *av)
{
	int I, J;
	for (I = 0; I < f->nu; I++)
		au[I] = 0.0;
	for (J = 0; J < f->nv; J++)
		av[J] = 0.0;
	for (I = 0; I < f->nu; I++)
		for (J = 0; J < f->nv; J++) {
			const trim_bound2 *M = &f->M[I * f->nv + J];
			REAL a = M->muu + M->muv, b = M->mvv + M->muv;
			au[I] = a > au[I] || isnan(a) ? (isnan(a) ? HUGE_VAL : a)
			                              : au[I];
			av[J] = b > av[J] || isnan(b) ? (isnan(b) ? HUGE_VAL : b)
			                              : av[J];
		}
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
 * dir, which stay fixed while dir's counts are chosen. */
static void
widths(const struct plan *pl, int dir)
{
	const struct field *f = pl->f;
	const REAL *o = dir ? f->bu : f->bv;
	const int *cnt = dir ? pl->m : pl->n;
	int J, n = dir ? f->nu : f->nv;
	for (J = 0; J < n; J++)
		pl->k[J] = (o[J + 1] - o[J]) / cnt[J];
}

/* Run the plan for one share theta; returns the line counts. */
static void
plan_run(const struct plan *pl, REAL theta, long *lu, long *lv)
{
	int round, I;
	start(pl, theta);
	for (round = 0; round < 2; round++) {
		widths(pl, 0);
		for (I = 0; I < pl->f->nu; I++)
			pl->m[I] = fewest(pl, 0, I);
		widths(pl, 1);
		for (I = 0; I < pl->f->nv; I++)
			pl->n[I] = fewest(pl, 1, I);
	}
	*lu = total(pl->m, pl->f->nu) + 1;
	*lv = total(pl->n, pl->f->nv) + 1;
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

/* The best plan over a few shares: cells (lines - 1 product) in *cells,
 * or -1 with the smallest need in need[2] when none fits. */
struct choice {
	long cells, need[2];
	int *bm, *bn; /* the counts of the best plan */
};

static void
plan_best(const struct plan *pl, struct choice *ch)
{
	static const REAL share[] = { 0.5, 0.1, 0.25, 0.4, 0.6, 0.75, 0.9 };
	const struct field *f = pl->f;
	long lu, lv;
	size_t i;
	ch->cells = -1;
	ch->need[0] = ch->need[1] = 0;
	for (i = 0; i < sizeof share / sizeof share[0]; i++) {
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
	}
}

/* A plan on field f with its scratch: counts and the best counts (ints),
 * start bounds and widths (reals).  Returns -1 when out of memory. */
static int
plan_init(struct plan *pl, struct choice *ch, const struct field *f,
    REAL srt, long limit)
{
	size_t n = (size_t)f->nu + (size_t)f->nv;
	int *buf = malloc(2 * n * sizeof *buf);
	REAL *rbuf = malloc(2 * n * sizeof *rbuf);
	if (!buf || !rbuf) {
		free(buf);
		free(rbuf);
		return -1;
	}
	pl->f = f;
	pl->srt = srt;
	pl->limit = limit;
	pl->m = buf;
	pl->n = buf + f->nu;
	ch->bm = buf + n;
	ch->bn = ch->bm + f->nu;
	pl->au = rbuf;
	pl->av = rbuf + f->nu;
	pl->k = rbuf + n;
	start_bounds(f, pl->au, pl->av);
	return 0;
}

static void
plan_fini(struct plan *pl)
{
	free(pl->m);
	free(pl->au);
}

/* Plan on one field; the grid is written when this plan has fewer cells
 * than *best (then updated). */
static int
plan_field(
    const struct field *f, REAL srt, long *best, long need[2], Grid_par_t *g)
{
	struct plan pl;
	struct choice ch;
	if (plan_init(&pl, &ch, f, srt, _TRIM_MAXISO) != 0)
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

/* Two plans: equal cells per knot span, and equal cells per
 * sub-rectangle of the table (denser where the surface bends more
 * within a span, but with the sub-rectangle breaks as lines).  The one
 * with fewer cells wins. */
int
trim_grid_adaptive_table(const struct trim_bounds *t, REAL srt, Grid_par_t *g)
{
	struct field fs = { t->nsu, t->nsv, t->bu, t->bv, t->span };
	struct field fr
	    = { t->nsu * t->sub, t->nsv * t->sub, t->sbu, t->sbv, t->rect };
	long best = -1, need[2] = { 0, 0 };
	int st;
	memset(g, 0, sizeof *g);
	if (!(srt > 0.0) || !isfinite(srt))
		return trim_error_set(
		    _TRIM_ERR_SRT, "SRT %g is not a positive number", srt);
	if (t->nsu + 1 > _TRIM_MAXISO || t->nsv + 1 > _TRIM_MAXISO)
		return too_many_knots(t->nsu + 1 > _TRIM_MAXISO ? 0 : 1,
		    t->nsu + 1 > _TRIM_MAXISO ? t->nsu : t->nsv);
	st = plan_field(&fs, srt, &best, need, g);
	if (!st && t->sub > 1 && fr.nu < _TRIM_MAXISO && fr.nv < _TRIM_MAXISO)
		st = plan_field(&fr, srt, &best, need, g);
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
	struct field fs = { t->nsu, t->nsv, t->bu, t->bv, t->span };
	struct plan pl;
	struct choice ch;
	int st = 0;
	if (plan_init(&pl, &ch, &fs, srt, COUNT_CAP) != 0)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
	plan_best(&pl, &ch);
	if (ch.cells < 0 || reduce_counts(ch.bm, t->nsu, fu) != 0
	    || reduce_counts(ch.bn, t->nsv, fv) != 0)
		st = trim_error_set(_TRIM_ERR_SRT,
		    "SRT %g needs more than %d x %d sub-cells "
		    "a direction",
		    srt, _TRIM_MAXISO, TRIM_GRID_MAX_REFINE);
	else if ((st = trim_grid_alloc(g, (int)total(ch.bm, t->nsu) + 1,
	              (int)total(ch.bn, t->nsv) + 1))
	    == 0) {
		place(t->bu, t->nsu, ch.bm, g->u);
		place(t->bv, t->nsv, ch.bn, g->v);
	}
	plan_fini(&pl);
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
