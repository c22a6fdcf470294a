/* dedit-application.h - the GtkApplication of the Trim domain editor.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_APPLICATION_H
#define DEDIT_APPLICATION_H

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define DEDIT_TYPE_APPLICATION (dedit_application_get_type())
G_DECLARE_FINAL_TYPE(
    DeditApplication, dedit_application, DEDIT, APPLICATION, GtkApplication)

DeditApplication *dedit_application_new(void);
GSettings *dedit_application_get_settings(DeditApplication *app);
/* The bundled example opened when no file is given: from the source tree
 * when run uninstalled, else from $(pkgdatadir)/examples.  g_free(). */
char *dedit_application_find_example(void);
/* Point GSettings at the build tree's schemas when run uninstalled. */
void dedit_application_setup_uninstalled(void);
/* Keep freed memory in the heap (made by every application at start;
 * a benchmark of the parts calls it too, to measure what the editor
 * runs). */
void dedit_keep_freed_memory(void);

G_END_DECLS

#endif /* DEDIT_APPLICATION_H */
