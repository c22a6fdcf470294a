/* test-file.c - documents saved and read back, failed saves, and
 * recovery files.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <locale.h>
#include <sys/stat.h>

#include <glib/gstdio.h>

#include "testlib.h"
#include "fixtures.h"
#include "editor/model/dedit-file.h"
#include "editor/model/dedit-validate.h"

static char *tmpdir;

/* Loops added in depth-first order, so that a document read back (ids
 * given depth first) is equal to it, ids and all. */
static DeditModel *
sample_document(void)
{
	DeditModel *m = fx_model();
	fx_add_square(m, 0.1, 0.1, 0.6, 0.6);
	fx_add_square(m, 0.2, 0.2, 0.5, 0.5);
	fx_add_square(m, 0.3, 0.3, 1.0 / 3.0, 0.4);
	fx_add_circle(m, 0.8, 0.8, 0.15);
	dedit_model_set_outside_active(m, FALSE);
	return m;
}

static char *
read_all(const char *path)
{
	char *text = NULL;
	if (!g_file_get_contents(path, &text, NULL, NULL))
		return NULL;
	return text;
}

static void
save_and_reload_equal(void)
{
	DeditModel *m = sample_document();
	char *path = g_build_filename(tmpdir, "doc.tree", NULL);
	GError *err = NULL;

	CHECK(dedit_model_is_modified(m));
	CHECK(dedit_model_save(m, path, &err));
	CHECK(err == NULL);
	CHECK(!dedit_model_is_modified(m));
	gboolean differs = TRUE;
	DeditModel *back = dedit_model_load_tree(path, &differs, &err);
	CHECK(back != NULL);
	if (back) {
		CHECK(!differs);
		CHECK(dedit_model_equal(m, back));
		CHECK(!dedit_model_is_modified(back));
		char *a = fx_tree_text(m), *b = fx_tree_text(back);
		CHECK_STR(a, b);
		char *file = read_all(path);
		CHECK_STR(file, a);
		g_free(a);
		g_free(b);
		g_free(file);
		/* Edited, saved, read again: still equal. */
		CHECK(dedit_model_move_point(
		    back, 2, 1, (point_r2) { 0.55, 0.15 }, NULL));
		CHECK(dedit_model_insert_point(back, 4, 2, 0.5, NULL, NULL));
		CHECK(dedit_model_save(back, path, NULL));
		DeditModel *again = dedit_model_load_tree(path, NULL, NULL);
		CHECK(again && dedit_model_equal(back, again));
		dedit_model_free(again);
	}
	dedit_model_free(back);
	g_unlink(path);
	g_free(path);
	dedit_model_free(m);
}

/* A save the library refuses (a point outside the square) leaves the
 * previous file as it was. */
static void
failed_save_keeps_file(void)
{
	DeditModel *m = sample_document();
	char *path = g_build_filename(tmpdir, "keep.tree", NULL);
	GError *err = NULL;

	CHECK(dedit_model_save(m, path, NULL));
	char *before = read_all(path);
	CHECK(dedit_model_move_point(m, 1, 0, (point_r2) { -0.5, 0.1 }, NULL));
	CHECK(!dedit_model_save(m, path, &err));
	CHECK(err && err->code == DEDIT_MODEL_ERROR_IO && err->message[0]);
	g_clear_error(&err);
	CHECK(dedit_model_is_modified(m));
	char *after = read_all(path);
	CHECK_STR(after, before);
	/* No temporary file left behind. */
	GDir *d = g_dir_open(tmpdir, 0, NULL);
	int files = 0;
	while (d && g_dir_read_name(d))
		files++;
	if (d)
		g_dir_close(d);
	CHECK_INT(files, 1);
	char *nodir = g_build_filename(tmpdir, "missing", "x.tree", NULL);
	CHECK(dedit_model_undo(m));
	CHECK(!dedit_model_save(m, nodir, &err));
	CHECK(err != NULL);
	g_clear_error(&err);
	g_free(nodir);
	g_free(before);
	g_free(after);
	g_unlink(path);
	g_free(path);
	dedit_model_free(m);
}

