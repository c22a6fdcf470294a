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

/* One tessellation and mapping; its time in *ms. */
static int
trim_once(Trimmed_nurbs_t *tn, const Trim_par_t *par, int quiet,
          Trimmed_surface_t **ts, double *ms)
{
	Trim_par_t p = *par;
	double t0 = bench_now_ms();
	*ts = NULL;
	if (Trim_triangulation(tn, &p, ts)) {
		if (!quiet)
			fprintf(stderr, "bench: libtrim: %s\n",
			        Trim_error_msg());
		return -1;
	}
	Trim_new_surface(tn->nurbs, *ts);
	*ms = bench_now_ms() - t0;
	return 0;
}

int
bench_trim_run(Trimmed_nurbs_t *tn, const Trim_par_t *par, int runs,
               int quiet, struct bench_mesh *m, struct bench_run *r)
{
	Trimmed_surface_t *ts;
	double ms;
	int k;
	if (trim_once(tn, par, quiet, &ts, &ms))
		return -1;
	r->cold = r->ms = ms;
	r->ntri = ts->npol;
	if (m) {
		bench_mesh_from_tsurf(m, ts);
		bench_mesh_map(m, tn->nurbs);
		bench_dev_measure(tn->nurbs, &tn->tree, m, &r->dev);
	}
	Trim_delete_surface(ts);
	for (k = 1; k < runs; k++) {
		if (trim_once(tn, par, quiet, &ts, &ms))
			return -1;
		r->ms = ms < r->ms ? ms : r->ms;
		Trim_delete_surface(ts);
	}
	return 0;
}

void
bench_trim_match(Trimmed_nurbs_t *tn, REAL target, struct bench_mesh *m,
                 struct bench_run *r)
{
	REAL crt = bench_diagonal(tn->nurbs) / 30.0;
	int k;
	r->found = 0;
	for (k = 0; k < BENCH_CRT_STEPS; k++, crt /= 2.0) {
		Trim_par_t par;
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, target, crt, &par);
		/* An SRT or CRT libtrim refuses ends the ladder: finer ones
		 * would be refused too. */
		if (bench_trim_run(tn, &par, 1, 1, m, r))
			return;
		if (bench_dev_max(&r->dev) <= target)
			break;
	}
	if (k == BENCH_CRT_STEPS)
		return;
	r->param = crt;
	r->found = 1;
	{
		Trim_par_t par;
		double cold = r->cold;
		struct bench_dev d = r->dev;
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, target, crt, &par);
		bench_trim_run(tn, &par, BENCH_RUNS, 0, NULL, r);
		r->cold = cold;
		r->dev = d;
	}
	r->dev.closest = bench_dev_closest(tn->nurbs, m);
}

/* ------------------------------------------------------------------
 * The table.
 * ---------------------------------------------------------------- */

void
bench_print_header(const char *other)
{
	printf("libtrim vs %s at matched achieved deviation\n", other);
	printf("%-16s %6s %-8s %-12s %8s %9s %9s %9s %9s %9s %7s\n", "case",
	       "target", "tool", "param", "tri", "ms", "1st ms", "interior",
	       "boundary", "closest", "ratio");
}

void
bench_print_row(const char *name, REAL rel, REAL diag, const char *tool,
                const char *pname, const struct bench_run *r,
                const struct bench_run *ref)
{
	char target[16] = "", param[32] = "-";
	if (name)
		snprintf(target, sizeof target, "%.0e", rel);
	if (!r->found) {
		printf("%-16s %6s %-8s %-12s %8s %9s %9s %9s %9s %9s %7s\n",
		       name ? name : "", target, tool, param, "n/a", "n/a",
		       "n/a", "n/a", "n/a", "n/a", ref ? "n/a" : "");
		return;
	}
	snprintf(param, sizeof param, "%s=%.2e", pname, r->param / diag);
	printf("%-16s %6s %-8s %-12s %8d %9.3f %9.3f %9.2e %9.2e %9.2e ",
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
bench_print_legend(const char *other, const char *ladder)
{
	printf("target: the deviation both tools must meet; it, the "
	       "deviations and the parameters are fractions of the\n"
	       "  bbox diagonal.  Each tool's parameter"
	       " is searched (coarse to fine, factor 2) for its cheapest\n"
	       "  run with max(interior, boundary) <= target, the same rule for "
	       "both tools:\n"
	       "  libtrim: SRT = target, CRT = diagonal/30, /60, ...; %s: %s\n"
	       "  n/a: not reached within the ladder (no ratio then).\n"
	       "interior: max |S(bary(uv)) - bary(S(corners))| (edge "
	       "midpoints, centroids), the bound libtrim certifies;\n"
	       "boundary: max distance from the exact trimmed boundary "
	       "(trims on the surface) to the mesh boundary;\n"
	       "closest: max distance of triangle midpoints/centroids to the "
	       "surface (Newton projection), informational.\n"
	       "ms: best of %d runs; 1st ms: the first run with that "
	       "parameter (libtrim's bounds table is cached by surface\n"
	       "  contents, so only the first parameter tried on a surface "
	       "pays for it); ratio = libtrim ms / %s ms.\n",
	       other, ladder, BENCH_RUNS, other);
}
