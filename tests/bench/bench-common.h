/* bench-common.h - what the tessellation benchmarks (bench-tess against
 * GLU, bench-occt against OpenCASCADE) share: reading the examples,
 * libtrim's side of the matched search, and the table they print.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The matching is the same for every tool: for a target accuracy (a
 * fraction of the bounding-box diagonal) each tool walks its own ladder
 * of parameters, coarse to fine, and the first (cheapest) run whose
 * achieved max(interior, boundary) deviation (or, in the geometric
 * table, max(closest, boundary)) is <= target is the one timed and
 * printed.  libtrim has two parameters: for each SRT of 16, 8, 4, 2, 1
 * times the target it walks a CRT ladder from 16 times the guide's
 * default (diagonal / 30) down, BENCH_CRT_STEPS steps at most, and the
 * fastest run found counts.
 */
#ifndef TRIM_TESTS_BENCH_COMMON_H
#define TRIM_TESTS_BENCH_COMMON_H

#include <trim/trim-types.h>

#include "deviation.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BENCH_RUNS 5      /* timed runs; the best one counts */
/* The paired timing of the two runs found (bench_trim_pair): rounds of
 * a row of each tool's runs (at least BENCH_PAIR_BATCH runs and
 * BENCH_ROW_MS ms, at most BENCH_ROW_MAX runs), at least
 * BENCH_PAIR_ROUNDS rounds, and more while under BENCH_PAIR_MS in all. */
#define BENCH_PAIR_BATCH 3
#define BENCH_ROW_MS 2.0
#define BENCH_ROW_MAX 100
#define BENCH_PAIR_ROUNDS 5
#define BENCH_PAIR_MS 1500.0
#define BENCH_PAIR_MAX_ROUNDS 200
#define BENCH_SRT_START 16.0 /* SRT ladder: 16, 8, 4, 2, 1 x target */
#define BENCH_CRT_START (16.0 / 30.0) /* x diagonal, then halved */
#define BENCH_CRT_STEPS 18

struct bench_run {
	int found;       /* the target was met */
	REAL param;      /* the tool's parameter of this run */
	int ntri;        /* triangles */
	double ms;       /* best of the timed runs */
	double cold;     /* the first run of this parameter */
	struct bench_dev dev;
	REAL srt;        /* libtrim's SRT (0 for the other tools) */
};

double bench_now_ms(void);
/* Read data/NAME of the source tree (TRIM_SRCDIR); message on failure. */
int bench_read(const char *name, Trimmed_nurbs_t **tn);
REAL bench_diagonal(const nurbs_surface *s);
/* max(interior, boundary). */
REAL bench_dev_max(const struct bench_dev *d);

/* What runs are matched on: the brief's max(interior, boundary), or the
 * geometric max(closest, boundary) (the same measure for both tools, for
 * tools that follow the geometry but not the parametrization). */
enum bench_match { BENCH_MATCH_UV, BENCH_MATCH_GEOM };

REAL bench_dev_match(const struct bench_dev *d, enum bench_match how);

/* One run of a tool with parameter p: returns its time in ms (< 0 when
 * the tool refuses p); when m is not NULL it also leaves the mesh there,
 * domain points and triangles (mapped by the caller), and the number of
 * triangles the tool made in *ntri. */
typedef double (*bench_run_fn)(void *ctx, REAL p, struct bench_mesh *m,
    int *ntri);

/* A tool's ladder: p = p0, p0 / 2, ... (steps at most) until a run meets
 * target under how; it stops early when the tool refuses p, makes more
 * than max_tri triangles, takes more than max_ms, or six steps in a row
 * bring the deviation no closer.  The run found is timed runs times
 * (best kept) and gets its closest-point deviation; m keeps its mesh. */
void bench_ladder(bench_run_fn run, void *ctx, const Trimmed_nurbs_t *tn,
    REAL p0, int steps, REAL target, enum bench_match how, int max_tri,
    double max_ms, int runs, struct bench_mesh *m, struct bench_run *r);

/* libtrim's search (see the top of this file). */
void bench_trim_match(Trimmed_nurbs_t *tn, REAL target, enum bench_match how,
    struct bench_mesh *m, struct bench_run *r);
/* Time libtrim's run lib (as bench_trim_match found it) and another
 * tool's run other (run and ctx, as its ladder found it) again, in
 * rounds of a row of runs of each (libtrim's, the
 * other's, libtrim's, ...), and keep each one's best of these rounds
 * only: a machine that slows down for a while then slows both, and
 * their ratio holds where two separate best-of-5 drift apart (by 25%
 * on the small cases).  Runs come in rows, as in the ladders, because
 * the first run after the other tool's finds cold caches: on the small
 * cases that costs as much as a libtrim run.  Nothing is done unless
 * both were found. */
void bench_trim_pair(Trimmed_nurbs_t *tn, struct bench_run *lib,
    bench_run_fn run, void *ctx, struct bench_run *other);
/* libtrim once with par, timed runs times (r->ntri, r->ms, r->cold). */
int bench_trim_time(Trimmed_nurbs_t *tn, const Trim_par_t *par, int runs,
    struct bench_run *r);

/* The table: one row per tool and case. */
void bench_print_header(const char *other, enum bench_match how);
/* case and target are printed when name is not NULL; ratio is
 * libtrim's time / this row's time (printed when ref is not NULL).
 * Deviations and the parameter are printed divided by diag. */
void bench_print_row(const char *name, REAL rel, REAL diag, const char *tool,
    const char *pname, const struct bench_run *r,
    const struct bench_run *ref);
/* other: the tool's name; ladder: how its parameter is searched. */
void bench_print_legend(const char *other, const char *ladder);

/* The goal of a table: libtrim's time over the other tool's at most
 * goal.  bench_tally_add() counts a case (ref: libtrim's run, r: the
 * other's); bench_tally_print() prints the count and the worst case,
 * and starts a new table. */
struct bench_tally {
	double goal, worst;
	int cases, compared, met;
	char worst_case[48];
};
void bench_tally_add(struct bench_tally *t, const char *name, REAL rel,
    const struct bench_run *ref, const struct bench_run *r);
void bench_tally_print(struct bench_tally *t, const char *other);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TESTS_BENCH_COMMON_H */
