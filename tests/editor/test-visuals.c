/* test-visuals.c - the editor on a screen whose default visual is not
 * TrueColor (its own Xvfb): built twice, as test-pseudocolor (8 bits,
 * PseudoColor) and test-directcolor (24 bits, DirectColor), by
 * VISUAL_CLASS.  GTK 3 cannot draw with a colormap of its own, so every
 * window takes a TrueColor visual; libtrim's X path draws with the
 * screen's default visual, so the 3D pane falls back to painting
 * libtrim's pixel buffer through cairo and the status bar says so.  The
 * pixels are read back from the server.  GTest, TAP output.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <string.h>

#include <X11/Xlib.h>
#include <gdk/gdkx.h>

#include "gui-harness.h"

#ifndef VISUAL_CLASS
#define VISUAL_CLASS PseudoColor
#endif

#if VISUAL_CLASS == PseudoColor
#define SCREEN "1280x800x8"
#define DEPTH 8
#define NAME "PseudoColor"
#define TAG "pseudocolor"
#elif VISUAL_CLASS == DirectColor
#define SCREEN "1280x800x24"
#define DEPTH 24
#define NAME "DirectColor"
#define TAG "directcolor"
#else
#error "VISUAL_CLASS: PseudoColor or DirectColor"
#endif

static DeditWindow *win;

/* The server is what the test is about, and the window can draw. */
static void
test_screen(void)
{
	Display *dpy = gdk_x11_display_get_xdisplay(gdk_display_get_default());
	GdkVisual *v = gtk_widget_get_visual(GTK_WIDGET(win));

	g_assert_cmpint(DefaultDepth(dpy, DefaultScreen(dpy)), ==, DEPTH);
	g_assert_cmpint(
	    DefaultVisual(dpy, DefaultScreen(dpy))->class, ==, VISUAL_CLASS);
	g_assert_cmpint(
	    gdk_visual_get_visual_type(v), ==, GDK_VISUAL_TRUE_COLOR);
}

static void
test_open(void)
{
	char *path = harness_fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(path);
	DeditSurfaceView *sv = dedit_window_get_surface_view(win);

	g_assert_true(dedit_window_open(win, f));
	harness_settle(win);
	g_assert_true(harness_wait_frame(sv));
	g_assert_cmpint(
	    dedit_document_get_tess(dedit_window_get_document(win))->ntriangles,
	    >, 0);
	g_object_unref(f);
	g_free(path);
}

/* The status bar names the fallback and why. */
static void
test_status(void)
{
	DeditSurfaceView *sv = dedit_window_get_surface_view(win);
	const char *msg = dedit_window_get_message_text(win);

	g_test_message("fallback: %s", msg);
	g_assert_nonnull(dedit_surface_view_get_fallback_reason(sv));
	g_assert_nonnull(
	    strstr(dedit_surface_view_get_fallback_reason(sv), NAME));
	g_assert_cmpuint(dedit_surface_view_get_xid(sv), ==, 0);
	g_assert_nonnull(strstr(msg, "cairo"));
	g_assert_nonnull(strstr(msg, NAME));
}

/* What the server shows: the surface in the 3D pane, the domain pane
 * drawn (not the black of a window GTK could not paint). */
static void
test_pixels(void)
{
	GtkWidget *sv = GTK_WIDGET(dedit_window_get_surface_view(win));
	GtkWidget *dv = GTK_WIDGET(dedit_window_get_domain_view(win));
	cairo_surface_t *im = harness_grab(sv);
	int w, h, lit;
	double cx, cy;

	g_assert_nonnull(im);
	w = cairo_image_surface_get_width(im);
	h = cairo_image_surface_get_height(im);
	lit = harness_lit(im, &cx, &cy);
	g_test_message("3D pane %dx%d: %d lit pixels about (%.0f, %.0f)", w, h,
	    lit, cx, cy);
	g_assert_cmpint(lit, >, w * h / 50);
	g_assert_cmpint(lit, <, w * h);
	cairo_surface_destroy(im);
	im = harness_grab(dv);
	lit = harness_lit(im, NULL, NULL);
	w = cairo_image_surface_get_width(im);
	h = cairo_image_surface_get_height(im);
	g_test_message("domain pane: %d of %d pixels not black", lit, w * h);
	g_assert_cmpint(lit, >, w * h / 2);
	cairo_surface_destroy(im);
	harness_shot(GTK_WIDGET(win), TAG "-window.png");
}

