/* test-gui.c - the editor window under its own Xvfb: open an example,
 * move the SRT slider, switch every mode and read the 3D pane's pixels
 * back from its X window, export every format, open a malformed file.
 * GTest, TAP output.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <locale.h>
#include <math.h>
#include <poll.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <glib/gstdio.h>

#include "dedit-dialogs.h"
#include "dedit-settings.h"
#include "gui-harness.h"

static DeditWindow *win;
static char *tmpdir;

#define fixture harness_fixture

/* Let the worker finish and both panes draw what it made. */
static void
settle(void)
{
	harness_settle(win);
}

static int
status_triangles(void)
{
	const char *s = strstr(dedit_window_get_status_text(win), "Triangles:");

	return s ? atoi(s + strlen("Triangles:")) : -1;
}

static void
test_open_example(void)
{
	char *path = fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(path);
	const DeditTess *t;

	g_assert_true(dedit_window_open(win, f));
	settle();
	t = dedit_document_get_tess(dedit_window_get_document(win));
	g_assert_nonnull(t);
	g_assert_cmpint(t->error, ==, 0);
	g_assert_cmpint(t->ntriangles, >, 0);
	g_assert_cmpint(status_triangles(), ==, t->ntriangles);
	g_object_unref(f);
	g_free(path);
}

static void
test_srt_slider(void)
{
	GtkAdjustment *adj = dedit_window_get_srt_adjustment(win);
	int before = status_triangles(), after;

	gtk_adjustment_set_value(adj, gtk_adjustment_get_value(adj) - 0.8);
	settle();
	after = status_triangles();
	g_assert_cmpint(before, >, 0);
	g_assert_cmpint(after, >, before);
	gtk_adjustment_set_value(adj, gtk_adjustment_get_value(adj) + 0.8);
	settle();
	g_assert_cmpint(status_triangles(), ==, before);
}

/* A window closed while a tolerance entry has the focus: the entry
 * loses it during the window's dispose, and must not apply its text to
 * the document then gone (this crashed). */
static void
test_close_with_entry_focused(void)
{
	DeditWindow *w2 = harness_window(900, 600);
	char *path = fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(path);
	GtkWidget *e = GTK_WIDGET(dedit_window_get_tolerance_entry(w2, TRUE));

	g_assert_true(dedit_window_open(w2, f));
	harness_settle(w2);
	/* No window manager: X's input focus is set directly, so that GTK
	 * sees the window active and the entry focused, as a user would. */
	gdk_window_focus(gtk_widget_get_window(GTK_WIDGET(w2)),
	    GDK_CURRENT_TIME);
	harness_settle(w2);
	gtk_widget_grab_focus(e);
	gtk_entry_set_text(GTK_ENTRY(e), "0.5");
	harness_settle(w2);
	g_assert_true(gtk_window_has_toplevel_focus(GTK_WINDOW(w2)));
	g_assert_true(gtk_widget_has_focus(e));
	gtk_widget_destroy(GTK_WIDGET(w2));
	settle();
	g_object_unref(f);
	g_free(path);
}

/* A mesh comes tessellated: the grid and tolerance controls are greyed
 * out and the status line says why; a surface brings them back. */
static void
test_mesh_controls(void)
{
	const char *src = g_getenv("TRIM_SRCDIR");
	char *mesh = g_build_filename(src ? src : TRIM_SRCDIR, "data", "cube.m",
	    NULL);
	char *tree = fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(mesh);
	GtkWidget *srt = GTK_WIDGET(dedit_window_get_tolerance_entry(win, TRUE));

	g_assert_true(dedit_window_open(win, f));
	settle();
	g_assert_false(gtk_widget_get_sensitive(srt));
	g_assert_nonnull(strstr(dedit_window_get_status_text(win),
	    "nothing to tessellate"));
	g_assert_cmpint(status_triangles(), ==, 12);
	g_object_unref(f);
	f = g_file_new_for_path(tree);
	g_assert_true(dedit_window_open(win, f));
	settle();
	g_assert_true(gtk_widget_get_sensitive(srt));
	g_assert_nonnull(
	    strstr(dedit_window_get_status_text(win), "Iso-lines"));
	g_object_unref(f);
	g_free(tree);
	g_free(mesh);
}

static void
chooser_response_cb(GtkNativeDialog *fc, int response, gpointer data)
{
}

