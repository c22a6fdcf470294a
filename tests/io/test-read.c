/* test-read.c - the .db and .tree readers on valid input, the variants
 * of the formats, and the position of each kind of error.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <unistd.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "io-util.h"
#include "testlib.h"

static const char plane_text[] =
	"FILENAME : plane.db\n"
	"DEGREE_U_V\n         1         1\n"
	"N.C.P._U_V\n         2         3\n"
	"KNOTS_U_V\n         4         5\n"
	"COORD.C.P.(X,Y,Z,W)\n"
	"0.0 0.0 0.0 1.0\n0.0 0.5 0.2 1.0\n0.0 1.0 0.0 1.0\n"
	"1.0 0.0 0.0 1.0\n1.0 0.5 0.2 1.0\n1.0 1.0 0.0 1.0\n"
	"KNOTS_U\n0\n0\n1\n1\nKNOTS_V\n0\n0\n0.5\n1\n1\n";

/* The same surface, squeezed: FILENAME:name, remarks of other text, all
 * numbers on few lines separated by tabs, CRLF line ends. */
static const char plane_squeezed[] =
	"FILENAME:plane.db\r\n"
	"degrees follow\r\n1\t1\r\n"
	"counts\r\n2 3\r\n"
	"knot counts\r\n4 5\r\n"
	"points\r\n0 0 0 1  0 .5 .2 1  0 1 0 1  1 0 0 1 1 .5 .2 1 1 1 0 1\r\n"
	"u\r\n0 0 1 1\r\nv\r\n0 0 0.5 1 1\r\n";

static nurbs_surface *
read_text(const char *text)
{
	nurbs_surface *s = NULL;
	FILE *f = io_string(text);
	if (f) {
		Trim_read_nurbs(f, &s);
		fclose(f);
	}
	return s;
}

static void
read_plane_as_formats_md_shows(void)
{
	nurbs_surface *s = read_text(plane_text);
	CHECK(s != NULL);
	if (!s)
		return;
	CHECK_STR(s->name, "plane.db");
	CHECK_INT(s->degu, 1);
	CHECK_INT(s->degv, 1);
	CHECK_INT(s->ncpu, 2);
	CHECK_INT(s->ncpv, 3);
	CHECK_INT(s->nku, 4);
	CHECK_INT(s->nkv, 5);
	/* cp[(i-1)*ncpv + j]: point (2, 2) is the 5th line. */
	CHECK_NEAR(s->cp[5].x, 1.0, 0);
	CHECK_NEAR(s->cp[5].y, 0.5, 0);
	CHECK_NEAR(s->cp[5].z, 0.2, 0);
	CHECK_NEAR(s->cp[5].w, 1.0, 0);
	CHECK_NEAR(s->kv[3], 0.5, 0);
	CHECK_NEAR(s->ku[4], 1.0, 0);
	Trim_free_nurbs(s);
}

static void
read_accepts_any_white_space_and_remark_text(void)
{
	nurbs_surface *a = read_text(plane_text);
	nurbs_surface *b = read_text(plane_squeezed);
	CHECK(a && b);
	if (a && b)
		CHECK(io_nurbs_equal(a, b));
	Trim_free_nurbs(a);
	Trim_free_nurbs(b);
}

static void
read_filename_variants(void)
{
	static const char *const first[] = { "FILENAME : my surface",
	                                      "FILENAME:my surface",
	                                      "filename :   my surface  " };
	char text[2048];
	int i;
	for (i = 0; i < 3; i++) {
		nurbs_surface *s;
		snprintf(text, sizeof text, "%s\n%s", first[i],
		         strchr(plane_text, '\n') + 1);
		s = read_text(text);
		CHECK(s != NULL);
		if (s)
			CHECK_STR(s->name, "my surface");
		Trim_free_nurbs(s);
	}
	/* An empty name is allowed. */
	snprintf(text, sizeof text, "FILENAME :\n%s",
	         strchr(plane_text, '\n') + 1);
	{
		nurbs_surface *s = read_text(text);
		CHECK(s != NULL);
		if (s)
			CHECK_STR(s->name, "");
		Trim_free_nurbs(s);
	}
}

