/* bench-eval.c - speed of NURBS evaluation: points per second of the
 * plain evaluators and of the prepared (row-cached) one, on the same
 * surfaces and points in the same run.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Run by `make bench`.  Times are CPU time of this process (the machine
 * is shared).  Prints one line per case with the rate and the
 * ratio against the plain trim_nurbs_point baseline of that surface.
 */
#include "config.h"

#include <stdio.h>
#include <time.h>

#include <trim/trim-core.h>

#include "core/nurbs-eval.h"
#include "eval/surfaces.h"

#define GRID 300 /* points per row and rows: a _TRIM_MAXISO grid */

static double
now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Keeps the compiler from dropping the evaluations. */
static volatile double sink;

enum mode {
	PLAIN_POINT,
	PLAIN_DERIV,
	PLAIN_NORMAL,
	PREP_ROWS,
	PREP_RANDOM,
	PREP_NORMAL_ROWS
};

static const char *const mode_name[] = { "trim_nurbs_point (baseline)",
	"trim_nurbs_deriv1", "trim_nurbs_normal", "prepared, row order",
	"prepared, random order", "prepared normal, row order" };

/* One pass over GRID x GRID points; returns the points evaluated. */
static long
pass(const nurbs_surface *ns, struct trim_nurbs_prepared *pr, enum mode m,
    const double *rs, const double *rt)
{
	double acc = 0.0;
	int i, j;
	for (j = 0; j < GRID; j++)
		for (i = 0; i < GRID; i++) {
			double s = (double)i / (GRID - 1),
			       t = (double)j / (GRID - 1);
			point_r3 p, a, b;
			switch (m) {
			case PLAIN_POINT:
				trim_nurbs_point(ns, s, t, &p);
				break;
			case PLAIN_DERIV:
				trim_nurbs_deriv1(ns, s, t, &p, &a, &b);
				break;
			case PLAIN_NORMAL:
				trim_nurbs_normal(ns, s, t, &p);
				break;
			case PREP_ROWS:
				trim_nurbs_prepared_eval(pr, s, t, &p, &a, &b);
				break;
			case PREP_RANDOM:
				trim_nurbs_prepared_eval(pr, rs[j * GRID + i],
				    rt[j * GRID + i], &p, &a, &b);
				break;
			case PREP_NORMAL_ROWS:
				trim_nurbs_prepared_normal(pr, s, t, &a, &p);
				break;
			}
			acc += p.x;
		}
	sink = acc;
	return (long)GRID * GRID;
}

/* Points per second of mode m, measured over at least 0.2 s. */
static double
rate(const nurbs_surface *ns, struct trim_nurbs_prepared *pr, enum mode m,
    const double *rs, const double *rt)
{
	double t0 = now(), t;
	long n = 0;
	do
		n += pass(ns, pr, m, rs, rt);
	while ((t = now() - t0) < 0.2);
	return (double)n / t;
}

static void
bench_surface(const char *name, const nurbs_surface *ns, const double *rs,
    const double *rt)
{
	struct trim_nurbs_prepared pr;
	double base = 0.0;
	int m;
	if (trim_nurbs_prepare(&pr, ns) != 0) {
		printf("%s: %s\n", name, Trim_error_msg());
		return;
	}
	printf("%s (degree %d x %d, %d x %d control points)\n", name, ns->degu,
	    ns->degv, ns->ncpu, ns->ncpv);
	for (m = PLAIN_POINT; m <= PREP_NORMAL_ROWS; m++) {
		double r = rate(ns, &pr, (enum mode)m, rs, rt);
		if (m == PLAIN_POINT)
			base = r;
		printf("  %-30s %8.2f Mpoints/s %7.1f ns/point  x%.2f\n",
		    mode_name[m], r * 1e-6, 1e9 / r, r / base);
	}
	trim_nurbs_prepared_free(&pr);
}

int
main(void)
{
	static double rs[GRID * GRID], rt[GRID * GRID];
	nurbs_surface *ns;
	int i;
	for (i = 0; i < GRID * GRID; i++)
		rs[i] = ts_rand(), rt[i] = ts_rand();
	ns = ts_wave(8, 0.3);
	bench_surface("bicubic wave", ns, rs, rt);
	ts_free(ns);
	ns = ts_sphere(1.0, 0, 0, 0);
	bench_surface("rational sphere", ns, rs, rt);
	ts_free(ns);
	ns = ts_random(5, 5, 12, 12, 1, 1);
	bench_surface("rational degree 5", ns, rs, rt);
	ts_free(ns);
	ns = ts_random(12, 12, 16, 16, 1, 1);
	bench_surface("rational degree 12", ns, rs, rt);
	ts_free(ns);
	return 0;
}