static void
load_errors_and_surfaces(void)
{
	char *bad = g_build_filename(tmpdir, "bad.tree", NULL);
	char *db = g_build_filename(tmpdir, "plane.db", NULL);
	GError *err = NULL;

	CHECK(g_file_set_contents(
	    bad, "FILENAME : x\nDEGREE_U_V\n1 q\n", -1, NULL));
	CHECK(dedit_model_load_tree(bad, NULL, &err) == NULL);
	CHECK(err && err->code == DEDIT_MODEL_ERROR_IO);
	CHECK_CONTAINS(err ? err->message : NULL, "bad.tree:");
	g_clear_error(&err);
	nurbs_surface *s = fx_plane();
	CHECK_INT(Trim_save_nurbs_file(db, s), 0);
	DeditModel *m = dedit_model_load_surface(db, &err);
	CHECK(m != NULL);
	if (m) {
		CHECK_INT(dedit_model_n_loops(m), 0);
		CHECK(dedit_model_get_outside_active(m));
		CHECK_INT(dedit_model_get_surface(m)->ncpu, 2);
	}
	dedit_model_free(m);
	CHECK(dedit_model_load_surface(bad, &err) == NULL);
	g_clear_error(&err);
	fx_free_surface(s);
	g_unlink(bad);
	g_unlink(db);
	g_free(bad);
	g_free(db);
}

static void
recovery_round_trip(void)
{
	char *cache = g_build_filename(tmpdir, "cache", NULL);
	g_setenv("XDG_CACHE_HOME", cache, TRUE);
	char *dir = dedit_recovery_dir();
	char *want_dir = g_build_filename(cache, "trim", "recovery", NULL);
	CHECK_STR(dir, want_dir);

	GPtrArray *list = dedit_recovery_list();
	CHECK_INT(list->len, 0);
	g_ptr_array_unref(list);

	/* Invalid geometry is kept too: two crossing loops, one outside. */
	DeditModel *m = sample_document();
	CHECK(dedit_model_transform_loop(m, 4, -0.25, -0.25, 1.0, 0.0, NULL));
	CHECK(dedit_model_move_point(m, 1, 0, (point_r2) { -0.2, 0.1 }, NULL));
	CHECK(!dedit_model_is_valid(m));
	const char *doc = "/home/someone/my doc \xc3\xbc.tree";
	GError *err = NULL;
	CHECK(dedit_recovery_save(m, doc, &err));
	CHECK(err == NULL);
	CHECK(dedit_recovery_save(m, doc, NULL)); /* overwrites */
	char *rpath = dedit_recovery_path_for(doc);
	CHECK(g_str_has_prefix(rpath, dir));
	CHECK(g_str_has_suffix(rpath, ".tree"));
	CHECK(strstr(rpath, "my_doc__") != NULL);
	GStatBuf st;
	CHECK(g_stat(rpath, &st) == 0 && (st.st_mode & 0777) == 0600);

	DeditModel *u = fx_model();
	fx_add_square(u, 0.2, 0.2, 0.3, 0.3);
	CHECK(dedit_recovery_save(u, NULL, NULL));

	list = dedit_recovery_list();
	CHECK_INT(list->len, 2);
	int found = 0;
	for (guint i = 0; i < list->len; i++) {
		DeditRecoveryInfo *info = g_ptr_array_index(list, i);
		if (info->doc_path && strcmp(info->doc_path, doc) == 0) {
			found++;
			CHECK_STR(info->path, rpath);
			CHECK(info->mtime > 0);
		} else
			CHECK(info->doc_path == NULL);
	}
	CHECK_INT(found, 1);
	g_ptr_array_unref(list);

	char *got_doc = NULL;
	DeditModel *back = dedit_recovery_load(rpath, &got_doc, &err);
	CHECK(back != NULL && err == NULL);
	CHECK_STR(got_doc, doc);
	if (back) {
		CHECK(dedit_model_equal(m, back));
		CHECK(dedit_model_is_modified(back));
	}
	dedit_model_free(back);
	g_free(got_doc);

	/* A valid document's recovery file is a .tree the library reads. */
	char *upath = dedit_recovery_path_for(NULL);
	Trimmed_nurbs_t *t = NULL;
	CHECK_INT(Trim_read_trimmed_nurbs_file(upath, &t), 0);
	CHECK(t && t->tree.ncurves == 1);
	Trim_free_trimmed_nurbs(t);

	/* A damaged file is an error, not a crash. */
	char *text = read_all(rpath);
	CHECK(text != NULL);
	if (text) {
		text[strlen(text) * 3 / 4] = '\0';
		CHECK(g_file_set_contents(rpath, text, -1, NULL));
		CHECK(dedit_recovery_load(rpath, NULL, &err) == NULL);
		CHECK(err != NULL);
		g_clear_error(&err);
	}
	g_free(text);

	CHECK(dedit_recovery_discard(rpath, NULL));
	CHECK(dedit_recovery_discard(rpath, NULL)); /* gone already: fine */
	CHECK(dedit_recovery_discard(upath, NULL));
	list = dedit_recovery_list();
	CHECK_INT(list->len, 0);
	g_ptr_array_unref(list);

	g_rmdir(dir);
	char *trimdir = g_path_get_dirname(dir);
	g_rmdir(trimdir);
	g_rmdir(cache);
	g_free(trimdir);
	g_free(upath);
	g_free(rpath);
	dedit_model_free(u);
	dedit_model_free(m);
	g_free(want_dir);
	g_free(dir);
	g_free(cache);
}

