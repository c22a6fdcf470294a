/* dedit-application.c - the GtkApplication of the Trim domain editor.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * startup installs the actions, accelerators and the style sheet;
 * activate opens a window on the bundled example; open shows the files
 * given on the command line (or by the desktop), one window each.
 */
#include "config.h"

#include <malloc.h>

#include <glib/gi18n.h>

#include "dedit-application.h"
#include "dedit-dialogs.h"
#include "dedit-resources.h"
#include "dedit-settings.h"
#include "dedit-window.h"

struct _DeditApplication {
	GtkApplication parent_instance;
};

G_DEFINE_TYPE(DeditApplication, dedit_application, GTK_TYPE_APPLICATION)

/* The examples the editor opens first, best first. */
static const char *const example_names[] = {
	"islands.tree",
	"holes.tree",
	"wave.tree",
	"nurbs-trim.tree",
};

/* TRUE when the running binary lives in the build tree. */
static gboolean
running_uninstalled(void)
{
	char *exe = g_file_read_link("/proc/self/exe", NULL);
	gboolean in = exe && g_str_has_prefix(exe, TRIM_BUILDDIR "/");

	g_free(exe);
	return in || g_getenv("TRIM_EDITOR_UNINSTALLED") != NULL;
}

void
dedit_application_setup_uninstalled(void)
{
	if (!running_uninstalled())
		return;
	if (!g_getenv("GSETTINGS_SCHEMA_DIR"))
		g_setenv(
		    "GSETTINGS_SCHEMA_DIR", TRIM_BUILDDIR "/src/editor", TRUE);
	bindtextdomain(GETTEXT_PACKAGE, TRIM_BUILDDIR "/src/editor/locale");
}

char *
dedit_application_find_example(void)
{
	const char *dirs[3];
	int n = 0;

	if (running_uninstalled()) {
		dirs[n++] = TRIM_BUILDDIR "/data";
		dirs[n++] = TRIM_SRCDIR "/data";
	}
	dirs[n++] = PKGDATADIR "/examples";
	for (int d = 0; d < n; d++)
		for (size_t i = 0; i < G_N_ELEMENTS(example_names); i++) {
			char *p
			    = g_build_filename(dirs[d], example_names[i], NULL);
			if (g_file_test(p, G_FILE_TEST_IS_REGULAR))
				return p;
			g_free(p);
		}
	/* Any .tree at all in the first directory that has one. */
	for (int d = 0; d < n; d++) {
		GDir *dir = g_dir_open(dirs[d], 0, NULL);
		const char *name;
		char *found = NULL;
		while (dir && !found && (name = g_dir_read_name(dir)))
			if (g_str_has_suffix(name, ".tree"))
				found = g_build_filename(dirs[d], name, NULL);
		if (dir)
			g_dir_close(dir);
		if (found)
			return found;
	}
	return NULL;
}

/* Quit closes every window as its close button would, so that each one
 * with unsaved changes asks Save / Discard / Cancel first; the
 * application ends when the last window has gone.  (A plain
 * g_application_quit() would drop the changes without a word.) */
static void
dedit_application_cmd_quit(GSimpleAction *a, GVariant *p, gpointer app)
{
	GList *wins = g_list_copy(gtk_application_get_windows(app)), *l;

	for (l = wins; l; l = l->next)
		gtk_window_close(GTK_WINDOW(l->data));
	g_list_free(wins);
}

static void
dedit_application_cmd_about(GSimpleAction *a, GVariant *p, gpointer app)
{
	static const char *authors[] = { "The trim authors", NULL };

	gtk_show_about_dialog(
	    gtk_application_get_active_window(GTK_APPLICATION(app)),
	    "program-name", _("Trim Domain Editor"), "logo-icon-name",
	    DEDIT_APP_ID, "version", PACKAGE_VERSION, "comments",
	    _("Inspect and tune the tessellation of trimmed "
	      "NURBS surfaces"),
	    "authors", authors, "license-type", GTK_LICENSE_CUSTOM, "license",
	    _("See the file COPYING of the trim sources."), NULL);
}

static const GActionEntry app_entries[] = {
	{ "quit", dedit_application_cmd_quit, NULL, NULL, NULL, { 0 } },
	{ "about", dedit_application_cmd_about, NULL, NULL, NULL, { 0 } },
};

