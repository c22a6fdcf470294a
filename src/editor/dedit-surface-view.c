/* dedit-surface-view.c - the shaded surface, drawn by libtrim into the
 * pane's own X window.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The pane is a GtkDrawingArea with a native GdkWindow; its XID and a
 * pixmap of the same size make the TWin_t that Trim_visual_create() draws
 * into, exactly as the guide's examples do with windows of their own.  The
 * draw handler renders into the pixmap and copies it to the window: GTK
 * only asks for a redraw on exposes, resizes and our own queue_draw.
 * Where Xlib cannot serve (no X11 display; a window whose visual is not
 * the screen's default TrueColor one, as on an 8-bit PseudoColor screen
 * where the window borrows a TrueColor visual because GTK 3 cannot draw
 * with a palette; Trim_init() or Trim_visual_create() failing) the pane
 * paints the frame libtrim renders into memory.
 *
 * HiDPI: the allocation is in logical pixels, the X window and the
 * frames are scale factor times larger; events stay logical.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <gdk/gdkx.h>
#include <glib/gi18n.h>
#include <trim/trim.h>

#include "dedit-input.h"
#include "dedit-surface-view.h"

struct _DeditSurfaceView {
	GtkDrawingArea parent_instance;

	DeditDocument *doc;
	gulong changed_id, geom_id;
	const Trimmed_surface_t *shown; /* the tessellation visualized */
	guint generation;
	guint drawn_generation; /* of the last frame drawn */

	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	gboolean view_set;

	/* X path */
	gboolean x_ok;
	char *fallback; /* why the X path is not used, or NULL */
	Display *dpy;
	TWin_t win;
	Pixmap pixmap;
	GC gc;
	int visid; /* -1: none */
	gboolean visual_dirty;

	/* fallback: libtrim renders in memory, cairo paints the frame */
	Trim_offscreen_t *off;
	int off_w, off_h;
	cairo_surface_t *frame;

	gboolean mark;
	double mark_u, mark_v;
	double render_ms;

	int drag_button;
	double drag_x, drag_y;
};

enum { PROP_0, PROP_MODE, PROP_FALLBACK, N_PROPS };
static GParamSpec *props[N_PROPS];
enum { SIGNAL_DRAWN, N_SIGNALS };
static guint signals[N_SIGNALS];

G_DEFINE_TYPE(DeditSurfaceView, dedit_surface_view, GTK_TYPE_DRAWING_AREA)

static int trim_users; /* Trim_init() once per process, for every pane */

/* ------------------------------------------------------------------
 * The view of the guide: scene centre at the box centre, the centre of
 * projection at +2r in x and +r in z.
 * ---------------------------------------------------------------- */

void
dedit_view_frame_bbox(View_par_t *v, const Bbox_t *bb)
{
	Trim_guide_view(bb, v);
	if (!(v->r > 0)) { /* a single point: a unit sphere about it */
		v->r = 1.0;
		v->cop.x = v->cs.x + 2.0;
		v->cop.z = v->cs.z + 1.0;
	}
	/* The window that just holds the bounding sphere (the guide's r / 2
	 * shows only its middle): sqrt(5) r / 2 at distance sqrt(5) r. */
	/* The projection plane through the scene centre, whatever the
	 * renderer's automatic distance is. */
	v->di = sqrt(5.0) * v->r;
	v->da = 0.5 * sqrt(5.0) * v->r;
}

