/* bench-tess-scale.c - does the trimmed tessellation stay linear?  Time
 * and peak memory per triangle for growing sizes (`make bench`).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * For each case the first call (a surface the bounds cache has not seen
 * yet) and the best of a few later calls are timed, tessellation plus
 * mapping; ns/tri should stay about flat as the triangle count grows by
 * 1000x, and so should bytes/tri.  Peak memory is counted by wrapping
 * malloc (glibc's __libc_* allocator, usable sizes): the largest heap in
 * use during the first call, above what was in use before it, so the
 * bounds table, the scratch arrays and the result all count.  The
 * same wrapper counts the allocation calls (malloc, calloc, realloc) of
 * a later call: fewer, larger blocks are a speed win on small meshes.
 *
 * With arguments, `bench-tess-scale FILE REL [RUNS]` runs one adaptive
 * case RUNS times (default 20) and prints its figures: a target for
 * callgrind or perf.  REL < 0 means a uniform grid of -REL lines.
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sys/resource.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#include "bench-common.h"

/* ------------------------------------------------------------------
 * Counting allocator (glibc only, and not under a sanitizer, which has
 * its own).
 * ---------------------------------------------------------------- */

#if defined(__SANITIZE_ADDRESS__)
#define NO_COUNTING 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define NO_COUNTING 1
#endif
#endif

#if defined(__GLIBC__) && !defined(NO_COUNTING)
#include <malloc.h>
#define COUNTING 1

extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
extern void __libc_free(void *);

static size_t heap_now, heap_peak;
static long heap_calls; /* allocation calls so far */

static void
heap_add(void *p)
{
	heap_calls++;
	if (p) {
		heap_now += malloc_usable_size(p);
		if (heap_now > heap_peak)
			heap_peak = heap_now;
	}
}

void *
malloc(size_t n)
{
	void *p = __libc_malloc(n);
	heap_add(p);
	return p;
}

void *
calloc(size_t n, size_t m)
{
	void *p = __libc_calloc(n, m);
	heap_add(p);
	return p;
}

void *
realloc(void *q, size_t n)
{
	size_t old = q ? malloc_usable_size(q) : 0;
	void *p = __libc_realloc(q, n);
	if (p || n == 0)
		heap_now -= old;
	heap_add(p);
	return p;
}

void
free(void *p)
{
	if (p)
		heap_now -= malloc_usable_size(p);
	__libc_free(p);
}
#endif

struct figures {
	int ntri;
	double first, best; /* ms */
	double peak;        /* bytes over the first call, or -1 */
	double phase[4];    /* per triangle, as phase[] */
	long faults[2];     /* the first call's, as faults[] */
	long allocs[2];     /* allocation calls of the first, the last call */
};

#ifdef COUNTING
/* Heap figures of the last call (bytes above the heap before it): the
 * peak of the triangulation, what it left, the peak of the mapping and
 * what that left (the result). */
static double phase[4];
#endif
static long faults[2]; /* minor page faults of the last call's phases */
static long allocs; /* allocation calls of the last call, or -1 */

static long
minflt(void)
{
	struct rusage ru;
	getrusage(RUSAGE_SELF, &ru);
	return ru.ru_minflt;
}

/* One tessellation and mapping; its time, or -1 on failure. */
static double
once(Trimmed_nurbs_t *tn, Trim_par_t *par, int *ntri)
{
	Trimmed_surface_t *ts = NULL;
	long f0 = minflt(), f1;
	double t0 = bench_now_ms(), t;
#ifdef COUNTING
	size_t base = heap_now;
	long calls = heap_calls;
	heap_peak = heap_now;
#endif
	if (Trim_triangulation(tn, par, &ts)) {
		fprintf(stderr, "bench-tess-scale: %s\n", Trim_error_msg());
		return -1.0;
	}
	f1 = minflt();
	faults[0] = f1 - f0;
#ifdef COUNTING
	phase[0] = (double)(heap_peak - base);
	phase[1] = (double)(heap_now - base);
	heap_peak = heap_now;
#endif
	Trim_new_surface(tn->nurbs, ts);
	t = bench_now_ms() - t0;
	faults[1] = minflt() - f1;
#ifdef COUNTING
	phase[2] = (double)(heap_peak - base);
	phase[3] = (double)(heap_now - base);
	allocs = heap_calls - calls;
#else
	allocs = -1;
#endif
	*ntri = ts->npol;
	Trim_delete_surface(ts);
	return t;
}

static int
measure(Trimmed_nurbs_t *tn, Trim_par_t *par, int runs, struct figures *f)
{
	int k;
	f->first = once(tn, par, &f->ntri);
	if (f->first < 0.0)
		return -1;
#ifdef COUNTING
	f->peak = phase[0] > phase[2] ? phase[0] : phase[2];
	for (k = 0; k < 4; k++)
		f->phase[k] = phase[k] / f->ntri;
#else
	f->peak = -1.0;
#endif
	/* Page faults are counted with or without the allocator. */
	f->faults[0] = faults[0];
	f->faults[1] = faults[1];
	f->allocs[0] = f->allocs[1] = allocs;
	f->best = f->first;
	for (k = 1; k < runs; k++) {
		double t = once(tn, par, &f->ntri);
		if (t < 0.0)
			return -1;
		f->best = t < f->best ? t : f->best;
		f->allocs[1] = allocs;
	}
	return 0;
}

