/* dedit-window.c - the editor's main window: controls, panes, status.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * GSettings is the single source of truth for the preferences: widgets
 * are bound to keys, and one "changed" handler pushes every key to the
 * document and the views.  So a key press in the 3D pane, the mode combo
 * and the stored preference can never disagree.
 */
#include "config.h"

#include <math.h>

#include <glib/gi18n.h>

#include "dedit-dialogs.h"
#include "dedit-settings.h"
#include "dedit-window-private.h"

G_DEFINE_TYPE(DeditWindow, dedit_window, GTK_TYPE_APPLICATION_WINDOW)

/* ------------------------------------------------------------------
 * Parameters: settings -> document
 * ---------------------------------------------------------------- */

static double
diag_of(DeditWindow *win)
{
	DeditGeometry *g = dedit_document_get_geometry(win->doc);

	return g ? g->diag : 1.0;
}

static void update_status(DeditWindow *win);

/* The SRT (srt) or the CRT the sliders ask for, in surface units. */
static double
tolerance_in_use(DeditWindow *win, gboolean srt)
{
	return diag_of(win)
	    * pow(10, g_settings_get_double(win->settings,
	                  srt ? DEDIT_KEY_SRT_LOG : DEDIT_KEY_CRT_LOG));
}

/* A tolerance as its entry shows it. */
static const char *
format_tolerance(char buf[G_ASCII_DTOSTR_BUF_SIZE], double v)
{
	return g_ascii_formatd(buf, G_ASCII_DTOSTR_BUF_SIZE, "%.4g", v);
}

static void
show_tolerances(DeditWindow *win, const DeditParams *p)
{
	char buf[G_ASCII_DTOSTR_BUF_SIZE];

	gtk_entry_set_text(win->srt_entry, format_tolerance(buf, p->srt));
	gtk_entry_set_text(win->crt_entry, format_tolerance(buf, p->crt));
}

/* The tessellation controls work on surfaces only: a mesh (.m) comes
 * tessellated, so they are greyed out; nu and nv need a uniform grid. */
static void
update_controls(DeditWindow *win)
{
	const DeditGeometry *g = dedit_document_get_geometry(win->doc);
	gboolean surface = !g || !g->mesh;
	gboolean uniform = g_settings_get_enum(win->settings,
	                       DEDIT_KEY_SUBDIVISION) == _TRIM_UNIFORM;
	GtkWidget *tess[] = { GTK_WIDGET(win->adaptive_radio),
		GTK_WIDGET(win->uniform_radio), GTK_WIDGET(win->srt_scale),
		GTK_WIDGET(win->srt_entry), GTK_WIDGET(win->crt_scale),
		GTK_WIDGET(win->crt_entry) };

	for (size_t i = 0; i < G_N_ELEMENTS(tess); i++)
		gtk_widget_set_sensitive(tess[i], surface);
	gtk_widget_set_sensitive(GTK_WIDGET(win->nu_spin), surface && uniform);
	gtk_widget_set_sensitive(GTK_WIDGET(win->nv_spin), surface && uniform);
}

static void
apply_params(DeditWindow *win)
{
	DeditParams p;
	gboolean uniform;

	uniform = g_settings_get_enum(win->settings, DEDIT_KEY_SUBDIVISION)
	    == _TRIM_UNIFORM;
	p.sub = uniform ? _TRIM_UNIFORM : _TRIM_ADAPTIVE;
	p.nu = g_settings_get_int(win->settings, DEDIT_KEY_NU);
	p.nv = g_settings_get_int(win->settings, DEDIT_KEY_NV);
	p.srt = tolerance_in_use(win, TRUE);
	p.crt = tolerance_in_use(win, FALSE);
	g_clear_pointer(&win->tolerance_error, g_free);
	update_controls(win);
	show_tolerances(win, &p);
	if (dedit_document_get_geometry(win->doc))
		dedit_document_set_params(win->doc, &p);
}

static void
apply_colour(DeditWindow *win)
{
	char *s = g_settings_get_string(win->settings, DEDIT_KEY_COLOUR);
	GdkRGBA c;

	if (gdk_rgba_parse(&c, s))
		dedit_surface_view_set_colour(
		    win->surface_view, c.red, c.green, c.blue);
	g_free(s);
}