/* A save chooser starts in the folder of the document at hand. */
static void
test_chooser_folder(void)
{
	const char *path = dedit_document_get_path(dedit_window_get_document(win));
	char *dir = g_path_get_dirname(path), *cur;
	GtkFileChooserNative *fc = dedit_save_chooser_show(GTK_WINDOW(win),
	    "test", path, "x", ".obj", NULL, G_CALLBACK(chooser_response_cb),
	    NULL);

	settle();
	cur = gtk_file_chooser_get_current_folder(GTK_FILE_CHOOSER(fc));
	g_assert_cmpstr(cur, ==, dir);
	gtk_native_dialog_hide(GTK_NATIVE_DIALOG(fc));
	g_object_unref(fc);
	settle();
	g_free(cur);
	g_free(dir);
}

/* A figure that cannot be written says why in plain words (cairo alone
 * says "error while writing to output stream"): /dev/full fails every
 * write with ENOSPC, as a full disk does. */
static void
test_export_full_disk(void)
{
	static const DeditExportKind kinds[] = { DEDIT_EXPORT_DOMAIN_PDF,
		DEDIT_EXPORT_DOMAIN_SVG, DEDIT_EXPORT_DOMAIN_PNG };

	for (size_t i = 0; i < G_N_ELEMENTS(kinds); i++) {
		GError *e = NULL;

		g_assert_false(dedit_window_export(win, kinds[i], "/dev/full",
		    &e));
		g_assert_nonnull(e);
		g_test_message("export %d: %s", (int)kinds[i], e->message);
		g_assert_nonnull(strstr(e->message, g_strerror(ENOSPC)));
		g_error_free(e);
	}
}

/* A uniform grid of 3 x 3 gets a line at every knot, and more between
 * crossings: the status line says so rather than show 3 x 3 as 20. */
static void
test_uniform_more_lines(void)
{
	GSettings *s = g_settings_new(DEDIT_SCHEMA_ID);
	const DeditTess *t;

	g_settings_set_int(s, DEDIT_KEY_NU, 3);
	g_settings_set_int(s, DEDIT_KEY_NV, 3);
	g_settings_set_enum(s, DEDIT_KEY_SUBDIVISION, _TRIM_UNIFORM);
	settle();
	t = dedit_document_get_tess(dedit_window_get_document(win));
	g_assert_nonnull(t);
	g_assert_cmpint(t->iso_u, >, 3);
	g_assert_nonnull(strstr(dedit_window_get_status_text(win),
	    "More iso-lines than asked"));
	g_settings_set_enum(s, DEDIT_KEY_SUBDIVISION, _TRIM_ADAPTIVE);
	settle();
	g_assert_null(strstr(dedit_window_get_status_text(win),
	    "More iso-lines than asked"));
	g_settings_reset(s, DEDIT_KEY_NU);
	g_settings_reset(s, DEDIT_KEY_NV);
	g_object_unref(s);
	settle();
}

/* Leave the SRT entry as Tab or a click elsewhere would. */
static void
leave_entry(GtkEntry *entry)
{
	GdkEvent *ev = gdk_event_new(GDK_FOCUS_CHANGE);
	gboolean handled;

	ev->focus_change.window = g_object_ref(
	    gtk_widget_get_window(GTK_WIDGET(win)));
	ev->focus_change.in = FALSE;
	g_signal_emit_by_name(entry, "focus-out-event", ev, &handled);
	gdk_event_free(ev);
	settle();
}

/* A tolerance typed in the entry is used once the entry is left (not
 * only on Enter); leaving it untouched changes nothing; text that is no
 * number is refused with a word in the status bar. */
