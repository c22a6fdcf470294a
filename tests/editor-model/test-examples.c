/* test-examples.c - the model on the bundled example files: each reads
 * into a document whose rebuilt tree is the file's, that validation finds
 * nothing wrong with, and that saves back to the same text.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <glib/gstdio.h>

#include "testlib.h"
#include "fixtures.h"
#include "editor/model/dedit-file.h"
#include "editor/model/dedit-validate.h"

static const char *trees[] = { "data/baseline.tree", "data/islands.tree",
	"data/nurbs-trim.tree", "data/wave-holes.tree" };
static const char *surfaces[]
    = { "data/plane.db", "data/wave.db", "data/sphere.db", "data/cylinder.db" };

/* The library's own text of a file, read and written back. */
static char *
library_text(const char *path)
{
	Trimmed_nurbs_t *t = NULL;
	char *buf = NULL;
	size_t len = 0;

	if (Trim_read_trimmed_nurbs_file(path, &t) != 0)
		return NULL;
	FILE *f = open_memstream(&buf, &len);
	int rc = Trim_write_trimmed_nurbs(f, t);
	fclose(f);
	Trim_free_trimmed_nurbs(t);
	char *out = rc == 0 ? g_strdup(buf) : NULL;
	free(buf);
	return out;
}

static void
examples_read_valid_and_unchanged(void)
{
	for (size_t i = 0; i < G_N_ELEMENTS(trees); i++) {
		const char *path = tl_srcpath(trees[i]);
		GError *err = NULL;
		gboolean differs = TRUE;
		DeditModel *m = dedit_model_load_tree(path, &differs, &err);
		CHECK_MSG(
		    m != NULL, "%s: %s", trees[i], err ? err->message : "");
		g_clear_error(&err);
		if (!m)
			continue;
		CHECK_MSG(
		    !differs, "%s: tree differs from the geometry", trees[i]);
		CHECK(dedit_model_n_loops(m) > 0);
		GPtrArray *p = dedit_model_validate(m);
		for (guint k = 0; k < p->len; k++)
			printf("# %s: %s\n", trees[i],
			    ((DeditProblem *)g_ptr_array_index(p, k))->message);
		CHECK_INT(p->len, 0);
		g_ptr_array_unref(p);
		char *mine = fx_tree_text(m), *lib = library_text(path);
		CHECK(mine != NULL && lib != NULL);
		CHECK_MSG(mine && lib && strcmp(mine, lib) == 0,
		    "%s: the model changes the file", trees[i]);
		g_free(mine);
		g_free(lib);
		dedit_model_free(m);
	}
}

static void
example_surfaces_open(void)
{
	for (size_t i = 0; i < G_N_ELEMENTS(surfaces); i++) {
		GError *err = NULL;
		DeditModel *m
		    = dedit_model_load_surface(tl_srcpath(surfaces[i]), &err);
		CHECK_MSG(
		    m != NULL, "%s: %s", surfaces[i], err ? err->message : "");
		g_clear_error(&err);
		if (m) {
			CHECK_INT(dedit_model_n_loops(m), 0);
			CHECK(dedit_model_point_active(
			    m, (point_r2) { 0.3, 0.7 }));
		}
		dedit_model_free(m);
	}
}

int
main(void)
{
	TL_RUN(examples_read_valid_and_unchanged);
	TL_RUN(example_surfaces_open);
	return tl_done();
}
