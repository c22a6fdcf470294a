/* dedit-edit-window.c - the editing half of the main window: the edit
 * actions (undo, redo, delete, save, new, remove trims, draw, snap), the
 * selection's numeric fields, the title's unsaved-changes mark, the
 * Save / Discard / Cancel question, autosave and recovery.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The question before losing changes is asynchronous (a dialog with a
 * response handler), so what was asked for (close, open a file, a new
 * document) is remembered in after_kind and done from the handler; a
 * "Save" answer that needs a file name or a warning first carries it on
 * through continue_after_save.
 */
#include "config.h"

#include <math.h>

#include <glib/gi18n.h>

#include "dedit-dialogs.h"
#include "dedit-settings.h"
#include "dedit-window-private.h"
#include "model/dedit-file.h"
#include "model/dedit-snap.h"
#include "model/dedit-validate.h"

enum { AFTER_NONE, AFTER_CLOSE, AFTER_OPEN, AFTER_NEW };
enum { RESPONSE_SAVE = 1, RESPONSE_DISCARD = 2 };
enum { RESPONSE_RESTORE = 1, RESPONSE_DROP = 2 };

#define AUTOSAVE_SECONDS 60

static DeditModel *
model_of(DeditWindow *win)
{
	return win->doc ? dedit_document_get_model(win->doc) : NULL;
}

static void
enable(DeditWindow *win, const char *name, gboolean on)
{
	GAction *a = g_action_map_lookup_action(G_ACTION_MAP(win), name);

	if (a && G_IS_SIMPLE_ACTION(a))
		g_simple_action_set_enabled(G_SIMPLE_ACTION(a), on);
}

/* ------------------------------------------------------------------
 * Title, problems, selection fields
 * ---------------------------------------------------------------- */

static void
update_title(DeditWindow *win)
{
	const char *path = dedit_document_get_path(win->doc);
	DeditModel *m = model_of(win);
	char *base = path ? g_path_get_basename(path)
	                  : g_strdup(m ? _("Untitled") : "");
	gboolean mod = m && dedit_model_is_modified(m);
	char *sub = g_strconcat(mod ? "• " : "", base, NULL);
	char *title = g_strdup_printf(_("%s — Trim Domain Editor"), sub);

	char *dir = path ? g_path_get_dirname(path) : NULL;

	/* The title names the file; the subtitle says where it is. */
	gtk_header_bar_set_subtitle(win->header_bar, dir);
	g_free(dir);
	gtk_window_set_title(GTK_WINDOW(win), title);
	g_free(title);
	g_free(sub);
	g_free(base);
}

const char *
dedit_window_get_title_text(DeditWindow *win)
{
	return gtk_window_get_title(GTK_WINDOW(win));
}

static void
update_problems(DeditWindow *win)
{
	GPtrArray *pr = dedit_domain_view_get_problems(win->domain_view);

	g_clear_pointer(&win->problem_text, g_free);
	if (!model_of(win) || !pr || pr->len == 0)
		return;
	const DeditProblem *p = g_ptr_array_index(pr, 0);
	if (pr->len == 1)
		win->problem_text = g_strdup(p->message);
	else
		win->problem_text = g_strdup_printf(
		    ngettext("%s And %u more problem.",
		        "%s And %u more problems.", pr->len - 1),
		    p->message, pr->len - 1);
}

const char *
dedit_window_edit_message(DeditWindow *win)
{
	DeditGeometry *g = dedit_document_get_geometry(win->doc);

	if (win->problem_text)
		return win->problem_text;
	if (g && g->mesh)
		return _("A mesh (.m) cannot be edited: open a .tree or a .db "
		         "file to edit trimming curves.");
	return NULL;
}

/* v in the fewest digits (6 at least) that read back to v itself: an
 * entry shows the exact value, so that Enter on it changes nothing (a
 * rational circle's weight 0.7071067811865476 stays that). */
