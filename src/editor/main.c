/* main.c - trim-editor, the Trim domain editor.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <locale.h>

#include <glib/gi18n.h>
#include <gtk/gtk.h>

#include "dedit-application.h"

int
main(int argc, char **argv)
{
	DeditApplication *app;
	int status;

	setlocale(LC_ALL, "");
	bindtextdomain(GETTEXT_PACKAGE, LOCALEDIR);
	bind_textdomain_codeset(GETTEXT_PACKAGE, "UTF-8");
	textdomain(GETTEXT_PACKAGE);
	/* libtrim draws with Xlib: use XWayland rather than Wayland when an
	 * X server is there; without one GDK picks what it can and the 3D
	 * pane falls back to painting through cairo. */
	if (g_getenv("DISPLAY"))
		gdk_set_allowed_backends("x11");
	dedit_application_setup_uninstalled();
	app = dedit_application_new();
	status = g_application_run(G_APPLICATION(app), argc, argv);
	g_object_unref(app);
	return status;
}