static void
test_tolerance_entry(void)
{
	GtkAdjustment *adj = dedit_window_get_srt_adjustment(win);
	GtkEntry *e = dedit_window_get_tolerance_entry(win, TRUE);
	DeditDocument *doc = dedit_window_get_document(win);
	double diag = dedit_document_get_geometry(doc)->diag;
	double before = gtk_adjustment_get_value(adj), want;
	char text[G_ASCII_DTOSTR_BUF_SIZE];

	leave_entry(e);
	g_assert_cmpfloat(gtk_adjustment_get_value(adj), ==, before);
	want = before - 0.5;
	g_ascii_formatd(text, sizeof text, "%.6g", diag * pow(10, want));
	gtk_entry_set_text(e, text);
	leave_entry(e);
	g_assert_cmpfloat_with_epsilon(
	    gtk_adjustment_get_value(adj), want, 1e-5);
	g_assert_cmpfloat_with_epsilon(
	    dedit_document_get_params(doc)->srt, diag * pow(10, want),
	    1e-5 * diag * pow(10, want));
	gtk_entry_set_text(e, "abc");
	leave_entry(e);
	g_assert_cmpfloat_with_epsilon(
	    gtk_adjustment_get_value(adj), want, 1e-5);
	g_assert_nonnull(strstr(dedit_window_get_message_text(win),
	    "positive number"));
	gtk_adjustment_set_value(adj, before);
	settle();
}

/* The built-in timing, shown on demand: a change is measured until both
 * panes have drawn it (the value is printed, never compared). */
static void
test_timing(void)
{
	GtkAdjustment *adj = dedit_window_get_srt_adjustment(win);
	GSettings *s = g_settings_new(DEDIT_SCHEMA_ID);

	g_assert_null(
	    strstr(dedit_window_get_status_text(win), "Change to both panes"));
	g_settings_set_boolean(s, DEDIT_KEY_SHOW_TIMING, TRUE);
	gtk_adjustment_set_value(adj, gtk_adjustment_get_value(adj) - 0.1);
	settle();
	g_test_message(
	    "change to both panes: %.2f ms", dedit_window_get_latency_ms(win));
	g_assert_cmpfloat(dedit_window_get_latency_ms(win), >, 0);
	g_assert_nonnull(
	    strstr(dedit_window_get_status_text(win), "Change to both panes"));
	g_settings_set_boolean(s, DEDIT_KEY_SHOW_TIMING, FALSE);
	gtk_adjustment_set_value(adj, gtk_adjustment_get_value(adj) + 0.1);
	settle();
	g_object_unref(s);
}

/* Hovering the domain names the region under the pointer. */
static void
test_hover(void)
{
	DeditDomainView *dv = dedit_window_get_domain_view(win);
	GtkWidget *w = GTK_WIDGET(dv);
	int cw = gtk_widget_get_allocated_width(w);
	int ch = gtk_widget_get_allocated_height(w);
	GdkEvent *ev = harness_event(w, GDK_MOTION_NOTIFY);
	GtkLabel *label;

	/* The pane's centre is domain point (0.5, 0.5) before any zoom. */
	ev->motion.x = cw / 2.0;
	ev->motion.y = ch / 2.0;
	harness_send(w, ev);
	label = GTK_LABEL(gtk_test_find_label(GTK_WIDGET(win), "u = *"));
	g_assert_nonnull(label);
	g_test_message("hover: %s", gtk_label_get_text(label));
	g_assert_nonnull(strstr(gtk_label_get_text(label), "u = 0.5000"));
	g_assert_nonnull(strstr(gtk_label_get_text(label), "v = 0.5000"));
	/* (0.5, 0.5) lies in the round hole of wave-islands.tree. */
	g_assert_nonnull(strstr(gtk_label_get_text(label), "inside a hole"));
}

/* Pixels of the 3D pane, read from its X window: how many are not the
 * background, and a checksum to tell modes apart. */
static void
read_pane(guint64 *sum, int *lit)
{
	DeditSurfaceView *sv = dedit_window_get_surface_view(win);
	cairo_surface_t *im;
	unsigned char *d;
	int stride;

	g_assert_cmpuint(dedit_surface_view_get_xid(sv), !=, 0);
	im = harness_grab(GTK_WIDGET(sv));
	g_assert_nonnull(im);
	d = cairo_image_surface_get_data(im);
	stride = cairo_image_surface_get_stride(im);
	*sum = 0;
	for (int y = 0; y < cairo_image_surface_get_height(im); y++)
		for (int x = 0; x < cairo_image_surface_get_width(im); x++)
			*sum = *sum * 1099511628211ull
			    + (((guint32 *)(d + y * stride))[x] & 0xffffff);
	*lit = harness_lit(im, NULL, NULL);
	cairo_surface_destroy(im);
}