static const char *
format_exact(char buf[G_ASCII_DTOSTR_BUF_SIZE], double v)
{
	static const char *const fmt[] = { "%.6g", "%.7g", "%.8g", "%.9g",
		"%.10g", "%.11g", "%.12g", "%.13g", "%.14g", "%.15g", "%.16g",
		"%.17g" };

	for (size_t i = 0; i < G_N_ELEMENTS(fmt); i++) {
		g_ascii_formatd(buf, G_ASCII_DTOSTR_BUF_SIZE, fmt[i], v);
		if (g_ascii_strtod(buf, NULL) == v)
			break;
	}
	return buf;
}

static void
set_entry(GtkEntry *e, gboolean on, double v)
{
	char buf[G_ASCII_DTOSTR_BUF_SIZE];

	gtk_widget_set_sensitive(GTK_WIDGET(e), on);
	gtk_entry_set_text(e, on ? format_exact(buf, v) : "");
}

static void
update_selection(DeditWindow *win)
{
	DeditModel *m = model_of(win);
	const DeditLoop *l = NULL;
	guint id;
	int idx;
	char *s;

	dedit_domain_view_get_selection(win->domain_view, &id, &idx);
	if (m && id)
		l = dedit_model_loop_by_id(m, id);
	if (!l)
		s = g_strdup(_("Nothing selected"));
	else if (idx < 0)
		s = g_strdup_printf(l->kind == DEDIT_LOOP_NURBS
		        ? _("NURBS loop %u (degree %d)")
		        : _("Polyline loop %u"),
		    l->id, l->deg);
	else
		s = g_strdup_printf(
		    _("Point %d of %d, loop %u"), idx + 1, l->npts, l->id);
	gtk_label_set_text(win->sel_label, s);
	g_free(s);
	idx = l ? idx : -1;
	set_entry(win->sel_u_entry, idx >= 0, idx >= 0 ? l->pts[idx].x : 0);
	set_entry(win->sel_v_entry, idx >= 0, idx >= 0 ? l->pts[idx].y : 0);
	set_entry(win->sel_w_entry, idx >= 0 && l->w,
	    idx >= 0 && l->w ? l->w[idx] : 0);
	enable(win, "delete", l != NULL);
	enable(win, "insert-point", l != NULL);
}

/* The toggle shows the model's root flag (after undo, redo, a load). */
static void
sync_outside(DeditWindow *win)
{
	DeditModel *m = model_of(win);
	GAction *a
	    = g_action_map_lookup_action(G_ACTION_MAP(win), "outside-active");
	gboolean on = m ? dedit_model_get_outside_active(m) : FALSE;
	GVariant *st;

	if (!a)
		return;
	st = g_action_get_state(a);
	if (g_variant_get_boolean(st) != on)
		g_simple_action_set_state(
		    G_SIMPLE_ACTION(a), g_variant_new_boolean(on));
	g_variant_unref(st);
}

static void
update_actions(DeditWindow *win)
{
	DeditModel *m = model_of(win);
	GAction *draw
	    = g_action_map_lookup_action(G_ACTION_MAP(win), "draw-loop");
	gboolean drawing = dedit_domain_view_get_drawing(win->domain_view);

	enable(win, "undo", m && dedit_model_can_undo(m));
	enable(win, "redo", m && dedit_model_can_redo(m));
	enable(win, "save", m != NULL);
	enable(win, "save-as", m != NULL);
	enable(win, "new-from-surface", m != NULL);
	enable(win, "clear-trims", m && dedit_model_n_loops(m) > 0);
	enable(win, "draw-loop", m != NULL);
	enable(win, "outside-active", m != NULL);
	sync_outside(win);
	if (draw) {
		GVariant *st = g_action_get_state(draw);
		if (g_variant_get_boolean(st) != drawing)
			g_simple_action_set_state(G_SIMPLE_ACTION(draw),
			    g_variant_new_boolean(drawing));
		g_variant_unref(st);
	}
}

