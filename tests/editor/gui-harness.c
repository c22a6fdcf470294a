/* gui-harness.c - the set-up shared by the editor's GUI tests.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Each GUI test runs its own server, found with -displayfd, so tests
 * running in parallel never share or guess a display number; the server
 * dies with the test, even when the test aborts.
 */
#include "config.h"

#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <gdk/gdkx.h>
#include <glib/gstdio.h>

#include "gui-harness.h"

/* LeakSanitizer (the --enable-sanitizers build): fontconfig keeps its
 * caches until exit by design, and GLib drops its quark table, made in
 * its library constructor, when it grows past 2048 quarks (the file
 * chooser makes that many); everything of ours is still checked.  GLib
 * has no frame pointers, so only full unwinding sees where an
 * allocation came from. */
const char *__asan_default_options(void);
const char *
__asan_default_options(void)
{
	return "fast_unwind_on_malloc=0";
}

const char *__lsan_default_suppressions(void);
const char *
__lsan_default_suppressions(void)
{
	return "leak:libfontconfig.so\nleak:_dl_init\n";
}

static pid_t xvfb_pid;
static int xvfb_class = -1; /* Xvfb -cc: the default visual's class */
static DeditApplication *app;
static guint surface_frames;

/* ---- the server ----------------------------------------------------- */

static void
xvfb_stop(void)
{
	if (xvfb_pid > 0) {
		kill(xvfb_pid, SIGTERM);
		waitpid(xvfb_pid, NULL, 0);
		xvfb_pid = 0;
	}
}

static void
xvfb_exec(int fd, const char *screen)
{
	char fdarg[16], cc[16];

	/* A test that aborts never runs its atexit handler: the server
	 * goes with it, and never holds the test's stdout. */
	prctl(PR_SET_PDEATHSIG, SIGTERM);
	snprintf(fdarg, sizeof(fdarg), "%d", fd);
	if (!freopen("/dev/null", "w", stderr)
	    || !freopen("/dev/null", "w", stdout))
		_exit(126);
	snprintf(cc, sizeof(cc), "%d", xvfb_class);
	if (xvfb_class >= 0)
		execlp(XVFB, XVFB, "-displayfd", fdarg, "-cc", cc, "-screen",
		    "0", screen, "-nolisten", "tcp", "-noreset", (char *)NULL);
	else
		execlp(XVFB, XVFB, "-displayfd", fdarg, "-screen", "0",
		    screen, "-nolisten", "tcp", "-noreset", (char *)NULL);
	_exit(127);
}

/* Start Xvfb with screen "WxHxD" and set DISPLAY. */
static gboolean
xvfb_start(const char *screen)
{
	int fds[2];
	char buf[32], dpy[40];
	ssize_t n, got = 0;

	if (pipe(fds) != 0 || (xvfb_pid = fork()) < 0)
		return FALSE;
	if (xvfb_pid == 0) {
		close(fds[0]);
		xvfb_exec(fds[1], screen);
	}
	close(fds[1]);
	while (got < (ssize_t)sizeof(buf) - 1
	    && (n = read(fds[0], buf + got, sizeof(buf) - 1 - (size_t)got))
	        > 0) {
		got += n;
		if (memchr(buf, '\n', (size_t)got))
			break;
	}
	close(fds[0]);
	if (got <= 0)
		return FALSE;
	buf[got] = '\0';
	buf[strcspn(buf, "\n")] = '\0';
	snprintf(dpy, sizeof(dpy), ":%s", buf);
	setenv("DISPLAY", dpy, 1);
	atexit(xvfb_stop);
	return TRUE;
}

/* ---- GTK -------------------------------------------------------------- */

static void
setup_environment(void)
{
	const char *build = g_getenv("TRIM_BUILDDIR");
	char *schemas = g_build_filename(
	    build ? build : TRIM_BUILDDIR, "src", "editor", NULL);

	g_setenv("GDK_BACKEND", "x11", TRUE);
	g_setenv("NO_AT_BRIDGE", "1", TRUE);
	g_setenv("GSETTINGS_BACKEND", "memory", TRUE);
	g_setenv("GSETTINGS_SCHEMA_DIR", schemas, TRUE);
	g_free(schemas);
}

void
harness_set_visual_class(int visual_class)
{
	xvfb_class = visual_class;
}

gboolean
harness_server_start(const char *screen)
{
	setup_environment();
	return xvfb_start(screen);
}

gboolean
harness_init(int *argc, char ***argv, const char *screen)
{
	if (!harness_server_start(screen)) {
		printf("Bail out! cannot start %s\n", XVFB);
		return FALSE;
	}
	gdk_set_allowed_backends("x11");
	gtk_test_init(argc, argv, NULL);
	/* gtk_test_init sets the "C" locale, where LANGUAGE is ignored. */
	setlocale(LC_ALL, "C.UTF-8");
	return TRUE;
}

DeditApplication *
harness_app(void)
{
	if (!app) {
		app = dedit_application_new();
		g_assert_true(
		    g_application_register(G_APPLICATION(app), NULL, NULL));
	}
	return app;
}