static void
test_modes(void)
{
	static const char *const modes[] = { "wireframe", "depth-cueing",
		"hidden-line", "flat", "gouraud", "phong" };
	GSettings *s = g_settings_new(DEDIT_SCHEMA_ID);
	DeditSurfaceView *sv = dedit_window_get_surface_view(win);
	guint64 sums[6];
	int lit[6], distinct = 0;

	g_assert_null(dedit_surface_view_get_fallback_reason(sv));
	for (int m = 0; m < 6; m++) {
		g_settings_set_string(s, DEDIT_KEY_MODE, modes[m]);
		settle();
		g_assert_cmpint(dedit_surface_view_get_mode(sv), ==, m);
		read_pane(&sums[m], &lit[m]);
		g_test_message("mode %s: %d lit pixels", modes[m], lit[m]);
		g_assert_cmpint(lit[m], >, 500);
	}
	for (int m = 0; m < 6; m++) {
		gboolean seen = FALSE;
		for (int k = 0; k < m; k++)
			seen |= sums[k] == sums[m];
		distinct += !seen;
	}
	/* Line modes and shaded modes cannot all look the same. */
	g_assert_cmpint(distinct, >=, 4);
	g_settings_set_string(s, DEDIT_KEY_MODE, "gouraud");
	settle();
	g_object_unref(s);
}

static char *
slurp(const char *path, gsize *len)
{
	char *data = NULL;

	g_assert_true(g_file_get_contents(path, &data, len, NULL));
	return data;
}

static void
check_png(const char *path, int min_w)
{
	gsize len;
	char *d = slurp(path, &len);
	const unsigned char *u = (const unsigned char *)d;

	g_assert_cmpuint(len, >, 33);
	g_assert_true(memcmp(d, "\x89PNG\r\n\x1a\n", 8) == 0);
	/* IHDR width, big-endian, at offset 16 */
	g_assert_cmpint(
	    (u[16] << 24) | (u[17] << 16) | (u[18] << 8) | u[19], >=, min_w);
	g_free(d);
}

static void
check_obj(const char *path)
{
	gsize len;
	char *d = slurp(path, &len);
	char **lines = g_strsplit(d, "\n", -1);
	int nv = 0, nf = 0, bad = 0;

	for (char **l = lines; *l; l++)
		if (g_str_has_prefix(*l, "v "))
			nv++;
	for (char **l = lines; *l; l++) {
		if (!g_str_has_prefix(*l, "f "))
			continue;
		char **idx = g_strsplit_set(*l + 2, " \t", -1);
		int k = 0;
		for (char **i = idx; *i; i++) {
			if (!**i)
				continue;
			long v = strtol(*i, NULL, 10);
			bad += v < 1 || v > nv;
			k++;
		}
		bad += k < 3;
		nf++;
		g_strfreev(idx);
	}
	g_assert_cmpint(nv, >, 3);
	g_assert_cmpint(nf, ==,
	    dedit_document_get_tess(dedit_window_get_document(win))
	        ->tsurf->npol);
	g_assert_cmpint(bad, ==, 0);
	g_strfreev(lines);
	g_free(d);
}

static void
test_exports(void)
{
	char *obj = g_build_filename(tmpdir, "mesh.obj", NULL);
	char *png = g_build_filename(tmpdir, "domain.png", NULL);
	char *svg = g_build_filename(tmpdir, "domain.svg", NULL);
	char *pdf = g_build_filename(tmpdir, "domain.pdf", NULL);
	char *view = g_build_filename(tmpdir, "view.png", NULL);
	GError *e = NULL;
	gsize len;
	char *d;

	g_assert_true(dedit_window_export(win, DEDIT_EXPORT_OBJ, obj, &e));
	g_assert_no_error(e);
	check_obj(obj);
	g_assert_true(
	    dedit_window_export(win, DEDIT_EXPORT_DOMAIN_PNG, png, &e));
	check_png(png, 600);
	g_assert_true(
	    dedit_window_export(win, DEDIT_EXPORT_DOMAIN_SVG, svg, &e));
	d = slurp(svg, &len);
	g_assert_true(g_str_has_prefix(d, "<?xml"));
	g_assert_true(strstr(d, "<svg") != NULL);
	g_assert_cmpuint(len, >, 1000);
	g_free(d);
	g_assert_true(
	    dedit_window_export(win, DEDIT_EXPORT_DOMAIN_PDF, pdf, &e));
	d = slurp(pdf, &len);
	g_assert_true(g_str_has_prefix(d, "%PDF-"));
	g_assert_cmpuint(len, >, 1000);
	g_free(d);
	g_assert_true(
	    dedit_window_export(win, DEDIT_EXPORT_VIEW_PNG, view, &e));
	check_png(view, 100);
	g_assert_no_error(e);
	for (char *p, **l = (char *[]) { obj, png, svg, pdf, view, NULL };
	     (p = *l); l++) {
		g_unlink(p);
		g_free(p);
	}
}

