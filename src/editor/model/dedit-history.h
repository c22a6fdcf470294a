/* dedit-history.h - the undo/redo history of the editor's model.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A step is kept as the document state before it (a snapshot).  States
 * are cheap to keep because loops are immutable once shared (dedit-loop.h):
 * a snapshot is an array of references, and two consecutive states share
 * every loop the step did not touch.  Restoring a snapshot therefore gives
 * back exactly the document that was, ids and all: there is no inverse
 * operation to get wrong.
 *
 * Each state carries a serial number, unique for the life of the
 * document; the model compares it with the serial of the saved state to
 * tell whether there are unsaved changes.
 */
#ifndef DEDIT_MODEL_HISTORY_H
#define DEDIT_MODEL_HISTORY_H

#include <glib.h>

#include "dedit-loop.h"

G_BEGIN_DECLS

typedef struct dedit_snapshot {
	GPtrArray *loops; /* DeditLoop, one reference each */
	gboolean outside_active;
	guint next_id; /* the id the next new loop gets */
	guint64 serial; /* identifies this state */
	char *label; /* the step that followed this state */
} DeditSnapshot;

/* A snapshot holding new references to loops[0..n-1]. */
DeditSnapshot *dedit_snapshot_new(DeditLoop *const *loops, int n,
    gboolean outside_active, guint next_id, guint64 serial, const char *label);
void dedit_snapshot_free(DeditSnapshot *snap);

typedef struct dedit_history DeditHistory;

/* A history keeping at most limit undo steps (the oldest go first). */
DeditHistory *dedit_history_new(guint limit);
void dedit_history_free(DeditHistory *history);

/* Record a step: before is the state before it (taken over).  Clears the
 * redo list. */
void dedit_history_push(DeditHistory *history, DeditSnapshot *before);

/* Undo: current (taken over) goes to the redo list under the label of the
 * step undone; returns the state to restore (the caller owns it), or
 * NULL (current is then freed) when there is nothing to undo. */
DeditSnapshot *dedit_history_undo(
    DeditHistory *history, DeditSnapshot *current);
/* The same towards the future. */
DeditSnapshot *dedit_history_redo(
    DeditHistory *history, DeditSnapshot *current);

guint dedit_history_n_undo(const DeditHistory *history);
guint dedit_history_n_redo(const DeditHistory *history);
/* Labels of the next undo / redo step, or NULL.  Borrowed. */
const char *dedit_history_undo_label(const DeditHistory *history);
const char *dedit_history_redo_label(const DeditHistory *history);

G_END_DECLS

#endif /* DEDIT_MODEL_HISTORY_H */