static void
surface_drawn_cb(DeditSurfaceView *v, guint gen, gpointer data)
{
	surface_frames++;
}

DeditWindow *
harness_window(int w, int h)
{
	DeditWindow *win = dedit_window_new(harness_app());

	gtk_window_set_default_size(GTK_WINDOW(win), w, h);
	gtk_widget_show(GTK_WIDGET(win));
	g_signal_connect(dedit_window_get_surface_view(win), "drawn",
	    G_CALLBACK(surface_drawn_cb), NULL);
	return win;
}

gboolean
harness_wait(gboolean (*done)(gpointer), gpointer data, int timeout_ms)
{
	gint64 end = g_get_monotonic_time() + (gint64)timeout_ms * 1000;

	while (!done(data) && g_get_monotonic_time() < end)
		if (!g_main_context_iteration(NULL, FALSE))
			g_usleep(1000);
	return done(data);
}

static gboolean
frame_ready(gpointer sv)
{
	return dedit_surface_view_snapshot_ready(sv);
}

gboolean
harness_wait_frame(DeditSurfaceView *sv)
{
	return harness_wait(frame_ready, sv, HARNESS_TIMEOUT_MS);
}

struct settle {
	DeditWindow *win;
	guint frames;
};

/* A frame came, or there is nothing to draw (a failed tessellation). */
static gboolean
frame_came(gpointer data)
{
	struct settle *st = data;
	const DeditTess *t
	    = dedit_document_get_tess(dedit_window_get_document(st->win));

	return surface_frames != st->frames || !t || !t->tsurf;
}

void
harness_settle(DeditWindow *win)
{
	struct settle st = { win, surface_frames };

	dedit_document_wait(dedit_window_get_document(win));
	gtk_widget_queue_draw(GTK_WIDGET(win));
	harness_wait(frame_came, &st, HARNESS_TIMEOUT_MS);
	while (g_main_context_iteration(NULL, FALSE))
		;
}

/* ---- files ------------------------------------------------------------ */

char *
harness_fixture(const char *name)
{
	const char *src = g_getenv("TRIM_SRCDIR");

	return g_build_filename(
	    src ? src : TRIM_SRCDIR, "tests", "editor", "data", name, NULL);
}

char *
harness_copy_fixture(const char *dir, const char *name)
{
	char *from = harness_fixture(name);
	char *to = g_build_filename(dir, name, NULL), *data = NULL;
	gsize len;

	g_assert_true(g_file_get_contents(from, &data, &len, NULL));
	g_assert_true(g_file_set_contents(to, data, (gssize)len, NULL));
	g_free(data);
	g_free(from);
	return to;
}

char *
harness_tmpdir(const char *templ)
{
	char *d = g_dir_make_tmp(templ, NULL);

	g_assert_nonnull(d);
	return d;
}

void
harness_remove_tree(const char *dir)
{
	GDir *d = g_dir_open(dir, 0, NULL);
	const char *name;

	while (d && (name = g_dir_read_name(d))) {
		char *p = g_build_filename(dir, name, NULL);
		if (g_file_test(p, G_FILE_TEST_IS_DIR))
			harness_remove_tree(p);
		else
			g_unlink(p);
		g_free(p);
	}
	if (d)
		g_dir_close(d);
	g_rmdir(dir);
}

/* ---- events ----------------------------------------------------------- */

GdkEvent *
harness_event(GtkWidget *widget, GdkEventType type)
{
	GdkEvent *ev = gdk_event_new(type);
	GdkSeat *seat
	    = gdk_display_get_default_seat(gtk_widget_get_display(widget));

	ev->any.window = g_object_ref(gtk_widget_get_window(widget));
	gdk_event_set_device(ev, gdk_seat_get_pointer(seat));
	return ev;
}

void
harness_send(GtkWidget *widget, GdkEvent *event)
{
	gtk_widget_event(widget, event);
	gdk_event_free(event);
}

/* ---- widgets ---------------------------------------------------------- */

GtkWidget *
harness_find(GtkWidget *root, const char *id)
{
	GList *kids;
	GtkWidget *found = NULL;

	if (GTK_IS_BUILDABLE(root)
	    && g_strcmp0(gtk_buildable_get_name(GTK_BUILDABLE(root)), id) == 0)
		return root;
	if (!GTK_IS_CONTAINER(root))
		return NULL;
	kids = gtk_container_get_children(GTK_CONTAINER(root));
	for (GList *l = kids; l && !found; l = l->next)
		found = harness_find(l->data, id);
	g_list_free(kids);
	return found;
}

GtkWidget *
harness_find_toplevel(GType type, GtkWidget *except)
{
	GList *all = gtk_window_list_toplevels();
	GtkWidget *found = NULL;

	for (GList *l = all; l && !found; l = l->next)
		if (l->data != except
		    && G_TYPE_CHECK_INSTANCE_TYPE(l->data, type)
		    && gtk_widget_get_visible(l->data))
			found = l->data;
	g_list_free(all);
	return found;
}

