/* dedit-file.h - opening and saving documents, and recovery files.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Saving goes through the library's atomic writer (a temporary file in the
 * same directory, fsync, rename), which refuses geometry it would not read
 * back: the GUI checks dedit_model_is_valid() first and warns.
 *
 * RECOVERY.  Every minute or so the GUI calls dedit_recovery_save(); the
 * file goes to $XDG_CACHE_HOME/trim/recovery/<name>.tree (by default
 * ~/.cache/...), written atomically, where <name> is made of the
 * document's file name and a hash of its full path ("untitled" for a
 * document never saved).  It is a .tree file with one comment line
 * naming the document, and it is written by the model itself, so that a
 * document with invalid geometry (a loop crossing another mid-edit) is
 * kept too.  At start the GUI lists the files (dedit_recovery_list()),
 * offers them, and loads (dedit_recovery_load()) or discards
 * (dedit_recovery_discard()) each; after a successful save or a clean
 * close it discards the document's own file.
 */
#ifndef DEDIT_MODEL_FILE_H
#define DEDIT_MODEL_FILE_H

#include <glib.h>

#include "dedit-model.h"

G_BEGIN_DECLS

/* Open a .tree file (tree_differs as dedit_model_new_from_trimmed_nurbs())
 * or a .db file (a new document, the whole square active).  NULL with
 * *error (DEDIT_MODEL_ERROR_IO, the library's "file:line:column: ..."
 * message) on failure. */
DeditModel *dedit_model_load_tree(
    const char *path, gboolean *tree_differs, GError **error);
DeditModel *dedit_model_load_surface(const char *path, GError **error);

/* Save as .tree, atomically; on success the document is marked saved.
 * On failure *error is set and the file at path is untouched. */
gboolean dedit_model_save(DeditModel *model, const char *path, GError **error);

/* ==== Recovery ====================================================== */

/* The recovery directory ($XDG_CACHE_HOME/trim/recovery), new string. */
char *dedit_recovery_dir(void);

/* The recovery file of the document saved at doc_path (NULL: untitled),
 * new string. */
char *dedit_recovery_path_for(const char *doc_path);

/* Write the document's recovery file, atomically (mode 0600). */
gboolean dedit_recovery_save(
    DeditModel *model, const char *doc_path, GError **error);

typedef struct {
	char *path; /* the recovery file */
	char *doc_path; /* the document it belongs to, NULL if untitled */
	gint64 mtime; /* when it was written, seconds since the epoch */
} DeditRecoveryInfo;

/* The recovery files there are, newest first: a new array of
 * DeditRecoveryInfo that frees its elements.  Empty when none. */
GPtrArray *dedit_recovery_list(void);

/* Read a recovery file: a document marked modified; *doc_path (may be
 * NULL) receives the document's path or NULL (g_free()). */
DeditModel *dedit_recovery_load(
    const char *path, char **doc_path, GError **error);

/* Remove a recovery file; a file that is not there is not an error. */
gboolean dedit_recovery_discard(const char *path, GError **error);

G_END_DECLS

#endif /* DEDIT_MODEL_FILE_H */