void
dedit_surface_view_reset_view(DeditSurfaceView *view)
{
	DeditGeometry *g
	    = view->doc ? dedit_document_get_geometry(view->doc) : NULL;

	if (!g)
		return;
	dedit_view_frame_bbox(&view->view, &g->bbox);
	view->view_set = TRUE;
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

/* Turn the centre of projection about the scene centre. */
static void
orbit(DeditSurfaceView *view, double dteta, double dfi)
{
	View_par_t *v = &view->view;
	double x = v->cop.x - v->cs.x, y = v->cop.y - v->cs.y;
	double z = v->cop.z - v->cs.z;
	double ro = sqrt(x * x + y * y + z * z);
	double teta, fi;

	if (!(ro > 0))
		return;
	teta = atan2(y, x) + dteta;
	fi = CLAMP(acos(z / ro) + dfi, 0.05, G_PI - 0.05);
	v->cop.x = v->cs.x + ro * sin(fi) * cos(teta);
	v->cop.y = v->cs.y + ro * sin(fi) * sin(teta);
	v->cop.z = v->cs.z + ro * cos(fi);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

static void
zoom(DeditSurfaceView *view, double factor)
{
	view->view.da = CLAMP(
	    view->view.da * factor, view->view.r * 1e-3, view->view.r * 20);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

static void
pan(DeditSurfaceView *view, double dx, double dy)
{
	view->view.ox += dx;
	view->view.oy += dy;
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

/* ------------------------------------------------------------------
 * The hover mark: the surface point over (u, v), interpolated in the
 * domain triangle holding it (within SRT of the surface).
 * ---------------------------------------------------------------- */

static gboolean
bary(const point_r2 *a, const point_r2 *b, const point_r2 *c, double u,
    double v, double w[3])
{
	double d
	    = (b->y - c->y) * (a->x - c->x) + (c->x - b->x) * (a->y - c->y);

	if (fabs(d) < 1e-300)
		return FALSE;
	w[0] = ((b->y - c->y) * (u - c->x) + (c->x - b->x) * (v - c->y)) / d;
	w[1] = ((c->y - a->y) * (u - c->x) + (a->x - c->x) * (v - c->y)) / d;
	w[2] = 1 - w[0] - w[1];
	return w[0] >= -1e-9 && w[1] >= -1e-9 && w[2] >= -1e-9;
}

static gboolean
surface_point(const Trimmed_surface_t *t, double u, double v, point_r3 *p)
{
	if (!t->domain.pt || !t->surface.pt)
		return FALSE;
	for (int i = 1; i <= t->npol; i++) {
		const int *q = t->domain.pol[i];
		int ntri = q[3] ? 2 : 1;
		for (int k = 0; k < ntri; k++) {
			int a = q[0], b = q[k + 1], c = q[k + 2];
			double w[3];
			if (!bary(&t->domain.pt[a], &t->domain.pt[b],
			        &t->domain.pt[c], u, v, w))
				continue;
			const point_r3 *A = &t->surface.pt[a];
			const point_r3 *B = &t->surface.pt[b];
			const point_r3 *C = &t->surface.pt[c];
			p->x = w[0] * A->x + w[1] * B->x + w[2] * C->x;
			p->y = w[0] * A->y + w[1] * B->y + w[2] * C->y;
			p->z = w[0] * A->z + w[1] * B->z + w[2] * C->z;
			return TRUE;
		}
	}
	return FALSE;
}

static gboolean
mark_position(DeditSurfaceView *view, int w, int h, int *x, int *y)
{
	point_r3 p;
	View_par_t v = view->view;
	REAL pz;

	if (!view->mark || !view->shown
	    || !surface_point(view->shown, view->mark_u, view->mark_v, &p))
		return FALSE;
	Trim_persp3_par(&v, 0, 0, (unsigned)w, (unsigned)h);
	Trim_persp3(&p, x, y, &pz);
	return TRUE;
}

/* ------------------------------------------------------------------
 * The X path
 * ---------------------------------------------------------------- */

static void
free_pixmap(DeditSurfaceView *view)
{
	if (view->pixmap) {
		XFreePixmap(view->dpy, view->pixmap);
		view->pixmap = 0;
	}
}

static void
destroy_visual(DeditSurfaceView *view)
{
	if (view->visid >= 0)
		Trim_visual_destroy(view->visid);
	view->visid = -1;
}

/* Make the pixmap match the pane; TRUE if the TWin_t changed. */
static gboolean
ensure_pixmap(DeditSurfaceView *view, int w, int h)
{
	GdkWindow *gw = gtk_widget_get_window(GTK_WIDGET(view));
	int depth = gdk_visual_get_depth(gdk_window_get_visual(gw));

	if (view->pixmap && view->win.width == (unsigned)w
	    && view->win.height == (unsigned)h)
		return FALSE;
	free_pixmap(view);
	view->pixmap = XCreatePixmap(view->dpy, view->win.winid, (unsigned)w,
	    (unsigned)h, (unsigned)depth);
	view->win.xpos = view->win.ypos = 0;
	view->win.vxmin = view->win.vymin = 0;
	view->win.width = (unsigned)w;
	view->win.height = (unsigned)h;
	view->win.pixid = view->pixmap;
	view->win.flag = _TRIM_DEFPIX;
	view->win.id = view->pixmap;
	return TRUE;
}

static void fall_back(DeditSurfaceView *view, char *reason);

/* FALSE when libtrim refused the window: the pane falls back. */
static gboolean
ensure_visual(DeditSurfaceView *view)
{
	Trimmed_surface_t *vt[1];

	if (!view->visual_dirty && view->visid >= 0)
		return TRUE;
	view->visual_dirty = FALSE;
	if (!view->shown) {
		destroy_visual(view);
		return TRUE;
	}
	/* A live id is replaced in place (the guide's way to change mode):
	 * its image buffers and shared memory stay, only the scene is new. */
	vt[0] = (Trimmed_surface_t *)view->shown;
	if (Trim_visual_create(
	        &view->win, &view->vis, &view->attr, vt, 1, &view->visid)
	    != 0) {
		destroy_visual(view); /* the replaced one, if any */
		fall_back(view,
		    g_strdup_printf(
		        _("the X visualization failed: %s"), Trim_error_msg()));
		return FALSE;
	}
	return TRUE;
}

/* The mark at device size w x h; s is the scale factor. */
static void
draw_mark_x(DeditSurfaceView *view, int w, int h, int s)
{
	int x, y, r = 6 * s, d = 2 * r;

	if (!mark_position(view, w, h, &x, &y))
		return;
	XSetLineAttributes(view->dpy, view->gc, 3 * (unsigned)s, LineSolid,
	    CapRound, JoinRound);
	XSetForeground(view->dpy, view->gc, _trim_grey[_TRIM_NGREY - 1]);
	XDrawArc(view->dpy, view->pixmap, view->gc, x - r, y - r, (unsigned)d,
	    (unsigned)d, 0, 360 * 64);
	XSetLineAttributes(
	    view->dpy, view->gc, (unsigned)s, LineSolid, CapRound, JoinRound);
	XSetForeground(view->dpy, view->gc, _trim_grey[0]);
	XDrawArc(view->dpy, view->pixmap, view->gc, x - r, y - r, (unsigned)d,
	    (unsigned)d, 0, 360 * 64);
	XFillArc(view->dpy, view->pixmap, view->gc, x - 2 * s, y - 2 * s,
	    4 * (unsigned)s, 4 * (unsigned)s, 0, 360 * 64);
}

/* Render at device size w x h (the allocation times scale s).  FALSE
 * when the X path failed and the pane has fallen back. */
static gboolean
render_x(DeditSurfaceView *view, cairo_t *cr, int w, int h, int s)
{
	if (ensure_pixmap(view, w, h))
		view->visual_dirty = TRUE;
	if (!ensure_visual(view))
		return FALSE;
	XSetForeground(view->dpy, view->gc, _trim_grey[0]);
	XFillRectangle(
	    view->dpy, view->pixmap, view->gc, 0, 0, (unsigned)w, (unsigned)h);
	if (view->visid >= 0 && view->view_set
	    && Trim_visual_do(view->visid, &view->view) != 0)
		g_warning("Trim_visual_do: %s", Trim_error_msg());
	draw_mark_x(view, w, h, s);
	/* GDK does not flush cairo to a native child by itself; flush what
	 * it may hold before Xlib writes the window. */
	cairo_surface_flush(cairo_get_target(cr));
	XCopyArea(view->dpy, view->pixmap, view->win.winid, view->gc, 0, 0,
	    (unsigned)w, (unsigned)h, 0, 0);
	XFlush(view->dpy);
	return TRUE;
}

/* ------------------------------------------------------------------
 * The fallback: draw the frame through cairo
 * ---------------------------------------------------------------- */

/* The frame libtrim rendered in memory at device size w x h, with the
 * mark, as a cairo image that is also what the 3D export saves; its
 * device scale s makes it paint over the logical allocation. */
static void
render_offscreen(DeditSurfaceView *view, int w, int h, int s)
{
	Trimmed_surface_t *vt[1];
	const unsigned int *px;
	int stride, x, y;

	if (!view->off || view->off_w != w || view->off_h != h) {
		Trim_offscreen_free(view->off);
		view->off = Trim_offscreen_new(w, h);
		view->off_w = w;
		view->off_h = h;
	}
	g_clear_pointer(&view->frame, cairo_surface_destroy);
	if (!view->off)
		return;
	Trim_offscreen_clear(view->off, 0, 0, 0);
	if (view->shown && view->view_set) {
		View_par_t v = view->view;
		vt[0] = (Trimmed_surface_t *)view->shown;
		if (Trim_offscreen_render(
		        view->off, &view->vis, &view->attr, vt, 1, &v)
		    != 0)
			g_warning(
			    "Trim_offscreen_render: %s", Trim_error_msg());
	}
	px = Trim_offscreen_pixels(view->off, NULL, NULL, &stride);
	view->frame = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
	unsigned char *dst = cairo_image_surface_get_data(view->frame);
	int dstride = cairo_image_surface_get_stride(view->frame);
	for (y = 0; y < h; y++)
		memcpy(dst + (size_t)y * (size_t)dstride,
		    (const unsigned char *)px + (size_t)y * (size_t)stride,
		    (size_t)w * 4);
	cairo_surface_mark_dirty(view->frame);
	if (mark_position(view, w, h, &x, &y)) {
		cairo_t *cr = cairo_create(view->frame);
		cairo_arc(cr, x, y, 6 * s, 0, 2 * G_PI);
		cairo_set_source_rgb(cr, 1, 1, 1);
		cairo_set_line_width(cr, 3 * s);
		cairo_stroke_preserve(cr);
		cairo_set_source_rgb(cr, 0, 0, 0);
		cairo_set_line_width(cr, s);
		cairo_stroke(cr);
		cairo_destroy(cr);
	}
	cairo_surface_set_device_scale(view->frame, s, s);
}

static void
render_fallback(DeditSurfaceView *view, cairo_t *cr, int w, int h, int s)
{
	render_offscreen(view, w * s, h * s, s);
	cairo_set_source_rgb(cr, 0, 0, 0);
	cairo_paint(cr);
	if (view->frame) {
		cairo_set_source_surface(cr, view->frame, 0, 0);
		cairo_paint(cr);
	}
	/* The pane may be a native child (after a failed X path): GDK does
	 * not flush cairo there by itself. */
	cairo_surface_flush(cairo_get_target(cr));
}

static gboolean
dedit_surface_view_draw(GtkWidget *widget, cairo_t *cr)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(widget);
	int w = gtk_widget_get_allocated_width(widget);
	int h = gtk_widget_get_allocated_height(widget);
	int s = MAX(gtk_widget_get_scale_factor(widget), 1);
	gint64 t0 = g_get_monotonic_time();

	if (w < 2 || h < 2)
		return TRUE;
	if (!view->x_ok || !render_x(view, cr, w * s, h * s, s))
		render_fallback(view, cr, w, h, s);
	view->render_ms = (double)(g_get_monotonic_time() - t0) / 1000.0;
	view->drawn_generation = view->generation;
	if (view->shown)
		g_signal_emit(view, signals[SIGNAL_DRAWN], 0, view->generation);
	return TRUE;
}

/* ------------------------------------------------------------------
 * Realize: decide between Xlib and the fallback.
 * ---------------------------------------------------------------- */

/* Pixels of visual a (depth da) mean what they mean in b (depth db):
 * GDK may pick another TrueColor visual than the default one (a GLX
 * capable one), which is as good when depth and masks agree. */
static gboolean
same_pixels(const Visual *a, const Visual *b, int da, int db)
{
	return a->class == b->class && da == db && a->red_mask == b->red_mask
	    && a->green_mask == b->green_mask && a->blue_mask == b->blue_mask;
}

/* Why libtrim cannot draw into this widget's window (a new string), or
 * NULL.  libtrim draws with the screen's default visual and colormap
 * (the guide's programs do), so the window must have that visual, and
 * it must be TrueColor: GTK 3 itself cannot draw with a palette. */
static char *
x_unusable(GtkWidget *widget)
{
	GdkDisplay *gd = gtk_widget_get_display(widget);
	GdkVisual *gv;
	Visual *xv;
	Display *dpy;

	if (!GDK_IS_X11_DISPLAY(gd))
		return g_strdup(_("not an X11 display"));
	dpy = gdk_x11_display_get_xdisplay(gd);
	xv = DefaultVisual(dpy, DefaultScreen(dpy));
	if (xv->class != TrueColor)
		return g_strdup_printf(
		    _("the screen is %d-bit %s, not TrueColor"),
		    DefaultDepth(dpy, DefaultScreen(dpy)),
		    xv->class == PseudoColor       ? "PseudoColor"
		        : xv->class == DirectColor ? "DirectColor"
		        : xv->class == GrayScale   ? "GrayScale"
		                                   : _("palette"));
	gv = gdk_window_get_visual(gtk_widget_get_window(widget));
	if (!same_pixels(gdk_x11_visual_get_xvisual(gv), xv,
	        gdk_visual_get_depth(gv),
	        DefaultDepth(dpy, DefaultScreen(dpy))))
		return g_strdup(
		    _("the window does not use the screen's default visual"));
	if (g_getenv("DEDIT_FORCE_FALLBACK"))
		return g_strdup(_("fallback forced by DEDIT_FORCE_FALLBACK"));
	return NULL;
}

/* Leave the X path: free what it holds; the cairo path takes over. */
static void
x_teardown(DeditSurfaceView *view)
{
	if (!view->x_ok)
		return;
	destroy_visual(view);
	free_pixmap(view);
	XFreeGC(view->dpy, view->gc);
	if (--trim_users == 0)
		Trim_close();
	view->x_ok = FALSE;
}

/* Use the cairo path from now on, for reason (taken). */
static void
fall_back(DeditSurfaceView *view, char *reason)
{
	x_teardown(view);
	g_free(view->fallback);
	view->fallback = reason;
	g_object_notify_by_pspec(G_OBJECT(view), props[PROP_FALLBACK]);
}

static void
realize_after_cb(GtkWidget *widget, gpointer data)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(widget);
	GdkWindow *gw = gtk_widget_get_window(widget);
	GdkDisplay *gd = gtk_widget_get_display(widget);
	char *why = x_unusable(widget);

	if (why) {
		fall_back(view, why);
		return;
	}
	gdk_window_ensure_native(gw);
	view->dpy = gdk_x11_display_get_xdisplay(gd);
	view->win.winid = gdk_x11_window_get_xid(gw);
	view->gc = XCreateGC(view->dpy, view->win.winid, 0, NULL);
	view->x_ok = TRUE;
	if (trim_users++ == 0) {
		int scr = DefaultScreen(view->dpy);
		Trim_error_clear();
		Trim_init(view->dpy, DefaultColormap(view->dpy, scr));
		if (Trim_error_number() != 0) {
			fall_back(view,
			    g_strdup_printf(
			        _("Trim_init failed: %s"), Trim_error_msg()));
			return;
		}
	}
	view->visual_dirty = TRUE;
	if (view->fallback) {
		g_clear_pointer(&view->fallback, g_free);
		g_object_notify_by_pspec(G_OBJECT(view), props[PROP_FALLBACK]);
	}
}

static void
dedit_surface_view_unrealize(GtkWidget *widget)
{
	x_teardown(DEDIT_SURFACE_VIEW(widget));
	GTK_WIDGET_CLASS(dedit_surface_view_parent_class)->unrealize(widget);
}

/* ------------------------------------------------------------------
 * Mouse and keys: drag orbits (button 1) or pans (2, 3), the wheel
 * zooms; the keys of the guide's xtreeview.
 * ---------------------------------------------------------------- */

static gboolean
dedit_surface_view_button_press(GtkWidget *widget, GdkEventButton *ev)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(widget);

	gtk_widget_grab_focus(widget);
	view->drag_button = (int)ev->button;
	view->drag_x = ev->x;
	view->drag_y = ev->y;
	return TRUE;
}

static gboolean
dedit_surface_view_button_release(GtkWidget *widget, GdkEventButton *ev)
{
	DEDIT_SURFACE_VIEW(widget)->drag_button = 0;
	return TRUE;
}

static gboolean
dedit_surface_view_motion(GtkWidget *widget, GdkEventMotion *ev)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(widget);
	double dx = ev->x - view->drag_x, dy = ev->y - view->drag_y;
	/* The projection maps 2 da to the shorter side (persp.c), so this
	 * keeps the picture under the pointer; logical pixels both. */
	int h = MAX(MIN(gtk_widget_get_allocated_width(widget),
	                gtk_widget_get_allocated_height(widget)),
	    1);

	if (!view->drag_button)
		return FALSE;
	view->drag_x = ev->x;
	view->drag_y = ev->y;
	if (view->drag_button == 1)
		orbit(view, -dx * 0.01, -dy * 0.01);
	else
		pan(view, -dx * 2 * view->view.da / h,
		    dy * 2 * view->view.da / h);
	return TRUE;
}

