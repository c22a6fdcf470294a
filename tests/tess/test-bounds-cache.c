/* test-bounds-cache.c - the shared bounds cache keys on surface contents.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The tessellator keeps the certified-bound tables of the last surfaces
 * it saw (src/core/bounds.c).  The editor edits a surface in place and
 * tessellates it again from two threads, so a stale table would silently
 * break the certificate: these tests make sure it cannot.
 */
#include "config.h"

#include <pthread.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>
#include <trim/trim-tess.h>

#include "testlib.h"

static nurbs_surface *
read_wave(void)
{
	nurbs_surface *s = NULL;
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/wave.db"), &s), 0);
	return s;
}

static void
scale_z(nurbs_surface *s, REAL k)
{
	int i;
	for (i = 1; i <= s->ncpu * s->ncpv; i++)
		s->cp[i].z *= k;
}

/* Tessellate adaptively at SRT srt; returns the report's figures. */
static Trim_tess_report
tessellate(nurbs_surface *s, REAL srt)
{
	Trim_par_t par;
	Trimmed_surface_t *t = NULL;
	Trim_tess_report rep, copy;
	Trim_set_params(_TRIM_ADAPTIVE, 0, 0, srt, 0.01, &par);
	CHECK_INT(Trim_nurbs_triangulation_ex(s, &par, &t, &rep), 0);
	Trim_delete_surface(t);
	copy = rep; /* the counts; free() zeroes the report */
	copy.bad = NULL;
	Trim_tess_report_free(&rep);
	return copy;
}

static void
edit_in_place_gets_new_bounds(void)
{
	nurbs_surface *s = read_wave(), *fresh = read_wave();
	Trim_tess_report before, edited, reference;
	if (!s || !fresh)
		return;
	before = tessellate(s, 1e-3);
	scale_z(s, 4.0); /* same address, other contents */
	edited = tessellate(s, 1e-3);
	scale_z(fresh, 4.0);
	reference = tessellate(fresh, 1e-3);
	CHECK(edited.npt > before.npt);
	CHECK(edited.bound != before.bound);
	CHECK_INT(edited.npt, reference.npt);
	CHECK_INT(edited.npol, reference.npol);
	CHECK(edited.bound == reference.bound);
	CHECK(edited.bound <= 1e-3);
	Trim_free_nurbs(s);
	Trim_free_nurbs(fresh);
}

struct worker {
	nurbs_surface *s;
	REAL srt;
	Trim_tess_report result;
};

static void *
worker_run(void *arg)
{
	struct worker *w = arg;
	int i;
	for (i = 0; i < 20; i++)
		w->result = tessellate(w->s, w->srt);
	return NULL;
}

/* Two threads tessellating two different surfaces through the cache get
 * the same results as one thread alone. */
static void
threads_share_the_cache_safely(void)
{
	nurbs_surface *a = read_wave(), *b = read_wave();
	struct worker wa, wb;
	Trim_tess_report alone_a, alone_b;
	pthread_t ta, tb;
	if (!a || !b)
		return;
	scale_z(b, 3.0);
	alone_a = tessellate(a, 2e-3);
	alone_b = tessellate(b, 2e-3);
	memset(&wa, 0, sizeof wa);
	wa.s = a;
	wa.srt = 2e-3;
	memset(&wb, 0, sizeof wb);
	wb.s = b;
	wb.srt = 2e-3;
	CHECK_INT(pthread_create(&ta, NULL, worker_run, &wa), 0);
	CHECK_INT(pthread_create(&tb, NULL, worker_run, &wb), 0);
	pthread_join(ta, NULL);
	pthread_join(tb, NULL);
	CHECK_INT(wa.result.npt, alone_a.npt);
	CHECK_INT(wb.result.npt, alone_b.npt);
	CHECK(wa.result.bound == alone_a.bound);
	CHECK(wb.result.bound == alone_b.bound);
	Trim_free_nurbs(a);
	Trim_free_nurbs(b);
}

int
main(void)
{
	TL_RUN(edit_in_place_gets_new_bounds);
	TL_RUN(threads_share_the_cache_safely);
	return tl_done();
}