void
dedit_window_edit_update(DeditWindow *win)
{
	update_title(win);
	update_problems(win);
	update_selection(win);
	update_actions(win);
	/* The status bar: problems first, then the tessellation's. */
	dedit_window_refresh_status(win);
}

static void
geometry_changed_cb(DeditDocument *doc, DeditWindow *win)
{
	dedit_window_edit_update(win);
}

static void
selection_changed_cb(DeditDomainView *view, DeditWindow *win)
{
	update_selection(win);
	update_actions(win);
}

static void
edit_message_cb(DeditDomainView *view, const char *text, DeditWindow *win)
{
	dedit_window_set_message(win, text, "dedit-note");
}

/* A coordinate or weight typed into the sidebar. */
static void
sel_entry_activate_cb(GtkEntry *entry, DeditWindow *win)
{
	DeditModel *m = model_of(win);
	const DeditLoop *l;
	GError *e = NULL;
	char *end = NULL;
	double v = g_ascii_strtod(gtk_entry_get_text(entry), &end);
	guint id;
	int idx;

	dedit_domain_view_get_selection(win->domain_view, &id, &idx);
	l = m && id ? dedit_model_loop_by_id(m, id) : NULL;
	if (!l || idx < 0 || !end || *end || !isfinite(v)) {
		gtk_widget_error_bell(GTK_WIDGET(entry));
		update_selection(win);
		return;
	}
	if (v == (entry == win->sel_w_entry ? (l->w ? l->w[idx] : 1.0)
	              : entry == win->sel_u_entry ? l->pts[idx].x
	                                          : l->pts[idx].y))
		return; /* Enter on the value as it is: no edit, no undo step */
	if (entry == win->sel_w_entry) {
		dedit_model_set_weight(m, id, idx, v, &e);
	} else {
		point_r2 p = l->pts[idx];
		if (entry == win->sel_u_entry)
			p.x = v;
		else
			p.y = v;
		dedit_model_move_point(m, id, idx, p, &e);
	}
	if (e) {
		dedit_window_set_message(win, e->message, "dedit-error");
		g_error_free(e);
	}
	update_selection(win);
}

/* ------------------------------------------------------------------
 * Saving
 * ---------------------------------------------------------------- */

static void after_question(DeditWindow *win);

static void
discard_recovery(const char *doc_path)
{
	char *r = dedit_recovery_path_for(doc_path);

	dedit_recovery_discard(r, NULL);
	g_free(r);
}

gboolean
dedit_window_save(DeditWindow *win, const char *path, GError **error)
{
	char *old = g_strdup(dedit_document_get_path(win->doc));

	if (!dedit_document_save(win->doc, path, error)) {
		g_free(old);
		return FALSE;
	}
	/* The file now holds everything: the old recovery files go. */
	discard_recovery(old);
	discard_recovery(path);
	g_free(old);
	if (g_path_is_absolute(path)) {
		char *uri = g_filename_to_uri(path, NULL, NULL);
		if (uri)
			gtk_recent_manager_add_item(
			    gtk_recent_manager_get_default(), uri);
		g_free(uri);
	}
	dedit_window_edit_update(win);
	return TRUE;
}

static void
save_now(DeditWindow *win, const char *path_in)
{
	/* path_in may be the document's own path, which the save replaces
	 * (and frees): the message below needs a copy. */
	char *path = g_strdup(path_in), *s;
	GError *e = NULL;

	if (!dedit_window_save(win, path, &e)) {
		s = g_strdup_printf(_("Could not save: %s"), e->message);
		dedit_window_set_message(win, s, "dedit-error");
		g_free(s);
		g_error_free(e);
		g_free(path);
		win->continue_after_save = FALSE;
		return;
	}
	s = g_strdup_printf(_("Saved %s"), path);
	dedit_window_set_message(win, s, "dedit-note");
	g_free(s);
	g_free(path);
	if (win->continue_after_save) {
		win->continue_after_save = FALSE;
		after_question(win);
	}
}