static gboolean
dedit_surface_view_scroll(GtkWidget *widget, GdkEventScroll *ev)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(widget);
	double dy = dedit_scroll_steps(ev);

	if (dy != 0)
		zoom(view, pow(1.15, dy));
	return TRUE;
}

static int
mode_for_key(guint key)
{
	switch (key) {
	case GDK_KEY_w:
		return _TRIM_WIREFRAME;
	case GDK_KEY_d:
		return _TRIM_DEPTHCUEING;
	case GDK_KEY_h:
		return _TRIM_HIDDENLINE;
	case GDK_KEY_f:
		return _TRIM_FLAT;
	case GDK_KEY_g:
		return _TRIM_GOURAUD;
	case GDK_KEY_p:
		return _TRIM_PHONG;
	default:
		return -1;
	}
}

static gboolean
dedit_surface_view_key_press(GtkWidget *widget, GdkEventKey *ev)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(widget);
	double step = view->view.r / 20.0, rot = G_PI / 36;
	int mode = mode_for_key(ev->keyval);

	if (mode >= 0 && !(ev->state & GDK_CONTROL_MASK)) {
		dedit_surface_view_set_mode(view, mode);
		return TRUE;
	}
	switch (ev->keyval) {
	case GDK_KEY_Left:
		orbit(view, -rot, 0);
		return TRUE;
	case GDK_KEY_Right:
		orbit(view, rot, 0);
		return TRUE;
	case GDK_KEY_Up:
		orbit(view, 0, -rot);
		return TRUE;
	case GDK_KEY_Down:
		orbit(view, 0, rot);
		return TRUE;
	case GDK_KEY_KP_Add:
	case GDK_KEY_plus:
		zoom(view, 1 / 1.1);
		return TRUE;
	case GDK_KEY_KP_Subtract:
	case GDK_KEY_minus:
		zoom(view, 1.1);
		return TRUE;
	case GDK_KEY_KP_4:
	case GDK_KEY_KP_Left:
		pan(view, -step, 0);
		return TRUE;
	case GDK_KEY_KP_6:
	case GDK_KEY_KP_Right:
		pan(view, step, 0);
		return TRUE;
	case GDK_KEY_KP_8:
	case GDK_KEY_KP_Up:
		pan(view, 0, step);
		return TRUE;
	case GDK_KEY_KP_2:
	case GDK_KEY_KP_Down:
		pan(view, 0, -step);
		return TRUE;
	case GDK_KEY_0:
	case GDK_KEY_Home:
		dedit_surface_view_reset_view(view);
		return TRUE;
	default:
		return GTK_WIDGET_CLASS(dedit_surface_view_parent_class)
		    ->key_press_event(widget, ev);
	}
}

