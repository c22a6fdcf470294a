/* test-document.c - DeditDocument without widgets: loading, errors that
 * keep the document, the worker thread and superseded requests, region
 * classification of the trimming tree.  GTest, TAP output.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <glib/gstdio.h>

#include <string.h>

#include "dedit-document.h"
#include "dedit-domain-view.h"

static char *
fixture(const char *name)
{
	const char *src = g_getenv("TRIM_SRCDIR");

	return g_build_filename(
	    src ? src : TRIM_SRCDIR, "tests", "editor", "data", name, NULL);
}

static int changed_count;

static void
changed_cb(DeditDocument *doc, gpointer data)
{
	changed_count++;
}

static DeditDocument *
load_fixture(const char *name)
{
	DeditDocument *doc = dedit_document_new();
	char *path = fixture(name);
	GError *error = NULL;

	g_assert_true(dedit_document_load(doc, path, &error));
	g_assert_no_error(error);
	dedit_document_wait(doc);
	g_free(path);
	return doc;
}

static void
test_load_tree(void)
{
	DeditDocument *doc = load_fixture("wave-islands.tree");
	const DeditTess *t = dedit_document_get_tess(doc);
	DeditGeometry *g = dedit_document_get_geometry(doc);

	g_assert_nonnull(g);
	g_assert_nonnull(g->tnurbs);
	g_assert_cmpint(g->tnurbs->tree.ncurves, ==, 1);
	g_assert_cmpfloat(g->diag, >, 1.0);
	g_assert_nonnull(t);
	g_assert_cmpint(t->error, ==, 0);
	g_assert_nonnull(t->tsurf);
	g_assert_cmpint(t->ntriangles, >, 10);
	g_assert_nonnull(t->tsurf->surface.pt);
	g_assert_true(t->geom == g);
	g_assert_true(g_str_has_suffix(
	    dedit_document_get_path(doc), "wave-islands.tree"));
	g_object_unref(doc);
}

static void
test_load_db_untrimmed(void)
{
	DeditDocument *doc = load_fixture("wave.db");
	DeditGeometry *g = dedit_document_get_geometry(doc);
	const DeditTess *t = dedit_document_get_tess(doc);

	/* The whole square is active: a hole tree with no loops. */
	g_assert_true(g->tnurbs->tree.holes);
	g_assert_cmpint(g->tnurbs->tree.ncurves, ==, 0);
	g_assert_nonnull(t->tsurf);
	g_assert_cmpint(t->ntriangles, >, 0);
	g_object_unref(doc);
}

/* A .m mesh needs no tessellation: it is shown as it is. */
static void
test_load_mesh(void)
{
	const char *src = g_getenv("TRIM_SRCDIR");
	char *path
	    = g_build_filename(src ? src : TRIM_SRCDIR, "data", "cube.m", NULL);
	DeditDocument *doc = dedit_document_new();
	GError *error = NULL;
	const DeditTess *t;

	g_assert_true(dedit_document_load(doc, path, &error));
	g_assert_no_error(error);
	dedit_document_wait(doc);
	t = dedit_document_get_tess(doc);
	g_assert_nonnull(t);
	g_assert_null(t->geom->tnurbs);
	g_assert_true(t->tsurf == t->geom->mesh);
	g_assert_cmpint(t->ntriangles, >=, 12);
	g_object_unref(doc);
	g_free(path);
}

/* What a file holds decides how it opens, not its name: a .tree saved
 * as .db keeps its trims, a mesh named .tree is a mesh. */
static void
test_kind_from_content(void)
{
	char *tree = fixture("wave-islands.tree"), *text = NULL;
	const char *src = g_getenv("TRIM_SRCDIR");
	char *cube = g_build_filename(src ? src : TRIM_SRCDIR, "data", "cube.m",
	    NULL);
	char *dir = g_dir_make_tmp("dedit-kind-XXXXXX", NULL);
	char *as_db = g_build_filename(dir, "islands.db", NULL);
	char *as_tree = g_build_filename(dir, "cube.tree", NULL);
	DeditDocument *doc = dedit_document_new();
	GError *error = NULL;
	gsize n;

	g_assert_true(g_file_get_contents(tree, &text, &n, NULL));
	g_assert_true(g_file_set_contents(as_db, text, (gssize)n, NULL));
	g_free(text);
	g_assert_true(g_file_get_contents(cube, &text, &n, NULL));
	g_assert_true(g_file_set_contents(as_tree, text, (gssize)n, NULL));
	g_free(text);
	g_assert_true(dedit_document_load(doc, as_db, &error));
	g_assert_no_error(error);
	g_assert_cmpint(
	    dedit_document_get_geometry(doc)->tnurbs->tree.ncurves, ==, 1);
	g_assert_true(dedit_document_load(doc, as_tree, &error));
	g_assert_no_error(error);
	g_assert_nonnull(dedit_document_get_geometry(doc)->mesh);
	dedit_document_wait(doc);
	g_object_unref(doc);
	g_unlink(as_db);
	g_unlink(as_tree);
	g_rmdir(dir);
	g_free(as_db);
	g_free(as_tree);
	g_free(dir);
	g_free(cube);
	g_free(tree);
}

