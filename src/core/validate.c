/* validate.c - checks of surfaces, trimming curves and trees.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The rules are listed in validate.h.  Messages name the offending item
 * by its 1-based index (and, in a tree, by its path "1.2.3": curve 3 of
 * the subtree of curve 2 of the subtree of root curve 1).
 */
#include "config.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/nurbs-alloc.h"
#include "core/validate.h"

/* The multiplicity rules: 0, or the offending index with why filled. */
static int
check_runs(const REAL *k, int deg, int ncp, char *why, size_t n)
{
	char a[32];
	int nk = ncp + deg + 1, i, run = 1;
	for (i = 2; i <= nk; i++) {
		run = k[i] == k[i - 1] ? run + 1 : 1;
		if (run > deg + 1) {
			snprintf(why, n, "knot %d (%s) is repeated %d times; "
			         "degree %d allows at most %d", i,
			         trim_c_fmt_real(a, sizeof a, k[i]), run, deg,
			         deg + 1);
			return i;
		}
		/* A full-multiplicity knot strictly inside the range
		 * splits the object into disconnected pieces. */
		if (run == deg + 1 && k[i] > k[deg + 1] && k[i] < k[ncp + 1]) {
			snprintf(why, n, "knot %d (%s) is repeated %d times "
			         "inside the parameter range; at most %d (the "
			         "degree) are allowed there", i,
			         trim_c_fmt_real(a, sizeof a, k[i]), run, deg);
			return i;
		}
	}
	return 0;
}

int
trim_knots_check(const REAL *k, int deg, int ncp, char *why, size_t n)
{
	char a[32], b[32];
	int nk = ncp + deg + 1, i, bad;

	for (i = 1; i <= nk; i++)
		if (!isfinite(k[i])) {
			snprintf(why, n, "knot %d is not finite", i);
			return i;
		}
	for (i = 2; i <= nk; i++)
		if (k[i] < k[i - 1]) {
			snprintf(why, n, "knot %d (%s) is less than knot %d "
			         "(%s): knots must not decrease", i,
			         trim_c_fmt_real(a, sizeof a, k[i]), i - 1,
			         trim_c_fmt_real(b, sizeof b, k[i - 1]));
			return i;
		}
	if ((bad = check_runs(k, deg, ncp, why, n)) != 0)
		return bad;
	if (!(k[ncp + 1] > k[deg + 1])) {
		snprintf(why, n, "the parameter range [knot %d, knot %d] = "
		         "[%s, %s] is empty", deg + 1, ncp + 1,
		         trim_c_fmt_real(a, sizeof a, k[deg + 1]),
		         trim_c_fmt_real(b, sizeof b, k[ncp + 1]));
		return ncp + 1;
	}
	return 0;
}

int
trim_weight_in_range(REAL w, REAL *lo, REAL *hi)
{
	*lo = w < *lo ? w : *lo;
	*hi = w > *hi ? w : *hi;
	return *hi <= TRIM_MAX_WEIGHT_RATIO * *lo;
}

int
trim_in_unit_square(REAL x, REAL y)
{
	return x >= 0.0 && x <= 1.0 && y >= 0.0 && y <= 1.0;
}

static int
same_point(const point_r2 *a, const point_r2 *b)
{
	return a->x == b->x && a->y == b->y;
}

int
trim_polyline_distinct(const point_r2 *pts, int n)
{
	int i, second = 0;
	for (i = 2; i <= n; i++) {
		if (!second) {
			if (!same_point(&pts[i], &pts[1]))
				second = i;
		} else if (!same_point(&pts[i], &pts[1])
		           && !same_point(&pts[i], &pts[second]))
			return 1;
	}
	return 0;
}