static void
invalid_response_cb(GtkDialog *d, int response, DeditWindow *win)
{
	char *path = g_strdup(g_object_get_data(G_OBJECT(d), "dedit-path"));

	if (win->invalid_dialog == GTK_WIDGET(d))
		win->invalid_dialog = NULL;
	gtk_widget_destroy(GTK_WIDGET(d));
	if (response == GTK_RESPONSE_ACCEPT)
		save_now(win, path);
	else
		win->continue_after_save = FALSE;
	g_free(path);
}

/* Geometry the file format cannot hold is not offered a save at all:
 * the dialog says why (blocker, taken) and has one button. */
static void
refuse_save(DeditWindow *win, const char *path, char *blocker)
{
	char *why = g_strdup_printf(
	    _("%s\n\nA .tree file keeps every point inside the unit square, "
	      "at least 3 distinct points a loop, and every NURBS loop "
	      "closed. Mend the curve, or undo, and save again."),
	    blocker);

	win->invalid_dialog = dedit_message_dialog_show(GTK_WINDOW(win),
	    GTK_MESSAGE_ERROR, _("These trimming curves cannot be saved"),
	    why, GTK_RESPONSE_CLOSE, G_CALLBACK(invalid_response_cb), win,
	    _("_Close"), GTK_RESPONSE_CLOSE, NULL);
	g_object_set_data_full(G_OBJECT(win->invalid_dialog), "dedit-path",
	    g_strdup(path), g_free);
	g_free(why);
	g_free(blocker);
}

/* Invalid geometry is saved only when the user says so, and only when
 * the file can hold it. */
static void
save_checked(DeditWindow *win, const char *path)
{
	char *why, *blocker;
	DeditSaveVerdict v = dedit_model_save_verdict(model_of(win), &blocker);

	if (v == DEDIT_SAVE_OK) {
		save_now(win, path);
		return;
	}
	if (win->invalid_dialog)
		gtk_widget_destroy(win->invalid_dialog);
	win->invalid_dialog = NULL;
	if (v == DEDIT_SAVE_REFUSED) {
		refuse_save(win, path, blocker);
		return;
	}
	why = g_strdup_printf(
	    _("%s\n\nOther programs, and the library's tessellation, "
	      "refuse loops that cross or touch. Save anyway?"),
	    win->problem_text ? win->problem_text : "");
	win->invalid_dialog = dedit_message_dialog_show(GTK_WINDOW(win),
	    GTK_MESSAGE_WARNING, _("The trimming curves have problems"), why,
	    GTK_RESPONSE_CANCEL, G_CALLBACK(invalid_response_cb), win,
	    _("_Cancel"), GTK_RESPONSE_CANCEL, _("Save _Anyway"),
	    GTK_RESPONSE_ACCEPT, NULL);
	g_object_set_data_full(G_OBJECT(win->invalid_dialog), "dedit-path",
	    g_strdup(path), g_free);
	g_free(why);
}

GtkWidget *
dedit_window_get_invalid_dialog(DeditWindow *win)
{
	return win->invalid_dialog;
}

static void
save_as_response_cb(GtkNativeDialog *dialog, int response, DeditWindow *win)
{
	if (response == GTK_RESPONSE_ACCEPT) {
		char *path
		    = gtk_file_chooser_get_filename(GTK_FILE_CHOOSER(dialog));
		if (!g_str_has_suffix(path, ".tree")) {
			char *p = g_strconcat(path, ".tree", NULL);
			g_free(path);
			path = p;
		}
		save_checked(win, path);
		g_free(path);
	} else {
		win->continue_after_save = FALSE;
	}
	g_object_unref(dialog);
}

