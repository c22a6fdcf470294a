/* test-mutations.c - the readers on damaged copies of valid files: every
 * truncation, and byte changes chosen by a fixed pseudo-random sequence.
 * Each read must either succeed or fail with _TRIM_ERR_FREAD at a real
 * position; never crash, hang or leak (run under ASan and valgrind).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdint.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "io-util.h"
#include "testlib.h"

enum kind { DB, TREE, MESH };

static uint32_t rng = 12345;

static uint32_t
next_random(void)
{
	rng ^= rng << 13;
	rng ^= rng >> 17;
	rng ^= rng << 5;
	return rng;
}

/* Read n bytes of text as kind; returns 1 if the outcome is acceptable.
 * Half of the reads go through a real file, so its size is known. */
static int
read_damaged(const char *text, size_t n, enum kind kind, int real_file)
{
	FILE *f = real_file ? tmpfile() : fmemopen((char *)text, n, "r");
	int r;
	if (!f)
		return 0;
	if (real_file) {
		if (fwrite(text, 1, n, f) != n)
			return fclose(f), 0;
		rewind(f);
	}
	if (kind == DB) {
		nurbs_surface *s = NULL;
		r = Trim_read_nurbs(f, &s);
		Trim_free_nurbs(s);
	} else if (kind == TREE) {
		Trimmed_nurbs_t *t = NULL;
		r = Trim_read_trimmed_nurbs(f, &t);
		Trim_free_trimmed_nurbs(t);
	} else {
		Trimmed_surface_t *m = NULL;
		r = Trim_read_mesh(f, &m);
		Trim_delete_surface(m);
	}
	fclose(f);
	if (r == 0)
		return 1;
	return r == _TRIM_ERR_FREAD && _trim_error.line >= 1
	       && _trim_error.column >= 1;
}

static void
damage(const char *rel, enum kind kind)
{
	char *text = io_slurp(tl_srcpath(rel)), *copy;
	size_t n, i;
	int bad = 0, k;
	CHECK(text != NULL);
	if (!text)
		return;
	n = strlen(text);
	copy = malloc(n + 1);
	for (i = 0; i < n; i++)
		bad += !read_damaged(text, i, kind, (int)(i % 2));
	for (k = 0; k < 3000 && copy; k++) {
		static const char pool[] = "0123456789.-+eE# \n\tx{}()=\001";
		memcpy(copy, text, n + 1);
		for (i = 0; i < 1 + next_random() % 3; i++)
			copy[next_random() % n] =
				pool[next_random() % (sizeof pool - 1)];
		bad += !read_damaged(copy, n, kind, k % 2);
	}
	CHECK_MSG(bad == 0, "%s: %d damaged copies were handled wrongly "
	          "(last: %s)", rel, bad, Trim_error_msg());
	free(copy);
	free(text);
}

static void
damaged_db_files(void)
{
	damage("data/plane.db", DB);
	damage("data/sphere.db", DB);
}

static void
damaged_tree_files(void)
{
	damage("data/nurbs-trim.tree", TREE);
	damage("data/islands.tree", TREE);
}

static void
damaged_meshes(void)
{
	damage("data/cube-quads.m", MESH);
	damage("data/tetra.m", MESH);
}

int
main(void)
{
	TL_RUN(damaged_db_files);
	TL_RUN(damaged_tree_files);
	TL_RUN(damaged_meshes);
	return tl_done();
}
