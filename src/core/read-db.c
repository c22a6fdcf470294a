/* read-db.c - the .db reader (a NURBS surface, xcmodel layout).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The layout is in FORMATS.md and trim-io.h.  Every count is checked
 * where it is read, against the documented limits and against what the
 * rest of the file could hold, before the surface is allocated; every
 * value is checked where it is read, so the error names its position.
 */
#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/nurbs-alloc.h"
#include "core/read.h"
#include "core/validate.h"

/* Whether a line starts with a number token (so it is not a remark). */
static int
starts_with_number(const char *s, char *tok, size_t n)
{
	char *end;
	size_t len = 0;
	trim_c_strtod(s, &end);
	if (end == s || (*end != '\0' && !isspace((unsigned char)*end)))
		return 0;
	while (s[len] && !isspace((unsigned char)s[len]) && len + 1 < n) {
		tok[len] = s[len];
		len++;
	}
	tok[len] = '\0';
	return 1;
}

/* Skip the remark line that should say `remark`.  Its text is not
 * checked (the original reader never did) unless it is a number. */
static int
read_remark(struct trim_lexer *lx, const char *remark)
{
	char line[TRIM_LEX_LINE_MAX + 1], tok[64];
	int r = trim_lex_line(lx, line, sizeof line);
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r == 0)
		return trim_lex_error(lx, "expected the remark line %s, found "
		                      "the end of the file", remark);
	if (starts_with_number(line, tok, sizeof tok))
		return trim_lex_error(lx, "expected the remark line %s, found "
		                      "the number '%s': the block above holds "
		                      "more values than its count says", remark,
		                      tok);
	return 0;
}

/* The FILENAME line: "FILENAME : name" or "FILENAME:name"; a first line
 * of another text is a remark and the name is "". */
static int
read_filename(struct trim_lexer *lx, char *name, size_t n)
{
	char line[TRIM_LEX_LINE_MAX + 1], tok[64];
	const char *p = line;
	int r = trim_lex_line(lx, line, sizeof line);
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r == 0)
		return trim_lex_error(lx, "empty file: expected a .db surface "
		                      "starting with a FILENAME line");
	name[0] = '\0';
	if (strncasecmp(line, "FILENAME", 8) == 0) {
		p += 8;
		while (isspace((unsigned char)*p))
			p++;
		if (*p == ':')
			p++;
		while (isspace((unsigned char)*p))
			p++;
		snprintf(name, n, "%s", p);
	} else if (starts_with_number(line, tok, sizeof tok))
		return trim_lex_error(lx, "expected the FILENAME line, found "
		                      "the number '%s'", tok);
	return 0;
}

struct db_header {
	int degu, degv, ncpu, ncpv, nku, nkv;
};

/* A control point count, which must exceed the degree. */
static int
read_ncp(struct trim_lexer *lx, const char *dir, int deg, int *ncp)
{
	char what[64];
	snprintf(what, sizeof what, "the number of control points in %s", dir);
	if (trim_lex_int(lx, 1, TRIM_MAX_CP, what, ncp))
		return _TRIM_ERR_FREAD;
	if (*ncp <= deg)
		return trim_lex_error(lx, "degree %d in %s needs at least %d "
		                      "control points, not %d", deg, dir,
		                      deg + 1, *ncp);
	return 0;
}

static int
read_nk(struct trim_lexer *lx, const char *dir, int deg, int ncp, int *nk)
{
	char what[64];
	snprintf(what, sizeof what, "the number of knots in %s", dir);
	if (trim_lex_int(lx, 1, TRIM_MAX_CP + TRIM_MAX_DEGREE + 1, what, nk))
		return _TRIM_ERR_FREAD;
	if (*nk != ncp + deg + 1)
		return trim_lex_error(lx, "%d knots in %s: %d control points "
		                      "of degree %d need %d", *nk, dir, ncp,
		                      deg, ncp + deg + 1);
	return 0;
}

static int
read_header(struct trim_lexer *lx, struct db_header *h)
{
	long long ncp;
	if (read_remark(lx, "DEGREE_U_V")
	    || trim_lex_int(lx, 1, TRIM_MAX_DEGREE, "the degree in u", &h->degu)
	    || trim_lex_int(lx, 1, TRIM_MAX_DEGREE, "the degree in v", &h->degv)
	    || read_remark(lx, "N.C.P._U_V")
	    || read_ncp(lx, "u", h->degu, &h->ncpu)
	    || read_ncp(lx, "v", h->degv, &h->ncpv))
		return _TRIM_ERR_FREAD;
	ncp = (long long)h->ncpu * h->ncpv;
	if (ncp > TRIM_MAX_CP)
		return trim_lex_error(lx, "%d x %d control points are more "
		                      "than the limit %d", h->ncpu, h->ncpv,
		                      TRIM_MAX_CP);
	if (read_remark(lx, "KNOTS_U_V")
	    || read_nk(lx, "u", h->degu, h->ncpu, &h->nku)
	    || read_nk(lx, "v", h->degv, h->ncpv, &h->nkv))
		return _TRIM_ERR_FREAD;
	/* Each control point needs at least "0 0 0 1\n" (8 bytes), each
	 * knot "0\n": refuse a header the file cannot back. */
	if (!trim_lex_room_for(lx, ncp * 4 + h->nku + h->nkv, 2))
		return trim_lex_error(lx, "the header claims %lld control "
		                      "points and %d knots, more than the "
		                      "remaining %lld bytes of the file can "
		                      "hold", ncp, h->nku + h->nkv,
		                      lx->remaining);
	return 0;
}

