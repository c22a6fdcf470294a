/* io-util.h - helpers shared by the io tests (header only).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Exact comparisons of surfaces and trees (bit-for-bit doubles: a round
 * trip must not move a single ulp), and reading a string as a stream.
 */
#ifndef TRIM_TESTS_IO_UTIL_H
#define TRIM_TESTS_IO_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

/* The bundled examples, as data/ holds them. */
static const char *const io_db_files[] = {
	"plane.db", "wave.db", "sphere.db", "cylinder.db", "vase.db",
	"baseline.db"
};
static const char *const io_tree_files[] = {
	"wave-holes.tree", "islands.tree", "nurbs-trim.tree", "baseline.tree"
};
#define IO_N(a) ((int)(sizeof(a) / sizeof((a)[0])))

static int
io_same(double a, double b)
{
	return memcmp(&a, &b, sizeof a) == 0;
}

__attribute__((unused)) static int
io_nurbs_equal(const nurbs_surface *a, const nurbs_surface *b)
{
	int i;
	if (a->degu != b->degu || a->degv != b->degv || a->ncpu != b->ncpu
	    || a->ncpv != b->ncpv || a->nku != b->nku || a->nkv != b->nkv
	    || strcmp(a->name, b->name) != 0)
		return 0;
	for (i = 1; i <= a->nku; i++)
		if (!io_same(a->ku[i], b->ku[i]))
			return 0;
	for (i = 1; i <= a->nkv; i++)
		if (!io_same(a->kv[i], b->kv[i]))
			return 0;
	for (i = 1; i <= a->ncpu * a->ncpv; i++)
		if (!io_same(a->cp[i].x, b->cp[i].x)
		    || !io_same(a->cp[i].y, b->cp[i].y)
		    || !io_same(a->cp[i].z, b->cp[i].z)
		    || !io_same(a->cp[i].w, b->cp[i].w))
			return 0;
	return 1;
}

static int io_tree_equal(const Trimming_tree_t *a, const Trimming_tree_t *b);

static int
io_curve_equal(const Trimming_curve_t *a, const Trimming_curve_t *b)
{
	int i;
	if (a->num_vertices != b->num_vertices || !a->nurbs != !b->nurbs)
		return 0;
	for (i = 1; i <= a->num_vertices; i++)
		if (!io_same(a->vertices[i].x, b->vertices[i].x)
		    || !io_same(a->vertices[i].y, b->vertices[i].y))
			return 0;
	if (a->nurbs) {
		const nurbs_curve *p = a->nurbs, *q = b->nurbs;
		if (p->deg != q->deg || p->ncp != q->ncp || p->nk != q->nk)
			return 0;
		for (i = 1; i <= p->ncp; i++)
			if (!io_same(p->cp[i].x, q->cp[i].x)
			    || !io_same(p->cp[i].y, q->cp[i].y)
			    || !io_same(p->cp[i].z, q->cp[i].z))
				return 0;
		for (i = 1; i <= p->nk; i++)
			if (!io_same(p->knot[i], q->knot[i]))
				return 0;
	}
	return io_tree_equal(&a->sub, &b->sub);
}

static int
io_tree_equal(const Trimming_tree_t *a, const Trimming_tree_t *b)
{
	int i;
	if (a->holes != b->holes || a->ncurves != b->ncurves)
		return 0;
	for (i = 1; i <= a->ncurves; i++)
		if (!io_curve_equal(&a->curves[i], &b->curves[i]))
			return 0;
	return 1;
}

__attribute__((unused)) static int
io_tnurbs_equal(const Trimmed_nurbs_t *a, const Trimmed_nurbs_t *b)
{
	return io_nurbs_equal(a->nurbs, b->nurbs)
	       && io_tree_equal(&a->tree, &b->tree);
}

/* A read-only stream over a string (fmemopen), so error messages name
 * "<stream>".  The caller fcloses it. */
__attribute__((unused)) static FILE *
io_string(const char *text)
{
	return fmemopen((char *)text, strlen(text), "r");
}

/* The text of a file, malloc'ed (NULL if unreadable). */
__attribute__((unused)) static char *
io_slurp(const char *path)
{
	FILE *f = fopen(path, "rb");
	char *buf;
	long n;
	if (!f)
		return NULL;
	fseek(f, 0, SEEK_END);
	n = ftell(f);
	rewind(f);
	buf = malloc((size_t)n + 1);
	if (buf && fread(buf, 1, (size_t)n, f) != (size_t)n) {
		free(buf);
		buf = NULL;
	}
	if (buf)
		buf[n] = '\0';
	fclose(f);
	return buf;
}

/* The error set is a read error at line:col whose message holds msg
 * (a macro: it uses testlib.h's checks, included after this file). */
#define IO_CHECK_READ_ERROR(line, col, msg)                                \
	do {                                                               \
		CHECK_INT(Trim_error_number(), _TRIM_ERR_FREAD);           \
		CHECK_MSG(_trim_error.line == (line)                       \
		              && _trim_error.column == (col),              \
		          "at %d:%d, expected %d:%d: %s", _trim_error.line, \
		          _trim_error.column, (line), (col),               \
		          Trim_error_msg());                               \
		CHECK_CONTAINS(Trim_error_msg(), (msg));                   \
	} while (0)

#endif /* TRIM_TESTS_IO_UTIL_H */