static void
settings_changed_cb(GSettings *settings, const char *key, DeditWindow *win)
{
	if (g_str_equal(key, DEDIT_KEY_MODE))
		dedit_surface_view_set_mode(
		    win->surface_view, g_settings_get_enum(settings, key));
	else if (g_str_equal(key, DEDIT_KEY_LIGHT_TETA)
	    || g_str_equal(key, DEDIT_KEY_LIGHT_FI))
		dedit_surface_view_set_light(win->surface_view,
		    g_settings_get_double(settings, DEDIT_KEY_LIGHT_TETA),
		    g_settings_get_double(settings, DEDIT_KEY_LIGHT_FI));
	else if (g_str_equal(key, DEDIT_KEY_LIGHT_VIEWER))
		dedit_surface_view_set_light_viewer(
		    win->surface_view, g_settings_get_boolean(settings, key));
	else if (g_str_equal(key, DEDIT_KEY_COLOUR))
		apply_colour(win);
	else if (g_str_equal(key, DEDIT_KEY_SHOW_TIMING))
		gtk_widget_queue_draw(GTK_WIDGET(win->stats_label));
	else
		apply_params(win);
}

static void
mode_notify_cb(GObject *view, GParamSpec *pspec, DeditWindow *win)
{
	g_settings_set_enum(win->settings, DEDIT_KEY_MODE,
	    dedit_surface_view_get_mode(win->surface_view));
}

/* A tolerance typed in surface units becomes a slider position; text
 * that is no positive number is refused with a word in the status bar. */
static void
tolerance_activate_cb(GtkEntry *entry, DeditWindow *win)
{
	gboolean srt = entry == win->srt_entry;
	GtkAdjustment *adj = srt ? win->srt_adj : win->crt_adj;
	const char *name = srt ? "SRT" : "CRT";
	const char *text = gtk_entry_get_text(entry);
	char *end = NULL, *msg;
	double v = g_ascii_strtod(text, &end);

	if (!end || *end || end == text || !(v > 0) || !isfinite(v)) {
		gtk_widget_error_bell(GTK_WIDGET(entry));
		msg = g_strdup_printf(_("%s must be a positive number in the "
		                        "units of the surface, not “%s”."),
		    name, text);
		apply_params(win); /* the entry shows the value in use */
		g_free(win->tolerance_error);
		win->tolerance_error = msg;
		update_status(win);
		return;
	}
	/* Out of the slider's range, the nearest end: the entry then
	 * shows what is used. */
	gtk_adjustment_set_value(adj,
	    CLAMP(log10(v / diag_of(win)), gtk_adjustment_get_lower(adj),
	        gtk_adjustment_get_upper(adj)));
	apply_params(win);
}

/* Leaving an entry with a new value in it applies it, as Enter does
 * (what it shows is what is used); leaving it unchanged changes
 * nothing (applying would round the slider to the 4 digits shown). */
static gboolean
tolerance_focus_out_cb(GtkWidget *entry, GdkEvent *ev, DeditWindow *win)
{
	char shown[G_ASCII_DTOSTR_BUF_SIZE];

	format_tolerance(shown,
	    tolerance_in_use(win, entry == GTK_WIDGET(win->srt_entry)));
	if (strcmp(gtk_entry_get_text(GTK_ENTRY(entry)), shown) != 0)
		tolerance_activate_cb(GTK_ENTRY(entry), win);
	return GDK_EVENT_PROPAGATE;
}

/* ------------------------------------------------------------------
 * Status bar
 * ---------------------------------------------------------------- */

/* Plain-words advice for a failed tessellation, or NULL: then the
 * library's own message says it best (a grid error without offending
 * edges is about the trims themselves: loops that cross, or a loop
 * filed in the wrong place in the tree). */
static const char *
advice_for(const DeditTess *t)
{
	switch (t->error) {
	case _TRIM_ERR_SRT:
		return _("SRT is too small: the adaptive grid would need too "
		         "many iso-lines. Raise SRT or switch to the uniform "
		         "grid.");
	case _TRIM_ERR_CRT:
		return _("CRT is too small: the trimming curves would need "
		         "too many points. Raise CRT.");
	case _TRIM_ERR_GRID:
		if (t->nbad == 0)
			return NULL;
		return _("The grid is not valid: a grid edge (in magenta) "
		         "crosses the trimming curves more than once. Use more "
		         "iso-lines: lower SRT, or raise nu and nv.");
	default:
		return NULL;
	}
}

static void
set_message(DeditWindow *win, const char *text, const char *style)
{
	GtkStyleContext *sc
	    = gtk_widget_get_style_context(GTK_WIDGET(win->message_label));

	gtk_style_context_remove_class(sc, "dedit-error");
	gtk_style_context_remove_class(sc, "dedit-note");
	if (style)
		gtk_style_context_add_class(sc, style);
	gtk_label_set_text(win->message_label, text ? text : "");
}

