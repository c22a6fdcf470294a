/* test-validate.c - the validation rules, Trim_nurbs_bbox, and the
 * count checks of the constructors.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/nurbs-alloc.h"
#include "core/validate.h"
#include "io-util.h"
#include "testlib.h"

static void
knot_rules(void)
{
	static const REAL ok[] = { -99, 0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1 };
	static const REAL unclamped[] = { -99, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 };
	static const REAL inner_full[] = { -99, 0, 0, 0, 0, .5, .5, .5, .5,
	                                   1, 1, 1, 1 };
	static const REAL too_many[] = { -99, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1 };
	static const REAL empty[] = { -99, 0, 0, 1, 1, 2, 2 };
	static const REAL down[] = { -99, 0, 0, 0, 0, 1, 0.5, 1, 1, 1, 1 };
	char why[256];
	/* Arrays are 1-based: element 0 (-99) is unused. */
	CHECK_INT(trim_knots_check(ok, 3, 7, why, sizeof why), 0);
	CHECK_INT(trim_knots_check(unclamped, 3, 6, why, sizeof why), 0);
	CHECK_INT(trim_knots_check(inner_full, 3, 8, why, sizeof why), 8);
	CHECK_CONTAINS(why, "inside the parameter range");
	CHECK_INT(trim_knots_check(too_many, 3, 7, why, sizeof why), 5);
	CHECK_CONTAINS(why, "repeated 5 times; degree 3 allows at most 4");
	CHECK_INT(trim_knots_check(empty, 2, 3, why, sizeof why), 4);
	CHECK_CONTAINS(why, "is empty");
	CHECK_INT(trim_knots_check(down, 3, 6, why, sizeof why), 6);
	CHECK_CONTAINS(why, "knot 6 (0.5) is less than knot 5 (1)");
}

static void
polyline_distinct_points(void)
{
	point_r2 p[5] = { { 0, 0 }, { 0, 0 }, { 1, 0 }, { 0, 0 }, { 1, 0 } };
	CHECK(!trim_polyline_distinct(p, 4));
	p[4].y = 1;
	CHECK(trim_polyline_distinct(p, 4));
	CHECK(trim_in_unit_square(0, 1));
	CHECK(!trim_in_unit_square(-1e-300, 0.5));
	CHECK(!trim_in_unit_square(NAN, 0.5));
}

static void
circle_is_closed_and_on_its_radius(void)
{
	Trimmed_nurbs_t *t = NULL;
	const nurbs_curve *c;
	REAL gap, x, y;
	int i;
	CHECK_INT(Trim_read_trimmed_nurbs_file(
		          tl_srcpath("data/nurbs-trim.tree"), &t), 0);
	if (!t)
		return;
	c = t->tree.curves[1].nurbs;
	CHECK(trim_curve_closed(c, &gap));
	CHECK(gap <= 1e-15);
	for (i = 0; i <= 40; i++) {
		trim_curve_eval_at(c, i / 40.0, &x, &y);
		CHECK_NEAR(hypot(x - 0.5, y - 0.5), 0.45, 1e-14);
	}
	/* A program's curve gets the reader's weight rule. */
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	t->tree.curves[1].nurbs->cp[2].z = 1e-13;
	CHECK_INT(Trim_check_trimmed_nurbs(t), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "control point 2 has weight 1e-13");
	Trim_free_trimmed_nurbs(t);
}

static void
bbox_of_control_points(void)
{
	nurbs_surface *s = NULL;
	Bbox_t bb;
	int i;
	REAL zmax = -1e300;
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/vase.db"), &s), 0);
	if (!s)
		return;
	Trim_nurbs_bbox(s, &bb);
	CHECK_NEAR(bb.xmin, -0.8, 0);
	CHECK_NEAR(bb.xmax, 0.8, 0);
	CHECK_NEAR(bb.ymin, -0.8, 0);
	CHECK_NEAR(bb.zmin, 0, 0);
	for (i = 1; i <= s->ncpu * s->ncpv; i++)
		zmax = s->cp[i].z > zmax ? s->cp[i].z : zmax;
	CHECK_NEAR(bb.zmax, zmax, 0);
	Trim_error_clear();
	Trim_nurbs_bbox(NULL, &bb);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	CHECK_NEAR(bb.xmax, 0, 0);
	Trim_free_nurbs(s);
}

static void
constructors_check_counts_before_allocating(void)
{
	long before;
	trim_mem_fail_at(0);
	CHECK(trim_nurbs_new(0, 1, 2, 2) == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "degree in u 0 is outside [1, 64]");
	CHECK(trim_nurbs_new(1, 1, 1 << 20, 1 << 20) == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "more than the limit");
	CHECK(trim_nurbs_new(3, 3, 3, 9) == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "degree 3 in u needs from 4 to ");
	CHECK(trim_curve_new(2, -5) == NULL);
	before = trim_mem_fail_at(0);
	CHECK_INT(before, 0); /* refused without a single allocation */
	{
		Trimming_tree_t t;
		CHECK_INT(trim_tree_init(&t, TRUE, -1), _TRIM_ERR_GENERIC);
		CHECK_INT(trim_tree_init(&t, TRUE, TRIM_MAX_CURVES + 1),
		          _TRIM_ERR_GENERIC);
	}
}

static void
check_functions_name_the_problem(void)
{
	nurbs_surface *s = NULL;
	CHECK_INT(Trim_read_nurbs_file(tl_srcpath("data/sphere.db"), &s), 0);
	if (!s)
		return;
	CHECK_INT(Trim_check_nurbs(s), 0);
	s->cp[5].y = INFINITY;
	CHECK_INT(Trim_check_nurbs(s), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "control point 5 has a coordinate");
	s->cp[5].y = 1;
	s->nku = 7;
	CHECK_INT(Trim_check_nurbs(s), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "7 knots in u");
	s->nku = 6;
	/* Weights 1e13 apart: the light points would be lost to rounding. */
	s->cp[5].w *= 1e13;
	CHECK_INT(Trim_check_nurbs(s), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "more than a factor of 1e+12");
	s->cp[5].w /= 1e13;
	CHECK_INT(Trim_check_nurbs(s), 0);
	CHECK_INT(Trim_check_nurbs(NULL), _TRIM_ERR_GENERIC);
	CHECK_INT(Trim_check_trimmed_nurbs(NULL), _TRIM_ERR_GENERIC);
	Trim_free_nurbs(s);
}

int
main(void)
{
	TL_RUN(knot_rules);
	TL_RUN(polyline_distinct_points);
	TL_RUN(circle_is_closed_and_on_its_radius);
	TL_RUN(bbox_of_control_points);
	TL_RUN(constructors_check_counts_before_allocating);
	TL_RUN(check_functions_name_the_problem);
	return tl_done();
}
