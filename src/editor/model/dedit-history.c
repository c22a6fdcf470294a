/* dedit-history.c - undo/redo as two stacks of document snapshots.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include "dedit-history.h"

struct dedit_history {
	GPtrArray *undo; /* DeditSnapshot, oldest first */
	GPtrArray *redo; /* DeditSnapshot, the next redo last */
	guint limit;
};

DeditSnapshot *
dedit_snapshot_new(DeditLoop *const *loops, int n, gboolean outside_active,
    guint next_id, guint64 serial, const char *label)
{
	DeditSnapshot *snap = g_new0(DeditSnapshot, 1);

	snap->loops = g_ptr_array_new_full(
	    (guint)MAX(n, 1), (GDestroyNotify)dedit_loop_unref);
	for (int i = 0; i < n; i++)
		g_ptr_array_add(snap->loops, dedit_loop_ref(loops[i]));
	snap->outside_active = outside_active;
	snap->next_id = next_id;
	snap->serial = serial;
	snap->label = g_strdup(label ? label : "");
	return snap;
}

void
dedit_snapshot_free(DeditSnapshot *snap)
{
	if (!snap)
		return;
	g_ptr_array_unref(snap->loops);
	g_free(snap->label);
	g_free(snap);
}

DeditHistory *
dedit_history_new(guint limit)
{
	DeditHistory *h = g_new0(DeditHistory, 1);

	h->undo = g_ptr_array_new_with_free_func(
	    (GDestroyNotify)dedit_snapshot_free);
	h->redo = g_ptr_array_new_with_free_func(
	    (GDestroyNotify)dedit_snapshot_free);
	h->limit = MAX(limit, 1);
	return h;
}

void
dedit_history_free(DeditHistory *history)
{
	if (!history)
		return;
	g_ptr_array_unref(history->undo);
	g_ptr_array_unref(history->redo);
	g_free(history);
}

void
dedit_history_push(DeditHistory *history, DeditSnapshot *before)
{
	g_ptr_array_set_size(history->redo, 0);
	g_ptr_array_add(history->undo, before);
	if (history->undo->len > history->limit)
		g_ptr_array_remove_index(history->undo, 0);
}

/* Move the top of from to the caller and current onto to, relabelled. */
static DeditSnapshot *
shift(GPtrArray *from, GPtrArray *to, DeditSnapshot *current)
{
	if (from->len == 0) {
		dedit_snapshot_free(current);
		return NULL;
	}
	DeditSnapshot *top = g_ptr_array_index(from, from->len - 1);
	/* Take it out without freeing it (the free function accepts NULL). */
	g_ptr_array_index(from, from->len - 1) = NULL;
	g_ptr_array_remove_index(from, from->len - 1);
	g_free(current->label);
	current->label = g_strdup(top->label);
	g_ptr_array_add(to, current);
	return top;
}

DeditSnapshot *
dedit_history_undo(DeditHistory *history, DeditSnapshot *current)
{
	return shift(history->undo, history->redo, current);
}

DeditSnapshot *
dedit_history_redo(DeditHistory *history, DeditSnapshot *current)
{
	return shift(history->redo, history->undo, current);
}

guint
dedit_history_n_undo(const DeditHistory *history)
{
	return history->undo->len;
}

guint
dedit_history_n_redo(const DeditHistory *history)
{
	return history->redo->len;
}

const char *
dedit_history_undo_label(const DeditHistory *history)
{
	if (history->undo->len == 0)
		return NULL;
	DeditSnapshot *s
	    = g_ptr_array_index(history->undo, history->undo->len - 1);
	return s->label;
}

const char *
dedit_history_redo_label(const DeditHistory *history)
{
	if (history->redo->len == 0)
		return NULL;
	DeditSnapshot *s
	    = g_ptr_array_index(history->redo, history->redo->len - 1);
	return s->label;
}