/* A bad file names its line and column and leaves the document alone. */
static void
test_bad_file_keeps_document(void)
{
	DeditDocument *doc = load_fixture("wave-islands.tree");
	DeditGeometry *before = dedit_document_get_geometry(doc);
	char *bad = fixture("malformed.tree"), *missing = fixture("none.tree");
	GError *error = NULL;
	const char *file;
	int line, column;

	g_assert_false(dedit_document_load(doc, bad, &error));
	g_assert_error(error, DEDIT_ERROR, _TRIM_ERR_FREAD);
	dedit_document_last_error_position(doc, &file, &line, &column);
	g_assert_cmpint(line, ==, 12);
	g_assert_cmpint(column, >, 0);
	g_assert_true(strstr(file, "malformed.tree") != NULL);
	g_assert_true(strstr(error->message, "12") != NULL);
	g_clear_error(&error);
	g_assert_true(dedit_document_get_geometry(doc) == before);
	g_assert_true(g_str_has_suffix(
	    dedit_document_get_path(doc), "wave-islands.tree"));
	g_assert_false(dedit_document_load(doc, missing, &error));
	g_assert_nonnull(error);
	g_clear_error(&error);
	g_assert_true(dedit_document_get_geometry(doc) == before);
	g_free(bad);
	g_free(missing);
	g_object_unref(doc);
}

/* Many requests in a row: the last one is shown, most are dropped. */
static void
test_supersede(void)
{
	DeditDocument *doc = load_fixture("wave-islands.tree");
	DeditParams p = *dedit_document_get_params(doc);
	DeditGeometry *g = dedit_document_get_geometry(doc);
	const DeditTess *t;
	int n = 40;

	changed_count = 0;
	g_signal_connect(doc, "changed", G_CALLBACK(changed_cb), NULL);
	for (int i = 0; i < n; i++) {
		p.srt = g->diag * (0.02 - 0.0004 * i);
		dedit_document_set_params(doc, &p);
		g_assert_true(dedit_document_is_busy(doc));
	}
	dedit_document_wait(doc);
	t = dedit_document_get_tess(doc);
	g_assert_cmpuint(t->generation, ==, dedit_document_get_requested(doc));
	g_assert_cmpint(changed_count, >=, 1);
	g_assert_cmpint(changed_count, <, n);
	/* What is shown was made with the last parameters. */
	g_assert_cmpfloat_with_epsilon(
	    t->tsurf->par.sub_par.srt, p.srt, p.srt * 1e-9);
	g_object_unref(doc);
}

/* A smaller SRT gives a finer mesh. */
/* Trims the library sampled finer than asked (a NURBS circle that
 * crosses a square hole 0.004 inside it at CRT 0.5) are reported with
 * the CRT used, which the status line shows. */
static void
test_finer_sampling_reported(void)
{
	const char *src = g_getenv("TRIM_SRCDIR");
	char *path = g_build_filename(src ? src : TRIM_SRCDIR, "tests", "data",
	    "hole-near-circle.tree", NULL);
	DeditDocument *doc = dedit_document_new();
	DeditParams p;
	const DeditTess *t;
	GError *error = NULL;

	g_assert_true(dedit_document_load(doc, path, &error));
	g_assert_no_error(error);
	dedit_document_wait(doc);
	p = *dedit_document_get_params(doc);
	p.sub = _TRIM_ADAPTIVE;
	p.srt = 0.05;
	p.crt = 0.5;
	dedit_document_set_params(doc, &p);
	dedit_document_wait(doc);
	t = dedit_document_get_tess(doc);
	g_assert_cmpint(t->error, ==, 0);
	g_assert_cmpfloat(t->params.crt, ==, 0.5);
	g_assert_cmpfloat(t->sample_crt, ==, 0.125);
	g_object_unref(doc);
	g_free(path);
}

