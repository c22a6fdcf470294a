/* dedit-dialogs.h - the message dialogs and save choosers of the main
 * window, made in one place, and the visual every toplevel must use.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_DIALOGS_H
#define DEDIT_DIALOGS_H

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* Give toplevel (not yet realized) a visual GTK 3 can draw with: on a
 * screen whose default visual is a palette (8-bit PseudoColor) GTK 3
 * draws nothing, so take the deepest TrueColor visual the screen has.
 * FALSE if there is none (the window will stay blank). */
gboolean dedit_use_drawable_visual(GtkWidget *toplevel);

/* Do that for every GtkWindow the process realizes from now on (the
 * main window, dialogs, file choosers, menus and tooltips of combo
 * boxes): once, at application start-up. */
void dedit_use_drawable_visuals(void);

/* A message dialog on parent, shown at once: the primary text, the
 * secondary text (may be NULL), then buttons as label / response id
 * pairs ending with NULL; default_response is focused.  response_cb
 * (a GtkDialog::response handler) gets data.  The dialog destroys
 * itself with its parent; the caller destroys it when answered. */
GtkWidget *dedit_message_dialog_show(GtkWindow *parent, GtkMessageType type,
    const char *primary, const char *secondary, int default_response,
    GCallback response_cb, gpointer data, const char *first_label,
    ...) G_GNUC_NULL_TERMINATED;

/* Start the chooser fc in the folder of the document doc_path (nothing
 * for NULL, an untitled document): a user who opens or exports next to
 * the file at hand should not have to walk there from the working
 * directory. */
void dedit_chooser_start_in(GtkFileChooser *fc, const char *doc_path);

/* A "save" file chooser on parent proposing the name of doc_path (or
 * fallback when NULL) with its extension replaced by suffix, asking
 * before overwriting, with filter (taken; may be NULL); shown at once.
 * response_cb is a GtkNativeDialog::response handler; it unrefs the
 * chooser. */
GtkFileChooserNative *dedit_save_chooser_show(GtkWindow *parent,
    const char *title, const char *doc_path, const char *fallback,
    const char *suffix, GtkFileFilter *filter, GCallback response_cb,
    gpointer data);

G_END_DECLS

#endif /* DEDIT_DIALOGS_H */
