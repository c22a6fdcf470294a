/* read-tree.c - the .tree reader (a trimmed NURBS surface).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A .db block, "TRIMMING_TREE", then the recursive grammar of trim-io.h.
 * The tree is built in place as it is read: every level is allocated
 * zeroed first, so freeing a half-read tree after an error is safe.  The
 * recursion depth is capped at TRIM_MAX_TREE_DEPTH before each level.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/error.h"
#include "core/nurbs-alloc.h"
#include "core/read.h"
#include "core/validate.h"

/* Smallest text of one curve: "POLYLINE 3 0 0 0 0 0 0 HOLES 0 CURVES 0"
 * is 39 bytes; 30 leaves room for any spacing trick. */
#define MIN_CURVE_BYTES 30

static int read_tree(struct trim_lexer *lx, Trimming_tree_t *t, int parent,
                     int depth);

/* One point (s, t) of a loop, which must lie in the unit square. */
static int
read_st(struct trim_lexer *lx, const char *what, int i, REAL *s, REAL *t)
{
	char buf[64];
	int line, col;
	snprintf(buf, sizeof buf, "point %d of the %s", i, what);
	if (trim_lex_real(lx, buf, s))
		return _TRIM_ERR_FREAD;
	line = lx->tok_line;
	col = lx->tok_col;
	if (trim_lex_real(lx, buf, t))
		return _TRIM_ERR_FREAD;
	if (!trim_in_unit_square(*s, *t))
		return trim_error_set_file(_TRIM_ERR_FREAD, lx->file, line,
		                           col, "%s (%g, %g) is outside the "
		                           "unit square [0,1] x [0,1]", buf,
		                           *s, *t);
	return 0;
}

static int
read_polyline(struct trim_lexer *lx, Trimming_curve_t *c, int kw_line,
              int kw_col)
{
	int n, i;
	if (trim_lex_int(lx, 3, TRIM_MAX_POINTS, "the number of points of a "
	                 "polyline", &n))
		return _TRIM_ERR_FREAD;
	if (!trim_lex_room_for(lx, 2LL * n, 2))
		return trim_lex_error(lx, "a polyline of %d points: more than "
		                      "the remaining %lld bytes of the file "
		                      "can hold", n, lx->remaining);
	c->vertices = trim_mem_calloc((size_t)n + 1, sizeof *c->vertices);
	if (!c->vertices)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory for a "
		                      "polyline of %d points", n);
	c->num_vertices = n;
	for (i = 1; i <= n; i++)
		if (read_st(lx, "polyline", i, &c->vertices[i].x,
		            &c->vertices[i].y))
			return _TRIM_ERR_FREAD;
	if (!trim_polyline_distinct(c->vertices, n))
		return trim_error_set_file(_TRIM_ERR_FREAD, lx->file, kw_line,
		                           kw_col, "the polyline has fewer "
		                           "than 3 distinct points");
	return 0;
}

static int
read_nurbs_header(struct trim_lexer *lx, int *deg, int *ncp)
{
	int nk;
	if (trim_lex_int(lx, 1, TRIM_MAX_DEGREE, "the degree of a NURBS "
	                 "trimming curve", deg)
	    || trim_lex_int(lx, 1, TRIM_MAX_POINTS, "the number of control "
	                    "points of a NURBS trimming curve", ncp))
		return _TRIM_ERR_FREAD;
	if (*ncp <= *deg)
		return trim_lex_error(lx, "a NURBS trimming curve of degree %d "
		                      "needs at least %d control points, not "
		                      "%d", *deg, *deg + 1, *ncp);
	if (trim_lex_int(lx, 1, TRIM_MAX_POINTS + TRIM_MAX_DEGREE + 1,
	                 "the number of knots of a NURBS trimming curve", &nk))
		return _TRIM_ERR_FREAD;
	if (nk != *ncp + *deg + 1)
		return trim_lex_error(lx, "%d knots: %d control points of "
		                      "degree %d need %d", nk, *ncp, *deg,
		                      *ncp + *deg + 1);
	if (!trim_lex_room_for(lx, 3LL * *ncp + nk, 2))
		return trim_lex_error(lx, "a NURBS curve of %d control points: "
		                      "more than the remaining %lld bytes of "
		                      "the file can hold", *ncp, lx->remaining);
	return 0;
}

static int
read_nurbs_trim(struct trim_lexer *lx, Trimming_curve_t *c, int kw_line,
                int kw_col)
{
	int deg, ncp, i;
	REAL gap, lo = HUGE_VAL, hi = 0.0;
	nurbs_curve *nc;

	if (read_nurbs_header(lx, &deg, &ncp))
		return _TRIM_ERR_FREAD;
	nc = c->nurbs = trim_curve_new(deg, ncp);
	if (!nc)
		return _TRIM_ERR_GENERIC;
	for (i = 1; i <= ncp; i++) {
		if (read_st(lx, "NURBS trimming curve", i, &nc->cp[i].x,
		            &nc->cp[i].y)
		    || trim_lex_real(lx, "a weight", &nc->cp[i].z))
			return _TRIM_ERR_FREAD;
		if (!(nc->cp[i].z > 0.0))
			return trim_lex_error(lx, "control point %d has weight "
			                      "%s; weights must be > 0", i,
			                      lx->tok);
		if (!trim_weight_in_range(nc->cp[i].z, &lo, &hi))
			return trim_lex_error(lx, "control point %d has weight "
			                      "%s: the weights span %g to %g, "
			                      "more than a factor of %g", i,
			                      lx->tok, lo, hi,
			                      TRIM_MAX_WEIGHT_RATIO);
	}
	if (trim_read_knots(lx, "NURBS trimming curve", deg, ncp,
	                    nc->knot))
		return Trim_error_number();
	if (!trim_curve_closed(nc, &gap))
		return trim_error_set_file(_TRIM_ERR_FREAD, lx->file, kw_line,
		                           kw_col, "the NURBS trimming curve "
		                           "is not closed: its ends are %g "
		                           "apart", gap);
	return trim_curve_set_polygon(c);
}

