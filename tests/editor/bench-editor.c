/* bench-editor.c - slider to both panes: how long the editor takes from
 * a parameter change to a new tessellation drawn in the domain pane and
 * the 3D pane, for a surface of about 50k triangles, against the library
 * alone (triangulation + mapping on the calling thread) in the same run.
 * Headless: the panes are drawn into memory (cairo image, libtrim's
 * offscreen renderer), as the window's fallback path does.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <cairo.h>
#include <trim/trim-ext.h>

#include "dedit-document.h"
#include "dedit-domain-view.h"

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
	DeditDocument *doc = dedit_document_new();
	cairo_surface_t *img
	    = cairo_image_surface_create(CAIRO_FORMAT_RGB24, PANE, PANE);
	Trim_offscreen_t *off = Trim_offscreen_new(PANE, PANE);
	double lib[RUNS], ed[RUNS], srt, srt2;
	GError *error = NULL;
	int ntri;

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
	printf("%-24s %10d %7.2f %10.2f %11.2f %12.2f\n", "slider-to-panes",
	    ntri, ml, me, me / ml, me / 16.0);
	printf("  of which: worker and delivery %.2f ms, domain pane %.2f ms, "
	       "3D pane %.2f ms\n",
	    median(tes_ms, RUNS), median(dom_ms, RUNS), median(ren_ms, RUNS));
	Trim_offscreen_free(off);
	cairo_surface_destroy(img);
	g_object_unref(doc);
	g_free(path);
	return 0;
}
