/* bench-editor.c - slider to both panes: how long the editor takes from
 * a parameter change to a new tessellation drawn in the domain pane and
 * the 3D pane, for a surface of about 50k triangles, against the library
 * alone (triangulation + mapping on the calling thread) in the same run.
 * Two cases: headless (the document, the domain painter on a cairo
 * image, libtrim's offscreen renderer, one after the other), and the
 * real window under its own Xvfb: the SRT slider's adjustment moves, and
 * the clock stops when both panes have drawn that tessellation and the
 * X server has done the drawing.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <cairo.h>
#include <trim/trim-ext.h>

#include "dedit-application.h"
#include "dedit-document.h"
#include "dedit-domain-view.h"
#include "dedit-window.h"
#include "gui-harness.h"

/* The sanitizer settings (fontconfig's caches) come with gui-harness.c. */

#define TARGET_TRIANGLES 50000
#define PANE 700
#define RUNS 15

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

static double
median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof(*v), cmp_double);
	return v[n / 2];
}

static int
triangles_at(DeditDocument *doc, double srt)
{
	DeditParams p = *dedit_document_get_params(doc);

	p.sub = _TRIM_ADAPTIVE;
	p.srt = srt;
	dedit_document_set_params(doc, &p);
	dedit_document_wait(doc);
	const DeditTess *t = dedit_document_get_tess(doc);
	return t && t->tsurf ? t->ntriangles : -1;
}

/* The SRT whose mesh has about TARGET_TRIANGLES triangles. */
static double
find_srt(DeditDocument *doc)
{
	double lo = log10(dedit_document_get_geometry(doc)->diag) - 6;
	double hi = lo + 5.5;

	for (int i = 0; i < 24; i++) {
		double mid = 0.5 * (lo + hi);
		int n = triangles_at(doc, pow(10, mid));
		if (n < 0 || n > TARGET_TRIANGLES)
			lo = mid;
		else
			hi = mid;
	}
	return pow(10, lo);
}

static double dom_ms[RUNS], ren_ms[RUNS], tes_ms[RUNS];

static double
ms_since(gint64 t0)
{
	return (double)(g_get_monotonic_time() - t0) / 1000.0;
}

static void
draw_panes(
    DeditDocument *doc, cairo_surface_t *img, Trim_offscreen_t *off, int run)
{
	gint64 t0 = g_get_monotonic_time();
	const DeditTess *t = dedit_document_get_tess(doc);
	cairo_t *cr = cairo_create(img);
	Trimmed_surface_t *vt[1] = { t->tsurf };
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view = { { 0, 0, 0 }, { 0, 0, 0 }, 0, 0, 0, 0, 0 };
	const Bbox_t *bb = &t->geom->bbox;

	dedit_domain_paint(doc, cr, PANE, PANE);
	cairo_destroy(cr);
	cairo_surface_flush(img);
	dom_ms[run] = ms_since(t0);
	t0 = g_get_monotonic_time();
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	vis.mode = _TRIM_GOURAUD;
	view.r = 0.5 * t->geom->diag;
	view.cs.x = 0.5 * (bb->xmin + bb->xmax);
	view.cs.y = 0.5 * (bb->ymin + bb->ymax);
	view.cs.z = 0.5 * (bb->zmin + bb->zmax);
	view.cop = view.cs;
	view.cop.x += 2 * view.r;
	view.cop.z += view.r;
	view.di = sqrt(5.0) * view.r;
	view.da = 0.5 * view.di;
	Trim_offscreen_clear(off, 0, 0, 0);
	Trim_offscreen_render(off, &vis, &attr, vt, 1, &view);
	ren_ms[run] = ms_since(t0);
}

/* ------------------------------------------------------------------
 * The window
 * ---------------------------------------------------------------- */

static guint domain_gen, surface_gen;
static gint64 domain_at, surface_at; /* when they drew */
static int domain_draws, surface_draws;

static void
domain_drawn_cb(DeditDomainView *v, guint gen, gpointer data)
{
	if (gen != domain_gen)
		domain_at = g_get_monotonic_time();
	domain_draws++;
	domain_gen = gen;
}

static void
surface_drawn_cb(DeditSurfaceView *v, guint gen, gpointer data)
{
	if (gen != surface_gen)
		surface_at = g_get_monotonic_time();
	surface_draws++;
	surface_gen = gen;
}

/* Let the main loop run for ms: each change starts from an idle window,
 * not from inside the frame clock's wait after the previous frame. */
static void
idle_ms(int ms)
{
	gint64 end = g_get_monotonic_time() + 1000 * (gint64)ms;

	while (g_get_monotonic_time() < end) {
		while (g_main_context_iteration(NULL, FALSE))
			;
		g_usleep(1000);
	}
}

static gint64 slide_t0;