/* Drains a FIFO into a string, on a thread of its own, until its writer
 * closes it; never waits more than 20 s for data (an export that does
 * not open the FIFO fails the test, it does not hang it).  Linux: a
 * FIFO no writer has opened yet reports no hang-up to poll. */
static gpointer
drain_fifo(gpointer path)
{
	GString *got = g_string_new(NULL);
	char buf[4096];
	int fd = g_open(path, O_RDONLY | O_NONBLOCK, 0);
	struct pollfd p = { fd, POLLIN, 0 };
	while (fd >= 0 && poll(&p, 1, 20000) > 0) {
		ssize_t n = read(fd, buf, sizeof buf);
		if (n > 0)
			g_string_append_len(got, buf, n);
		else if (n == 0 || errno != EAGAIN)
			break; /* the writer closed it */
	}
	if (fd >= 0)
		close(fd);
	return got;
}

/* A figure exported through a symbolic link replaces the link's target
 * and leaves the link; one exported into a FIFO goes through it, and
 * the FIFO stays one (a rename of a temporary file over it would have
 * replaced it). */
static void
test_export_link_and_fifo(void)
{
	char *target = g_build_filename(tmpdir, "target.png", NULL);
	char *link = g_build_filename(tmpdir, "link.png", NULL);
	char *fifo = g_build_filename(tmpdir, "fifo.png", NULL);
	GError *e = NULL;
	GStatBuf st;
	GThread *reader;
	GString *got;

	g_assert_true(g_file_set_contents(target, "old", -1, NULL));
	g_assert_cmpint(symlink(target, link), ==, 0);
	g_assert_true(
	    dedit_window_export(win, DEDIT_EXPORT_DOMAIN_PNG, link, &e));
	g_assert_no_error(e);
	g_assert_cmpint(g_lstat(link, &st), ==, 0);
	g_assert_true(S_ISLNK(st.st_mode));
	check_png(target, 600);

	g_assert_cmpint(mkfifo(fifo, 0600), ==, 0);
	reader = g_thread_new("fifo", drain_fifo, fifo);
	g_assert_true(
	    dedit_window_export(win, DEDIT_EXPORT_DOMAIN_SVG, fifo, &e));
	g_assert_no_error(e);
	/* the writer closed it: the reader has it all */
	got = g_thread_join(reader);
	g_assert_true(g_str_has_prefix(got->str, "<?xml"));
	g_assert_cmpuint(got->len, >, 1000);
	g_assert_cmpint(g_lstat(fifo, &st), ==, 0);
	g_assert_true(S_ISFIFO(st.st_mode));
	g_string_free(got, TRUE);
	for (char *p, **l = (char *[]) { target, link, fifo, NULL };
	     (p = *l); l++) {
		g_unlink(p);
		g_free(p);
	}
}

static void
test_malformed(void)
{
	DeditDocument *doc = dedit_window_get_document(win);
	char *before = g_strdup(dedit_document_get_path(doc));
	int tri = status_triangles();
	char *bad = fixture("malformed.tree"), *text = NULL;
	GFile *f = g_file_new_for_path(bad);
	GtkWidget *dialog;

	g_assert_false(dedit_window_open(win, f));
	dialog = dedit_window_get_error_dialog(win);
	g_assert_nonnull(dialog);
	g_assert_true(GTK_IS_MESSAGE_DIALOG(dialog));
	g_object_get(dialog, "secondary-text", &text, NULL);
	g_test_message("dialog: %s", text);
	g_assert_true(strstr(text, "malformed.tree") != NULL);
	g_assert_true(strstr(text, "Line: 12") != NULL);
	g_assert_true(strstr(text, "column:") != NULL);
	settle();
	g_assert_cmpstr(dedit_document_get_path(doc), ==, before);
	g_assert_cmpint(status_triangles(), ==, tri);
	gtk_dialog_response(GTK_DIALOG(dialog), GTK_RESPONSE_CLOSE);
	g_assert_null(dedit_window_get_error_dialog(win));
	g_free(text);
	g_free(bad);
	g_free(before);
	g_object_unref(f);
}

