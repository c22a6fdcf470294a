/* dedit-window-private.h - the window's fields, shared by dedit-window.c
 * and its editing half dedit-edit-window.c.  Not for other files.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_WINDOW_PRIVATE_H
#define DEDIT_WINDOW_PRIVATE_H

#include "dedit-window.h"

G_BEGIN_DECLS

struct _DeditWindow {
	GtkApplicationWindow parent_instance;

	GtkHeaderBar *header_bar;
	GtkMenuButton *recent_button, *menu_button, *export_button;
	GtkComboBoxText *mode_combo;
	GtkToggleButton *adaptive_radio, *uniform_radio;
	GtkSpinButton *nu_spin, *nv_spin;
	GtkAdjustment *nu_adj, *nv_adj, *srt_adj, *crt_adj, *teta_adj, *fi_adj;
	GtkEntry *srt_entry, *crt_entry;
	GtkScale *srt_scale, *crt_scale;
	GtkColorButton *colour_button;
	GtkCheckButton *viewer_check;
	GtkLabel *hover_label, *stats_label, *message_label;
	GtkLabel *sel_label;
	GtkEntry *sel_u_entry, *sel_v_entry, *sel_w_entry;
	GtkInfoBar *recovery_bar;
	GtkLabel *recovery_label;
	DeditDomainView *domain_view;
	DeditSurfaceView *surface_view;

	GSettings *settings;
	DeditDocument *doc;
	GtkWidget *error_dialog;

	/* latency of the last change: request to both panes drawn */
	guint drawn_domain, drawn_surface;
	double latency_ms;

	/* Editing (dedit-edit-window.c) */
	guint autosave_id;
	char *recovery_path; /* offered in the info bar */
	GtkWidget *confirm_dialog; /* Save / Discard / Cancel */
	GtkWidget *invalid_dialog; /* save invalid geometry anyway? */
	int after_kind; /* what follows the question: AFTER_* */
	GFile *after_confirm; /* AFTER_OPEN: this file */
	gboolean continue_after_save; /* a save answers the question */
	gboolean closing; /* the window may go */
	char *problem_text; /* first problem of the geometry, or NULL */
	/* Why the text typed in a tolerance entry was refused, shown until
	 * the next tolerance is applied; or NULL. */
	char *tolerance_error;
};

/* dedit-window.c: add parameterless actions names[0..n-1] to win; each
 * calls run(win, i) with its index i (one handler for a family of
 * commands instead of one near-copy each). */
typedef void (*DeditWindowCommand)(DeditWindow *win, int index);
void dedit_window_add_commands(
    DeditWindow *win, const char *const *names, int n, DeditWindowCommand run);

/* dedit-edit-window.c */
void dedit_window_edit_init(DeditWindow *win);
void dedit_window_edit_dispose(DeditWindow *win);
/* After a load or a model change: title, selection fields, problems. */
void dedit_window_edit_update(DeditWindow *win);
/* After a file was opened: the above, and offer its recovery file. */
void dedit_window_edit_loaded(DeditWindow *win);
/* A status-bar message that wins over the tessellation's, or NULL. */
const char *dedit_window_edit_message(DeditWindow *win);
void dedit_window_refresh_status(DeditWindow *win);
void dedit_window_set_message(
    DeditWindow *win, const char *text, const char *style);

G_END_DECLS

#endif /* DEDIT_WINDOW_PRIVATE_H */
