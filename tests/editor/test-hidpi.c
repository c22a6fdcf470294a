/* test-hidpi.c - the editor at GDK_SCALE=2 (its own Xvfb): the 3D pane,
 * drawn by libtrim into the pane's own X window, fills the whole pane
 * at device pixels, a drag pans by device pixels twice the logical
 * ones, and the domain pane's hover still names the point under the
 * pointer, with its cross drawn at device size.  The cairo fallback fills the pane too.  GTest, TAP output.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include "gui-harness.h"

static DeditWindow *win;

static void
open_example(DeditWindow *w)
{
	char *path = harness_fixture("wave-islands.tree");
	GFile *f = g_file_new_for_path(path);

	g_assert_true(dedit_window_open(w, f));
	harness_settle(w);
	g_assert_true(harness_wait_frame(dedit_window_get_surface_view(w)));
	g_object_unref(f);
	g_free(path);
}

static void
test_scale(void)
{
	g_assert_cmpint(gtk_widget_get_scale_factor(GTK_WIDGET(win)), ==, 2);
	open_example(win);
	g_test_message("fallback: %s",
	    dedit_surface_view_get_fallback_reason(
	        dedit_window_get_surface_view(win)));
	g_assert_null(dedit_surface_view_get_fallback_reason(
	    dedit_window_get_surface_view(win)));
}

/* Lit pixels over the pane at device size: their box spans most of the
 * pane and their mean is near its middle (unscaled, the frame would
 * sit in the top-left quarter). */
static void
check_fills(GtkWidget *pane, cairo_surface_t *im)
{
	int w = cairo_image_surface_get_width(im);
	int h = cairo_image_surface_get_height(im);
	double cx, cy;
	int lit = harness_lit(im, &cx, &cy);

	g_test_message("pane %dx%d logical, %dx%d device: %d lit about "
	               "(%.0f, %.0f)",
	    gtk_widget_get_allocated_width(pane),
	    gtk_widget_get_allocated_height(pane), w, h, lit, cx, cy);
	g_assert_cmpint(w, ==, 2 * gtk_widget_get_allocated_width(pane));
	g_assert_cmpint(h, ==, 2 * gtk_widget_get_allocated_height(pane));
	g_assert_cmpint(lit, >, w * h / 20);
	g_assert_cmpfloat(fabs(cx - w / 2.0), <, w * 0.12);
	g_assert_cmpfloat(fabs(cy - h / 2.0), <, h * 0.12);
}

static void
test_fills_pane(void)
{
	GtkWidget *sv = GTK_WIDGET(dedit_window_get_surface_view(win));
	cairo_surface_t *im = harness_grab(sv), *snap;

	g_assert_nonnull(im);
	check_fills(sv, im);
	/* The 3D export is the device-size frame too. */
	snap = dedit_surface_view_snapshot(DEDIT_SURFACE_VIEW(sv));
	g_assert_cmpint(cairo_image_surface_get_width(snap), ==,
	    cairo_image_surface_get_width(im));
	cairo_surface_destroy(snap);
	cairo_surface_destroy(im);
	harness_shot(GTK_WIDGET(win), "hidpi-window.png");
}

static void
send_button(GtkWidget *w, GdkEventType type, double x, double y)
{
	GdkEvent *ev = harness_event(w, type);

	ev->button.x = x;
	ev->button.y = y;
	ev->button.button = 2;
	harness_send(w, ev);
}

static void
send_motion(GtkWidget *w, double x, double y)
{
	GdkEvent *ev = harness_event(w, GDK_MOTION_NOTIFY);

	ev->motion.x = x;
	ev->motion.y = y;
	ev->motion.state = GDK_BUTTON2_MASK;
	harness_send(w, ev);
}

/* Events are logical: a 15-pixel drag moves the picture 30 device
 * pixels, the way the pointer went. */
static void
test_pan(void)
{
	GtkWidget *sv = GTK_WIDGET(dedit_window_get_surface_view(win));
	cairo_surface_t *a = harness_grab(sv), *b;
	double ax, ay, bx, by;

	harness_lit(a, &ax, &ay);
	send_button(sv, GDK_BUTTON_PRESS, 200, 200);
	for (int i = 1; i <= 3; i++)
		send_motion(sv, 200 + 5 * i, 200);
	send_button(sv, GDK_BUTTON_RELEASE, 215, 200);
	harness_settle(win);
	b = harness_grab(sv);
	harness_lit(b, &bx, &by);
	g_test_message("centre of the picture moved by (%.1f, %.1f) device "
	               "pixels",
	    bx - ax, by - ay);
	g_assert_cmpfloat(fabs(bx - ax - 30), <, 3);
	g_assert_cmpfloat(fabs(by - ay), <, 3);
	cairo_surface_destroy(a);
	cairo_surface_destroy(b);
	dedit_surface_view_reset_view(DEDIT_SURFACE_VIEW(sv));
	harness_settle(win);
}

/* The box of the pixels that differ between two grabs of one widget;
 * FALSE when none do. */