void
dedit_window_set_message(DeditWindow *win, const char *text, const char *style)
{
	set_message(win, text, style);
}

static void
update_message(DeditWindow *win, const DeditTess *t)
{
	const char *reason
	    = dedit_surface_view_get_fallback_reason(win->surface_view);
	const char *edit = dedit_window_edit_message(win);

	if (win->tolerance_error) {
		set_message(win, win->tolerance_error, "dedit-error");
	} else if (edit && win->problem_text) {
		set_message(win, edit, "dedit-error");
	} else if (t && t->error) {
		const char *advice = advice_for(t);
		char *s = advice ? g_strdup(advice)
		                 : g_strdup_printf(_("Tessellation failed: %s"),
		                     t->message ? t->message : "");
		set_message(win, s, "dedit-error");
		g_free(s);
	} else if (reason) {
		char *s = g_strdup_printf(
		    _("3D view painted through cairo (%s)."), reason);
		set_message(win, s, "dedit-note");
		g_free(s);
	} else {
		set_message(win, edit, edit ? "dedit-note" : NULL);
	}
}

/* Whether the uniform grid of t has more lines than the nu x nv it was
 * asked for: it goes through every knot, and lines are inserted between
 * the crossings of grid edges that meet the trims twice. */
static gboolean
more_lines_than_asked(const DeditTess *t)
{
	return t->params.sub == _TRIM_UNIFORM
	    && (t->iso_u > t->params.nu || t->iso_v > t->params.nv);
}

static void
update_status(DeditWindow *win)
{
	const DeditTess *t = dedit_document_get_tess(win->doc);
	GString *s = g_string_new(NULL);

	if (t && t->tsurf && t->geom && t->geom->mesh) {
		/* a mesh comes tessellated: no grid, no tolerances */
		g_string_append_printf(s,
		    _("Points: %d   Triangles: %d   Mesh: nothing to "
		      "tessellate   Render: %.1f ms"),
		    t->tsurf->npt, t->ntriangles,
		    dedit_surface_view_get_render_ms(win->surface_view));
	} else if (t && t->tsurf) {
		g_string_append_printf(s,
		    _("Points: %d   Triangles: %d   "
		      "Iso-lines: u %d, v %d   "),
		    t->tsurf->npt, t->ntriangles, t->iso_u, t->iso_v);
		g_string_append_printf(s,
		    _("Tessellation: %.1f ms   Render: %.1f ms"), t->tess_ms,
		    dedit_surface_view_get_render_ms(win->surface_view));
		if (t->bound >= 0)
			g_string_append_printf(
			    s, _("   Bound: %.3g"), t->bound);
		/* a uniform grid of 3 x 3 that shows 52 lines needs a word */
		if (more_lines_than_asked(t))
			g_string_append(s, _("   More iso-lines than asked: "
			                     "every knot is one, and crossings "
			                     "add some"));
		/* the library sampled finer than asked: say so, or the CRT
		 * slider would seem not to act */
		if (t->sample_crt > 0 && t->sample_crt < t->params.crt)
			g_string_append_printf(s,
			    _("   Trims sampled at CRT %.3g"), t->sample_crt);
		if (g_settings_get_boolean(win->settings, DEDIT_KEY_SHOW_TIMING)
		    && win->latency_ms >= 0) {
			g_string_append_printf(s,
			    _("   Change to both panes: %.1f ms"),
			    win->latency_ms);
			/* where it went: worker (tessellation, mapping and the
			 * domain masks, delivery), then each pane's draw */
			g_string_append_printf(s,
			    _(" (worker %.1f, domain %.1f, 3D %.1f)"),
			    (double)(t->delivered_at - t->requested_at)
			        / 1000.0,
			    dedit_domain_view_get_draw_ms(win->domain_view),
			    dedit_surface_view_get_render_ms(
			        win->surface_view));
		}
	}
	gtk_label_set_text(win->stats_label, s->str);
	g_string_free(s, TRUE);
	update_message(win, t);
}

void
dedit_window_refresh_status(DeditWindow *win)
{
	update_status(win);
}

static void
doc_changed_cb(DeditDocument *doc, DeditWindow *win)
{
	update_controls(win);
	update_status(win);
}

/* The 3D pane left the X path (or came back to it): say so. */
static void
fallback_notify_cb(GObject *view, GParamSpec *pspec, DeditWindow *win)
{
	update_status(win);
}