void
trim_curve_eval_at(const nurbs_curve *c, REAL u, REAL *x, REAL *y)
{
	REAL N[TRIM_MAX_DEGREE + 1], left[TRIM_MAX_DEGREE + 1];
	REAL right[TRIM_MAX_DEGREE + 1], hx = 0.0, hy = 0.0, hw = 0.0;
	const REAL *k = c->knot;
	int p = c->deg, s = p + 1, j, r;

	/* The span s with k[s] <= u < k[s+1] (the last one at the right
	 * end); its basis functions belong to control points s-p .. s. */
	while (s < c->ncp && u >= k[s + 1])
		s++;
	N[0] = 1.0;
	for (j = 1; j <= p; j++) {
		REAL saved = 0.0;
		left[j] = u - k[s + 1 - j];
		right[j] = k[s + j] - u;
		for (r = 0; r < j; r++) {
			REAL d = right[r + 1] + left[j - r];
			REAL tmp = d != 0.0 ? N[r] / d : 0.0;
			N[r] = saved + right[r + 1] * tmp;
			saved = left[j - r] * tmp;
		}
		N[j] = saved;
	}
	for (j = 0; j <= p; j++) {
		const point_r3 *q = &c->cp[s - p + j];
		hx += N[j] * q->z * q->x;
		hy += N[j] * q->z * q->y;
		hw += N[j] * q->z;
	}
	*x = hw != 0.0 ? hx / hw : 0.0;
	*y = hw != 0.0 ? hy / hw : 0.0;
}

/* Whether the knots k[1..deg+1] are one value, and k[ncp+1..nk] too:
 * the curve then starts at its first control point and ends at its
 * last. */
static int
clamped(const nurbs_curve *c)
{
	int i;
	for (i = 2; i <= c->deg + 1; i++)
		if (c->knot[i] != c->knot[1])
			return 0;
	for (i = c->ncp + 2; i <= c->nk; i++)
		if (c->knot[i] != c->knot[c->ncp + 1])
			return 0;
	return 1;
}

int
trim_curve_closed(const nurbs_curve *c, REAL *gap)
{
	REAL x0, y0, x1, y1, g;
	if (clamped(c)) { /* no evaluation: checked before every call */
		x0 = c->cp[1].x, y0 = c->cp[1].y;
		x1 = c->cp[c->ncp].x, y1 = c->cp[c->ncp].y;
	} else {
		trim_curve_eval_at(c, c->knot[c->deg + 1], &x0, &y0);
		trim_curve_eval_at(c, c->knot[c->ncp + 1], &x1, &y1);
	}
	g = hypot(x1 - x0, y1 - y0);
	if (gap)
		*gap = g;
	return g <= TRIM_CLOSED_TOL;
}

/* ---------------------------------------------------------------------
 * Whole surfaces
 * ------------------------------------------------------------------- */

static int
check_direction(const char *dir, int deg, int ncp, int nk, const REAL *k,
                int code)
{
	char why[256];
	if (deg < 1 || deg > TRIM_MAX_DEGREE)
		return trim_error_set(code, "degree in %s is %d, outside [1, "
		                      "%d]", dir, deg, TRIM_MAX_DEGREE);
	if (ncp <= deg || ncp > TRIM_MAX_CP)
		return trim_error_set(code, "degree %d in %s needs from %d "
		                      "to %d control points, not %d", deg,
		                      dir, deg + 1, TRIM_MAX_CP, ncp);
	if (nk != ncp + deg + 1)
		return trim_error_set(code, "%d knots in %s: %d control "
		                      "points of degree %d need %d", nk, dir,
		                      ncp, deg, ncp + deg + 1);
	if (!k)
		return trim_error_set(code, "no knots in %s", dir);
	if (trim_knots_check(k, deg, ncp, why, sizeof why))
		return trim_error_set(code, "knots in %s: %s", dir, why);
	return 0;
}