/* The editor runs under the user's locale: with a decimal comma, saved
 * documents and recovery files must still read back exactly. */
static void
comma_locale_round_trip(void)
{
	if (!setlocale(LC_ALL, "it_IT.UTF-8")
	    || strcmp(localeconv()->decimal_point, ",") != 0) {
		setlocale(LC_ALL, "C");
		TL_SKIP("no it_IT.UTF-8 locale (.ci/setup generates it)");
	}
	char *cache = g_build_filename(tmpdir, "cache-it", NULL);
	g_setenv("XDG_CACHE_HOME", cache, TRUE);
	DeditModel *m = sample_document();
	char *path = g_build_filename(tmpdir, "comma.tree", NULL);
	CHECK(dedit_model_save(m, path, NULL));
	DeditModel *back = dedit_model_load_tree(path, NULL, NULL);
	CHECK(back != NULL && dedit_model_equal(m, back));
	dedit_model_free(back);

	CHECK(dedit_recovery_save(m, path, NULL));
	char *rpath = dedit_recovery_path_for(path);
	char *text = read_all(rpath);
	CHECK(text != NULL && strstr(text, "0,3") == NULL);
	back = dedit_recovery_load(rpath, NULL, NULL);
	CHECK(back != NULL && dedit_model_equal(m, back));
	CHECK(dedit_recovery_discard(rpath, NULL));
	setlocale(LC_ALL, "C");

	char *dir = dedit_recovery_dir(), *trimdir = g_path_get_dirname(dir);
	g_rmdir(dir);
	g_rmdir(trimdir);
	g_rmdir(cache);
	g_remove(path);
	g_free(trimdir);
	g_free(dir);
	g_free(text);
	g_free(rpath);
	dedit_model_free(back);
	dedit_model_free(m);
	g_free(path);
	g_free(cache);
}

int
main(void)
{
	tmpdir = g_dir_make_tmp("dedit-model-XXXXXX", NULL);
	if (!tmpdir) {
		printf("Bail out! no temporary directory\n");
		return 1;
	}
	TL_RUN(save_and_reload_equal);
	TL_RUN(failed_save_keeps_file);
	TL_RUN(load_errors_and_surfaces);
	TL_RUN(recovery_round_trip);
	TL_RUN(comma_locale_round_trip);
	g_rmdir(tmpdir);
	g_free(tmpdir);
	return tl_done();
}