/* Where Xlib cannot serve, the pane paints libtrim's in-memory frame
 * through cairo and the status bar says so. */
static void
test_fallback(void)
{
	DeditWindow *w2;
	char *path = fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(path);
	DeditSurfaceView *sv;
	cairo_surface_t *shot;
	int lit = 0;

	g_setenv("DEDIT_FORCE_FALLBACK", "1", TRUE);
	w2 = dedit_window_new(harness_app());
	gtk_widget_show(GTK_WIDGET(w2));
	g_assert_true(dedit_window_open(w2, f));
	dedit_document_wait(dedit_window_get_document(w2));
	sv = dedit_window_get_surface_view(w2);
	g_assert_true(harness_wait_frame(sv));
	g_assert_nonnull(dedit_surface_view_get_fallback_reason(sv));
	g_assert_cmpuint(dedit_surface_view_get_xid(sv), ==, 0);
	g_assert_nonnull(strstr(dedit_window_get_message_text(w2), "cairo"));
	shot = dedit_surface_view_snapshot(sv);
	g_assert_nonnull(shot);
	unsigned char *d = cairo_image_surface_get_data(shot);
	int stride = cairo_image_surface_get_stride(shot);
	for (int y = 0; y < cairo_image_surface_get_height(shot); y++)
		for (int x = 0; x < cairo_image_surface_get_width(shot); x++)
			lit += (((guint32 *)(d + y * stride))[x] & 0xffffff)
			    != 0;
	g_test_message("fallback frame: %d lit pixels", lit);
	g_assert_cmpint(lit, >, 500);
	cairo_surface_destroy(shot);
	gtk_widget_destroy(GTK_WIDGET(w2));
	g_unsetenv("DEDIT_FORCE_FALLBACK");
	g_object_unref(f);
	g_free(path);
}

/* A window whose visual is not the screen's default one (here the 32-bit
 * ARGB visual, on a 24-bit screen): libtrim's pixmaps have the default
 * depth and could not be copied there, so the pane falls back, says why,
 * and still shows the surface on the server. */
static void
test_fallback_visual(void)
{
	GdkVisual *argb = gdk_screen_get_rgba_visual(gdk_screen_get_default());
	char *path = fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(path);
	DeditSurfaceView *sv;
	cairo_surface_t *im;
	DeditWindow *w2;
	int lit;

	g_assert_nonnull(argb);
	g_assert_cmpint(gdk_visual_get_depth(argb), ==, 32);
	w2 = dedit_window_new(harness_app());
	gtk_widget_set_visual(GTK_WIDGET(w2), argb);
	gtk_window_set_default_size(GTK_WINDOW(w2), 900, 600);
	gtk_widget_show(GTK_WIDGET(w2));
	g_assert_true(dedit_window_open(w2, f));
	dedit_document_wait(dedit_window_get_document(w2));
	sv = dedit_window_get_surface_view(w2);
	g_assert_true(harness_wait_frame(sv));
	g_test_message("%s", dedit_window_get_message_text(w2));
	g_assert_nonnull(strstr(
	    dedit_surface_view_get_fallback_reason(sv), "default visual"));
	g_assert_nonnull(strstr(dedit_window_get_message_text(w2), "cairo"));
	im = harness_grab(GTK_WIDGET(sv));
	g_assert_nonnull(im);
	lit = harness_lit(im, NULL, NULL);
	g_test_message("3D pane on the ARGB visual: %d lit pixels", lit);
	g_assert_cmpint(lit, >, 500);
	cairo_surface_destroy(im);
	dedit_document_wait(dedit_window_get_document(w2));
	gtk_widget_destroy(GTK_WIDGET(w2));
	g_object_unref(f);
	g_free(path);
}

/* ---- drag and drop: a real XDND drop from a source window of this
 * process onto the editor window, carrying a text/uri-list as a file
 * manager sends it (a comment line, CRLF, an escaped space). */

static char *drop_list; /* what the source sends */