/* Move the slider to value; run until both panes drew the result. */
static double
slide(DeditWindow *win, double value)
{
	DeditDocument *doc = dedit_window_get_document(win);
	GdkDisplay *dpy = gtk_widget_get_display(GTK_WIDGET(win));
	gint64 t0 = slide_t0 = g_get_monotonic_time();
	guint req;

	gtk_adjustment_set_value(dedit_window_get_srt_adjustment(win), value);
	req = dedit_document_get_requested(doc);
	while (dedit_document_is_busy(doc) || domain_gen != req
	    || surface_gen != req)
		g_main_context_iteration(NULL, TRUE);
	gdk_display_sync(dpy);
	return ms_since(t0);
}

static int
window_triangles(DeditWindow *win, double value)
{
	const DeditTess *t;

	slide(win, value);
	t = dedit_document_get_tess(dedit_window_get_document(win));
	return t && t->tsurf ? t->ntriangles : -1;
}

/* The slider position whose mesh has about TARGET_TRIANGLES triangles. */
static double
window_find(DeditWindow *win)
{
	GtkAdjustment *adj = dedit_window_get_srt_adjustment(win);
	double lo = gtk_adjustment_get_lower(adj);
	double hi = gtk_adjustment_get_upper(adj);

	for (int i = 0; i < 20; i++) {
		double mid = 0.5 * (lo + hi);
		int n = window_triangles(win, mid);
		if (n < 0 || n > TARGET_TRIANGLES)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

/* The pointer moves over the domain: the median draw of the pane, which
 * composites its cached frame and the cross. */
static double
hover_ms(DeditWindow *win)
{
	DeditDomainView *dv = dedit_window_get_domain_view(win);
	GtkWidget *w = GTK_WIDGET(dv);
	double v[RUNS];

	for (int i = 0; i < RUNS; i++) {
		GdkEvent *ev = gdk_event_new(GDK_MOTION_NOTIFY);
		ev->motion.window = g_object_ref(gtk_widget_get_window(w));
		ev->motion.x
		    = gtk_widget_get_allocated_width(w) * (0.3 + 0.02 * i);
		ev->motion.y = gtk_widget_get_allocated_height(w) * 0.5;
		gtk_widget_event(w, ev);
		gdk_event_free(ev);
		idle_ms(20);
		v[i] = dedit_domain_view_get_draw_ms(dv);
	}
	return median(v, RUNS);
}

static void
window_report(
    DeditWindow *win, double ml, const double *total, const double *stage[4])
{
	GtkWidget *dv = GTK_WIDGET(dedit_window_get_domain_view(win));
	GtkWidget *sv = GTK_WIDGET(dedit_window_get_surface_view(win));
	double v[RUNS], me;
	const DeditTess *t
	    = dedit_document_get_tess(dedit_window_get_document(win));

	memcpy(v, total, sizeof(v));
	me = median(v, RUNS);
	printf("%-24s %10d %7.2f %10.2f %11.2f %12.2f\n", "window-slider",
	    t->ntriangles, ml, me, me / ml, me / 16.0);
	/* On a shared machine the best run is closer to a quiet one. */
	printf(
	    "  best run %.2f ms; panes drawn at 60 Hz need <= 16 ms\n", v[0]);
	for (int k = 0; k < 4; k++) {
		memcpy(v, stage[k], sizeof(v));
		v[0] = median(v, RUNS);
		printf(k == 0    ? "  of which: worker and delivery %.2f ms"
		        : k == 1 ? ", domain pane %.2f ms"
		        : k == 2 ? ", 3D pane %.2f ms"
		                 : ", the rest %.2f ms\n",
		    v[0]);
	}
	printf("  panes: domain %dx%d, 3D %dx%d\n",
	    gtk_widget_get_allocated_width(dv),
	    gtk_widget_get_allocated_height(dv),
	    gtk_widget_get_allocated_width(sv),
	    gtk_widget_get_allocated_height(sv));
}

static void
window_bench(const char *path, double ml)
{
	DeditApplication *app = dedit_application_new();
	DeditWindow *win;
	GFile *f = g_file_new_for_path(path);
	double total[RUNS], work[RUNS], dom[RUNS], sur[RUNS], rest[RUNS];
	const double *stage[4] = { work, dom, sur, rest };
	double v1, v2;

	g_application_register(G_APPLICATION(app), NULL, NULL);
	win = dedit_window_new(app);
	gtk_window_set_default_size(GTK_WINDOW(win), 1400, 800);
	g_signal_connect(dedit_window_get_domain_view(win), "drawn",
	    G_CALLBACK(domain_drawn_cb), NULL);
	g_signal_connect(dedit_window_get_surface_view(win), "drawn",
	    G_CALLBACK(surface_drawn_cb), NULL);
	gtk_widget_show(GTK_WIDGET(win));
	if (!dedit_window_open(win, f)) {
		fprintf(stderr, "bench-editor: cannot open %s\n", path);
		exit(1);
	}
	v1 = window_find(win);
	v2 = v1 + log10(1.02);
	for (int i = 0; i < RUNS; i++) {
		const DeditTess *t;
		idle_ms(50);
		if (i > 0 && g_getenv("BENCH_EDITOR_TRACE"))
			fprintf(stderr, "  draws: domain %d, 3D %d\n",
			    domain_draws, surface_draws);
		domain_draws = surface_draws = 0;
		total[i] = slide(win, i % 2 ? v1 : v2);
		t = dedit_document_get_tess(dedit_window_get_document(win));
		work[i] = (double)(t->delivered_at - t->requested_at) / 1000.0;
		dom[i] = dedit_domain_view_get_draw_ms(
		    dedit_window_get_domain_view(win));
		sur[i] = dedit_surface_view_get_render_ms(
		    dedit_window_get_surface_view(win));
		rest[i] = total[i] - work[i] - dom[i] - sur[i];
		if (g_getenv("BENCH_EDITOR_TRACE"))
			fprintf(stderr,
			    "run %d: requested +%.2f delivered +%.2f domain "
			    "drawn +%.2f (%.2f) 3D drawn +%.2f (%.2f) total "
			    "%.2f\n",
			    i, (double)(t->requested_at - slide_t0) / 1e3,
			    (double)(t->delivered_at - slide_t0) / 1e3,
			    (double)(domain_at - slide_t0) / 1e3, dom[i],
			    (double)(surface_at - slide_t0) / 1e3, sur[i],
			    total[i]);
	}
	window_report(win, ml, total, stage);
	printf("  hover redraw of the domain pane: %.2f ms\n", hover_ms(win));
	gtk_widget_destroy(GTK_WIDGET(win));
	g_object_unref(app);
	g_object_unref(f);
}

int
main(int argc, char **argv)
{
	const char *src = getenv("TRIM_SRCDIR");
	char *path = g_build_filename(argc > 1 ? argv[1]
	        : src                          ? src
	                                       : TRIM_SRCDIR,
	    argc > 1 ? NULL
	             : "tests/editor/data/"
	               "wave-islands.tree",
	    NULL);
	DeditDocument *doc;
	cairo_surface_t *img
	    = cairo_image_surface_create(CAIRO_FORMAT_RGB24, PANE, PANE);
	Trim_offscreen_t *off = Trim_offscreen_new(PANE, PANE);
	double lib[RUNS], ed[RUNS], srt, srt2;
	GError *error = NULL;
	int ntri;

	/* The library and the parts run with the editor's memory setting. */
	dedit_keep_freed_memory();
	doc = dedit_document_new();
	if (!dedit_document_load(doc, path, &error)) {
		fprintf(stderr, "bench-editor: %s\n", error->message);
		return 1;
	}
	srt = find_srt(doc);
	srt2 = srt * 1.02;
	ntri = triangles_at(doc, srt);
	for (int i = 0; i < RUNS; i++) {
		/* the library alone, on this thread */
		DeditGeometry *g = dedit_document_get_geometry(doc);
		Trimmed_surface_t *ts = NULL;
		Trim_par_t par;
		gint64 t0 = g_get_monotonic_time();
		Trim_set_params(_TRIM_ADAPTIVE, 0, 0, i % 2 ? srt2 : srt,
		    dedit_document_get_params(doc)->crt, &par);
		if (Trim_triangulation(g->tnurbs, &par, &ts) == 0)
			Trim_new_surface(g->tnurbs->nurbs, ts);
		lib[i] = (double)(g_get_monotonic_time() - t0) / 1000.0;
		Trim_delete_surface(ts);
		/* the editor: worker, delivery, both panes drawn */
		DeditParams p = *dedit_document_get_params(doc);
		p.srt = i % 2 ? srt : srt2;
		t0 = g_get_monotonic_time();
		dedit_document_set_params(doc, &p);
		dedit_document_wait(doc);
		tes_ms[i] = ms_since(t0);
		draw_panes(doc, img, off, i);
		ed[i] = (double)(g_get_monotonic_time() - t0) / 1000.0;
	}
	double ml = median(lib, RUNS), me = median(ed, RUNS);
	printf("case                      triangles  lib_ms  editor_ms  "
	       "editor/lib  editor/16ms\n");
	printf("%-24s %10d %7.2f %10.2f %11.2f %12.2f\n", "headless-slider",
	    ntri, ml, me, me / ml, me / 16.0);
	printf("  of which: worker and delivery %.2f ms, domain pane %.2f ms, "
	       "3D pane %.2f ms\n",
	    median(tes_ms, RUNS), median(dom_ms, RUNS), median(ren_ms, RUNS));
	Trim_offscreen_free(off);
	cairo_surface_destroy(img);
	g_object_unref(doc);
	fflush(stdout); /* the server's fork must not copy the buffer */
	if (!harness_server_start("1600x1000x24")) {
		printf("window-slider: skipped, cannot start %s\n", XVFB);
	} else {
		gdk_set_allowed_backends("x11");
		gtk_init(&argc, &argv);
		window_bench(path, ml);
	}
	g_free(path);
	return 0;
}