/* Replace the first `from` of plane_text by `to`, read it, and check the
 * error's position and message. */
static void
expect_error(const char *from, const char *to, int line, int col,
             const char *msg)
{
	char text[4096];
	const char *at = strstr(plane_text, from);
	nurbs_surface *s = (nurbs_surface *)1;
	FILE *f;
	CHECK(at != NULL);
	if (!at)
		return;
	snprintf(text, sizeof text, "%.*s%s%s", (int)(at - plane_text),
	         plane_text, to, at + strlen(from));
	f = io_string(text);
	CHECK_INT(Trim_read_nurbs(f, &s), _TRIM_ERR_FREAD);
	fclose(f);
	CHECK(s == NULL);
	IO_CHECK_READ_ERROR(line, col, msg);
	CHECK_STR(_trim_error.file, "<stream>");
}

static void
db_errors_have_positions(void)
{
	expect_error("         1         1", "    0 1", 3, 5,
	             "the degree in u is 0, outside [1, 64]");
	expect_error("         1         1", "  1 99", 3, 5,
	             "the degree in v is 99");
	expect_error("         2         3", "1 3", 5, 1,
	             "degree 1 in u needs at least 2 control points, not 1");
	expect_error("         4         5", "4 x", 7, 3,
	             "expected the number of knots in v (an integer), "
	             "found 'x'");
	expect_error("         4         5", "4 5.5", 7, 3, "found '5.5'");
	expect_error("0.0 0.5 0.2 1.0", "0.0 0.5 0.2 -1", 10, 13,
	             "control point (1, 2) has weight -1");
	expect_error("0.0 0.5 0.2 1.0", "0.0 0.5 1e999 1", 10, 9,
	             "'1e999': numbers must be finite");
	expect_error("KNOTS_U\n0\n0\n1", "KNOTS_U\n0\n2\n1", 18, 1,
	             "u knots: knot 3 (1) is less than knot 2 (2)");
	expect_error("KNOTS_V\n0\n0\n0.5\n1\n1\n", "KNOTS_V\n0\n0\n0.5\n1\n",
	             25, 1, "expected knot 5 of 5 in v (a number), found "
	             "the end of the file");
	expect_error("N.C.P._U_V\n", "N.C.P._U_V\n\001", 5, 1,
	             "binary data (byte 0x01)");
}

static void
db_knot_multiplicity_is_checked(void)
{
	/* Knots 0 0 0 0 0: the range [k2, k4] is empty. */
	/* Degree 1 allows a knot twice; a third 0 is refused where it is. */
	expect_error("KNOTS_V\n0\n0\n0.5\n1\n1\n",
	             "KNOTS_V\n0\n0\n0\n0\n0\n", 23, 1,
	             "v knots: knot 3 (0) is repeated 3 times; degree 1 "
	             "allows at most 2");
}

static void
read_huge_counts_fail_before_allocating(void)
{
	/* A pipe-like stream has no known size: the cap still applies. */
	expect_error("         2         3", "2000000000 3", 5, 1,
	             "outside [1, 16777216]");
	expect_error("         2         3", "5000 5000", 5, 6,
	             "5000 x 5000 control points are more than the limit");
}

static void
null_arguments_are_errors(void)
{
	nurbs_surface *s = (nurbs_surface *)1;
	Trimmed_nurbs_t *t = (Trimmed_nurbs_t *)1;
	CHECK_INT(Trim_read_nurbs(NULL, &s), _TRIM_ERR_FREAD);
	CHECK(s == NULL);
	CHECK_INT(Trim_read_trimmed_nurbs(NULL, &t), _TRIM_ERR_FREAD);
	CHECK(t == NULL);
	CHECK(Trim_read_nurbs(stdin, NULL) != 0);
	CHECK_INT(Trim_read_nurbs_file("/nonexistent/x.db", &s),
	          _TRIM_ERR_FREAD);
	CHECK_CONTAINS(Trim_error_msg(), "/nonexistent/x.db: cannot open");
	Trim_free_nurbs(NULL);
	Trim_free_trimmed_nurbs(NULL);
}

