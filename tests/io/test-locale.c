/* test-locale.c - the readers and writers under a locale with a decimal
 * comma (as in the editor, which runs under the user's locale): files
 * still read and write with a decimal point, and the program's locale is
 * left as it was.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <locale.h>

#include <trim/trim-core.h>
#include <trim/trim-io.h>

#include "io-util.h"
#include "testlib.h"

/* Switch to a locale whose decimal point is a comma; 0 if none exists
 * (.ci/setup generates it_IT.UTF-8). */
static int
comma_locale(void)
{
	static const char *const names[] = {
		"it_IT.UTF-8", "it_IT.utf8", "de_DE.UTF-8", "de_DE.utf8",
		"fr_FR.UTF-8", "fr_FR.utf8", "nl_NL.UTF-8", "es_ES.UTF-8"
	};
	int i;
	for (i = 0; i < IO_N(names); i++)
		if (setlocale(LC_ALL, names[i])
		    && strcmp(localeconv()->decimal_point, ",") == 0)
			return 1;
	setlocale(LC_ALL, "C");
	return 0;
}

#define NEED_COMMA_LOCALE()                                                \
	do {                                                               \
		if (!comma_locale())                                       \
			TL_SKIP("no locale with a decimal comma installed " \
			        "(.ci/setup generates it_IT.UTF-8)");      \
	} while (0)

static const char *
data_path(const char *name)
{
	char buf[256];
	snprintf(buf, sizeof buf, "data/%s", name);
	return tl_srcpath(buf);
}

static void
locale_reads_db(void)
{
	int i;
	NEED_COMMA_LOCALE();
	for (i = 0; i < IO_N(io_db_files); i++) {
		nurbs_surface *c = NULL, *l = NULL;
		setlocale(LC_ALL, "C");
		CHECK_INT(Trim_read_nurbs_file(data_path(io_db_files[i]), &c),
		          0);
		comma_locale();
		CHECK_MSG(Trim_read_nurbs_file(data_path(io_db_files[i]), &l)
		              == 0,
		          "%s: %s", io_db_files[i], Trim_error_msg());
		CHECK_MSG(c && l && io_nurbs_equal(c, l), "%s differs",
		          io_db_files[i]);
		Trim_free_nurbs(c);
		Trim_free_nurbs(l);
	}
	setlocale(LC_ALL, "C");
}

static void
locale_reads_tree(void)
{
	int i;
	NEED_COMMA_LOCALE();
	for (i = 0; i < IO_N(io_tree_files); i++) {
		Trimmed_nurbs_t *c = NULL, *l = NULL;
		const char *p = data_path(io_tree_files[i]);
		setlocale(LC_ALL, "C");
		CHECK_INT(Trim_read_trimmed_nurbs_file(p, &c), 0);
		comma_locale();
		CHECK_MSG(Trim_read_trimmed_nurbs_file(p, &l) == 0, "%s: %s",
		          io_tree_files[i], Trim_error_msg());
		CHECK_MSG(c && l && io_tnurbs_equal(c, l), "%s differs",
		          io_tree_files[i]);
		Trim_free_trimmed_nurbs(c);
		Trim_free_trimmed_nurbs(l);
	}
	setlocale(LC_ALL, "C");
}

/* Written under the comma locale: decimal points, and it reads back. */
static void
locale_writes_points(void)
{
	nurbs_surface *s = NULL, *back = NULL;
	char *text = NULL;
	size_t len = 0;
	FILE *f;

	NEED_COMMA_LOCALE();
	setlocale(LC_ALL, "C");
	CHECK_INT(Trim_read_nurbs_file(data_path("sphere.db"), &s), 0);
	comma_locale();
	f = open_memstream(&text, &len);
	CHECK(f != NULL);
	if (!s || !f) {
		if (f)
			fclose(f);
		free(text);
		Trim_free_nurbs(s);
		return;
	}
	CHECK_INT(Trim_write_nurbs(f, s), 0);
	fclose(f);
	CHECK_CONTAINS(text, "0.7071067811865476");
	CHECK(strstr(text, "0,7071") == NULL);
	/* The program's own locale is untouched. */
	CHECK_STR(localeconv()->decimal_point, ",");
	f = io_string(text);
	CHECK_INT(Trim_read_nurbs(f, &back), 0);
	CHECK(back && io_nurbs_equal(s, back));
	fclose(f);
	free(text);
	Trim_free_nurbs(s);
	Trim_free_nurbs(back);
	setlocale(LC_ALL, "C");
}

static void
locale_reads_mesh_normals(void)
{
	Trimmed_surface_t *m = NULL;
	const char *text = "Vertex 1 0 0 0 {normal=(0.5 0.25 0.75)}\n"
	                   "Vertex 2 1.5 0 0 {normal=(0.5 0.25 0.75)}\n"
	                   "Vertex 3 0 1.25 0 {normal=(0.5 0.25 0.75)}\n"
	                   "Face 1 1 2 3\n";
	FILE *f;

	NEED_COMMA_LOCALE();
	f = io_string(text);
	CHECK_MSG(Trim_read_mesh(f, &m) == 0, "%s", Trim_error_msg());
	fclose(f);
	if (m) {
		CHECK_INT(m->npt, 3);
		CHECK(m->surface.pt[2].x == 1.5 && m->surface.pt[3].y == 1.25);
		Trim_delete_surface(m);
	}
	setlocale(LC_ALL, "C");
}

int
main(void)
{
	TL_RUN(locale_reads_db);
	TL_RUN(locale_reads_tree);
	TL_RUN(locale_writes_points);
	TL_RUN(locale_reads_mesh_normals);
	return tl_done();
}