static int
read_points(struct trim_lexer *lx, nurbs_surface *s)
{
	char what[96];
	int i, j, k = 0;
	REAL lo = HUGE_VAL, hi = 0.0;
	for (i = 1; i <= s->ncpu; i++)
		for (j = 1; j <= s->ncpv; j++) {
			point_r4 *p = &s->cp[++k];
			snprintf(what, sizeof what, "control point (%d, %d)",
			         i, j);
			if (trim_lex_real(lx, what, &p->x)
			    || trim_lex_real(lx, what, &p->y)
			    || trim_lex_real(lx, what, &p->z)
			    || trim_lex_real(lx, what, &p->w))
				return _TRIM_ERR_FREAD;
			if (!(p->w > 0.0))
				return trim_lex_error(lx, "control point (%d, "
				                      "%d) has weight %s; "
				                      "weights must be > 0",
				                      i, j, lx->tok);
			if (!trim_weight_in_range(p->w, &lo, &hi))
				return trim_lex_error(lx, "control point (%d, "
				                      "%d) has weight %s: the "
				                      "weights span %g to %g, "
				                      "more than a factor of "
				                      "%g",
				                      i, j, lx->tok, lo, hi,
				                      TRIM_MAX_WEIGHT_RATIO);
		}
	return 0;
}

struct knot_pos {
	int line, col;
};

int
trim_read_knots(struct trim_lexer *lx, const char *dir, int deg, int ncp,
                REAL *k)
{
	int nk = ncp + deg + 1, i, bad;
	char what[64], why[256];
	struct knot_pos *pos = trim_mem_alloc((size_t)nk + 1, sizeof *pos);

	if (!pos)
		return trim_error_set(_TRIM_ERR_GENERIC, "out of memory for "
		                      "%d knots", nk);
	for (i = 1; i <= nk; i++) {
		snprintf(what, sizeof what, "knot %d of %d in %s", i, nk, dir);
		if (trim_lex_real(lx, what, &k[i])) {
			free(pos);
			return _TRIM_ERR_FREAD;
		}
		pos[i].line = lx->tok_line;
		pos[i].col = lx->tok_col;
	}
	bad = trim_knots_check(k, deg, ncp, why, sizeof why);
	if (bad) {
		trim_error_set_file(_TRIM_ERR_FREAD, lx->file, pos[bad].line,
		                    pos[bad].col, "%s knots: %s", dir, why);
		free(pos);
		return _TRIM_ERR_FREAD;
	}
	free(pos);
	return 0;
}

int
trim_read_db_block(struct trim_lexer *lx, nurbs_surface **out)
{
	char name[TRIM_LEX_LINE_MAX + 1];
	struct db_header h;
	nurbs_surface *s;

	*out = NULL;
	if (read_filename(lx, name, sizeof name) || read_header(lx, &h))
		return Trim_error_number();
	s = trim_nurbs_new(h.degu, h.degv, h.ncpu, h.ncpv);
	if (!s || trim_nurbs_set_name(s, name)) {
		trim_nurbs_free(s);
		return _TRIM_ERR_GENERIC;
	}
	if (read_remark(lx, "COORD.C.P.(X,Y,Z,W)") || read_points(lx, s)
	    || read_remark(lx, "KNOTS_U")
	    || trim_read_knots(lx, "u", s->degu, s->ncpu, s->ku)
	    || read_remark(lx, "KNOTS_V")
	    || trim_read_knots(lx, "v", s->degv, s->ncpv, s->kv)) {
		trim_nurbs_free(s);
		return Trim_error_number();
	}
	*out = s;
	return 0;
}

static int
is_directory(FILE *f)
{
	struct stat st;
	return fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode);
}

FILE *
trim_open_read(const char *path)
{
	FILE *f;
	if (!path) {
		trim_error_set(_TRIM_ERR_FREAD, "no file name");
		return NULL;
	}
	f = fopen(path, "r");
	if (!f)
		trim_error_set_file(_TRIM_ERR_FREAD, path, 0, 0, "cannot open "
		                    "for reading: %s", strerror(errno));
	else if (is_directory(f)) {
		/* fopen() takes a directory, and reading it then fails as if
		 * it were an empty file: say what it is. */
		fclose(f);
		f = NULL;
		trim_error_set_file(_TRIM_ERR_FREAD, path, 0, 0,
		                    "is a directory, not a file");
	}
	return f;
}

static int
read_nurbs(FILE *f, const char *name, nurbs_surface **nurbs)
{
	struct trim_lexer lx;
	if (!nurbs)
		return trim_error_set(_TRIM_ERR_GENERIC, "no place for the "
		                      "surface (nurbs is NULL)");
	*nurbs = NULL;
	if (!f)
		return trim_error_set(_TRIM_ERR_FREAD, "no file to read");
	trim_lex_init(&lx, f, name);
	if (trim_read_db_block(&lx, nurbs))
		return Trim_error_number();
	if (ferror(f)) {
		trim_nurbs_free(*nurbs);
		*nurbs = NULL;
		return trim_error_set_file(_TRIM_ERR_FREAD, lx.file, 0, 0,
		                           "read error");
	}
	return 0;
}

int
Trim_read_nurbs(FILE *f, nurbs_surface **nurbs)
{
	return read_nurbs(f, NULL, nurbs);
}

int
Trim_read_nurbs_file(const char *path, nurbs_surface **nurbs)
{
	FILE *f;
	int r;
	if (nurbs)
		*nurbs = NULL;
	f = trim_open_read(path);
	if (!f)
		return _TRIM_ERR_FREAD;
	r = read_nurbs(f, path, nurbs);
	fclose(f);
	return r;
}
