/* gui-harness.h - what every GUI test of the editor needs: a private
 * Xvfb, GTK on it, a shown window, waiting for both panes, fixtures and
 * pixels read back from the server.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TESTS_EDITOR_GUI_HARNESS_H
#define TESTS_EDITOR_GUI_HARNESS_H

#include <gtk/gtk.h>

#include "dedit-application.h"
#include "dedit-window.h"

G_BEGIN_DECLS

/* How long a test waits for something that should come at once (polled:
 * it costs nothing when things are fast; generous for a loaded CI
 * machine running the sanitizer build). */
#define HARNESS_TIMEOUT_MS 15000

/* The environment of a GUI test, a private Xvfb with screen ("WxHxD"),
 * GTK on it (gtk_test_init) and the C.UTF-8 locale.  FALSE (after a
 * "Bail out!" line) when the server does not start. */
gboolean harness_init(int *argc, char ***argv, const char *screen);
/* The class of the server's default visual (an X11 visual class such as
 * DirectColor; Xvfb's -cc), for the next server started; by default
 * Xvfb's own choice (TrueColor, PseudoColor at 8 bits). */
void harness_set_visual_class(int visual_class);
/* Only the private server with screen ("WxHxD") and the environment of
 * harness_init, for programs that start GTK themselves (benchmarks). */
gboolean harness_server_start(const char *screen);

/* A registered application, and a window of it of size w x h, shown,
 * whose 3D pane's frames are counted for harness_settle(). */
DeditApplication *harness_app(void);
DeditWindow *harness_window(int w, int h);

/* Until the worker is done and the 3D pane of win has drawn a frame
 * since (polled, up to HARNESS_TIMEOUT_MS), then the pending events. */
void harness_settle(DeditWindow *win);
/* Until the 3D pane sv has drawn the current tessellation; TRUE if so. */
gboolean harness_wait_frame(DeditSurfaceView *sv);
/* Iterate the main loop until done(data) or about timeout_ms passed;
 * the value of done at the end. */
gboolean harness_wait(
    gboolean (*done)(gpointer), gpointer data, int timeout_ms);

/* tests/editor/data/name (new string); a copy of it in dir. */
char *harness_fixture(const char *name);
char *harness_copy_fixture(const char *dir, const char *name);
/* A new temporary directory, and removing one with all it holds. */
char *harness_tmpdir(const char *templ);
void harness_remove_tree(const char *dir);

/* A new event of type for widget's window from the default pointer, and
 * sending one (freed) to widget as GDK would. */
GdkEvent *harness_event(GtkWidget *widget, GdkEventType type);
void harness_send(GtkWidget *widget, GdkEvent *event);

/* The widget under root built from a .ui file with id (GtkBuilder names
 * each object after its id), or NULL. */
GtkWidget *harness_find(GtkWidget *root, const char *id);
/* The shown toplevel of type type other than except, or NULL. */
GtkWidget *harness_find_toplevel(GType type, GtkWidget *except);

/* What the X server shows of widget (whole device pixels, as RGB24 in
 * a new cairo image; the widget's own window or, for a widget without
 * one, its part of the toplevel's), or NULL. */
cairo_surface_t *harness_grab(GtkWidget *widget);
/* With DEDIT_TEST_SHOTS=DIR in the environment, save harness_grab()
 * of widget as DIR/name (for a person to look at); else nothing. */
void harness_shot(GtkWidget *widget, const char *name);
/* Pixels of image that are not black; their mean position. */
int harness_lit(cairo_surface_t *image, double *cx, double *cy);

G_END_DECLS

#endif /* TESTS_EDITOR_GUI_HARNESS_H */