static int
read_curve(struct trim_lexer *lx, Trimming_curve_t *c, int holes, int i,
           int n, int depth)
{
	int r = trim_lex_next(lx, 0), line = lx->tok_line, col = lx->tok_col;
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r > 0 && strcasecmp(lx->tok, "POLYLINE") == 0)
		r = read_polyline(lx, c, line, col);
	else if (r > 0 && strcasecmp(lx->tok, "NURBS") == 0)
		r = read_nurbs_trim(lx, c, line, col);
	else
		return trim_lex_error(lx, "expected POLYLINE or NURBS (curve "
		                      "%d of %d), found %s%s%s", i, n,
		                      r ? "'" : "the end of the file",
		                      r ? lx->tok : "", r ? "'" : "");
	if (r)
		return r;
	return read_tree(lx, &c->sub, holes, depth + 1);
}

/* parent: the enclosing level's flag, or -1 at the root. */
static int
read_tree(struct trim_lexer *lx, Trimming_tree_t *t, int parent, int depth)
{
	int holes, n, i;
	if (trim_lex_keyword(lx, "HOLES"))
		return _TRIM_ERR_FREAD;
	if (depth > TRIM_MAX_TREE_DEPTH)
		return trim_lex_error(lx, "the trimming tree is deeper than "
		                      "%d levels", TRIM_MAX_TREE_DEPTH);
	if (trim_lex_int(lx, 0, 1, "the holes flag (0 or 1)", &holes))
		return _TRIM_ERR_FREAD;
	if (parent >= 0 && holes == parent)
		return trim_lex_error(lx, "HOLES %d inside a loop of a HOLES "
		                      "%d level: levels must alternate, so "
		                      "this must be HOLES %d", holes, parent,
		                      !parent);
	if (trim_lex_keyword(lx, "CURVES")
	    || trim_lex_int(lx, 0, TRIM_MAX_CURVES, "the number of curves",
	                    &n))
		return _TRIM_ERR_FREAD;
	if (!trim_lex_room_for(lx, n, MIN_CURVE_BYTES))
		return trim_lex_error(lx, "%d curves: more than the remaining "
		                      "%lld bytes of the file can hold", n,
		                      lx->remaining);
	if (trim_tree_init(t, holes, n))
		return _TRIM_ERR_GENERIC;
	for (i = 1; i <= n; i++)
		if (read_curve(lx, &t->curves[i], holes, i, n, depth))
			return Trim_error_number();
	return 0;
}

static int
read_tnurbs(struct trim_lexer *lx, Trimmed_nurbs_t *t)
{
	int r;
	if (trim_read_db_block(lx, &t->nurbs))
		return Trim_error_number();
	lx->comments = 1;
	if (trim_lex_keyword(lx, "TRIMMING_TREE")
	    || read_tree(lx, &t->tree, -1, 1))
		return Trim_error_number();
	r = trim_lex_next(lx, 0);
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r > 0)
		return trim_lex_error(lx, "unexpected '%s' after the end of "
		                      "the trimming tree", lx->tok);
	return 0;
}

static int
read_trimmed(FILE *f, const char *name, Trimmed_nurbs_t **tnurbs)
{
	struct trim_lexer lx;
	Trimmed_nurbs_t *t;
	int r;

	if (!tnurbs)
		return trim_error_set(_TRIM_ERR_GENERIC, "no place for the "
		                      "surface (tnurbs is NULL)");
	*tnurbs = NULL;
	if (!f)
		return trim_error_set(_TRIM_ERR_FREAD, "no file to read");
	t = trim_mem_calloc(1, sizeof *t);
	if (!t)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory for a "
		                      "trimmed surface");
	trim_lex_init(&lx, f, name);
	r = read_tnurbs(&lx, t);
	if (r == 0 && ferror(f))
		r = trim_error_set_file(_TRIM_ERR_FREAD, lx.file, 0, 0,
		                        "read error");
	if (r) {
		Trim_free_trimmed_nurbs(t);
		return r;
	}
	*tnurbs = t;
	return 0;
}

int
Trim_read_trimmed_nurbs(FILE *f, Trimmed_nurbs_t **tnurbs)
{
	return read_trimmed(f, NULL, tnurbs);
}

int
Trim_read_trimmed_nurbs_file(const char *path, Trimmed_nurbs_t **tnurbs)
{
	FILE *f;
	int r;
	if (tnurbs)
		*tnurbs = NULL;
	f = trim_open_read(path);
	if (!f)
		return _TRIM_ERR_FREAD;
	r = read_trimmed(f, path, tnurbs);
	fclose(f);
	return r;
}