static void
save_as_ask(DeditWindow *win)
{
	GtkFileFilter *f = gtk_file_filter_new();

	gtk_file_filter_set_name(f, _("Trimmed NURBS (.tree)"));
	gtk_file_filter_add_pattern(f, "*.tree");
	dedit_save_chooser_show(GTK_WINDOW(win), _("Save the Trimmed Surface"),
	    dedit_document_get_path(win->doc), _("untitled"), ".tree", f,
	    G_CALLBACK(save_as_response_cb), win);
}

/* Save: a .tree keeps its name; a .db or an untitled one asks. */
static void
save_flow(DeditWindow *win)
{
	const char *path = dedit_document_get_path(win->doc);

	if (path && g_str_has_suffix(path, ".tree"))
		save_checked(win, path);
	else
		save_as_ask(win);
}

/* ------------------------------------------------------------------
 * Unsaved changes: the question, and what follows it
 * ---------------------------------------------------------------- */

static void
new_from_surface(DeditWindow *win)
{
	DeditModel *m = model_of(win);
	GError *e = NULL;
	DeditModel *n;

	if (!m)
		return;
	n = dedit_model_new_from_surface(dedit_model_get_surface(m), &e);
	if (!n) {
		dedit_window_set_message(win, e->message, "dedit-error");
		g_error_free(e);
		return;
	}
	dedit_domain_view_select(win->domain_view, 0, -1);
	dedit_document_set_model(win->doc, n, NULL);
}

static void
after_question(DeditWindow *win)
{
	int kind = win->after_kind;
	GFile *f = win->after_confirm;

	win->after_kind = AFTER_NONE;
	win->after_confirm = NULL;
	if (kind == AFTER_CLOSE) {
		win->closing = TRUE;
		gtk_window_close(GTK_WINDOW(win));
	} else if (kind == AFTER_OPEN && f) {
		dedit_window_open(win, f);
	} else if (kind == AFTER_NEW) {
		new_from_surface(win);
	}
	g_clear_object(&f);
}

static void
confirm_response_cb(GtkDialog *d, int response, DeditWindow *win)
{
	gtk_widget_destroy(GTK_WIDGET(d));
	win->confirm_dialog = NULL;
	if (response == RESPONSE_SAVE) {
		win->continue_after_save = TRUE;
		save_flow(win);
	} else if (response == RESPONSE_DISCARD) {
		discard_recovery(dedit_document_get_path(win->doc));
		after_question(win);
	} else {
		win->after_kind = AFTER_NONE;
		g_clear_object(&win->after_confirm);
	}
}

/* Ask before kind (AFTER_*) loses unsaved changes; TRUE if it may go on
 * at once. */
static gboolean
confirm(DeditWindow *win, int kind, GFile *file)
{
	DeditModel *m = model_of(win);
	const char *path = dedit_document_get_path(win->doc);
	char *base, *primary;

	if (!m || !dedit_model_is_modified(m) || win->confirm_dialog)
		return !win->confirm_dialog;
	win->after_kind = kind;
	g_set_object(&win->after_confirm, file);
	base = path ? g_path_get_basename(path) : g_strdup(_("Untitled"));
	primary = g_strdup_printf(_("Save the changes to “%s”?"), base);
	win->confirm_dialog
	    = dedit_message_dialog_show(GTK_WINDOW(win), GTK_MESSAGE_QUESTION,
	        primary, _("If you don't save, your changes will be lost."),
	        RESPONSE_SAVE, G_CALLBACK(confirm_response_cb), win,
	        _("_Discard"), RESPONSE_DISCARD, _("_Cancel"),
	        GTK_RESPONSE_CANCEL, _("_Save"), RESPONSE_SAVE, NULL);
	g_free(primary);
	g_free(base);
	return FALSE;
}

GtkWidget *
dedit_window_get_confirm_dialog(DeditWindow *win)
{
	return win->confirm_dialog;
}

void
dedit_window_open_confirmed(DeditWindow *win, GFile *file)
{
	if (confirm(win, AFTER_OPEN, file))
		dedit_window_open(win, file);
}