static void
set_accels(GtkApplication *app)
{
	static const struct {
		const char *action;
		const char *accels[3]; /* NULL-terminated */
	} accels[] = {
		{ "app.quit", { "<Primary>q", NULL } },
		{ "win.open", { "<Primary>o", NULL } },
		{ "win.export-obj", { "<Primary>e", NULL } },
		{ "win.export-domain-pdf", { "<Primary><Shift>e", NULL } },
		{ "win.reset-views", { "<Primary>0", NULL } },
		{ "win.show-timing", { "<Primary>t", NULL } },
		{ "win.show-help-overlay", { "<Primary>question", NULL } },
		{ "win.undo", { "<Primary>z", NULL } },
		{ "win.redo", { "<Primary><Shift>z", "<Primary>y" } },
		{ "win.save", { "<Primary>s", NULL } },
		{ "win.save-as", { "<Primary><Shift>s", NULL } },
		{ "win.new-from-surface", { "<Primary>n", NULL } },
		{ "win.draw-loop", { "<Primary>d", NULL } },
		{ "win.snap-grid", { "<Primary>g", NULL } },
		{ "win.snap-knots", { "<Primary>k", NULL } },
		{ "win.snap-border", { "<Primary>b", NULL } },
	};

	for (size_t i = 0; i < G_N_ELEMENTS(accels); i++)
		gtk_application_set_accels_for_action(
		    app, accels[i].action, accels[i].accels);
}

static void
dedit_application_startup(GApplication *gapp)
{
	GtkCssProvider *css;

	G_APPLICATION_CLASS(dedit_application_parent_class)->startup(gapp);
	/* On a palette screen GTK 3 draws only in TrueColor windows (the 3D
	 * pane then paints through cairo). */
	dedit_use_drawable_visuals();
	g_action_map_add_action_entries(
	    G_ACTION_MAP(gapp), app_entries, G_N_ELEMENTS(app_entries), gapp);
	set_accels(GTK_APPLICATION(gapp));
	css = gtk_css_provider_new();
	gtk_css_provider_load_from_resource(
	    css, "/io/github/trim/Editor/dedit.css");
	gtk_style_context_add_provider_for_screen(gdk_screen_get_default(),
	    GTK_STYLE_PROVIDER(css), GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);
	g_object_unref(css);
	/* Uninstalled, the icon is in the source tree's icon theme only
	 * (the About dialog's logo was a broken image). */
	if (running_uninstalled())
		gtk_icon_theme_append_search_path(
		    gtk_icon_theme_get_default(), TRIM_SRCDIR "/icons");
	gtk_window_set_default_icon_name(DEDIT_APP_ID);
}

static void
dedit_application_activate(GApplication *gapp)
{
	DeditWindow *win = dedit_window_new(DEDIT_APPLICATION(gapp));
	char *example = dedit_application_find_example();

	gtk_window_present(GTK_WINDOW(win));
	if (example) {
		GFile *f = g_file_new_for_path(example);
		dedit_window_open(win, f);
		g_object_unref(f);
		g_free(example);
	}
	/* Started without a file: an untitled document lost last time is
	 * offered too (a titled one is offered when its file opens). */
	dedit_window_offer_untitled_recovery(win);
}

static void
dedit_application_open(
    GApplication *gapp, GFile **files, int nfiles, const char *hint)
{
	for (int i = 0; i < nfiles; i++) {
		DeditWindow *win = dedit_window_new(DEDIT_APPLICATION(gapp));
		gtk_window_present(GTK_WINDOW(win));
		dedit_window_open(win, files[i]);
	}
}

static void
dedit_application_class_init(DeditApplicationClass *klass)
{
	GApplicationClass *ac = G_APPLICATION_CLASS(klass);

	ac->startup = dedit_application_startup;
	ac->activate = dedit_application_activate;
	ac->open = dedit_application_open;
}

/* Every tessellation allocates and frees the same tens of megabytes.
 * glibc returns blocks above its mmap threshold, and the top of a heap
 * above its trim threshold, to the kernel at once, so the next one
 * page-faults all of it in again: measured, that doubled the worker's
 * time on a 50k-triangle surface.  Keeping freed memory in the heap
 * caps the process at its peak, which an editor reaches anyway. */
void
dedit_keep_freed_memory(void)
{
	mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
	mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
}

static void
dedit_application_init(DeditApplication *app)
{
	dedit_keep_freed_memory();
	/* The resource lives in a static library: register it by hand so
	 * the linker keeps it, before GTK looks for gtk/menus.ui. */
	g_resources_register(dedit_get_resource());
}

DeditApplication *
dedit_application_new(void)
{
	return g_object_new(DEDIT_TYPE_APPLICATION, "application-id",
	    DEDIT_APP_ID, "flags",
	    G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE,
	    "resource-base-path", "/io/github/trim/Editor", NULL);
}
