/* dedit-dialogs.c - message dialogs, save choosers and the toplevels'
 * visual for the main window (dedit-window.c, dedit-edit-window.c).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every question the window asks (an open error, unsaved changes, a save
 * of invalid geometry) is the same modal message dialog with its own
 * buttons and response handler, and both save choosers (Save As and the
 * exports) propose the document's name with another suffix: made here
 * so they look and behave alike.
 */
#include "config.h"

#include <stdarg.h>
#include <string.h>

#include <glib/gi18n.h>

#include "dedit-dialogs.h"

/* The deepest TrueColor visual of the screen, or NULL. */
static GdkVisual *
best_truecolor(GdkScreen *screen)
{
	GList *all = gdk_screen_list_visuals(screen);
	GdkVisual *best = NULL;

	for (GList *l = all; l; l = l->next) {
		GdkVisual *v = l->data;
		if (gdk_visual_get_visual_type(v) != GDK_VISUAL_TRUE_COLOR)
			continue;
		if (!best
		    || gdk_visual_get_depth(v) > gdk_visual_get_depth(best))
			best = v;
	}
	g_list_free(all);
	return best;
}

gboolean
dedit_use_drawable_visual(GtkWidget *toplevel)
{
	static gboolean warned;
	GdkScreen *screen = gtk_widget_get_screen(toplevel);
	GdkVisual *sys = gdk_screen_get_system_visual(screen), *tc;

	if (gdk_visual_get_visual_type(sys) == GDK_VISUAL_TRUE_COLOR
	    || gdk_visual_get_visual_type(gtk_widget_get_visual(toplevel))
	        == GDK_VISUAL_TRUE_COLOR)
		return TRUE;
	tc = best_truecolor(screen);
	if (!tc) {
		if (!warned)
			g_warning("no TrueColor visual: GTK 3 cannot draw on "
			          "this screen (try trim-editor "
			          "--render-png=FILE)");
		warned = TRUE;
		return FALSE;
	}
	gtk_widget_set_visual(toplevel, tc);
	return TRUE;
}

/* GtkWindow's own realize, which the patched one calls. */
static void (*window_realize)(GtkWidget *widget);

static void
drawable_window_realize(GtkWidget *widget)
{
	dedit_use_drawable_visual(widget);
	window_realize(widget);
}

/* Give every class of type and below that GTK has already made (and so
 * copied GtkWindow's realize into) the patched realize; classes made
 * later copy it from their parent. */
static void
patch_realize(GType type)
{
	GtkWidgetClass *wc = g_type_class_peek(type);
	GType *kids;
	guint n;

	if (wc && wc->realize == window_realize)
		wc->realize = drawable_window_realize;
	kids = g_type_children(type, &n);
	for (guint i = 0; i < n; i++)
		patch_realize(kids[i]);
	g_free(kids);
}

/* GTK 3 has no hook to choose the visual of the windows it makes itself
 * (a combo box's menu, a tooltip, the file chooser behind
 * GtkFileChooserNative), and it chooses the screen's system visual: on a
 * palette screen, black windows.  So the realize of GtkWindow, which
 * every toplevel runs (subclasses chain up to it), picks a TrueColor
 * visual first.  On a TrueColor screen it does nothing. */
void
dedit_use_drawable_visuals(void)
{
	GtkWidgetClass *wc = g_type_class_ref(GTK_TYPE_WINDOW);

	if (!window_realize) {
		window_realize = wc->realize;
		patch_realize(GTK_TYPE_WINDOW);
	}
	g_type_class_unref(wc);
}

GtkWidget *
dedit_message_dialog_show(GtkWindow *parent, GtkMessageType type,
    const char *primary, const char *secondary, int default_response,
    GCallback response_cb, gpointer data, const char *first_label, ...)
{
	GtkWidget *d = gtk_message_dialog_new(parent,
	    GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT, type,
	    GTK_BUTTONS_NONE, "%s", primary);
	va_list ap;

	if (secondary)
		gtk_message_dialog_format_secondary_text(
		    GTK_MESSAGE_DIALOG(d), "%s", secondary);
	va_start(ap, first_label);
	for (const char *label = first_label; label;
	     label = va_arg(ap, const char *))
		gtk_dialog_add_button(GTK_DIALOG(d), label, va_arg(ap, int));
	va_end(ap);
	gtk_dialog_set_default_response(GTK_DIALOG(d), default_response);
	g_signal_connect(d, "response", response_cb, data);
	gtk_widget_show(d);
	return d;
}

void
dedit_chooser_start_in(GtkFileChooser *fc, const char *doc_path)
{
	char *dir, *abs, *cwd;

	if (!doc_path)
		return;
	dir = g_path_get_dirname(doc_path);
	/* the chooser wants an absolute folder (GLib 2.56 has no
	 * g_canonicalize_filename) */
	cwd = g_get_current_dir();
	abs = g_path_is_absolute(dir) ? g_strdup(dir)
	                              : g_build_filename(cwd, dir, NULL);
	gtk_file_chooser_set_current_folder(fc, abs);
	g_free(cwd);
	g_free(abs);
	g_free(dir);
}

GtkFileChooserNative *
dedit_save_chooser_show(GtkWindow *parent, const char *title,
    const char *doc_path, const char *fallback, const char *suffix,
    GtkFileFilter *filter, GCallback response_cb, gpointer data)
{
	char *base = g_path_get_basename(doc_path ? doc_path : fallback);
	char *dot = strrchr(base, '.'), *name;
	GtkFileChooserNative *fc = gtk_file_chooser_native_new(title, parent,
	    GTK_FILE_CHOOSER_ACTION_SAVE, _("_Save"), _("_Cancel"));

	if (dot && dot != base)
		*dot = '\0';
	name = g_strconcat(base, suffix, NULL);
	if (filter)
		gtk_file_chooser_add_filter(GTK_FILE_CHOOSER(fc), filter);
	dedit_chooser_start_in(GTK_FILE_CHOOSER(fc), doc_path);
	gtk_file_chooser_set_current_name(GTK_FILE_CHOOSER(fc), name);
	gtk_file_chooser_set_do_overwrite_confirmation(
	    GTK_FILE_CHOOSER(fc), TRUE);
	g_signal_connect(fc, "response", response_cb, data);
	gtk_native_dialog_show(GTK_NATIVE_DIALOG(fc));
	g_free(name);
	g_free(base);
	return fc;
}
