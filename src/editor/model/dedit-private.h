/* dedit-private.h - helpers shared by the files of the editor's model
 * (not for the GUI).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_MODEL_PRIVATE_H
#define DEDIT_MODEL_PRIVATE_H

#include <glib.h>

/* A g_malloc()ed copy of n bytes of p (at least 1 byte is allocated).
 * GLib's g_memdup2() would do, but it needs GLib 2.68 and configure
 * asks for 2.56. */
gpointer dedit_memdup(gconstpointer p, gsize n);

#endif /* DEDIT_MODEL_PRIVATE_H */
