/* dedit-window.h - the main window of the Trim domain editor.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_WINDOW_H
#define DEDIT_WINDOW_H

#include <gtk/gtk.h>

#include "dedit-application.h"
#include "dedit-document.h"
#include "dedit-domain-view.h"
#include "dedit-export.h"
#include "dedit-surface-view.h"

G_BEGIN_DECLS

#define DEDIT_TYPE_WINDOW (dedit_window_get_type())
G_DECLARE_FINAL_TYPE(
    DeditWindow, dedit_window, DEDIT, WINDOW, GtkApplicationWindow)

DeditWindow *dedit_window_new(DeditApplication *app);
/* Open file; on failure show the error dialog and keep the document. */
gboolean dedit_window_open(DeditWindow *win, GFile *file);
/* Export without asking for a name (the dialogs end up here). */
gboolean dedit_window_export(
    DeditWindow *win, DeditExportKind kind, const char *path, GError **error);

DeditDocument *dedit_window_get_document(DeditWindow *win);
DeditDomainView *dedit_window_get_domain_view(DeditWindow *win);
DeditSurfaceView *dedit_window_get_surface_view(DeditWindow *win);
GtkAdjustment *dedit_window_get_srt_adjustment(DeditWindow *win);
/* The entry where SRT (srt) or CRT is typed in surface units. */
GtkEntry *dedit_window_get_tolerance_entry(DeditWindow *win, gboolean srt);
GtkWidget *dedit_window_get_error_dialog(DeditWindow *win);
const char *dedit_window_get_status_text(DeditWindow *win);
const char *dedit_window_get_message_text(DeditWindow *win);
/* Slider change to both panes redrawn, ms, of the last change; < 0 none. */
double dedit_window_get_latency_ms(DeditWindow *win);

/* ---- Editing (dedit-edit-window.c) ---- */
/* Save the document as .tree at path, atomically, without dialogs; the
 * recovery file goes.  FALSE with *error on failure (file untouched). */
gboolean dedit_window_save(DeditWindow *win, const char *path, GError **error);
/* Open file after asking about unsaved changes (what the Open button,
 * recent files and drag and drop do). */
void dedit_window_open_confirmed(DeditWindow *win, GFile *file);
/* The window title (a leading "• " marks unsaved changes). */
const char *dedit_window_get_title_text(DeditWindow *win);
/* The Save / Discard / Cancel question while it is shown, else NULL. */
GtkWidget *dedit_window_get_confirm_dialog(DeditWindow *win);
/* The "save invalid geometry anyway?" question while shown, else NULL. */
GtkWidget *dedit_window_get_invalid_dialog(DeditWindow *win);
/* The recovery info bar's file, while it is offered, else NULL. */
const char *dedit_window_get_offered_recovery(DeditWindow *win);
/* At start: offer the newest recovery file of an untitled document (a
 * crash or a stop without saving a new one), unless the info bar already
 * offers one; TRUE if offered. */
gboolean dedit_window_offer_untitled_recovery(DeditWindow *win);
/* Write the recovery file now, as the minute timer does. */
gboolean dedit_window_autosave(DeditWindow *win);

G_END_DECLS

#endif /* DEDIT_WINDOW_H */