static gboolean
delete_event_cb(GtkWidget *w, GdkEvent *ev, DeditWindow *win)
{
	if (win->closing)
		return FALSE;
	if (!confirm(win, AFTER_CLOSE, NULL))
		return TRUE;
	/* A clean close: nothing to recover. */
	if (model_of(win))
		discard_recovery(dedit_document_get_path(win->doc));
	return FALSE;
}

/* ------------------------------------------------------------------
 * Autosave and recovery
 * ---------------------------------------------------------------- */

gboolean
dedit_window_autosave(DeditWindow *win)
{
	DeditModel *m = model_of(win);
	GError *e = NULL;

	if (!m || !dedit_model_is_modified(m))
		return FALSE;
	if (!dedit_recovery_save(m, dedit_document_get_path(win->doc), &e)) {
		dedit_window_set_message(win, e->message, "dedit-error");
		g_error_free(e);
		return FALSE;
	}
	return TRUE;
}

static gboolean
autosave_cb(gpointer data)
{
	dedit_window_autosave(data);
	return G_SOURCE_CONTINUE;
}

static void
recovery_response_cb(GtkInfoBar *bar, int response, DeditWindow *win)
{
	char *rec = win->recovery_path;
	GError *e = NULL;

	win->recovery_path = NULL;
	gtk_widget_hide(GTK_WIDGET(bar));
	if (!rec)
		return;
	if (response == RESPONSE_RESTORE) {
		char *doc_path = NULL;
		DeditModel *m = dedit_recovery_load(rec, &doc_path, &e);
		if (m) {
			dedit_domain_view_select(win->domain_view, 0, -1);
			dedit_document_set_model(win->doc, m, doc_path);
			dedit_window_set_message(win,
			    _("Recovered the unsaved changes."), "dedit-note");
		} else {
			dedit_window_set_message(
			    win, e->message, "dedit-error");
			g_error_free(e);
		}
		g_free(doc_path);
	} else if (response == RESPONSE_DROP) {
		dedit_recovery_discard(rec, NULL);
	}
	g_free(rec);
}

const char *
dedit_window_get_offered_recovery(DeditWindow *win)
{
	return win->recovery_path;
}

static gboolean
same_file(const char *a, const char *b)
{
	GFile *fa, *fb;
	gboolean eq;

	if (!a || !b)
		return FALSE;
	fa = g_file_new_for_path(a);
	fb = g_file_new_for_path(b);
	eq = g_file_equal(fa, fb);
	g_object_unref(fa);
	g_object_unref(fb);
	return eq;
}

/* Show the info bar offering recovery file r (of the document at path,
 * NULL for an untitled one). */
static void
show_recovery(DeditWindow *win, const DeditRecoveryInfo *r, const char *path)
{
	GDateTime *t = g_date_time_new_from_unix_local(r->mtime);
	char *when = g_date_time_format(t, "%x %X");
	char *base = path ? g_path_get_basename(path) : NULL;
	char *s;

	if (base)
		s = g_strdup_printf(
		    _("Unsaved changes to “%s” from %s were "
		      "kept when the editor last stopped (%s)."),
		    base, when, r->path);
	else
		s = g_strdup_printf(_("An untitled document from %s was kept "
		                      "when the editor last stopped (%s)."),
		    when, r->path);

	gtk_label_set_text(win->recovery_label, s);
	g_free(win->recovery_path);
	win->recovery_path = g_strdup(r->path);
	gtk_widget_show(GTK_WIDGET(win->recovery_bar));
	g_free(s);
	g_free(base);
	g_free(when);
	g_date_time_unref(t);
}

/* Offer the newest recovery file of the document at path (NULL: of an
 * untitled document); TRUE if there was one. */