static void
test_params_change_mesh(void)
{
	DeditDocument *doc = load_fixture("wave-islands.tree");
	DeditParams p = *dedit_document_get_params(doc);
	int coarse, fine;

	p.sub = _TRIM_UNIFORM;
	p.nu = p.nv = 5;
	dedit_document_set_params(doc, &p);
	dedit_document_wait(doc);
	coarse = dedit_document_get_tess(doc)->ntriangles;
	p.nu = p.nv = 40;
	dedit_document_set_params(doc, &p);
	dedit_document_wait(doc);
	fine = dedit_document_get_tess(doc)->ntriangles;
	g_assert_cmpint(fine, >, coarse);
	g_assert_cmpint(dedit_document_get_tess(doc)->iso_u, <=, 40);
	g_object_unref(doc);
}

/* An edit (here: the triangular hole moved) retessellates the new
 * geometry while the old one stays valid for whoever holds it. */
static void
test_set_geometry(void)
{
	DeditDocument *doc = load_fixture("wave-islands.tree");
	DeditGeometry *old
	    = dedit_geometry_ref(dedit_document_get_geometry(doc));
	Trimmed_nurbs_t *tn = dedit_tnurbs_copy(old->tnurbs);
	Trimming_curve_t *tri = &tn->tree.curves[1].sub.curves[2];
	const DeditTess *t;
	double u0 = tri->vertices[1].x;

	g_assert_cmpint(tri->num_vertices, ==, 3);
	for (int i = 1; i <= tri->num_vertices; i++)
		tri->vertices[i].x -= 0.05;
	dedit_document_set_geometry(doc, dedit_geometry_new_tnurbs(tn));
	dedit_document_wait(doc);
	t = dedit_document_get_tess(doc);
	g_assert_true(t->geom == dedit_document_get_geometry(doc));
	g_assert_cmpfloat_with_epsilon(
	    t->geom->tnurbs->tree.curves[1].sub.curves[2].vertices[1].x,
	    u0 - 0.05, 1e-12);
	g_assert_cmpfloat_with_epsilon(
	    old->tnurbs->tree.curves[1].sub.curves[2].vertices[1].x, u0, 1e-12);
	dedit_geometry_unref(old);
	g_object_unref(doc);
}

static void
test_region_classify(void)
{
	DeditDocument *doc = load_fixture("wave-islands.tree");
	const Trimmed_nurbs_t *tn = dedit_document_get_geometry(doc)->tnurbs;
	int depth;

	/* outside the outer boundary */
	g_assert_false(dedit_region_classify(tn, 0.02, 0.5, &depth));
	g_assert_cmpint(depth, ==, 0);
	/* active, between boundary and holes */
	g_assert_true(dedit_region_classify(tn, 0.8, 0.8, &depth));
	g_assert_cmpint(depth, ==, 1);
	/* in the round hole */
	g_assert_false(dedit_region_classify(tn, 0.35, 0.75, &depth));
	g_assert_cmpint(depth, ==, 2);
	/* on the island inside it */
	g_assert_true(dedit_region_classify(tn, 0.35, 0.6, &depth));
	g_assert_cmpint(depth, ==, 3);
	/* in the triangular hole */
	g_assert_false(dedit_region_classify(tn, 0.75, 0.28, &depth));
	g_assert_cmpint(depth, ==, 2);
	/* outside the square */
	g_assert_false(dedit_region_classify(tn, 1.5, 0.5, &depth));
	g_object_unref(doc);
}

int
main(int argc, char **argv)
{
	g_test_init(&argc, &argv, NULL);
	g_test_add_func("/document/load-tree", test_load_tree);
	g_test_add_func("/document/load-db", test_load_db_untrimmed);
	g_test_add_func("/document/load-mesh", test_load_mesh);
	g_test_add_func("/document/kind-from-content", test_kind_from_content);
	g_test_add_func("/document/bad-file", test_bad_file_keeps_document);
	g_test_add_func("/document/supersede", test_supersede);
	g_test_add_func("/document/params", test_params_change_mesh);
	g_test_add_func(
	    "/document/finer-sampling", test_finer_sampling_reported);
	g_test_add_func("/document/set-geometry", test_set_geometry);
	g_test_add_func("/document/region", test_region_classify);
	return g_test_run();
}