/* Both panes have drawn generation gen: that ends one change. */
static void
pane_drawn(DeditWindow *win)
{
	const DeditTess *t = dedit_document_get_tess(win->doc);

	if (!t || win->drawn_domain != t->generation
	    || win->drawn_surface != t->generation)
		return;
	if (t->requested_at) {
		win->latency_ms
		    = (double)(g_get_monotonic_time() - t->requested_at)
		    / 1000.0;
		update_status(win);
	}
}

static void
domain_drawn_cb(DeditDomainView *v, guint gen, DeditWindow *win)
{
	gboolean first = gen != win->drawn_domain;

	win->drawn_domain = gen;
	if (first)
		pane_drawn(win);
}

static void
surface_drawn_cb(DeditSurfaceView *v, guint gen, DeditWindow *win)
{
	gboolean first = gen != win->drawn_surface;

	win->drawn_surface = gen;
	if (first)
		pane_drawn(win);
}

static void
hover_cb(
    DeditDomainView *v, gboolean inside, double u, double w, DeditWindow *win)
{
	DeditGeometry *g = dedit_document_get_geometry(win->doc);
	int depth;

	dedit_surface_view_set_mark(win->surface_view, inside, u, w);
	if (!inside || !g || !g->tnurbs) {
		gtk_label_set_text(win->hover_label, " ");
		return;
	}
	gboolean active = dedit_region_classify(g->tnurbs, u, w, &depth);
	char *s = g_strdup_printf(_("u = %.4f, v = %.4f\n%s"), u, w,
	    dedit_region_name(g->tnurbs, active, depth));
	gtk_label_set_text(win->hover_label, s);
	g_free(s);
}

/* ------------------------------------------------------------------
 * Files
 * ---------------------------------------------------------------- */

static void
error_response_cb(GtkDialog *dialog, int response, DeditWindow *win)
{
	if (win->error_dialog == GTK_WIDGET(dialog))
		win->error_dialog = NULL;
	gtk_widget_destroy(GTK_WIDGET(dialog));
}

static void
show_open_error(DeditWindow *win, const char *path, const GError *error)
{
	const char *file;
	int line, column;
	char *pos, *primary, *secondary, *base = g_path_get_basename(path);

	dedit_document_last_error_position(win->doc, &file, &line, &column);
	if (line > 0)
		pos = g_strdup_printf(
		    _("File: %s\nLine: %d, column: %d"), file, line, column);
	else
		pos = g_strdup_printf(_("File: %s"), file);
	if (win->error_dialog)
		gtk_widget_destroy(win->error_dialog);
	primary = g_strdup_printf(_("Could not open “%s”"), base);
	/* At start-up there is no document to stay open. */
	if (dedit_document_get_geometry(win->doc))
		secondary = g_strdup_printf(
		    _("%s\n\n%s\n\nThe current document stays open."), pos,
		    error->message);
	else
		secondary = g_strdup_printf("%s\n\n%s", pos, error->message);
	win->error_dialog = dedit_message_dialog_show(GTK_WINDOW(win),
	    GTK_MESSAGE_ERROR, primary, secondary, GTK_RESPONSE_CLOSE,
	    G_CALLBACK(error_response_cb), win, _("_Close"), GTK_RESPONSE_CLOSE,
	    NULL);
	g_free(secondary);
	g_free(primary);
	g_free(base);
	g_free(pos);
}

gboolean
dedit_window_open(DeditWindow *win, GFile *file)
{
	char *path = g_file_get_path(file);
	GError *error = NULL;

	if (!path) {
		path = g_file_get_uri(file);
		g_set_error(&error, DEDIT_ERROR, _TRIM_ERR_FREAD,
		    _("Only local files can be opened."));
	} else if (dedit_document_load(win->doc, path, &error)) {
		char *uri = g_file_get_uri(file);
		gtk_recent_manager_add_item(
		    gtk_recent_manager_get_default(), uri);
		g_free(uri);
		apply_params(win);
		dedit_window_edit_loaded(win);
		dedit_domain_view_reset_zoom(win->domain_view);
		g_free(path);
		return TRUE;
	}
	show_open_error(win, path, error);
	g_error_free(error);
	g_free(path);
	return FALSE;
}

static void
open_response_cb(GtkNativeDialog *dialog, int response, DeditWindow *win)
{
	if (response == GTK_RESPONSE_ACCEPT) {
		GFile *f = gtk_file_chooser_get_file(GTK_FILE_CHOOSER(dialog));
		dedit_window_open_confirmed(win, f);
		g_object_unref(f);
	}
	g_object_unref(dialog);
}

