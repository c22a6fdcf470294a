/* bench-common.c - the tessellation benchmarks' shared part: reading,
 * libtrim's matched runs, the table (see bench-common.h).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <trim/trim-ext.h>

#include "bench-common.h"

double
bench_now_ms(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

int
bench_read(const char *name, Trimmed_nurbs_t **tn)
{
	char path[4096];
	const char *src = getenv("TRIM_SRCDIR");
	snprintf(path, sizeof path, "%s/data/%s", src ? src : TRIM_SRCDIR,
	         name);
	*tn = NULL;
	if (Trim_read_trimmed_nurbs_file(path, tn)) {
		printf("%-16s cannot read: %s\n", name, Trim_error_msg());
		return -1;
	}
	return 0;
}

REAL
bench_diagonal(const nurbs_surface *s)
{
	Bbox_t b;
	Trim_nurbs_bbox((nurbs_surface *)s, &b);
	return sqrt((b.xmax - b.xmin) * (b.xmax - b.xmin) +
	            (b.ymax - b.ymin) * (b.ymax - b.ymin) +
	            (b.zmax - b.zmin) * (b.zmax - b.zmin));
}

REAL
bench_dev_max(const struct bench_dev *d)
{
	return d->interior > d->boundary ? d->interior : d->boundary;
}

REAL
bench_dev_match(const struct bench_dev *d, enum bench_match how)
{
	REAL a = how == BENCH_MATCH_UV ? d->interior : d->closest;
	return a > d->boundary ? a : d->boundary;
}

/* Measure m for the ladder (closest only when matching on it). */
static void
measure(const Trimmed_nurbs_t *tn, enum bench_match how, struct bench_mesh *m,
        struct bench_dev *d)
{
	bench_mesh_map(m, tn->nurbs);
	bench_dev_measure(tn->nurbs, &tn->tree, m, d);
	if (how == BENCH_MATCH_GEOM)
		d->closest = bench_dev_closest(tn->nurbs, m);
}

/* Time the run found: runs - 1 more runs, the best kept. */
static void
time_more(bench_run_fn run, void *ctx, int runs, struct bench_run *r)
{
	int k;
	for (k = 1; k < runs; k++) {
		double t = run(ctx, r->param, NULL, NULL);
		r->ms = t >= 0.0 && t < r->ms ? t : r->ms;
	}
}

void
bench_ladder(bench_run_fn run, void *ctx, const Trimmed_nurbs_t *tn, REAL p0,
             int steps, REAL target, enum bench_match how, int max_tri,
             double max_ms, int runs, struct bench_mesh *m,
             struct bench_run *r)
{
	REAL p = p0, best = HUGE_VAL, dev;
	int k, stale = 0;
	r->found = 0;
	r->srt = 0.0;
	for (k = 0; k < steps; k++, p /= 2.0) {
		r->cold = r->ms = run(ctx, p, m, &r->ntri);
		if (r->ms < 0.0)
			return;
		measure(tn, how, m, &r->dev);
		dev = bench_dev_match(&r->dev, how);
		if (getenv("BENCH_VERBOSE"))
			fprintf(stderr, "  param %.3e: %d triangles, %.3f ms, "
			        "interior %.3e, boundary %.3e (%d edges)\n",
			        p, r->ntri, r->ms, r->dev.interior,
			        r->dev.boundary, r->dev.nbedges);
		if (dev <= target) {
			r->param = p;
			r->found = 1;
			break;
		}
		/* "Closer" means by more than 1%: not converging. */
		stale = dev < 0.99 * best ? 0 : stale + 1;
		best = dev < best ? dev : best;
		if (stale >= 6 || r->ntri > max_tri || r->ms > max_ms)
			return;
	}
	if (!r->found)
		return;
	time_more(run, ctx, runs, r);
	if (how != BENCH_MATCH_GEOM)
		r->dev.closest = bench_dev_closest(tn->nurbs, m);
}

/* ------------------------------------------------------------------
 * libtrim's side.
 * ---------------------------------------------------------------- */

struct trim_ctx {
	Trimmed_nurbs_t *tn;
	REAL srt;
	int calls;
};

/* One tessellation and mapping; its time in *ms. */
static int
trim_once(Trimmed_nurbs_t *tn, const Trim_par_t *par, Trimmed_surface_t **ts,
          double *ms)
{
	Trim_par_t p = *par;
	double t0 = bench_now_ms();
	*ts = NULL;
	if (Trim_triangulation(tn, &p, ts))
		return -1;
	Trim_new_surface(tn->nurbs, *ts);
	*ms = bench_now_ms() - t0;
	return 0;
}