static gboolean
offer_recovery_of(DeditWindow *win, const char *path)
{
	GPtrArray *list = dedit_recovery_list();
	gboolean found = FALSE;

	for (guint i = 0; i < list->len && model_of(win) && !found; i++) {
		const DeditRecoveryInfo *r = g_ptr_array_index(list, i);
		if (path ? same_file(r->doc_path, path) : r->doc_path == NULL) {
			show_recovery(win, r, path);
			found = TRUE;
		}
	}
	g_ptr_array_unref(list);
	return found;
}

/* Offer the recovery file of the document just opened, if there is one. */
static void
offer_recovery(DeditWindow *win)
{
	const char *path = dedit_document_get_path(win->doc);

	g_clear_pointer(&win->recovery_path, g_free);
	gtk_widget_hide(GTK_WIDGET(win->recovery_bar));
	if (path)
		offer_recovery_of(win, path);
}

gboolean
dedit_window_offer_untitled_recovery(DeditWindow *win)
{
	/* The document's own recovery file, offered by the open, wins. */
	if (win->recovery_path)
		return FALSE;
	return offer_recovery_of(win, NULL);
}

void
dedit_window_edit_loaded(DeditWindow *win)
{
	dedit_domain_view_select(win->domain_view, 0, -1);
	dedit_domain_view_set_drawing(win->domain_view, FALSE);
	offer_recovery(win);
	dedit_window_edit_update(win);
}

/* ------------------------------------------------------------------
 * Actions
 * ---------------------------------------------------------------- */

/* The plain edit commands, run by edit_command() by their index. */
enum {
	CMD_UNDO,
	CMD_REDO,
	CMD_DELETE,
	CMD_INSERT_POINT,
	CMD_SAVE,
	CMD_SAVE_AS,
	CMD_NEW_FROM_SURFACE,
	CMD_CLEAR_TRIMS,
	N_CMDS
};
static const char *const edit_commands[N_CMDS] = { "undo", "redo", "delete",
	"insert-point", "save", "save-as", "new-from-surface", "clear-trims" };

static void
edit_command(DeditWindow *win, int index)
{
	DeditModel *m = model_of(win);

	/* A save asked for here answers no Save / Discard question. */
	if (index == CMD_SAVE || index == CMD_SAVE_AS)
		win->continue_after_save = FALSE;
	if (index == CMD_DELETE)
		dedit_domain_view_delete_selection(win->domain_view);
	else if (index == CMD_INSERT_POINT)
		dedit_domain_view_insert_point(win->domain_view);
	else if (index == CMD_NEW_FROM_SURFACE) {
		if (confirm(win, AFTER_NEW, NULL))
			new_from_surface(win);
	} else if (!m)
		return; /* the rest need a model (not a mesh) */
	else if (index == CMD_UNDO)
		dedit_model_undo(m);
	else if (index == CMD_REDO)
		dedit_model_redo(m);
	else if (index == CMD_SAVE)
		save_flow(win);
	else if (index == CMD_SAVE_AS)
		save_as_ask(win);
	else if (index == CMD_CLEAR_TRIMS)
		dedit_model_clear_trims(m);
}

static void
cmd_draw_loop(GSimpleAction *a, GVariant *state, gpointer data)
{
	DeditWindow *win = data;

	dedit_domain_view_set_drawing(
	    win->domain_view, g_variant_get_boolean(state));
	g_simple_action_set_state(a,
	    g_variant_new_boolean(
	        dedit_domain_view_get_drawing(win->domain_view)));
	gtk_widget_grab_focus(GTK_WIDGET(win->domain_view));
}

/* The root flag of the tree: an undoable edit of the model, whose
 * geometry-changed brings the state back through sync_outside(). */
static void
cmd_outside_active(GSimpleAction *a, GVariant *state, gpointer data)
{
	DeditWindow *win = data;

	if (model_of(win))
		dedit_model_set_outside_active(
		    model_of(win), g_variant_get_boolean(state));
	sync_outside(win);
}