int
trim_nurbs_validate(const nurbs_surface *s, int code)
{
	REAL lo = HUGE_VAL, hi = 0.0;
	int i, n;
	if (!s)
		return trim_error_set(code, "no surface");
	if (check_direction("u", s->degu, s->ncpu, s->nku, s->ku, code)
	    || check_direction("v", s->degv, s->ncpv, s->nkv, s->kv, code))
		return code;
	if ((long long)s->ncpu * s->ncpv > TRIM_MAX_CP)
		return trim_error_set(code, "%d x %d control points are more "
		                      "than the limit %d", s->ncpu, s->ncpv,
		                      TRIM_MAX_CP);
	if (!s->cp)
		return trim_error_set(code, "no control points");
	n = s->ncpu * s->ncpv;
	for (i = 1; i <= n; i++) {
		const point_r4 *p = &s->cp[i];
		if (!isfinite(p->x) || !isfinite(p->y) || !isfinite(p->z))
			return trim_error_set(code, "control point %d has a "
			                      "coordinate that is not finite",
			                      i);
		if (!isfinite(p->w) || !(p->w > 0.0))
			return trim_error_set(code, "control point %d has "
			                      "weight %.17g; weights must be "
			                      "finite and > 0", i, p->w);
		if (!trim_weight_in_range(p->w, &lo, &hi))
			return trim_error_set(code, "control point %d has "
			                      "weight %g: the weights span %g "
			                      "to %g, more than a factor of "
			                      "%g", i, p->w, lo, hi,
			                      TRIM_MAX_WEIGHT_RATIO);
	}
	return 0;
}

/* ---------------------------------------------------------------------
 * Trees
 * ------------------------------------------------------------------- */

/* Where a curve sits in the tree: its 1-based index on its level, and
 * the curve whose subtree that level is (NULL at the root).  Spelled
 * "1.2.3" only for a message, so that a valid tree (checked before
 * every tessellation) costs no formatting. */
struct tree_path {
	const struct tree_path *up;
	int index;
};

static const char *
path_text(const struct tree_path *p, char *buf, size_t n)
{
	int idx[TRIM_MAX_TREE_DEPTH + 1], depth = 0;
	size_t len = 0;
	for (; p && depth <= TRIM_MAX_TREE_DEPTH; p = p->up)
		idx[depth++] = p->index;
	buf[0] = '\0';
	while (depth-- > 0 && len < n)
		len += (size_t)snprintf(buf + len, n - len, "%s%d",
		                        len ? "." : "", idx[depth]);
	return buf;
}

/* The error "trimming curve PATH" followed by the formatted rest. */
static int __attribute__((format(printf, 3, 4)))
curve_error(int code, const struct tree_path *at, const char *fmt, ...)
{
	char path[TRIM_ERROR_MSG_MAX / 2], rest[TRIM_ERROR_MSG_MAX];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(rest, sizeof rest, fmt, ap);
	va_end(ap);
	return trim_error_set(code, "trimming curve %s%s",
	                      path_text(at, path, sizeof path), rest);
}

static int
check_nurbs_trim(const nurbs_curve *c, const struct tree_path *at, int code)
{
	char why[256];
	REAL gap, lo = HUGE_VAL, hi = 0.0;
	int i;
	if (c->deg < 1 || c->deg > TRIM_MAX_DEGREE || c->ncp <= c->deg
	    || c->ncp > TRIM_MAX_POINTS || c->nk != c->ncp + c->deg + 1
	    || !c->cp || !c->knot)
		return curve_error(code, at, ": degree %d with %d control "
		                   "points and %d knots is not a valid NURBS "
		                   "curve", c->deg, c->ncp, c->nk);
	if (trim_knots_check(c->knot, c->deg, c->ncp, why, sizeof why))
		return curve_error(code, at, ": %s", why);
	for (i = 1; i <= c->ncp; i++) {
		if (!trim_in_unit_square(c->cp[i].x, c->cp[i].y))
			return curve_error(code, at, ": control point %d "
			                   "(%g, %g) is outside the unit square",
			                   i, c->cp[i].x, c->cp[i].y);
		if (!isfinite(c->cp[i].z) || !(c->cp[i].z > 0.0))
			return curve_error(code, at, ": control point %d has "
			                   "weight %g; weights must be > 0", i,
			                   c->cp[i].z);
		if (!trim_weight_in_range(c->cp[i].z, &lo, &hi))
			return curve_error(code, at, ": control point %d has "
			                   "weight %g: the weights span %g to "
			                   "%g, more than a factor of %g", i,
			                   c->cp[i].z, lo, hi,
			                   TRIM_MAX_WEIGHT_RATIO);
	}
	if (!trim_curve_closed(c, &gap))
		return curve_error(code, at, " is not closed: its ends are "
		                   "%g apart", gap);
	return 0;
}