static void
add_filter(GtkFileChooser *fc, const char *name, const char *const *pats)
{
	GtkFileFilter *f = gtk_file_filter_new();

	gtk_file_filter_set_name(f, name);
	for (; *pats; pats++)
		gtk_file_filter_add_pattern(f, *pats);
	gtk_file_chooser_add_filter(fc, f);
}

static void
dedit_window_cmd_open(GSimpleAction *a, GVariant *p, gpointer data)
{
	DeditWindow *win = data;
	static const char *const all[] = { "*.tree", "*.db", "*.m", NULL };
	static const char *const tree[] = { "*.tree", NULL };
	static const char *const db[] = { "*.db", NULL };
	static const char *const mesh[] = { "*.m", NULL };
	GtkFileChooserNative *fc
	    = gtk_file_chooser_native_new(_("Open a Surface"), GTK_WINDOW(win),
	        GTK_FILE_CHOOSER_ACTION_OPEN, _("_Open"), _("_Cancel"));

	add_filter(GTK_FILE_CHOOSER(fc), _("All surfaces"), all);
	add_filter(GTK_FILE_CHOOSER(fc), _("Trimmed NURBS (.tree)"), tree);
	add_filter(GTK_FILE_CHOOSER(fc), _("NURBS surfaces (.db)"), db);
	add_filter(GTK_FILE_CHOOSER(fc), _("Meshes (.m)"), mesh);
	dedit_chooser_start_in(
	    GTK_FILE_CHOOSER(fc), dedit_document_get_path(win->doc));
	g_signal_connect(fc, "response", G_CALLBACK(open_response_cb), win);
	gtk_native_dialog_show(GTK_NATIVE_DIALOG(fc));
}

static void
recent_activated_cb(GtkRecentChooser *chooser, DeditWindow *win)
{
	char *uri = gtk_recent_chooser_get_current_uri(chooser);
	GFile *f;

	if (!uri)
		return;
	f = g_file_new_for_uri(uri);
	dedit_window_open_confirmed(win, f);
	g_object_unref(f);
	g_free(uri);
}

static void
setup_recent(DeditWindow *win)
{
	GtkWidget *menu = gtk_recent_chooser_menu_new();
	GtkRecentFilter *f = gtk_recent_filter_new();

	gtk_recent_filter_add_pattern(f, "*.tree");
	gtk_recent_filter_add_pattern(f, "*.db");
	gtk_recent_filter_add_pattern(f, "*.m");
	gtk_recent_chooser_add_filter(GTK_RECENT_CHOOSER(menu), f);
	gtk_recent_chooser_set_show_not_found(GTK_RECENT_CHOOSER(menu), FALSE);
	gtk_recent_chooser_set_limit(GTK_RECENT_CHOOSER(menu), 12);
	g_signal_connect(
	    menu, "item-activated", G_CALLBACK(recent_activated_cb), win);
	gtk_menu_button_set_popup(win->recent_button, menu);
}

static void
drag_data_received_cb(GtkWidget *w, GdkDragContext *ctx, int x, int y,
    GtkSelectionData *data, guint info, guint time, DeditWindow *win)
{
	char **uris = gtk_selection_data_get_uris(data);
	gboolean ok = FALSE;

	if (uris && uris[0]) {
		GFile *f = g_file_new_for_uri(uris[0]);
		dedit_window_open_confirmed(win, f);
		ok = TRUE;
		g_object_unref(f);
	}
	g_strfreev(uris);
	gtk_drag_finish(ctx, ok, FALSE, time);
}

/* ------------------------------------------------------------------
 * Exports
 * ---------------------------------------------------------------- */

gboolean
dedit_window_export(
    DeditWindow *win, DeditExportKind kind, const char *path, GError **error)
{
	dedit_document_wait(win->doc);
	switch (kind) {
	case DEDIT_EXPORT_OBJ:
		return dedit_export_obj(win->doc, path, error);
	case DEDIT_EXPORT_VIEW_PNG:
		return dedit_export_view_png(win->surface_view, path, error);
	default:
		return dedit_export_domain(win->domain_view, kind, path, error);
	}
}

static void
export_response_cb(GtkNativeDialog *dialog, int response, DeditWindow *win)
{
	DeditExportKind kind = GPOINTER_TO_INT(
	    g_object_get_data(G_OBJECT(dialog), "dedit-kind"));
	GError *error = NULL;

	if (response == GTK_RESPONSE_ACCEPT) {
		char *path
		    = gtk_file_chooser_get_filename(GTK_FILE_CHOOSER(dialog));
		if (!dedit_window_export(win, kind, path, &error)) {
			set_message(win, error->message, "dedit-error");
			g_error_free(error);
		} else {
			char *s = g_strdup_printf(_("Saved %s"), path);
			set_message(win, s, "dedit-note");
			g_free(s);
		}
		g_free(path);
	}
	g_object_unref(dialog);
}