static void
drag_data_get_cb(GtkWidget *w, GdkDragContext *ctx, GtkSelectionData *data,
    guint info, guint time, gpointer user)
{
	gtk_selection_data_set(data,
	    gdk_atom_intern_static_string("text/uri-list"), 8,
	    (const guchar *)drop_list, (int)strlen(drop_list));
}

static gboolean
drop_done(gpointer data)
{
	const char *path
	    = dedit_document_get_path(dedit_window_get_document(win));

	return (path && g_str_equal(path, data))
	    || dedit_window_get_error_dialog(win);
}

static gboolean
status_came(gpointer data)
{
	return gdk_drag_context_get_selected_action(data) != 0;
}

/* Drag from source to the middle of the editor window and drop. */
static void
drop_on_window(GtkWidget *source, const char *expect)
{
	GtkTargetList *targets = gtk_target_list_new(NULL, 0);
	GdkWindow *top = gtk_widget_get_window(GTK_WIDGET(win)), *dest = NULL;
	GdkDragProtocol proto = GDK_DRAG_PROTO_NONE;
	GdkDragContext *ctx;
	int x, y;

	gtk_target_list_add_uri_targets(targets, 0);
	ctx = gtk_drag_begin_with_coordinates(
	    source, targets, GDK_ACTION_COPY, 1, NULL, -1, -1);
	g_assert_nonnull(ctx);
	gdk_window_get_origin(top, &x, &y);
	x += gtk_widget_get_allocated_width(GTK_WIDGET(win)) / 2;
	y += gtk_widget_get_allocated_height(GTK_WIDGET(win)) / 2;
	gdk_drag_find_window_for_screen(
	    ctx, NULL, gtk_widget_get_screen(source), x, y, &dest, &proto);
	g_assert_nonnull(dest);
	g_assert_cmpint(proto, !=, GDK_DRAG_PROTO_NONE);
	gdk_drag_motion(ctx, dest, proto, x, y, GDK_ACTION_COPY,
	    GDK_ACTION_COPY, GDK_CURRENT_TIME);
	g_assert_true(harness_wait(status_came, ctx, HARNESS_TIMEOUT_MS));
	gdk_drag_drop(ctx, GDK_CURRENT_TIME);
	g_assert_true(
	    harness_wait(drop_done, (gpointer)expect, HARNESS_TIMEOUT_MS));
	gtk_target_list_unref(targets);
}

static void
test_drop(void)
{
	GtkWidget *src_win = gtk_window_new(GTK_WINDOW_TOPLEVEL);
	GtkWidget *src = gtk_button_new_with_label("drag me");
	char *dir = g_build_filename(tmpdir, "a dir", NULL);
	char *from = fixture("wave.db"), *data = NULL, *to, *uri;
	gsize len;

	/* The file, in a directory whose name the URI escapes. */
	g_assert_cmpint(g_mkdir(dir, 0700), ==, 0);
	to = g_build_filename(dir, "dropped.db", NULL);
	g_assert_true(g_file_get_contents(from, &data, &len, NULL));
	g_assert_true(g_file_set_contents(to, data, (gssize)len, NULL));
	uri = g_filename_to_uri(to, NULL, NULL);
	g_assert_nonnull(strstr(uri, "a%20dir"));
	drop_list = g_strdup_printf("# from a file manager\r\n%s\r\n"
	                            "file:///nonexistent/second.tree\r\n",
	    uri);
	gtk_container_add(GTK_CONTAINER(src_win), src);
	gtk_drag_source_set(src, GDK_BUTTON1_MASK, NULL, 0, GDK_ACTION_COPY);
	gtk_drag_source_add_uri_targets(src);
	g_signal_connect(
	    src, "drag-data-get", G_CALLBACK(drag_data_get_cb), NULL);
	gtk_window_move(GTK_WINDOW(src_win), 1200, 700);
	gtk_widget_show_all(src_win);
	g_assert_true(gtk_widget_get_realized(src));

	drop_on_window(src, to);
	g_test_message("dropped: %s",
	    dedit_document_get_path(dedit_window_get_document(win)));
	g_assert_null(dedit_window_get_error_dialog(win));
	g_assert_cmpstr(
	    dedit_document_get_path(dedit_window_get_document(win)), ==, to);
	settle();
	g_assert_cmpint(status_triangles(), >, 0);

	/* A URI that is not a local file: said, and the document stays. */
	g_free(drop_list);
	drop_list = g_strdup("http://example.invalid/remote.tree\r\n");
	drop_on_window(src, "(none)");
	g_assert_nonnull(dedit_window_get_error_dialog(win));
	g_assert_cmpstr(
	    dedit_document_get_path(dedit_window_get_document(win)), ==, to);
	gtk_dialog_response(
	    GTK_DIALOG(dedit_window_get_error_dialog(win)), GTK_RESPONSE_CLOSE);

	gtk_widget_destroy(src_win);
	g_unlink(to);
	g_rmdir(dir);
	g_free(drop_list);
	g_free(uri);
	g_free(data);
	g_free(from);
	g_free(to);
	g_free(dir);
}