static int
check_polyline(const Trimming_curve_t *c, const struct tree_path *at,
               int code)
{
	int i;
	if (c->num_vertices < 3 || c->num_vertices > TRIM_MAX_POINTS
	    || !c->vertices)
		return curve_error(code, at, " has %d points; a loop needs at "
		                   "least 3", c->num_vertices);
	for (i = 1; i <= c->num_vertices; i++)
		if (!trim_in_unit_square(c->vertices[i].x, c->vertices[i].y))
			return curve_error(code, at, ": point %d (%g, %g) is "
			                   "outside the unit square", i,
			                   c->vertices[i].x, c->vertices[i].y);
	if (!trim_polyline_distinct(c->vertices, c->num_vertices))
		return curve_error(code, at, " has fewer than 3 distinct "
		                   "points");
	return 0;
}

static int
check_level(const Trimming_tree_t *t, const struct tree_path *up, int depth,
            int code)
{
	char path[TRIM_ERROR_MSG_MAX / 2];
	int i;
	if (depth > TRIM_MAX_TREE_DEPTH)
		return trim_error_set(code, "the trimming tree is deeper than "
		                      "%d levels", TRIM_MAX_TREE_DEPTH);
	if (t->holes != TRUE && t->holes != FALSE)
		return trim_error_set(code, "holes flag %d%s%s is not 0 or 1",
		                      t->holes, up ? " under curve " : "",
		                      path_text(up, path, sizeof path));
	if (t->ncurves < 0 || t->ncurves > TRIM_MAX_CURVES
	    || (t->ncurves > 0 && !t->curves))
		return trim_error_set(code, "%d curves on one level",
		                      t->ncurves);
	for (i = 1; i <= t->ncurves; i++) {
		const Trimming_curve_t *c = &t->curves[i];
		struct tree_path at = { up, i };
		if (c->nurbs ? check_nurbs_trim(c->nurbs, &at, code)
		             : check_polyline(c, &at, code))
			return code;
		if (c->sub.holes != !t->holes)
			return trim_error_set(code, "the subtree of trimming "
			                      "curve %s has holes = %d; inside "
			                      "a level with holes = %d it must "
			                      "be %d",
			                      path_text(&at, path, sizeof path),
			                      c->sub.holes, t->holes, !t->holes);
		if (check_level(&c->sub, &at, depth + 1, code))
			return code;
	}
	return 0;
}

int
trim_tree_validate(const Trimming_tree_t *tree, int code)
{
	if (!tree)
		return trim_error_set(code, "no trimming tree");
	return check_level(tree, NULL, 1, code);
}

/* ---------------------------------------------------------------------
 * Public checks
 * ------------------------------------------------------------------- */

int
Trim_check_nurbs(const nurbs_surface *nurbs)
{
	return trim_nurbs_validate(nurbs, _TRIM_ERR_GENERIC);
}

int
Trim_check_trimmed_nurbs(const Trimmed_nurbs_t *tnurbs)
{
	if (!tnurbs)
		return trim_error_set(_TRIM_ERR_GENERIC, "no trimmed surface");
	if (trim_nurbs_validate(tnurbs->nurbs, _TRIM_ERR_GENERIC))
		return _TRIM_ERR_GENERIC;
	return trim_tree_validate(&tnurbs->tree, _TRIM_ERR_GENERIC);
}