static void
export_ask(DeditWindow *win, DeditExportKind kind)
{
	char *suffix = g_strconcat(kind == DEDIT_EXPORT_VIEW_PNG ? "-3d" : "",
	    dedit_export_suffix(kind), NULL);
	GtkFileChooserNative *fc = dedit_save_chooser_show(GTK_WINDOW(win),
	    _("Export"), dedit_document_get_path(win->doc), "surface", suffix,
	    NULL, G_CALLBACK(export_response_cb), win);

	g_object_set_data(G_OBJECT(fc), "dedit-kind", GINT_TO_POINTER(kind));
	g_free(suffix);
}

/* The export actions, in the order of export_kinds. */
static const char *const export_actions[] = { "export-obj", "export-domain-png",
	"export-domain-svg", "export-domain-pdf", "export-view-png" };
static const DeditExportKind export_kinds[]
    = { DEDIT_EXPORT_OBJ, DEDIT_EXPORT_DOMAIN_PNG, DEDIT_EXPORT_DOMAIN_SVG,
	      DEDIT_EXPORT_DOMAIN_PDF, DEDIT_EXPORT_VIEW_PNG };

static void
export_command(DeditWindow *win, int index)
{
	export_ask(win, export_kinds[index]);
}

struct command {
	DeditWindow *win;
	DeditWindowCommand run;
	int index;
};

static void
command_activate_cb(GSimpleAction *a, GVariant *p, struct command *c)
{
	c->run(c->win, c->index);
}

void
dedit_window_add_commands(
    DeditWindow *win, const char *const *names, int n, DeditWindowCommand run)
{
	for (int i = 0; i < n; i++) {
		GSimpleAction *a = g_simple_action_new(names[i], NULL);
		struct command *c = g_new(struct command, 1);
		c->win = win;
		c->run = run;
		c->index = i;
		g_signal_connect_data(a, "activate",
		    G_CALLBACK(command_activate_cb), c,
		    (GClosureNotify)(void (*)(void))g_free, 0);
		g_action_map_add_action(G_ACTION_MAP(win), G_ACTION(a));
		g_object_unref(a);
	}
}

static void
dedit_window_cmd_reset_views(GSimpleAction *a, GVariant *p, gpointer data)
{
	DeditWindow *win = data;

	dedit_domain_view_reset_zoom(win->domain_view);
	dedit_surface_view_reset_view(win->surface_view);
}

static const GActionEntry win_entries[] = {
	{ "open", dedit_window_cmd_open, NULL, NULL, NULL, { 0 } },
	{ "reset-views", dedit_window_cmd_reset_views, NULL, NULL, NULL,
	    { 0 } },
};

/* ------------------------------------------------------------------
 * Settings bindings
 * ---------------------------------------------------------------- */

static gboolean
uniform_get(GValue *value, GVariant *variant, gpointer data)
{
	g_value_set_boolean(
	    value, g_str_equal(g_variant_get_string(variant, NULL), "uniform"));
	return TRUE;
}

static GVariant *
uniform_set(const GValue *value, const GVariantType *type, gpointer data)
{
	return g_variant_new_string(
	    g_value_get_boolean(value) ? "uniform" : "adaptive");
}

static gboolean
colour_get(GValue *value, GVariant *variant, gpointer data)
{
	GdkRGBA c;

	if (!gdk_rgba_parse(&c, g_variant_get_string(variant, NULL)))
		return FALSE;
	g_value_set_boxed(value, &c);
	return TRUE;
}

static GVariant *
colour_set(const GValue *value, const GVariantType *type, gpointer data)
{
	const GdkRGBA *c = g_value_get_boxed(value);
	char buf[16];

	g_snprintf(buf, sizeof(buf), "#%02x%02x%02x", (int)lround(c->red * 255),
	    (int)lround(c->green * 255), (int)lround(c->blue * 255));
	return g_variant_new_string(buf);
}