static const GActionEntry edit_entries[] = {
	{ "draw-loop", NULL, NULL, "false", cmd_draw_loop, { 0 } },
	{ "outside-active", NULL, NULL, "false", cmd_outside_active, { 0 } },
};

static void
apply_snap(DeditWindow *win)
{
	guint f = 0;

	if (g_settings_get_boolean(win->settings, DEDIT_KEY_SNAP_GRID))
		f |= DEDIT_SNAP_GRID;
	if (g_settings_get_boolean(win->settings, DEDIT_KEY_SNAP_KNOTS))
		f |= DEDIT_SNAP_KNOTS;
	if (g_settings_get_boolean(win->settings, DEDIT_KEY_SNAP_BORDER))
		f |= DEDIT_SNAP_BORDER;
	dedit_domain_view_set_snap(win->domain_view, f);
}

static void
snap_changed_cb(GSettings *s, const char *key, DeditWindow *win)
{
	apply_snap(win);
}

static void
add_snap_actions(DeditWindow *win)
{
	static const char *const keys[] = { DEDIT_KEY_SNAP_GRID,
		DEDIT_KEY_SNAP_KNOTS, DEDIT_KEY_SNAP_BORDER };

	for (size_t i = 0; i < G_N_ELEMENTS(keys); i++) {
		GAction *a = g_settings_create_action(win->settings, keys[i]);
		char *sig = g_strconcat("changed::", keys[i], NULL);
		g_action_map_add_action(G_ACTION_MAP(win), a);
		g_object_unref(a);
		g_signal_connect(
		    win->settings, sig, G_CALLBACK(snap_changed_cb), win);
		g_free(sig);
	}
	apply_snap(win);
}

void
dedit_window_edit_init(DeditWindow *win)
{
	dedit_window_add_commands(win, edit_commands, N_CMDS, edit_command);
	g_action_map_add_action_entries(
	    G_ACTION_MAP(win), edit_entries, G_N_ELEMENTS(edit_entries), win);
	add_snap_actions(win);
	gtk_info_bar_add_buttons(win->recovery_bar, _("_Restore"),
	    RESPONSE_RESTORE, _("_Discard"), RESPONSE_DROP, NULL);
	g_signal_connect(win->recovery_bar, "response",
	    G_CALLBACK(recovery_response_cb), win);
	g_signal_connect(
	    win->doc, "geometry-changed", G_CALLBACK(geometry_changed_cb), win);
	g_signal_connect(win->domain_view, "selection-changed",
	    G_CALLBACK(selection_changed_cb), win);
	g_signal_connect(
	    win->domain_view, "edit-message", G_CALLBACK(edit_message_cb), win);
	for (GtkEntry **e = (GtkEntry *[]) { win->sel_u_entry, win->sel_v_entry,
	         win->sel_w_entry, NULL };
	     *e; e++)
		g_signal_connect(
		    *e, "activate", G_CALLBACK(sel_entry_activate_cb), win);
	g_signal_connect(win, "delete-event", G_CALLBACK(delete_event_cb), win);
	win->autosave_id
	    = g_timeout_add_seconds(AUTOSAVE_SECONDS, autosave_cb, win);
	update_selection(win);
	update_actions(win);
}

void
dedit_window_edit_dispose(DeditWindow *win)
{
	/* The panes go after the document: they must not call back. */
	if (win->domain_view)
		g_signal_handlers_disconnect_by_data(win->domain_view, win);
	if (win->autosave_id) {
		g_source_remove(win->autosave_id);
		win->autosave_id = 0;
	}
	if (win->confirm_dialog) {
		gtk_widget_destroy(win->confirm_dialog);
		win->confirm_dialog = NULL;
	}
	if (win->invalid_dialog) {
		gtk_widget_destroy(win->invalid_dialog);
		win->invalid_dialog = NULL;
	}
	g_clear_object(&win->after_confirm);
	g_clear_pointer(&win->recovery_path, g_free);
	g_clear_pointer(&win->problem_text, g_free);
}