/* ------------------------------------------------------------------
 * State
 * ---------------------------------------------------------------- */

static void
restyle(DeditSurfaceView *view)
{
	view->visual_dirty = TRUE;
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

void
dedit_surface_view_set_mode(DeditSurfaceView *view, int mode)
{
	if (mode < _TRIM_WIREFRAME || mode > _TRIM_PHONG
	    || (int)view->vis.mode == mode)
		return;
	view->vis.mode = (Drawing_mode_t)mode;
	restyle(view);
	g_object_notify_by_pspec(G_OBJECT(view), props[PROP_MODE]);
}

int
dedit_surface_view_get_mode(DeditSurfaceView *view)
{
	return (int)view->vis.mode;
}

void
dedit_surface_view_set_light(DeditSurfaceView *view, double teta, double fi)
{
	view->vis.pos.teta = teta;
	view->vis.pos.fi = fi;
	restyle(view);
}

void
dedit_surface_view_set_light_viewer(DeditSurfaceView *view, gboolean viewer)
{
	view->vis.sys = viewer ? _TRIM_COPSYS : _TRIM_OBJSYS;
	restyle(view);
}

void
dedit_surface_view_set_colour(
    DeditSurfaceView *view, double r, double g, double b)
{
	view->attr.color.c[0] = (BYTE)lround(CLAMP(r, 0, 1) * 255);
	view->attr.color.c[1] = (BYTE)lround(CLAMP(g, 0, 1) * 255);
	view->attr.color.c[2] = (BYTE)lround(CLAMP(b, 0, 1) * 255);
	restyle(view);
}

void
dedit_surface_view_set_mark(
    DeditSurfaceView *view, gboolean on, double u, double v)
{
	if (!on && !view->mark)
		return;
	view->mark = on;
	view->mark_u = u;
	view->mark_v = v;
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

const char *
dedit_surface_view_get_fallback_reason(DeditSurfaceView *view)
{
	return view->fallback;
}

gboolean
dedit_surface_view_snapshot_ready(DeditSurfaceView *view)
{
	return view->shown && view->drawn_generation == view->generation;
}

double
dedit_surface_view_get_render_ms(DeditSurfaceView *view)
{
	return view->render_ms;
}

unsigned long
dedit_surface_view_get_xid(DeditSurfaceView *view)
{
	return view->x_ok ? view->win.winid : 0;
}

/* One pixel of an XImage as RGB, for any TrueColor masks. */
static guint32
pixel_rgb(XImage *im, int x, int y)
{
	unsigned long p = XGetPixel(im, x, y);
	unsigned long m[3] = { im->red_mask, im->green_mask, im->blue_mask };
	guint32 out = 0;

	for (int c = 0; c < 3; c++) {
		unsigned long mask = m[c];
		int shift = 0;
		if (!mask)
			continue;
		while (!(mask & 1)) {
			mask >>= 1;
			shift++;
		}
		unsigned long v = (p >> shift) & mask;
		out = (out << 8) | (guint32)(v * 255 / mask);
	}
	return out;
}

cairo_surface_t *
dedit_surface_view_snapshot(DeditSurfaceView *view)
{
	cairo_surface_t *s;
	XImage *im;
	int w, h, stride;
	unsigned char *data;

	if (!view->x_ok)
		return view->frame ? cairo_surface_reference(view->frame)
		                   : NULL;
	if (!view->pixmap)
		return NULL;
	w = (int)view->win.width;
	h = (int)view->win.height;
	im = XGetImage(view->dpy, view->pixmap, 0, 0, (unsigned)w, (unsigned)h,
	    AllPlanes, ZPixmap);
	if (!im)
		return NULL;
	s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
	data = cairo_image_surface_get_data(s);
	stride = cairo_image_surface_get_stride(s);
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++)
			((guint32 *)(data + y * stride))[x]
			    = pixel_rgb(im, x, y);
	cairo_surface_mark_dirty(s);
	XDestroyImage(im);
	return s;
}

static void
doc_changed_cb(DeditDocument *doc, DeditSurfaceView *view)
{
	const DeditTess *t = dedit_document_get_tess(doc);

	/* Switch to the new tessellation now: the old one is freed as
	 * soon as this handler returns. */
	view->shown = t ? t->tsurf : NULL;
	view->generation = t ? t->generation : 0;
	/* The scene holds copies: it may outlive the old tessellation until
	 * the next draw replaces it. */
	view->visual_dirty = TRUE;
	if (!view->view_set && t && t->tsurf)
		dedit_surface_view_reset_view(view);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

static void
doc_geometry_cb(DeditDocument *doc, DeditSurfaceView *view)
{
	/* A new file: a new view.  (Edits will want to keep it.) */
	view->view_set = FALSE;
	dedit_surface_view_reset_view(view);
}

void
dedit_surface_view_set_document(DeditSurfaceView *view, DeditDocument *doc)
{
	if (view->doc) {
		g_signal_handler_disconnect(view->doc, view->changed_id);
		g_signal_handler_disconnect(view->doc, view->geom_id);
		g_clear_object(&view->doc);
	}
	destroy_visual(view);
	view->shown = NULL;
	if (doc) {
		view->doc = g_object_ref(doc);
		view->changed_id = g_signal_connect(
		    doc, "changed", G_CALLBACK(doc_changed_cb), view);
		view->geom_id = g_signal_connect(
		    doc, "geometry-changed", G_CALLBACK(doc_geometry_cb), view);
		if (dedit_document_get_tess(doc))
			doc_changed_cb(doc, view);
	}
}

static void
dedit_surface_view_get_property(
    GObject *object, guint id, GValue *value, GParamSpec *pspec)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(object);

	if (id == PROP_MODE)
		g_value_set_int(value, (int)view->vis.mode);
	else if (id == PROP_FALLBACK)
		g_value_set_string(value, view->fallback);
	else
		G_OBJECT_WARN_INVALID_PROPERTY_ID(object, id, pspec);
}

static void
dedit_surface_view_set_property(
    GObject *object, guint id, const GValue *value, GParamSpec *pspec)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(object);

	if (id == PROP_MODE)
		dedit_surface_view_set_mode(view, g_value_get_int(value));
	else
		G_OBJECT_WARN_INVALID_PROPERTY_ID(object, id, pspec);
}