static void
bind_settings(DeditWindow *win)
{
	GSettings *s = win->settings;

	g_settings_bind(s, DEDIT_KEY_MODE, win->mode_combo, "active-id",
	    G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(s, DEDIT_KEY_LIGHT_TETA, win->teta_adj, "value",
	    G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(s, DEDIT_KEY_LIGHT_FI, win->fi_adj, "value",
	    G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(s, DEDIT_KEY_LIGHT_VIEWER, win->viewer_check, "active",
	    G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(
	    s, DEDIT_KEY_NU, win->nu_adj, "value", G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(
	    s, DEDIT_KEY_NV, win->nv_adj, "value", G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(s, DEDIT_KEY_SRT_LOG, win->srt_adj, "value",
	    G_SETTINGS_BIND_DEFAULT);
	g_settings_bind(s, DEDIT_KEY_CRT_LOG, win->crt_adj, "value",
	    G_SETTINGS_BIND_DEFAULT);
	g_settings_bind_with_mapping(s, DEDIT_KEY_SUBDIVISION,
	    win->uniform_radio, "active", G_SETTINGS_BIND_DEFAULT, uniform_get,
	    uniform_set, NULL, NULL);
	g_settings_bind_with_mapping(s, DEDIT_KEY_COLOUR, win->colour_button,
	    "rgba", G_SETTINGS_BIND_DEFAULT, colour_get, colour_set, NULL,
	    NULL);
	/* The radio group: setting "uniform" FALSE must select adaptive. */
	gtk_toggle_button_set_active(win->adaptive_radio,
	    !gtk_toggle_button_get_active(win->uniform_radio));
}

static void
apply_all_settings(DeditWindow *win)
{
	GSettings *s = win->settings;

	dedit_surface_view_set_mode(
	    win->surface_view, g_settings_get_enum(s, DEDIT_KEY_MODE));
	dedit_surface_view_set_light(win->surface_view,
	    g_settings_get_double(s, DEDIT_KEY_LIGHT_TETA),
	    g_settings_get_double(s, DEDIT_KEY_LIGHT_FI));
	dedit_surface_view_set_light_viewer(win->surface_view,
	    g_settings_get_boolean(s, DEDIT_KEY_LIGHT_VIEWER));
	apply_colour(win);
}

/* ------------------------------------------------------------------
 * Accessors for the application and the tests
 * ---------------------------------------------------------------- */

DeditDocument *
dedit_window_get_document(DeditWindow *win)
{
	return win->doc;
}

DeditDomainView *
dedit_window_get_domain_view(DeditWindow *win)
{
	return win->domain_view;
}

DeditSurfaceView *
dedit_window_get_surface_view(DeditWindow *win)
{
	return win->surface_view;
}

GtkAdjustment *
dedit_window_get_srt_adjustment(DeditWindow *win)
{
	return win->srt_adj;
}

GtkEntry *
dedit_window_get_tolerance_entry(DeditWindow *win, gboolean srt)
{
	return srt ? win->srt_entry : win->crt_entry;
}

GtkWidget *
dedit_window_get_error_dialog(DeditWindow *win)
{
	return win->error_dialog;
}

const char *
dedit_window_get_status_text(DeditWindow *win)
{
	return gtk_label_get_text(win->stats_label);
}

const char *
dedit_window_get_message_text(DeditWindow *win)
{
	return gtk_label_get_text(win->message_label);
}

double
dedit_window_get_latency_ms(DeditWindow *win)
{
	return win->latency_ms;
}

/* ------------------------------------------------------------------
 * GObject
 * ---------------------------------------------------------------- */

static void
dedit_window_dispose(GObject *object)
{
	DeditWindow *win = DEDIT_WINDOW(object);

	dedit_window_edit_dispose(win);
	/* GtkWindow's dispose, below, takes the focus away: an entry that
	 * had it would then apply its text to a document already gone. */
	if (win->srt_entry)
		g_signal_handlers_disconnect_by_data(win->srt_entry, win);
	if (win->crt_entry)
		g_signal_handlers_disconnect_by_data(win->crt_entry, win);
	if (win->surface_view)
		g_signal_handlers_disconnect_by_data(win->surface_view, win);
	if (win->doc)
		g_signal_handlers_disconnect_by_data(win->doc, win);
	if (win->settings)
		g_signal_handlers_disconnect_by_data(win->settings, win);
	g_clear_object(&win->settings);
	g_clear_object(&win->doc);
	g_clear_pointer(&win->tolerance_error, g_free);
	G_OBJECT_CLASS(dedit_window_parent_class)->dispose(object);
}

#define BIND(name) gtk_widget_class_bind_template_child(wc, DeditWindow, name)

static void
dedit_window_class_init(DeditWindowClass *klass)
{
	GtkWidgetClass *wc = GTK_WIDGET_CLASS(klass);

	G_OBJECT_CLASS(klass)->dispose = dedit_window_dispose;
	g_type_ensure(DEDIT_TYPE_DOMAIN_VIEW);
	g_type_ensure(DEDIT_TYPE_SURFACE_VIEW);
	gtk_widget_class_set_template_from_resource(
	    wc, "/io/github/trim/Editor/dedit-window.ui");
	BIND(header_bar);
	BIND(recent_button);
	BIND(menu_button);
	BIND(export_button);
	BIND(mode_combo);
	BIND(adaptive_radio);
	BIND(uniform_radio);
	BIND(nu_spin);
	BIND(nv_spin);
	BIND(nu_adj);
	BIND(nv_adj);
	BIND(srt_adj);
	BIND(crt_adj);
	BIND(teta_adj);
	BIND(fi_adj);
	BIND(srt_entry);
	BIND(crt_entry);
	BIND(srt_scale);
	BIND(crt_scale);
	BIND(colour_button);
	BIND(viewer_check);
	BIND(hover_label);
	BIND(stats_label);
	BIND(message_label);
	BIND(sel_label);
	BIND(sel_u_entry);
	BIND(sel_v_entry);
	BIND(sel_w_entry);
	BIND(recovery_bar);
	BIND(recovery_label);
	BIND(domain_view);
	BIND(surface_view);
}

static void
connect_signals(DeditWindow *win)
{
	g_signal_connect(win->doc, "changed", G_CALLBACK(doc_changed_cb), win);
	g_signal_connect(
	    win->settings, "changed", G_CALLBACK(settings_changed_cb), win);
	g_signal_connect(
	    win->surface_view, "notify::mode", G_CALLBACK(mode_notify_cb), win);
	g_signal_connect(win->surface_view, "notify::fallback-reason",
	    G_CALLBACK(fallback_notify_cb), win);
	g_signal_connect(
	    win->srt_entry, "activate", G_CALLBACK(tolerance_activate_cb), win);
	g_signal_connect(
	    win->crt_entry, "activate", G_CALLBACK(tolerance_activate_cb), win);
	g_signal_connect(win->srt_entry, "focus-out-event",
	    G_CALLBACK(tolerance_focus_out_cb), win);
	g_signal_connect(win->crt_entry, "focus-out-event",
	    G_CALLBACK(tolerance_focus_out_cb), win);
	g_signal_connect(win->domain_view, "hover", G_CALLBACK(hover_cb), win);
	g_signal_connect(
	    win->domain_view, "drawn", G_CALLBACK(domain_drawn_cb), win);
	g_signal_connect(
	    win->surface_view, "drawn", G_CALLBACK(surface_drawn_cb), win);
	gtk_drag_dest_set(
	    GTK_WIDGET(win), GTK_DEST_DEFAULT_ALL, NULL, 0, GDK_ACTION_COPY);
	gtk_drag_dest_add_uri_targets(GTK_WIDGET(win));
	g_signal_connect(
	    win, "drag-data-received", G_CALLBACK(drag_data_received_cb), win);
}

static void
dedit_window_init(DeditWindow *win)
{
	GAction *timing;

	gtk_widget_init_template(GTK_WIDGET(win));
	win->latency_ms = -1;
	win->doc = dedit_document_new();
	win->settings = g_settings_new(DEDIT_SCHEMA_ID);
	dedit_domain_view_set_document(win->domain_view, win->doc);
	dedit_surface_view_set_document(win->surface_view, win->doc);
	g_action_map_add_action_entries(
	    G_ACTION_MAP(win), win_entries, G_N_ELEMENTS(win_entries), win);
	G_STATIC_ASSERT(
	    G_N_ELEMENTS(export_actions) == G_N_ELEMENTS(export_kinds));
	dedit_window_add_commands(
	    win, export_actions, G_N_ELEMENTS(export_actions), export_command);
	timing = g_settings_create_action(win->settings, DEDIT_KEY_SHOW_TIMING);
	g_action_map_add_action(G_ACTION_MAP(win), timing);
	g_object_unref(timing);
	bind_settings(win);
	apply_all_settings(win);
	connect_signals(win);
	setup_recent(win);
	dedit_window_edit_init(win);
}

DeditWindow *
dedit_window_new(DeditApplication *app)
{
	DeditWindow *win
	    = g_object_new(DEDIT_TYPE_WINDOW, "application", app, NULL);
	GtkApplication *ga = GTK_APPLICATION(app);

	gtk_menu_button_set_menu_model(win->menu_button,
	    G_MENU_MODEL(gtk_application_get_menu_by_id(ga, "primary_menu")));
	gtk_menu_button_set_menu_model(win->export_button,
	    G_MENU_MODEL(gtk_application_get_menu_by_id(ga, "export_menu")));
	return win;
}
