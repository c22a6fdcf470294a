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

static int
run_headless(const char *file, const char *out)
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
		g_print(_("trim-editor: no display; rendered %s to %s\n"), file,
		    out);
	}
	g_object_unref(doc);
	g_free(example);
	return rc;
}

/* Take --render-png=OUT out of argv; NULL if absent. */
static char *
take_render_option(int *argc, char **argv)
{
	char *out = NULL;
	int j = 1;

	for (int i = 1; i < *argc; i++) {
		if (g_str_has_prefix(argv[i], "--render-png="))
			out = g_strdup(argv[i] + strlen("--render-png="));
		else
			argv[j++] = argv[i];
	}
	*argc = j;
	argv[j] = NULL;
	return out;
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
	out = take_render_option(&argc, argv);
	if (out || (!g_getenv("DISPLAY") && !g_getenv("WAYLAND_DISPLAY"))) {
		status = run_headless(argc > 1 ? argv[1] : NULL,
		    out ? out : "trim-editor-demo.png");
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
		return run_headless(
		    argc > 1 ? argv[1] : NULL, "trim-editor-demo.png");
	}
	app = dedit_application_new();
	status = g_application_run(G_APPLICATION(app), argc, argv);
	g_object_unref(app);
	return status;
}