/* A directory given as the file: fopen() takes it, and reading it would
 * look like an empty file; every path reader says what it is. */
static void
directory_is_named_as_such(void)
{
	nurbs_surface *s = (nurbs_surface *)1;
	Trimmed_nurbs_t *t = (Trimmed_nurbs_t *)1;
	Trimmed_surface_t *m = (Trimmed_surface_t *)1;
	const char *dir = TRIM_SRCDIR "/data";
	CHECK_INT(Trim_read_nurbs_file(dir, &s), _TRIM_ERR_FREAD);
	CHECK(s == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "is a directory");
	CHECK_INT(Trim_read_trimmed_nurbs_file(dir, &t), _TRIM_ERR_FREAD);
	CHECK(t == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "is a directory");
	CHECK_INT(Trim_read_mesh_file(dir, &m), _TRIM_ERR_FREAD);
	CHECK(m == NULL);
	CHECK_CONTAINS(Trim_error_msg(), "is a directory");
	CHECK_CONTAINS(Trim_error_msg(), "/data");
}

/* Write text to a new temporary file named ...NAME (the extension is
 * what Trim_file_kind must not trust); its path in path[n]. */
static int
temp_file(const char *name, const char *text, char *path, size_t n)
{
	const char *dir = getenv("TMPDIR");
	FILE *f;
	snprintf(path, n, "%s/trim-kind-%ld-%s", dir && *dir ? dir : "/tmp",
	         (long)getpid(), name);
	f = fopen(path, "w");
	if (!f)
		return -1;
	fputs(text, f);
	return fclose(f);
}

/* The kind of what text holds, written to a file called name. */
static Trim_file_kind_t
kind_of_text(const char *name, const char *text)
{
	char path[512];
	Trim_file_kind_t k = TRIM_FILE_UNREADABLE;
	if (temp_file(name, text, path, sizeof path) == 0)
		k = Trim_file_kind(path);
	unlink(path);
	return k;
}

