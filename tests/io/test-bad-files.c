/* test-bad-files.c - the corpus of malformed files in tests/data/bad/.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each file must be refused with _TRIM_ERR_FREAD at the position of its
 * first problem, with a message that says what is wrong, and without a
 * leak (ASan/valgrind).  Every file of the folder must be in the table,
 * so a new bad file cannot be forgotten.
 */
#include "config.h"

#include <dirent.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "testlib.h"

struct bad {
	const char *file;
	int line, column;
	const char *message; /* a part of the expected message */
};

static const struct bad corpus[] = {
	{ "empty.db", 1, 1, "empty file" },
	{ "truncated.db", 7, 20, "more than the remaining" },
	{ "negative-count.db", 5, 9, "control points in u is -2, outside" },
	{ "huge-count.db", 5, 1, "is 1000000000, outside [1, 16777216]" },
	{ "huge-product.db", 7, 17, "the header claims 16000000 control" },
	{ "nan.db", 10, 3, "'nan': numbers must be finite" },
	{ "inf-weight.db", 13, 11, "'inf': numbers must be finite" },
	{ "unsorted-knots.db", 24, 1, "knot 4 (0.5) is less than knot 3" },
	{ "zero-weight.db", 14, 7, "weight 0; weights must be > 0" },
	{ "weight-ratio.db", 14, 7, "weight 1e13: the weights span 1 to "
	                            "1e+13, more than a factor of 1e+12" },
	{ "wrong-knot-count.db", 7, 20, "6 knots in v: 3 control points" },
	{ "degree-too-high.db", 5, 10, "degree 3 in u needs at least 4 "
	                               "control points, not 2" },
	{ "binary.db", 1, 1, "binary data (byte 0x7f)" },
	{ "extra-values.db", 20, 1, "expected the remark line KNOTS_V" },
	{ "bad-number.db", 9, 3, "expected control point (1, 1) (a number), "
	                         "found 'abc'" },
	{ "holes-alternation.tree", 30, 9, "levels must alternate" },
	{ "outside-square.tree", 29, 15, "(1.2, 0.1) is outside the unit "
	                                 "square" },
	{ "few-points.tree", 31, 14, "points of a polyline is 2" },
	{ "degenerate-polyline.tree", 31, 5, "fewer than 3 distinct points" },
	{ "missing-keyword.tree", 33, 5, "expected HOLES, found 'HOLE'" },
	{ "trailing.tree", 35, 1, "unexpected 'POLYLINE' after the end" },
	{ "huge-curves.tree", 27, 16, "1000000 curves: more than the "
	                              "remaining" },
	{ "truncated.tree", 32, 17, "found the end of the file" },
	{ "bad-flag.tree", 27, 7, "holes flag (0 or 1) is 2" },
	{ "no-tree.tree", 26, 1, "expected TRIMMING_TREE, found the end" },
	{ "nurbs-open.tree", 28, 3, "not closed: its ends are 0.05 apart" },
	{ "nurbs-zero-weight.tree", 31, 13, "control point 3 has weight 0" },
	{ "nurbs-weight-ratio.tree", 31, 13, "control point 3 has weight "
	                                     "1e-13: the weights span" },
	{ "nurbs-unsorted-knots.tree", 38, 20, "knot 6 (0.25) is less than "
	                                       "knot 5 (0.5)" },
	{ "nurbs-wrong-knot-count.tree", 28, 13, "11 knots: 9 control "
	                                         "points of degree 2 need "
	                                         "12" },
	{ "too-deep.tree", 283, 1, "deeper than 256 levels" },
	{ "unknown-vertex.m", 8, 13, "vertex 9 is not defined" },
	{ "duplicate-vertex.m", 5, 8, "vertex 2 is defined twice" },
	{ "bad-record.m", 4, 1, "found 'Vertx'" },
	{ "short-vertex.m", 5, 14, "expected the vertex's z (a number), "
	                           "found the end of the line" },
	{ "no-vertices.m", 4, 1, "no Vertex records" },
	{ "nan.m", 3, 13, "'NaN': numbers must be finite" },
	{ "two-vertex-face.m", 8, 1, "face 3 has 2 vertices" },
	{ "repeated-vertex.m", 8, 13, "face 3 uses vertex 2 twice" },
	{ "binary.m", 2, 1, "binary data (byte 0x00)" },
	{ "unterminated-attribute.m", 5, 32, "expected ')' to close" },
	{ "bad-normal.m", 5, 18, "three finite numbers in normal" },
	{ "no-faces.m", 3, 1, "no Face records" },
};
#define NBAD ((int)(sizeof corpus / sizeof corpus[0]))

