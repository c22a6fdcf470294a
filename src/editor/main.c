/* main.c - trim-editor, the Trim domain editor.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * With a display it runs the GTK application.  With none (or with
 * --render-png=OUT) it renders what the window would show into a PNG and
 * says where it is: the README's main command then still shows something
 * on a headless machine.
 */
#include "config.h"

#include <locale.h>
#include <string.h>

#include <glib/gi18n.h>
#include <gtk/gtk.h>

#include "dedit-application.h"
#include "dedit-headless.h"

/* Render file (or the bundled example) to out; no_display: say that
 * this is what happens for want of a display. */
static int
run_headless(const char *file, const char *out, gboolean no_display)
{
	DeditDocument *doc = dedit_document_new();
	char *example = file ? NULL : dedit_application_find_example();
	GError *error = NULL;
	int rc = 0;

	if (!file)
		file = example;
	if (!file) {
		g_printerr(_("trim-editor: no example found; give a file\n"));
		rc = 1;
	} else if (!dedit_document_load(doc, file, &error)
	    || !dedit_headless_render(
	        doc, _TRIM_GOURAUD, 1600, 800, out, &error)) {
		g_printerr("trim-editor: %s\n", error->message);
		g_error_free(error);
		rc = 1;
	} else {
		const DeditTess *t = dedit_document_get_tess(doc);
		if (t && t->error)
			g_printerr("trim-editor: %s\n", t->message);
		if (no_display)
			g_print(_("trim-editor: no display; rendered %s to "
			          "%s\n"),
			    file, out);
		else
			g_print(_("trim-editor: rendered %s to %s\n"), file,
			    out);
	}
	g_object_unref(doc);
	g_free(example);
	return rc;
}

static void
print_usage(void)
{
	g_print(_("Usage: trim-editor [GTK-OPTION...] [--render-png=OUT] "
	          "[FILE...]\n"
	          "Inspect and tune the tessellation of trimmed NURBS "
	          "surfaces.\n"
	          "\n"
	          "Each FILE (.tree, .db or .m) opens in a window of its own; "
	          "without one,\n"
	          "a bundled example opens.\n"
	          "\n"
	          "  --render-png=OUT  render what the window would show to "
	          "the PNG OUT\n"
	          "                    (one FILE), without opening a window; "
	          "with no display\n"
	          "                    this happens anyway, to "
	          "trim-editor-demo.png\n"
	          "  -h, --help        show this help and exit\n"
	          "  -V, --version     show the version and exit\n"
	          "  --help-gtk        show the GTK options\n"));
}

/* The editor's own options, taken out of argv: --render-png=OUT (or
 * --render-png OUT) into *out, --help and --version answered here (so
 * that they work with no display).  Returns -1 to go on, else the exit
 * status. */
static int
take_options(int *argc, char **argv, char **out)
{
	int j = 1;

	*out = NULL;
	for (int i = 1; i < *argc; i++) {
		const char *a = argv[i];

		if (g_str_equal(a, "--help") || g_str_equal(a, "-h")) {
			print_usage();
			return 0;
		} else if (g_str_equal(a, "--version") || g_str_equal(a, "-V")) {
			g_print("trim-editor %s\n", PACKAGE_VERSION);
			return 0;
		} else if (g_str_has_prefix(a, "--render-png=")) {
			g_free(*out);
			*out = g_strdup(a + strlen("--render-png="));
		} else if (g_str_equal(a, "--render-png")) {
			if (i + 1 >= *argc) {
				g_printerr(_("trim-editor: --render-png needs "
				             "a file name (--render-png=OUT)\n"));
				return 2;
			}
			g_free(*out);
			*out = g_strdup(argv[++i]);
		} else
			argv[j++] = argv[i];
	}
	*argc = j;
	argv[j] = NULL;
	if (*out && !**out) {
		g_printerr(_("trim-editor: --render-png needs a file name\n"));
		return 2;
	}
	return -1;
}

/* The one FILE of a headless run (argv[1], or NULL for the example):
 * the exit status 2 when argv holds an option or more than one file. */
static int
headless_input(int argc, char **argv, const char **file)
{
	*file = argc > 1 ? argv[1] : NULL;
	if (argc > 1 && argv[1][0] == '-' && argv[1][1]) {
		g_printerr(_("trim-editor: unknown option '%s' (GTK options "
		             "need a display; see --help)\n"),
		    argv[1]);
		return 2;
	}
	if (argc > 2) {
		g_printerr(_("trim-editor: renders one FILE to a PNG, "
		             "not %d\n"),
		    argc - 1);
		return 2;
	}
	return -1;
}

/* No window: render the one FILE of argv (or the example) to out, or to
 * trim-editor-demo.png for want of a display (out NULL). */
static int
render_instead(int argc, char **argv, const char *out)
{
	const char *file;
	int status = headless_input(argc, argv, &file);

	if (status >= 0)
		return status;
	return run_headless(
	    file, out ? out : "trim-editor-demo.png", out == NULL);
}

int
main(int argc, char **argv)
{
	DeditApplication *app;
	char *out;
	int status;

	setlocale(LC_ALL, "");
	bindtextdomain(GETTEXT_PACKAGE, LOCALEDIR);
	bind_textdomain_codeset(GETTEXT_PACKAGE, "UTF-8");
	textdomain(GETTEXT_PACKAGE);
	dedit_application_setup_uninstalled();
	if ((status = take_options(&argc, argv, &out)) >= 0) {
		g_free(out);
		return status;
	}
	if (out || (!g_getenv("DISPLAY") && !g_getenv("WAYLAND_DISPLAY"))) {
		status = render_instead(argc, argv, out);
		g_free(out);
		return status;
	}
	/* libtrim draws with Xlib: use XWayland rather than Wayland when an
	 * X server is there (unless GDK_BACKEND says otherwise); without one
	 * GDK picks what it can and the 3D pane falls back to painting
	 * through cairo. */
	if (g_getenv("DISPLAY") && !g_getenv("GDK_BACKEND"))
		gdk_set_allowed_backends("x11");
	if (!gtk_init_check(&argc, &argv)) {
		/* A display was named but cannot be opened (no compositor, a
		 * dead X server, a backend that is not there): say so, and
		 * still show something. */
		g_printerr(
		    _("trim-editor: cannot open the display "
		      "(GDK_BACKEND=%s, DISPLAY=%s, WAYLAND_DISPLAY=%s)\n"),
		    g_getenv("GDK_BACKEND") ? g_getenv("GDK_BACKEND") : "",
		    g_getenv("DISPLAY") ? g_getenv("DISPLAY") : "",
		    g_getenv("WAYLAND_DISPLAY") ? g_getenv("WAYLAND_DISPLAY")
		                                : "");
		return render_instead(argc, argv, NULL);
	}
	app = dedit_application_new();
	status = g_application_run(G_APPLICATION(app), argc, argv);
	g_object_unref(app);
	return status;
}