/* The kind of a file comes from what it holds, not from its name. */
static void
file_kind_comes_from_content(void)
{
	static const char db_head[] = "FILENAME : a.db\nDEGREE_U_V\n1 1\n";
	char *tree = io_slurp(TRIM_SRCDIR "/data/islands.tree");
	char *mesh = io_slurp(TRIM_SRCDIR "/data/cube.m");
	CHECK(tree && mesh);
	if (!tree || !mesh)
		goto out;
	CHECK_INT(Trim_file_kind(TRIM_SRCDIR "/data/baseline.db"),
	          TRIM_FILE_DB);
	CHECK_INT(Trim_file_kind(TRIM_SRCDIR "/data/islands.tree"),
	          TRIM_FILE_TREE);
	CHECK_INT(Trim_file_kind(TRIM_SRCDIR "/data/cube.m"), TRIM_FILE_MESH);
	CHECK_INT(kind_of_text("tree-as.db", tree), TRIM_FILE_TREE);
	CHECK_INT(kind_of_text("tree-as.txt", tree), TRIM_FILE_TREE);
	CHECK_INT(kind_of_text("mesh-as.tree", mesh), TRIM_FILE_MESH);
	CHECK_INT(kind_of_text("comments.x", "# a mesh\n#\n\nFace 1 1 2 3\n"),
	          TRIM_FILE_MESH);
	/* A .db may open with a remark that starts with '#'. */
	CHECK_INT(kind_of_text("remark.x", "# made by hand\nDEGREE_U_V\n"),
	          TRIM_FILE_DB);
	/* The FILENAME line may name anything. */
	CHECK_INT(kind_of_text("name.x", "FILENAME : TRIMMING_TREE\n1 1\n"),
	          TRIM_FILE_DB);
	CHECK_INT(kind_of_text("empty.x", ""), TRIM_FILE_DB);
	/* Content that names no kind: the extension decides, so that a
	 * .tree whose keyword is misspelt meets the .tree reader (and its
	 * error), not the .db reader, which would drop the trims. */
	CHECK_INT(kind_of_text("db.tree", db_head), TRIM_FILE_TREE);
	CHECK_INT(kind_of_text("empty.m", ""), TRIM_FILE_MESH);
	CHECK_INT(kind_of_text("Vetrex.m", "Vetrex 1 0 0 0\n"), TRIM_FILE_MESH);
	CHECK_INT(Trim_file_kind("/nonexistent/x.tree"), TRIM_FILE_UNREADABLE);
	CHECK_CONTAINS(Trim_error_msg(), "/nonexistent/x.tree: cannot open");
	CHECK_INT(Trim_file_kind(TRIM_SRCDIR "/data"), TRIM_FILE_UNREADABLE);
	CHECK_CONTAINS(Trim_error_msg(), "is a directory");
	{
		/* A pipe is not read (its reader could not read it again):
		 * its name decides, and the reader then gets it all. */
		char *db = io_slurp(TRIM_SRCDIR "/data/wave.db"), name[64];
		int fd[2];
		nurbs_surface *nb = NULL;
		CHECK(db != NULL && pipe(fd) == 0);
		if (db && write(fd[1], db, strlen(db)) == (ssize_t)strlen(db)) {
			close(fd[1]);
			snprintf(name, sizeof name, "/dev/fd/%d", fd[0]);
			CHECK_INT(Trim_file_kind(name), TRIM_FILE_DB);
			CHECK_INT(Trim_read_nurbs_file(name, &nb), 0);
			CHECK(nb != NULL && nb->ncpu > 1);
			Trim_free_nurbs(nb);
			close(fd[0]);
		}
		free(db);
	}
out:
	free(tree);
	free(mesh);
}

/* ---------------------------------------------------------------------
 * .tree
 * ------------------------------------------------------------------- */

static Trimmed_nurbs_t *
read_tree_text(const char *tree)
{
	char text[8192];
	Trimmed_nurbs_t *t = NULL;
	FILE *f;
	snprintf(text, sizeof text, "%s%s", plane_text, tree);
	f = io_string(text);
	Trim_read_trimmed_nurbs(f, &t);
	fclose(f);
	return t;
}

static void
tree_example_of_formats_md(void)
{
	Trimmed_nurbs_t *t = read_tree_text(
		"TRIMMING_TREE\nHOLES 0 CURVES 1\n  POLYLINE 4\n"
		"    0.1 0.1   0.9 0.1   0.9 0.9   0.1 0.9\n"
		"  HOLES 1 CURVES 1\n    POLYLINE 3\n"
		"      0.4 0.4   0.6 0.4   0.5 0.6\n    HOLES 0 CURVES 0\n");
	const Trimming_curve_t *c;
	CHECK(t != NULL);
	if (!t)
		return;
	CHECK_INT(t->tree.holes, FALSE);
	CHECK_INT(t->tree.ncurves, 1);
	c = &t->tree.curves[1];
	CHECK(c->nurbs == NULL);
	CHECK_INT(c->num_vertices, 4);
	CHECK_NEAR(c->vertices[2].x, 0.9, 0);
	CHECK_NEAR(c->vertices[2].y, 0.1, 0);
	CHECK_INT(c->sub.holes, TRUE);
	CHECK_INT(c->sub.ncurves, 1);
	CHECK_INT(c->sub.curves[1].num_vertices, 3);
	CHECK_NEAR(c->sub.curves[1].vertices[3].y, 0.6, 0);
	CHECK_INT(c->sub.curves[1].sub.holes, FALSE);
	CHECK_INT(c->sub.curves[1].sub.ncurves, 0);
	Trim_free_trimmed_nurbs(t);
}