static int
ends_with(const char *s, const char *tail)
{
	size_t n = strlen(s), t = strlen(tail);
	return n >= t && strcmp(s + n - t, tail) == 0;
}

/* Read path by its extension; returns the code, checks out is NULL. */
static int
read_any(const char *path)
{
	int r;
	if (ends_with(path, ".db")) {
		nurbs_surface *s = (nurbs_surface *)1;
		r = Trim_read_nurbs_file(path, &s);
		CHECK(s == NULL);
		Trim_free_nurbs(r ? NULL : s);
	} else if (ends_with(path, ".tree")) {
		Trimmed_nurbs_t *t = (Trimmed_nurbs_t *)1;
		r = Trim_read_trimmed_nurbs_file(path, &t);
		CHECK(t == NULL);
		Trim_free_trimmed_nurbs(r ? NULL : t);
	} else {
		Trimmed_surface_t *m = (Trimmed_surface_t *)1;
		r = Trim_read_mesh_file(path, &m);
		CHECK(m == NULL);
		Trim_delete_surface(r ? NULL : m);
	}
	return r;
}

static void
bad_files_are_refused_at_their_position(void)
{
	int i;
	for (i = 0; i < NBAD; i++) {
		char rel[256], prefix[64];
		const char *path;
		snprintf(rel, sizeof rel, "tests/data/bad/%s", corpus[i].file);
		path = tl_srcpath(rel);
		Trim_error_clear();
		CHECK_MSG(read_any(path) == _TRIM_ERR_FREAD, "%s: code %d (%s)",
		          corpus[i].file, Trim_error_number(),
		          Trim_error_msg());
		CHECK_INT(Trim_error_number(), _TRIM_ERR_FREAD);
		CHECK_MSG(_trim_error.line == corpus[i].line
		          && _trim_error.column == corpus[i].column,
		          "%s: at %d:%d, expected %d:%d (%s)", corpus[i].file,
		          _trim_error.line, _trim_error.column, corpus[i].line,
		          corpus[i].column, Trim_error_msg());
		CHECK_STR(_trim_error.file, path);
		CHECK_CONTAINS(Trim_error_msg(), corpus[i].message);
		snprintf(prefix, sizeof prefix, ":%d:%d: ", corpus[i].line,
		         corpus[i].column);
		CHECK_CONTAINS(Trim_error_msg(), prefix);
	}
}

/* The folder holds nothing the table forgets. */
static void
every_bad_file_is_listed(void)
{
	DIR *d = opendir(tl_srcpath("tests/data/bad"));
	struct dirent *e;
	int seen = 0, i;
	CHECK(d != NULL);
	if (!d)
		return;
	while ((e = readdir(d)) != NULL) {
		int found = 0;
		if (e->d_name[0] == '.')
			continue;
		for (i = 0; i < NBAD; i++)
			found |= strcmp(e->d_name, corpus[i].file) == 0;
		CHECK_MSG(found, "tests/data/bad/%s is not in the table",
		          e->d_name);
		seen++;
	}
	closedir(d);
	CHECK_INT(seen, NBAD);
}

/* Reading from a stream names the file through /proc/self/fd. */
static void
stream_errors_name_the_file(void)
{
	const char *path = tl_srcpath("tests/data/bad/zero-weight.db");
	FILE *f = fopen(path, "r");
	nurbs_surface *s = NULL;
	CHECK(f != NULL);
	if (!f)
		return;
	CHECK_INT(Trim_read_nurbs(f, &s), _TRIM_ERR_FREAD);
	CHECK(s == NULL);
	CHECK_CONTAINS(_trim_error.file, "zero-weight.db");
	CHECK_CONTAINS(Trim_error_msg(), "zero-weight.db:14:7: ");
	fclose(f);
}

int
main(void)
{
	TL_RUN(bad_files_are_refused_at_their_position);
	TL_RUN(every_bad_file_is_listed);
	TL_RUN(stream_errors_name_the_file);
	return tl_done();
}