static void
dedit_surface_view_dispose(GObject *object)
{
	DeditSurfaceView *view = DEDIT_SURFACE_VIEW(object);

	dedit_surface_view_set_document(view, NULL);
	g_clear_pointer(&view->frame, cairo_surface_destroy);
	g_clear_pointer(&view->off, Trim_offscreen_free);
	G_OBJECT_CLASS(dedit_surface_view_parent_class)->dispose(object);
}

static void
dedit_surface_view_finalize(GObject *object)
{
	g_free(DEDIT_SURFACE_VIEW(object)->fallback);
	G_OBJECT_CLASS(dedit_surface_view_parent_class)->finalize(object);
}

static void
dedit_surface_view_class_init(DeditSurfaceViewClass *klass)
{
	GObjectClass *oc = G_OBJECT_CLASS(klass);
	GtkWidgetClass *wc = GTK_WIDGET_CLASS(klass);

	oc->dispose = dedit_surface_view_dispose;
	oc->finalize = dedit_surface_view_finalize;
	oc->get_property = dedit_surface_view_get_property;
	oc->set_property = dedit_surface_view_set_property;
	wc->draw = dedit_surface_view_draw;
	wc->unrealize = dedit_surface_view_unrealize;
	wc->button_press_event = dedit_surface_view_button_press;
	wc->button_release_event = dedit_surface_view_button_release;
	wc->motion_notify_event = dedit_surface_view_motion;
	wc->scroll_event = dedit_surface_view_scroll;
	wc->key_press_event = dedit_surface_view_key_press;
	props[PROP_MODE]
	    = g_param_spec_int("mode", "Mode", "Drawing mode (Drawing_mode_t)",
	        _TRIM_WIREFRAME, _TRIM_PHONG, _TRIM_DEF_MODE,
	        G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY
	            | G_PARAM_STATIC_STRINGS);
	/* Why the cairo path is used (NULL: the X path), for the status. */
	props[PROP_FALLBACK] = g_param_spec_string("fallback-reason",
	    "Fallback reason", "Why the X path is not used", NULL,
	    G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY
	        | G_PARAM_STATIC_STRINGS);
	g_object_class_install_properties(oc, N_PROPS, props);
	/* drawn (generation): a frame of that tessellation was shown. */
	signals[SIGNAL_DRAWN]
	    = g_signal_new("drawn", G_TYPE_FROM_CLASS(klass), G_SIGNAL_RUN_LAST,
	        0, NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_UINT);
}

static void
dedit_surface_view_init(DeditSurfaceView *view)
{
	GtkWidget *w = GTK_WIDGET(view);

	view->visid = -1;
	Trim_default_visual(&view->vis);
	Trim_default_attrib(&view->attr);
	gtk_widget_set_can_focus(w, TRUE);
	gtk_widget_set_app_paintable(w, TRUE);
	G_GNUC_BEGIN_IGNORE_DEPRECATIONS
	gtk_widget_set_double_buffered(w, FALSE);
	G_GNUC_END_IGNORE_DEPRECATIONS
	gtk_widget_add_events(w,
	    GDK_SCROLL_MASK | GDK_SMOOTH_SCROLL_MASK | GDK_BUTTON_PRESS_MASK
	        | GDK_BUTTON_RELEASE_MASK | GDK_POINTER_MOTION_MASK
	        | GDK_KEY_PRESS_MASK);
	gtk_widget_set_size_request(w, 300, 300);
	g_signal_connect_after(
	    w, "realize", G_CALLBACK(realize_after_cb), NULL);
}

GtkWidget *
dedit_surface_view_new(void)
{
	return g_object_new(DEDIT_TYPE_SURFACE_VIEW, NULL);
}