static void
tree_keywords_are_case_insensitive_with_comments(void)
{
	Trimmed_nurbs_t *t = read_tree_text(
		"# a comment right after the db block\n"
		"trimming_tree # the tree\nholes 1 curves 1 polyline 3\n"
		"0.1 0.1 0.5 0.1 0.3 0.4 # a triangle\n"
		"Holes 0 Curves 0\n# trailing comment");
	CHECK(t != NULL);
	if (t) {
		CHECK_INT(t->tree.holes, TRUE);
		CHECK_INT(t->tree.curves[1].num_vertices, 3);
	}
	Trim_free_trimmed_nurbs(t);
}

static void
tree_nurbs_trims_keep_their_control_polygon(void)
{
	Trimmed_nurbs_t *t = NULL;
	const Trimming_curve_t *c;
	CHECK_INT(Trim_read_trimmed_nurbs_file(
		          tl_srcpath("data/nurbs-trim.tree"), &t), 0);
	if (!t)
		return;
	c = &t->tree.curves[1];
	CHECK(c->nurbs != NULL);
	if (!c->nurbs)
		goto done;
	CHECK_INT(c->nurbs->deg, 2);
	CHECK_INT(c->nurbs->ncp, 9);
	CHECK_INT(c->num_vertices, 9);
	CHECK_NEAR(c->vertices[2].x, c->nurbs->cp[2].x, 0);
	CHECK_NEAR(c->vertices[2].y, c->nurbs->cp[2].y, 0);
	CHECK_NEAR(c->nurbs->cp[2].z, sqrt(0.5), 1e-15);
	CHECK_INT(c->sub.holes, TRUE);
	CHECK(c->sub.curves[1].nurbs != NULL);
	CHECK(c->sub.curves[1].sub.curves[1].nurbs == NULL);
done:
	Trim_free_trimmed_nurbs(t);
}

/* Counts loops on each level of a tree. */
static void
count_levels(const Trimming_tree_t *t, int depth, int *per_level)
{
	int i;
	per_level[depth] += t->ncurves;
	for (i = 1; i <= t->ncurves; i++)
		count_levels(&t->curves[i].sub, depth + 1, per_level);
}

static void
tree_islands_example_has_four_levels(void)
{
	Trimmed_nurbs_t *t = NULL;
	int levels[8] = { 0 };
	CHECK_INT(Trim_read_trimmed_nurbs_file(tl_srcpath("data/islands.tree"),
	                                       &t), 0);
	if (!t)
		return;
	count_levels(&t->tree, 1, levels);
	CHECK_INT(levels[1], 1);
	CHECK_INT(levels[2], 2);
	CHECK_INT(levels[3], 3);
	CHECK_INT(levels[4], 1);
	CHECK_INT(levels[5], 0);
	CHECK_INT(Trim_check_trimmed_nurbs(t), 0);
	Trim_free_trimmed_nurbs(t);
}

static void
all_examples_read_and_validate(void)
{
	int i;
	for (i = 0; i < IO_N(io_db_files); i++) {
		char rel[64];
		nurbs_surface *s = NULL;
		snprintf(rel, sizeof rel, "data/%s", io_db_files[i]);
		CHECK_MSG(Trim_read_nurbs_file(tl_srcpath(rel), &s) == 0,
		          "%s", Trim_error_msg());
		CHECK(s && Trim_check_nurbs(s) == 0);
		if (s)
			CHECK_STR(s->name, io_db_files[i]);
		Trim_free_nurbs(s);
	}
	for (i = 0; i < IO_N(io_tree_files); i++) {
		char rel[64];
		Trimmed_nurbs_t *t = NULL;
		snprintf(rel, sizeof rel, "data/%s", io_tree_files[i]);
		CHECK_MSG(Trim_read_trimmed_nurbs_file(tl_srcpath(rel), &t)
		          == 0, "%s", Trim_error_msg());
		CHECK(t && Trim_check_trimmed_nurbs(t) == 0);
		Trim_free_trimmed_nurbs(t);
	}
}