/* ---- pixels ----------------------------------------------------------- */

/* One channel of pixel p under mask, scaled to 0..255. */
static guint32
channel(unsigned long p, unsigned long mask)
{
	int shift = 0;

	if (!mask)
		return 0;
	while (!(mask & 1)) {
		mask >>= 1;
		shift++;
	}
	return (guint32)(((p >> shift) & mask) * 255 / mask);
}

static cairo_surface_t *
image_to_rgb(XImage *im, Visual *v)
{
	cairo_surface_t *s = cairo_image_surface_create(
	    CAIRO_FORMAT_RGB24, im->width, im->height);
	unsigned char *data = cairo_image_surface_get_data(s);
	int stride = cairo_image_surface_get_stride(s);

	for (int y = 0; y < im->height; y++)
		for (int x = 0; x < im->width; x++) {
			unsigned long p = XGetPixel(im, x, y);
			((guint32 *)(data + y * stride))[x]
			    = channel(p, v->red_mask) << 16
			    | channel(p, v->green_mask) << 8
			    | channel(p, v->blue_mask);
		}
	cairo_surface_mark_dirty(s);
	return s;
}

/* Cut the rectangle (x, y, w, h) of window xw to the part on the
 * screen. */
static void
clip_to_screen(Display *dpy, Window xw, int *x, int *y, int *w, int *h)
{
	Window root = DefaultRootWindow(dpy), child;
	int rx, ry, sw = DisplayWidth(dpy, DefaultScreen(dpy));
	int sh = DisplayHeight(dpy, DefaultScreen(dpy));

	XTranslateCoordinates(dpy, xw, root, *x, *y, &rx, &ry, &child);
	if (rx < 0) {
		*x -= rx;
		*w += rx;
		rx = 0;
	}
	if (ry < 0) {
		*y -= ry;
		*h += ry;
		ry = 0;
	}
	*w = MIN(*w, sw - rx);
	*h = MIN(*h, sh - ry);
}

cairo_surface_t *
harness_grab(GtkWidget *widget)
{
	GdkWindow *gw = gtk_widget_get_window(widget);
	Display *dpy
	    = gdk_x11_display_get_xdisplay(gtk_widget_get_display(widget));
	int scale = gtk_widget_get_scale_factor(widget);
	int x = 0, y = 0, w, h;
	XImage *im;
	cairo_surface_t *s;

	w = gtk_widget_get_allocated_width(widget) * scale;
	h = gtk_widget_get_allocated_height(widget) * scale;
	if (!gdk_window_has_native(gw)) {
		/* Its part of the nearest native window. */
		GtkWidget *top = gtk_widget_get_toplevel(widget);
		gtk_widget_translate_coordinates(widget, top, 0, 0, &x, &y);
		gw = gtk_widget_get_window(top);
		x *= scale;
		y *= scale;
	}
	/* Only what is on the screen can be read (else BadMatch). */
	clip_to_screen(dpy, gdk_x11_window_get_xid(gw), &x, &y, &w, &h);
	if (w <= 0 || h <= 0)
		return NULL;
	gdk_x11_display_error_trap_push(gtk_widget_get_display(widget));
	XSync(dpy, False);
	im = XGetImage(dpy, gdk_x11_window_get_xid(gw), x, y, (unsigned)w,
	    (unsigned)h, AllPlanes, ZPixmap);
	gdk_x11_display_error_trap_pop_ignored(gtk_widget_get_display(widget));
	if (!im)
		return NULL;
	s = image_to_rgb(
	    im, gdk_x11_visual_get_xvisual(gdk_window_get_visual(gw)));
	XDestroyImage(im);
	return s;
}

void
harness_shot(GtkWidget *widget, const char *name)
{
	const char *dir = g_getenv("DEDIT_TEST_SHOTS");
	cairo_surface_t *im;
	char *path;

	if (!dir)
		return;
	gtk_test_widget_wait_for_draw(widget);
	if (!(im = harness_grab(widget))) {
		g_test_message("no screenshot of %s: not on the screen", name);
		return;
	}
	path = g_build_filename(dir, name, NULL);
	cairo_surface_write_to_png(im, path);
	g_test_message("screenshot %s", path);
	g_free(path);
	cairo_surface_destroy(im);
}

int
harness_lit(cairo_surface_t *image, double *cx, double *cy)
{
	unsigned char *d = cairo_image_surface_get_data(image);
	int stride = cairo_image_surface_get_stride(image);
	int w = cairo_image_surface_get_width(image);
	int h = cairo_image_surface_get_height(image), lit = 0;
	double sx = 0, sy = 0;

	cairo_surface_flush(image);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			if (((guint32 *)(d + y * stride))[x] & 0xffffff) {
				lit++;
				sx += x;
				sy += y;
			}
	if (cx)
		*cx = lit ? sx / lit : 0;
	if (cy)
		*cy = lit ? sy / lit : 0;
	return lit;
}