static double
trim_run(void *ctx, REAL crt, struct bench_mesh *m, int *ntri)
{
	struct trim_ctx *c = ctx;
	Trimmed_surface_t *ts;
	Trim_par_t par;
	double ms;
	/* libtrim remembers the grid it planned for the last SRT of a
	 * surface (the editor's CRT slider keeps SRT); each run here asks
	 * for an SRT a hair different, so every time is that of a new
	 * request, as GLU's are.  The per-surface bounds table stays (the
	 * first run of a surface, "1st ms", shows its cost). */
	REAL srt = c->srt * (1.0 - 1e-12 * c->calls++);
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, srt, crt, &par);
	/* An SRT or CRT libtrim refuses ends the ladder: finer ones would
	 * be refused too. */
	if (trim_once(c->tn, &par, &ts, &ms))
		return -1.0;
	if (m) {
		bench_mesh_from_tsurf(m, ts);
		*ntri = ts->npol;
	}
	Trim_delete_surface(ts);
	return ms;
}

/* libtrim's search, by the rule the other tools' ladders follow: SRT
 * from 16 times the target down to the target (as their tolerances
 * start at 16 times the target), each with a CRT ladder from 16 times
 * the guide's default (diagonal / 30) down; the fastest run that meets
 * the target is kept.  SRT = target always meets the interior part of
 * the uv table (libtrim certifies it); a looser SRT may still meet it, as
 * the certified bound is an upper bound. */
void
bench_trim_match(Trimmed_nurbs_t *tn, REAL target, enum bench_match how,
                 struct bench_mesh *m, struct bench_run *r)
{
	REAL mult, crt0 = BENCH_CRT_START * bench_diagonal(tn->nurbs);
	r->found = 0;
	for (mult = BENCH_SRT_START; mult >= 1.0; mult /= 2.0) {
		struct trim_ctx c = { tn, mult * target, 0 };
		struct bench_run t;
		bench_ladder(trim_run, &c, tn, crt0, BENCH_CRT_STEPS, target,
		             how, 50000000, 1e5, BENCH_RUNS, m, &t);
		t.srt = c.srt;
		if (t.found && (!r->found || t.ms < r->ms))
			*r = t;
	}
}

/* The best of a row of runs of run(ctx, p): at least n runs, and more
 * until they took BENCH_ROW_MS (at most BENCH_ROW_MAX runs).  The first
 * runs warm the caches and predictors that the other tool's row
 * cooled; a row of three 25 us runs is not warm yet (its best was 25%
 * above the steady state), one of 2 ms is.  The total time is added to
 * *spent.  Negative when the tool refuses p. */
static double
best_in_a_row(bench_run_fn run, void *ctx, REAL p, int n, double *spent)
{
	double best = HUGE_VAL, row = 0.0;
	int k;
	for (k = 0; k < n || (row < BENCH_ROW_MS && k < BENCH_ROW_MAX); k++) {
		double t = run(ctx, p, NULL, NULL);
		if (t < 0.0)
			return -1.0;
		best = t < best ? t : best;
		row += t;
	}
	*spent += row;
	return best;
}

void
bench_trim_pair(Trimmed_nurbs_t *tn, struct bench_run *lib, bench_run_fn run,
                void *ctx, struct bench_run *other)
{
	struct trim_ctx c = { tn, lib->srt, 0 };
	double best_lib = HUGE_VAL, best_other = HUGE_VAL, spent = 0.0;
	int rounds;
	if (!lib->found || !other->found)
		return;
	for (rounds = 0; rounds < BENCH_PAIR_ROUNDS ||
	                 (spent < BENCH_PAIR_MS &&
	                  rounds < BENCH_PAIR_MAX_ROUNDS);
	     rounds++) {
		double a = best_in_a_row(trim_run, &c, lib->param,
		                         BENCH_PAIR_BATCH, &spent);
		double b = best_in_a_row(run, ctx, other->param,
		                         BENCH_PAIR_BATCH, &spent);
		if (a < 0.0 || b < 0.0)
			return; /* refused now: the ladders' times stay */
		best_lib = a < best_lib ? a : best_lib;
		best_other = b < best_other ? b : best_other;
	}
	lib->ms = best_lib;
	other->ms = best_other;
}

int
bench_trim_time(Trimmed_nurbs_t *tn, const Trim_par_t *par, int runs,
                struct bench_run *r)
{
	Trimmed_surface_t *ts;
	double ms;
	int k;
	for (k = 0; k < runs; k++) {
		if (trim_once(tn, par, &ts, &ms)) {
			fprintf(stderr, "bench: libtrim: %s\n",
			        Trim_error_msg());
			return -1;
		}
		if (k == 0) {
			r->cold = r->ms = ms;
			r->ntri = ts->npol;
		}
		r->ms = ms < r->ms ? ms : r->ms;
		Trim_delete_surface(ts);
	}
	return 0;
}

/* ------------------------------------------------------------------
 * The table.
 * ---------------------------------------------------------------- */

void
bench_print_header(const char *other, enum bench_match how)
{
	printf("\nlibtrim vs %s, matched on %s\n", other,
	       how == BENCH_MATCH_UV
	               ? "max(interior, boundary) (uv-interpolation bound)"
	               : "max(closest, boundary) (geometric)");
	printf("%-16s %6s %-8s %-22s %8s %9s %9s %9s %9s %9s %7s\n", "case",
	       "target", "tool", "param", "tri", "ms", "1st ms", "interior",
	       "boundary", "closest", "ratio");
}