static void
expect_tree_error(const char *tree, int line, int col, const char *msg)
{
	Trimmed_nurbs_t *t;
	Trim_error_clear();
	t = read_tree_text(tree);
	CHECK(t == NULL);
	Trim_free_trimmed_nurbs(t);
	/* The .db block takes lines 1-25. */
	IO_CHECK_READ_ERROR(line, col, msg);
}

static void
tree_errors_have_positions(void)
{
	expect_tree_error("", 26, 1, "expected TRIMMING_TREE, found the end");
	expect_tree_error("TRIMMING_TREE\nHOLES 0 CURVES -1\n", 27, 16,
	                  "the number of curves is -1");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nCIRCLE 3\n", 28,
	                  1, "expected POLYLINE or NURBS (curve 1 of 1), "
	                     "found 'CIRCLE'");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nPOLYLINE 3\n"
	                  "0 0 1 0 0 -0.5\n", 29, 9,
	                  "point 3 of the polyline (0, -0.5) is outside");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nPOLYLINE 3\n"
	                  "0 0 1 0 0 1 HOLES 1 CURVES 0\n", 29, 19,
	                  "HOLES 1 inside a loop of a HOLES 1 level");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nNURBS 1 3 5\n"
	                  "0 0 1  1 0 1  0 0 1\n0 0 1 1 1\nHOLES 0 CURVES 0\n",
	                  30, 9, "knot 5 (1) is repeated 3 times");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nNURBS 1 4 6\n"
	                  "0 0 1  1 0 1  0 1 1  0.5 0.5 1\n0 0 .3 .6 1 1\n"
	                  "HOLES 0 CURVES 0\n", 28, 1, "not closed");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nNURBS 0 4 6\n",
	                  28, 7, "degree of a NURBS trimming curve is 0");
	expect_tree_error("TRIMMING_TREE\nHOLES 1 CURVES 1\nNURBS 3 3 7\n",
	                  28, 9, "of degree 3 needs at least 4 control points, not 3");
}

static void
tree_degree_one_nurbs_square_is_closed(void)
{
	Trimmed_nurbs_t *t = read_tree_text(
		"TRIMMING_TREE\nHOLES 1 CURVES 1\nNURBS 1 5 7\n"
		"0.2 0.2 1  0.8 0.2 1  0.8 0.8 2  0.2 0.8 1  0.2 0.2 1\n"
		"0 0 .25 .5 .75 1 1\nHOLES 0 CURVES 0\n");
	CHECK_MSG(t != NULL, "%s", Trim_error_msg());
	if (t)
		CHECK_INT(t->tree.curves[1].num_vertices, 5);
	Trim_free_trimmed_nurbs(t);
}

int
main(void)
{
	TL_RUN(read_plane_as_formats_md_shows);
	TL_RUN(read_accepts_any_white_space_and_remark_text);
	TL_RUN(read_filename_variants);
	TL_RUN(db_errors_have_positions);
	TL_RUN(db_knot_multiplicity_is_checked);
	TL_RUN(read_huge_counts_fail_before_allocating);
	TL_RUN(null_arguments_are_errors);
	TL_RUN(directory_is_named_as_such);
	TL_RUN(file_kind_comes_from_content);
	TL_RUN(tree_example_of_formats_md);
	TL_RUN(tree_keywords_are_case_insensitive_with_comments);
	TL_RUN(tree_nurbs_trims_keep_their_control_polygon);
	TL_RUN(tree_islands_example_has_four_levels);
	TL_RUN(all_examples_read_and_validate);
	TL_RUN(tree_errors_have_positions);
	TL_RUN(tree_degree_one_nurbs_square_is_closed);
	return tl_done();
}