/* Open tests/data/name in the window and let it settle. */
static void
open_test_data(const char *name)
{
	const char *src = g_getenv("TRIM_SRCDIR");
	char *path = g_build_filename(src ? src : TRIM_SRCDIR, "tests", "data",
	    name, NULL);
	GFile *f = g_file_new_for_path(path);

	g_assert_true(dedit_window_open(win, f));
	settle();
	g_object_unref(f);
	g_free(path);
}

/* Trims the library sampled finer than asked are named in the status
 * line with the CRT used; at the CRT asked for, nothing is said. */
static void
test_finer_sampling_status(void)
{
	DeditDocument *doc = dedit_window_get_document(win);
	DeditParams p;

	open_test_data("hole-near-circle.tree");
	g_assert_null(strstr(dedit_window_get_status_text(win), "sampled"));
	p = *dedit_document_get_params(doc);
	p.sub = _TRIM_ADAPTIVE;
	p.srt = 0.05;
	p.crt = 0.5;
	dedit_document_set_params(doc, &p);
	settle();
	g_assert_nonnull(strstr(dedit_window_get_status_text(win),
	    "Trims sampled at CRT 0.125"));
	harness_shot(GTK_WIDGET(win), "finer-sampling.png");
}

/* A grid error without offending grid edges is about the trims (here a
 * hole filed under an active loop it lies outside of): the status line
 * gives the library's words, not the advice about magenta edges. */
static void
test_trim_error_status(void)
{
	const char *msg;

	open_test_data("stray-hole.tree");
	msg = dedit_window_get_message_text(win);
	g_assert_nonnull(strstr(msg, "trimming curve 2 lies outside curve 1"));
	g_assert_null(strstr(msg, "magenta"));
}

int
main(int argc, char **argv)
{
	int rc;

	if (!harness_init(&argc, &argv, "1280x800x24"))
		return 1;
	tmpdir = harness_tmpdir("dedit-gui-XXXXXX");
	win = harness_window(1100, 650);
	g_test_add_func("/gui/open-example", test_open_example);
	g_test_add_func("/gui/srt-slider", test_srt_slider);
	g_test_add_func("/gui/tolerance-entry", test_tolerance_entry);
	g_test_add_func("/gui/mesh-controls", test_mesh_controls);
	g_test_add_func("/gui/close-with-entry-focused",
	    test_close_with_entry_focused);
	g_test_add_func("/gui/chooser-folder", test_chooser_folder);
	g_test_add_func("/gui/uniform-more-lines", test_uniform_more_lines);
	g_test_add_func("/gui/timing", test_timing);
	g_test_add_func("/gui/hover", test_hover);
	g_test_add_func("/gui/modes", test_modes);
	g_test_add_func("/gui/exports", test_exports);
	g_test_add_func("/gui/export-link-and-fifo", test_export_link_and_fifo);
	g_test_add_func("/gui/export-full-disk", test_export_full_disk);
	g_test_add_func("/gui/malformed", test_malformed);
	g_test_add_func("/gui/fallback", test_fallback);
	g_test_add_func("/gui/fallback-visual", test_fallback_visual);
	g_test_add_func("/gui/drop", test_drop);
	g_test_add_func("/gui/finer-sampling", test_finer_sampling_status);
	g_test_add_func("/gui/trim-error", test_trim_error_status);
	rc = g_test_run();
	gtk_widget_destroy(GTK_WIDGET(win));
	g_object_unref(harness_app());
	harness_remove_tree(tmpdir);
	g_free(tmpdir);
	return rc;
}