static gboolean
changed_box(cairo_surface_t *a, cairo_surface_t *b, int box[4])
{
	int w = cairo_image_surface_get_width(a);
	int h = cairo_image_surface_get_height(a);
	int sa = cairo_image_surface_get_stride(a);
	int sb = cairo_image_surface_get_stride(b);
	const guint8 *pa = cairo_image_surface_get_data(a);
	const guint8 *pb = cairo_image_surface_get_data(b);

	g_assert_cmpint(w, ==, cairo_image_surface_get_width(b));
	g_assert_cmpint(h, ==, cairo_image_surface_get_height(b));
	box[0] = w, box[1] = h, box[2] = -1, box[3] = -1;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			guint32 ca = ((const guint32 *)(pa + y * sa))[x];
			guint32 cb = ((const guint32 *)(pb + y * sb))[x];
			if ((ca & 0xffffff) == (cb & 0xffffff))
				continue;
			box[0] = MIN(box[0], x), box[1] = MIN(box[1], y);
			box[2] = MAX(box[2], x), box[3] = MAX(box[3], y);
		}
	return box[2] >= 0;
}

/* The domain pane maps logical pointer positions to (u, v), and its
 * hover cross (7 logical pixels each way) is drawn at device size: 14
 * device pixels each way, centred on the pointer's device position. */
static void
test_hover(void)
{
	GtkWidget *w = GTK_WIDGET(dedit_window_get_domain_view(win));
	GdkEvent *ev = harness_event(w, GDK_MOTION_NOTIFY);
	double x, y;
	GtkLabel *label;
	cairo_surface_t *before, *after;
	int box[4];

	gtk_test_widget_wait_for_draw(w);
	before = harness_grab(w);
	dedit_domain_view_to_widget(
	    dedit_window_get_domain_view(win), 0.25, 0.75, &x, &y);
	ev->motion.x = x;
	ev->motion.y = y;
	harness_send(w, ev);
	gtk_test_widget_wait_for_draw(w);
	after = harness_grab(w);
	g_assert_true(changed_box(before, after, box));
	g_test_message("hover cross: device pixels x %d..%d, y %d..%d", box[0],
	    box[2], box[1], box[3]);
	/* 28 pixels across with antialiasing: 27..31. */
	g_assert_cmpint(box[2] - box[0] + 1, >=, 27);
	g_assert_cmpint(box[2] - box[0] + 1, <=, 31);
	g_assert_cmpint(box[3] - box[1] + 1, >=, 27);
	g_assert_cmpint(box[3] - box[1] + 1, <=, 31);
	g_assert_cmpfloat(fabs(0.5 * (box[0] + box[2] + 1) - 2 * x), <=, 1.5);
	g_assert_cmpfloat(fabs(0.5 * (box[1] + box[3] + 1) - 2 * y), <=, 1.5);
	cairo_surface_destroy(before);
	cairo_surface_destroy(after);
	label = GTK_LABEL(gtk_test_find_label(GTK_WIDGET(win), "u = *"));
	g_assert_nonnull(label);
	g_test_message(
	    "hover at (%.0f, %.0f): %s", x, y, gtk_label_get_text(label));
	g_assert_nonnull(strstr(gtk_label_get_text(label), "u = 0.2500"));
	g_assert_nonnull(strstr(gtk_label_get_text(label), "v = 0.7500"));
}

/* The cairo path paints a device-size frame over the pane. */
static void
test_fallback(void)
{
	DeditWindow *w2;
	GtkWidget *sv;
	cairo_surface_t *im;

	g_setenv("DEDIT_FORCE_FALLBACK", "1", TRUE);
	w2 = harness_window(900, 600);
	open_example(w2);
	sv = GTK_WIDGET(dedit_window_get_surface_view(w2));
	g_assert_nonnull(
	    dedit_surface_view_get_fallback_reason(DEDIT_SURFACE_VIEW(sv)));
	im = harness_grab(sv);
	check_fills(sv, im);
	cairo_surface_destroy(im);
	harness_shot(GTK_WIDGET(w2), "hidpi-fallback.png");
	dedit_document_wait(dedit_window_get_document(w2));
	gtk_widget_destroy(GTK_WIDGET(w2));
	g_unsetenv("DEDIT_FORCE_FALLBACK");
}

int
main(int argc, char **argv)
{
	int rc;

	g_setenv("GDK_SCALE", "2", TRUE);
	if (!harness_init(&argc, &argv, "2800x1600x24"))
		return 1;
	win = harness_window(1100, 650);
	g_test_add_func("/hidpi/scale", test_scale);
	g_test_add_func("/hidpi/fills-pane", test_fills_pane);
	g_test_add_func("/hidpi/pan", test_pan);
	g_test_add_func("/hidpi/hover", test_hover);
	g_test_add_func("/hidpi/fallback", test_fallback);
	rc = g_test_run();
	dedit_document_wait(dedit_window_get_document(win));
	gtk_widget_destroy(GTK_WIDGET(win));
	g_object_unref(harness_app());
	return rc;
}