void
bench_print_row(const char *name, REAL rel, REAL diag, const char *tool,
                const char *pname, const struct bench_run *r,
                const struct bench_run *ref)
{
	char target[16] = "", param[48] = "-";
	if (name)
		snprintf(target, sizeof target, "%.0e", rel);
	if (!r->found) {
		printf("%-16s %6s %-8s %-22s %8s %9s %9s %9s %9s %9s %7s\n",
		       name ? name : "", target, tool, param, "n/a", "n/a",
		       "n/a", "n/a", "n/a", "n/a", ref ? "n/a" : "");
		return;
	}
	if (r->srt > 0.0)
		snprintf(param, sizeof param, "srt=%.0e,%s=%.2e", r->srt / diag,
		         pname, r->param / diag);
	else
		snprintf(param, sizeof param, "%s=%.2e", pname, r->param / diag);
	printf("%-16s %6s %-8s %-22s %8d %9.3f %9.3f %9.2e %9.2e %9.2e ",
	       name ? name : "", target, tool, param, r->ntri, r->ms, r->cold,
	       r->dev.interior / diag, r->dev.boundary / diag,
	       r->dev.closest / diag);
	if (!ref)
		printf("%7s\n", "");
	else if (!ref->found || r->ms <= 0.0)
		printf("%7s\n", "n/a");
	else
		printf("%7.3f\n", ref->ms / r->ms);
}

void
bench_tally_add(struct bench_tally *t, const char *name, REAL rel,
                const struct bench_run *ref, const struct bench_run *r)
{
	double ratio;
	t->cases++;
	if (!ref->found || !r->found || r->ms <= 0.0)
		return;
	ratio = ref->ms / r->ms;
	t->compared++;
	t->met += ratio <= t->goal;
	if (t->compared == 1 || ratio > t->worst) {
		t->worst = ratio;
		snprintf(t->worst_case, sizeof t->worst_case, "%s %.0e", name,
		         rel);
	}
}

void
bench_tally_print(struct bench_tally *t, const char *other)
{
	printf("goal (ratio <= %g) met in %d of the %d cases both tools "
	       "could run", t->goal, t->met, t->compared);
	if (t->compared)
		printf("; worst ratio %.3f (%s)", t->worst, t->worst_case);
	if (t->cases > t->compared)
		printf("; %d cases where %s or libtrim found no run",
		       t->cases - t->compared, other);
	printf("\n");
	t->cases = t->compared = t->met = 0;
	t->worst = 0.0;
	t->worst_case[0] = '\0';
}

void
bench_print_legend(const char *other, const char *ladder)
{
	printf("target: the deviation both tools must meet; it, the "
	       "deviations and the parameters are fractions of the\n"
	       "  bbox diagonal.  Each tool's parameter"
	       " is searched (coarse to fine, factor 2) for its cheapest\n"
	       "  run whose deviation (as the table's title says) is <= "
	       "target, the same rule for both\n"
	       "  tools (a ladder also stops after 6 steps without "
	       "improvement):\n"
	       "  libtrim: SRT = target x 16, 8, 4, 2, 1, each with CRT = "
	       "diagonal x 16/30, 8/30, ... (16 x the guide's\n"
	       "  default, then halved); the fastest run that meets the "
	       "target counts;\n  %s: %s\n"
	       "  n/a: not reached within the ladder (no ratio then).\n"
	       "interior: max |S(bary(uv)) - bary(S(corners))| (edge "
	       "midpoints, centroids), the bound libtrim certifies;\n"
	       "boundary: max distance from the exact trimmed boundary "
	       "(trims on the surface) to the mesh boundary;\n"
	       "closest: max distance of triangle midpoints/centroids to the "
	       "surface (Newton projection), the geometric\n"
	       "  error (<= interior); the second table matches on it, as "
	       "a tool may follow the geometry and not the\n"
	       "  parametrization.\n"
	       "ms: the best of the paired rounds: once both searches are "
	       "done, the two runs found are timed again in\n"
	       "  turn, rows of %d runs and %.0f ms at least each (libtrim, "
	       "%s, libtrim, ...; the first runs of a row\n"
	       "  warm the caches), %d rounds\n"
	       "  and more while under %.1f s in all, so that a machine "
	       "slowing down for a while slows both (a tool\n"
	       "  alone: best of %d runs);\n"
	       "1st ms: the first run with that "
	       "parameter (libtrim's bounds table is cached by surface\n"
	       "  contents, so only the first parameter tried on a surface "
	       "pays for it; its memo of the last grid\n"
	       "  plan is defeated: every libtrim run asks for an SRT a hair "
	       "different); ratio = libtrim ms / %s ms.\n"
	       "Each run's output is new memory for both tools (libtrim: "
	       "a new mesh with points and normals; GLU: a soup\n"
	       "  of positions and normals).\n",
	       other, ladder, BENCH_PAIR_BATCH, BENCH_ROW_MS, other,
	       BENCH_PAIR_ROUNDS,
	       BENCH_PAIR_MS / 1000.0, BENCH_RUNS, other);
}