/* Another mode changes what the fallback shows. */
static void
test_mode(void)
{
	DeditSurfaceView *sv = dedit_window_get_surface_view(win);
	cairo_surface_t *a = harness_grab(GTK_WIDGET(sv)), *b;
	int la = harness_lit(a, NULL, NULL), lb;

	dedit_surface_view_set_mode(sv, _TRIM_WIREFRAME);
	harness_settle(win);
	b = harness_grab(GTK_WIDGET(sv));
	lb = harness_lit(b, NULL, NULL);
	g_test_message("lit pixels: shaded %d, wireframe %d", la, lb);
	g_assert_cmpint(lb, >, 100);
	g_assert_cmpint(lb, <, la);
	cairo_surface_destroy(a);
	cairo_surface_destroy(b);
}

static gboolean
is_truecolor(GtkWidget *w)
{
	return gdk_visual_get_visual_type(gtk_widget_get_visual(w))
	    == GDK_VISUAL_TRUE_COLOR;
}

/* Pixels of w on the server that are not black, as a share. */
static double
drawn_share(GtkWidget *w)
{
	cairo_surface_t *im;
	double share;

	gtk_test_widget_wait_for_draw(w);
	im = harness_grab(w);
	g_assert_nonnull(im);
	share = (double)harness_lit(im, NULL, NULL)
	    / (cairo_image_surface_get_width(im)
	        * cairo_image_surface_get_height(im));
	cairo_surface_destroy(im);
	return share;
}

/* A dialog the window makes: TrueColor, and drawn. */
static void
test_dialog(void)
{
	char *bad = harness_fixture("malformed.tree");
	GFile *f = g_file_new_for_path(bad);
	GtkWidget *d;
	double share;

	g_assert_false(dedit_window_open(win, f));
	d = dedit_window_get_error_dialog(win);
	g_assert_nonnull(d);
	g_assert_true(is_truecolor(d));
	share = drawn_share(d);
	g_test_message("error dialog: %.0f%% of its pixels drawn", 100 * share);
	g_assert_cmpfloat(share, >, 0.5);
	harness_shot(d, TAG "-dialog.png");
	gtk_dialog_response(GTK_DIALOG(d), GTK_RESPONSE_CLOSE);
	g_object_unref(f);
	g_free(bad);
}

static gboolean
chooser_shown(gpointer data)
{
	*(GtkWidget **)data
	    = harness_find_toplevel(GTK_TYPE_FILE_CHOOSER_DIALOG, NULL);
	return *(GtkWidget **)data != NULL;
}

/* Windows GTK makes by itself are TrueColor and drawn too: the file
 * chooser behind Save As (GtkFileChooserNative's), and a popup window
 * like those of menus and tooltips. */
static void
test_gtk_windows(void)
{
	GtkWidget *d = NULL, *pop, *label;
	double share;

	g_action_group_activate_action(G_ACTION_GROUP(win), "save-as", NULL);
	g_assert_true(harness_wait(chooser_shown, &d, HARNESS_TIMEOUT_MS));
	g_assert_true(is_truecolor(d));
	share = drawn_share(d);
	g_test_message("file chooser: %.0f%% of its pixels drawn", 100 * share);
	g_assert_cmpfloat(share, >, 0.5);
	gtk_dialog_response(GTK_DIALOG(d), GTK_RESPONSE_CANCEL);
	pop = gtk_window_new(GTK_WINDOW_POPUP);
	label = gtk_label_new("Gouraud shading");
	gtk_container_add(GTK_CONTAINER(pop), label);
	gtk_widget_show_all(pop);
	g_assert_true(is_truecolor(pop));
	share = drawn_share(pop);
	g_test_message("popup window: %.0f%% of its pixels drawn", 100 * share);
	g_assert_cmpfloat(share, >, 0.5);
	gtk_widget_destroy(pop);
}

int
main(int argc, char **argv)
{
	int rc;

	harness_set_visual_class(VISUAL_CLASS);
	if (!harness_init(&argc, &argv, SCREEN))
		return 1;
	win = harness_window(1100, 650);
	g_test_add_func("/" TAG "/screen", test_screen);
	g_test_add_func("/" TAG "/open", test_open);
	g_test_add_func("/" TAG "/status", test_status);
	g_test_add_func("/" TAG "/pixels", test_pixels);
	g_test_add_func("/" TAG "/mode", test_mode);
	g_test_add_func("/" TAG "/dialog", test_dialog);
	g_test_add_func("/" TAG "/gtk-windows", test_gtk_windows);
	rc = g_test_run();
	dedit_document_wait(dedit_window_get_document(win));
	gtk_widget_destroy(GTK_WIDGET(win));
	g_object_unref(harness_app());
	return rc;
}