static Trimmed_nurbs_t *
load(const char *name)
{
	char path[4096];
	Trimmed_nurbs_t *tn = NULL;
	if (strchr(name, '/'))
		snprintf(path, sizeof path, "%s", name);
	else
		snprintf(path, sizeof path, "%s/data/%s",
		         getenv("TRIM_SRCDIR") ? getenv("TRIM_SRCDIR")
		                               : TRIM_SRCDIR,
		         name);
	if (Trim_read_trimmed_nurbs_file(path, &tn)) {
		fprintf(stderr, "bench-tess-scale: %s\n", Trim_error_msg());
		return NULL;
	}
	return tn;
}

/* rel > 0: adaptive, SRT = CRT = rel * diagonal; rel <= 0: uniform
 * -rel x -rel lines, CRT = diagonal / 300 (as bench-tess's 50k row). */
static void
set_params(Trimmed_nurbs_t *tn, REAL rel, Trim_par_t *par)
{
	REAL d = bench_diagonal(tn->nurbs);
	if (rel > 0.0)
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, rel * d, rel * d, par);
	else
		Trim_set_params(_TRIM_UNIFORM, (int)-rel, (int)-rel, 0.0,
		                d / 300, par);
}

static void
print_row(const char *name, REAL rel, const struct figures *f)
{
	char label[64];
	if (rel > 0.0)
		snprintf(label, sizeof label, "srt %g", rel);
	else
		snprintf(label, sizeof label, "uniform %d", (int)-rel);
	printf("%-16s %-12s | %8d %9.3f %9.3f | %7.1f %7.1f | %7.1f %6ld\n",
	       name, label, f->ntri, f->first, f->best,
	       1e6 * f->first / f->ntri, 1e6 * f->best / f->ntri,
	       f->peak >= 0.0 ? f->peak / f->ntri : -1.0, f->allocs[1]);
}

static int
run_case(const char *name, REAL rel, int runs, int verbose)
{
	Trimmed_nurbs_t *tn = load(name);
	Trim_par_t par;
	struct figures f;
	int rc;
	if (!tn)
		return 1;
	set_params(tn, rel, &par);
	rc = measure(tn, &par, runs, &f);
	if (rc == 0)
		print_row(name, rel, &f);
	if (rc == 0 && verbose && f.peak >= 0.0)
		printf("  bytes/tri: triangulation peak %.1f, left %.1f; "
		       "mapping peak %.1f, left %.1f\n", f.phase[0],
		       f.phase[1], f.phase[2], f.phase[3]);
	if (rc == 0 && verbose)
		printf("  page faults: first call %ld + %ld, last call %ld + "
		       "%ld (triangulation + mapping)\n", f.faults[0],
		       f.faults[1], faults[0], faults[1]);
	if (rc == 0 && verbose && f.allocs[1] >= 0)
		printf("  allocation calls: first call %ld, last call %ld\n",
		       f.allocs[0], f.allocs[1]);
	Trim_free_trimmed_nurbs(tn);
	return rc ? 1 : 0;
}

int
main(int argc, char **argv)
{
	static const struct {
		const char *file;
		REAL rel;
	} cases[] = { { "baseline.tree", 1e-2 }, { "baseline.tree", 1e-3 },
		      { "baseline.tree", 1e-4 }, { "baseline.tree", 1e-5 },
		      { "islands.tree", 1e-3 },  { "islands.tree", 1e-4 },
		      { "islands.tree", 1e-5 },  { "baseline.tree", -100 },
		      { "baseline.tree", -200 }, { "baseline.tree", -290 } };
	size_t k;
	int rc = 0;
	printf("%-16s %-12s | %8s %9s %9s | %7s %7s | %7s %6s\n", "case",
	       "grid", "tri", "1st ms", "best ms", "ns/tri", "ns/tri", "B/tri",
	       "allocs");
	printf("%-16s %-12s | %8s %9s %9s | %7s %7s | %7s %6s\n", "", "", "",
	       "", "", "1st", "best", "peak 1st", "later");
	if (argc > 2)
		return run_case(argv[1], atof(argv[2]),
		                argc > 3 ? atoi(argv[3]) : 20, 1);
	for (k = 0; k < sizeof cases / sizeof cases[0]; k++)
		rc |= run_case(cases[k].file, cases[k].rel, 3, 0);
	printf("ns/tri: time per triangle of the first call and of the best "
	       "of 3; B/tri: peak heap\nbytes per triangle during the first "
	       "call; allocs: allocation calls (malloc, calloc,\nrealloc) "
	       "of the last call (both counting malloc; -1 where not "
	       "available)\n");
	return rc;
}
