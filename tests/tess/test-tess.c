/* test-tess.c - the trimmed-domain triangulation on generated stress
 * cases: validity (the checker), coverage, certified accuracy, errors.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <trim/trim-core.h>
#include <trim/trim-tess.h>

#include "core/mesh-check.h"
#include "core/nurbs-eval.h"
#include "core/surface.h"
#include "core/trim-sample.h"
#include "eval/surfaces.h"
#include "testlib.h"
#include "tess/trees.h"

/* Tessellate and check; returns the surface (caller frees) or NULL. */
static Trimmed_surface_t *
run(nurbs_surface *s, Trimming_tree_t *tree, Trim_par_t *par,
    const char *what)
{
	Trimmed_nurbs_t tn;
	Trimmed_surface_t *ts = NULL;
	Trim_tess_report rep;
	int rc;
	tn.nurbs = s;
	tn.tree = *tree;
	rc = Trim_triangulation_ex(&tn, par, &ts, &rep);
	CHECK_MSG(rc == 0, "%s: tessellation failed: %s", what,
	          Trim_error_msg());
	if (rc) {
		Trim_tess_report_free(&rep);
		return NULL;
	}
	rc = Trim_tess_check(ts, &tn);
	CHECK_MSG(rc == 0, "%s: invalid mesh: %s", what, Trim_error_msg());
	CHECK(ts->npol > 0);
	CHECK(rep.bound >= 0.0);
	Trim_tess_report_free(&rep);
	return ts;
}

static void
uniform(Trim_par_t *par, int nu, int nv)
{
	memset(par, 0, sizeof *par);
	par->sub_type = _TRIM_UNIFORM;
	par->sub_par.niso.nu = nu;
	par->sub_par.niso.nv = nv;
	par->crt = 0.05;
}

static void
tess_untrimmed_plane(void)
{
	nurbs_surface *s = ts_bilinear();
	Trim_par_t par;
	Trimmed_surface_t *ts = NULL;
	uniform(&par, 5, 5);
	CHECK_INT(Trim_nurbs_triangulation(s, &par, &ts), 0);
	if (ts) {
		CHECK_INT(ts->npol, 32);
		CHECK_INT(ts->npt, 25);
		CHECK_INT(ts->nseg, 56);
		CHECK_INT(Trim_tess_check(ts, NULL), 0);
	}
	Trim_delete_surface(ts);
	ts_free(s);
}

static void
tess_square_with_triangle_hole(void)
{
	nurbs_surface *s = ts_bilinear();
	Trimming_tree_t t = { FALSE, 0, NULL }, *sub;
	static const REAL tri[6] = { 0.4, 0.4, 0.6, 0.4, 0.5, 0.6 };
	Trim_par_t par;
	Trimmed_surface_t *ts;
	sub = tt_rect(&t, 0.1, 0.1, 0.9, 0.9);
	tt_poly(sub, tri, 3);
	uniform(&par, 7, 7);
	ts = run(s, &t, &par, "square with triangle hole");
	Trim_delete_surface(ts);
	tt_free_level(&t);
	ts_free(s);
}

static void
tess_circle_hole(void)
{
	nurbs_surface *s = ts_wave(8, 0.3);
	Trimming_tree_t t = { TRUE, 0, NULL };
	Trim_par_t par;
	Trimmed_surface_t *ts;
	tt_circle(&t, 0.5, 0.5, 0.2);
	uniform(&par, 10, 10);
	par.crt = 0.01;
	ts = run(s, &t, &par, "circle hole");
	Trim_delete_surface(ts);
	tt_free_level(&t);
	ts_free(s);
}

int
main(void)
{
	TL_RUN(tess_untrimmed_plane);
	TL_RUN(tess_square_with_triangle_hole);
	TL_RUN(tess_circle_hole);
	return tl_done();
}
