/* dedit-domain-view.c - the parametric domain drawn with cairo.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Layers, bottom to top: the unit square and the active region, grid
 * iso-lines with the knot lines marked, the triangulation, the trimming
 * loops coloured by tree level, the sampled trim points, the grid edges
 * that broke the one-crossing rule, the hover cross, and the legend.
 * The same painter serves the screen and the PNG/SVG/PDF exports; on
 * raster targets the dense layers (grid, mesh, trim points) are masks
 * made by hand (dedit-domain-raster.c), on SVG and PDF cairo strokes.
 * The screen caches what a slider leaves alone and takes the masks the
 * worker made beside the mapping (dedit-document.c), so a new
 * tessellation costs the main thread a few composites.
 */
#include "config.h"

#include <math.h>
#include <string.h>

#include <glib/gi18n.h>
#include <trim/trim-eval.h>

#include "dedit-domain-private.h"
#include "dedit-domain-raster.h"
#include "dedit-input.h"
#include "model/dedit-model.h"

enum { SIGNAL_HOVER, SIGNAL_DRAWN, N_SIGNALS };
static guint signals[N_SIGNALS];

G_DEFINE_TYPE(DeditDomainView, dedit_domain_view, GTK_TYPE_DRAWING_AREA)

#define N_LEVEL_COLOURS 6
static const double level_rgb[N_LEVEL_COLOURS][3] = {
	{ 0.10, 0.35, 0.80 }, /* level 1 */
	{ 0.85, 0.15, 0.15 }, /* level 2 */
	{ 0.10, 0.60, 0.20 }, /* level 3 */
	{ 0.80, 0.45, 0.00 }, /* level 4 */
	{ 0.55, 0.20, 0.70 }, /* level 5 */
	{ 0.00, 0.55, 0.60 }, /* level 6 and deeper */
};

/* ------------------------------------------------------------------
 * Geometry helpers
 * ---------------------------------------------------------------- */

double *
dedit_loop_polyline(const Trimming_curve_t *c, int *n)
{
	double *xy;

	if (!c->nurbs) {
		*n = c->num_vertices;
		xy = g_new(double, 2 * (size_t)(*n > 0 ? *n : 1));
		for (int i = 0; i < *n; i++) {
			xy[2 * i] = c->vertices[i + 1].x;
			xy[2 * i + 1] = c->vertices[i + 1].y;
		}
		return xy;
	}
	const nurbs_curve *nc = c->nurbs;
	*n = 32 * nc->ncp;
	xy = g_new(double, 2 * (size_t)*n);
	for (int i = 0; i < *n; i++) {
		point_r2 p;
		Trim_curve_eval(nc, (double)i / *n, &p, NULL);
		xy[2 * i] = p.x;
		xy[2 * i + 1] = p.y;
	}
	return xy;
}

static gboolean
loop_contains(const Trimming_curve_t *c, double u, double v)
{
	int n;
	double *xy = dedit_loop_polyline(c, &n);
	gboolean in = FALSE;

	for (int i = 0, j = n - 1; i < n; j = i++) {
		double xi = xy[2 * i], yi = xy[2 * i + 1];
		double xj = xy[2 * j], yj = xy[2 * j + 1];
		if ((yi > v) != (yj > v)
		    && u < (xj - xi) * (v - yi) / (yj - yi) + xi)
			in = !in;
	}
	g_free(xy);
	return in;
}

gboolean
dedit_region_classify(const Trimmed_nurbs_t *tn, double u, double v, int *depth)
{
	const Trimming_tree_t *level = &tn->tree;
	gboolean active = tn->tree.holes;

	*depth = 0;
	if (u < 0 || u > 1 || v < 0 || v > 1)
		return FALSE;
	for (;;) {
		const Trimming_curve_t *inside = NULL;
		for (int i = 1; i <= level->ncurves && !inside; i++)
			if (loop_contains(&level->curves[i], u, v))
				inside = &level->curves[i];
		if (!inside)
			return active;
		active = !active;
		(*depth)++;
		level = &inside->sub;
	}
}

/* TRUE if the loops at depth d (1 = the root's) enclose active area. */
static gboolean
level_encloses_active(const Trimmed_nurbs_t *tn, int d)
{
	gboolean holes = tn->tree.holes;

	if ((d - 1) % 2)
		holes = !holes;
	return !holes;
}

static const char *
loop_kind(const Trimmed_nurbs_t *tn, int d)
{
	if (!level_encloses_active(tn, d))
		return _("hole");
	return d == 1 ? _("outer boundary") : _("island");
}

const char *
dedit_region_name(const Trimmed_nurbs_t *tn, gboolean active, int depth)
{
	if (depth == 0)
		return active ? _("active (no trim around)")
		              : _("removed (outside every boundary)");
	if (!active)
		return _("removed (inside a hole)");
	return depth == 1 ? _("active (inside an outer boundary)")
	                  : _("active (on an island)");
}

/* ------------------------------------------------------------------
 * Painting
 * ---------------------------------------------------------------- */

void
dedit_domain_to_dev(const Xform *x, double u, double v, double *dx, double *dy)
{
	*dx = x->ox + u * x->s;
	*dy = x->oy - v * x->s;
}

static void
loop_path(cairo_t *cr, const Xform *x, const Trimming_curve_t *c)
{
	int n;
	double *xy = dedit_loop_polyline(c, &n), dx, dy;

	for (int i = 0; i < n; i++) {
		dedit_domain_to_dev(x, xy[2 * i], xy[2 * i + 1], &dx, &dy);
		if (i == 0)
			cairo_move_to(cr, dx, dy);
		else
			cairo_line_to(cr, dx, dy);
	}
	if (n > 0)
		cairo_close_path(cr);
	g_free(xy);
}

static void
tree_path(cairo_t *cr, const Xform *x, const Trimming_tree_t *t)
{
	for (int i = 1; i <= t->ncurves; i++) {
		loop_path(cr, x, &t->curves[i]);
		tree_path(cr, x, &t->curves[i].sub);
	}
}

static void
paint_square(cairo_t *cr, const Xform *x, const Trimmed_nurbs_t *tn)
{
	cairo_save(cr);
	cairo_rectangle(cr, x->ox, x->oy - x->s, x->s, x->s);
	cairo_set_source_rgb(cr, 0.97, 0.97, 0.97);
	cairo_fill(cr);
	/* Even-odd over every loop is exactly the alternating tree. */
	if (tn) {
		if (tn->tree.holes)
			cairo_rectangle(cr, x->ox, x->oy - x->s, x->s, x->s);
		tree_path(cr, x, &tn->tree);
		cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
		cairo_set_source_rgb(cr, 0.80, 0.88, 0.98);
		cairo_fill(cr);
	}
	cairo_rectangle(cr, x->ox, x->oy - x->s, x->s, x->s);
	cairo_set_line_width(cr, 1.5 * x->px);
	cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
	cairo_stroke(cr);
	cairo_restore(cr);
}

/* Distinct interior knots of one direction, normalised to [0, 1]. */
static int
knot_lines(const REAL *k, int deg, int ncp, double *out, int max)
{
	double a = k[deg + 1], b = k[ncp + 1];
	int n = 0;

	for (int i = deg + 2; i <= ncp && n < max && b > a; i++)
		if (k[i] > k[i - 1] && k[i] < b)
			out[n++] = (k[i] - a) / (b - a);
	return n;
}

static void
paint_knots(cairo_t *cr, const Xform *x, const nurbs_surface *s)
{
	double ku[512], kv[512], d0, d1, e0, e1;
	int nu = knot_lines(s->ku, s->degu, s->ncpu, ku, 512);
	int nv = knot_lines(s->kv, s->degv, s->ncpv, kv, 512);
	double dash[2] = { 0.1 * x->px, 4 * x->px };

	cairo_save(cr);
	cairo_set_source_rgb(cr, 0.25, 0.25, 0.25);
	cairo_set_line_width(cr, 1.5 * x->px);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	cairo_set_dash(cr, dash, 2, 0);
	for (int i = 0; i < nu; i++) {
		dedit_domain_to_dev(x, ku[i], 0, &d0, &e0);
		dedit_domain_to_dev(x, ku[i], 1, &d1, &e1);
		cairo_move_to(cr, d0, e0);
		cairo_line_to(cr, d1, e1);
	}
	for (int i = 0; i < nv; i++) {
		dedit_domain_to_dev(x, 0, kv[i], &d0, &e0);
		dedit_domain_to_dev(x, 1, kv[i], &d1, &e1);
		cairo_move_to(cr, d0, e0);
		cairo_line_to(cr, d1, e1);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
}

/* ------------------------------------------------------------------
 * Dense layers: on a raster target the grid and the mesh go through
 * hand-made masks (dedit-domain-raster.c), on SVG and PDF through
 * cairo's vector strokes.
 * ---------------------------------------------------------------- */

/* An A8 mask covering cr's image target in device pixels, cleared, with
 * the view in those pixels in *rx and one user unit in device pixels in
 * *dev; NULL for vector targets and rotated or skewed matrices.  reuse
 * (may be NULL) is taken when it has the right size. */
static cairo_surface_t *
raster_mask(cairo_t *cr, const Xform *x, cairo_surface_t *reuse,
    struct dedit_raster_xform *rx, double *dev)
{
	cairo_surface_t *target = cairo_get_target(cr);
	cairo_matrix_t m;
	double dsx, dsy;
	int w, h;

	cairo_get_matrix(cr, &m);
	if (cairo_surface_get_type(target) != CAIRO_SURFACE_TYPE_IMAGE
	    || m.xy != 0 || m.yx != 0 || m.xx != m.yy || !(m.xx > 0))
		return NULL;
	cairo_surface_get_device_scale(target, &dsx, &dsy);
	w = cairo_image_surface_get_width(target);
	h = cairo_image_surface_get_height(target);
	if (dsx != dsy || w < 1 || h < 1)
		return NULL;
	*dev = dsx * m.xx;
	rx->ox = dsx * (m.xx * x->ox + m.x0);
	rx->oy = dsx * (m.yy * x->oy + m.y0);
	rx->s = *dev * x->s;
	if (reuse && cairo_image_surface_get_width(reuse) == w
	    && cairo_image_surface_get_height(reuse) == h) {
		dedit_raster_clear(reuse);
		cairo_surface_set_device_scale(reuse, dsx, dsy);
		return cairo_surface_reference(reuse);
	}
	reuse = cairo_image_surface_create(CAIRO_FORMAT_A8, w, h);
	cairo_surface_set_device_scale(reuse, dsx, dsy);
	return reuse;
}

/* Paint the current source through mask, which covers the target. */
static void
paint_mask(cairo_t *cr, cairo_surface_t *mask)
{
	cairo_save(cr);
	cairo_identity_matrix(cr);
	cairo_mask_surface(cr, mask, 0, 0);
	cairo_restore(cr);
	cairo_surface_destroy(mask);
}

/* premade: the worker's mask for this target, or NULL. */
/* A mask the worker made in the target's device pixels: it gets the
 * target's device scale (HiDPI), so one mask pixel is one device pixel. */
static void
paint_premade(cairo_t *cr, cairo_surface_t *mask)
{
	double sx, sy;

	cairo_surface_get_device_scale(cairo_get_target(cr), &sx, &sy);
	cairo_surface_set_device_scale(mask, sx, sy);
	paint_mask(cr, cairo_surface_reference(mask));
}

static void
paint_grid(cairo_t *cr, const Xform *x, const Grid_par_t *g,
    cairo_surface_t *scratch, cairo_surface_t *premade)
{
	struct dedit_raster_xform rx;
	double d0, d1, e0, e1, dev;
	double spacing = x->s / MAX(MAX(g->nu, g->nv), 1);
	cairo_surface_t *mask;

	cairo_save(cr);
	cairo_set_source_rgba(
	    cr, 0.35, 0.35, 0.35, CLAMP(spacing / 12.0, 0.15, 0.55));
	if (premade) {
		paint_premade(cr, premade);
		cairo_restore(cr);
		return;
	}
	mask = raster_mask(cr, x, scratch, &rx, &dev);
	if (mask) {
		dedit_raster_grid(
		    mask, &rx, g->u, g->nu, g->v, g->nv, 0.7 * x->px * dev);
		paint_mask(cr, mask);
		cairo_restore(cr);
		return;
	}
	cairo_set_line_width(cr, 0.7 * x->px);
	for (int i = 1; i <= g->nu; i++) {
		dedit_domain_to_dev(x, g->u[i], 0, &d0, &e0);
		dedit_domain_to_dev(x, g->u[i], 1, &d1, &e1);
		cairo_move_to(cr, d0, e0);
		cairo_line_to(cr, d1, e1);
	}
	for (int i = 1; i <= g->nv; i++) {
		dedit_domain_to_dev(x, 0, g->v[i], &d0, &e0);
		dedit_domain_to_dev(x, 1, g->v[i], &d1, &e1);
		cairo_move_to(cr, d0, e0);
		cairo_line_to(cr, d1, e1);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
}

/* Raster targets get one-pixel edges (each drawn once when the document
 * listed them) through a mask: cairo's stroker takes tens of ms for a
 * 50k-triangle mesh, this one or two. */
static gboolean
paint_triangulation_fast(
    cairo_t *cr, const Xform *x, const DeditTess *t, cairo_surface_t *scratch)
{
	const Trimmed_surface_t *ts = t->tsurf;
	struct dedit_raster_xform rx;
	cairo_surface_t *mask;
	const int *edges;
	double dev;
	int n;

	mask = raster_mask(cr, x, scratch, &rx, &dev);
	if (!mask)
		return FALSE;
	edges = dedit_tess_edges(t, &n);
	if (edges)
		dedit_raster_edges(mask, &rx, ts->domain.pt, edges, n);
	else
		dedit_raster_polygons(
		    mask, &rx, ts->domain.pt, ts->domain.pol, ts->npol);
	paint_mask(cr, mask);
	return TRUE;
}

static void
paint_triangulation(cairo_t *cr, const Xform *x, const DeditTess *tess,
    cairo_surface_t *scratch, cairo_surface_t *premade)
{
	const Trimmed_surface_t *t = tess->tsurf;
	double dx, dy;
	/* Dense meshes would paint the square solid: fade their edges by the
	 * number of triangles per square pixel of the domain. */
	double density = t->npol / MAX(x->s * x->s, 1.0);
	double alpha = CLAMP(0.02 / MAX(density, 1e-9), 0.12, 0.6);

	cairo_save(cr);
	cairo_set_source_rgba(cr, 0.05, 0.15, 0.35, alpha);
	if (premade) {
		paint_premade(cr, premade);
		cairo_restore(cr);
		return;
	}
	if (paint_triangulation_fast(cr, x, tess, scratch)) {
		cairo_restore(cr);
		return;
	}
	cairo_set_line_width(cr, 0.5 * x->px);
	for (int i = 1; i <= t->npol; i++) {
		const int *p = t->domain.pol[i];
		int n = p[3] ? 4 : 3;
		for (int k = 0; k < n; k++) {
			const point_r2 *q = &t->domain.pt[p[k]];
			dedit_domain_to_dev(x, q->x, q->y, &dx, &dy);
			if (k == 0)
				cairo_move_to(cr, dx, dy);
			else
				cairo_line_to(cr, dx, dy);
		}
		cairo_close_path(cr);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
}

static void
paint_tree(cairo_t *cr, const Xform *x, const Trimmed_nurbs_t *tn,
    const Trimming_tree_t *t, int depth)
{
	const double *rgb = level_rgb[MIN(depth, N_LEVEL_COLOURS) - 1];
	double dash[2] = { 5 * x->px, 3 * x->px };

	for (int i = 1; i <= t->ncurves; i++) {
		cairo_save(cr);
		loop_path(cr, x, &t->curves[i]);
		cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
		cairo_set_line_width(cr, 2.0 * x->px);
		if (!level_encloses_active(tn, depth))
			cairo_set_dash(cr, dash, 2, 0);
		cairo_stroke(cr);
		cairo_restore(cr);
		paint_tree(cr, x, tn, &t->curves[i].sub, depth + 1);
	}
}

/* The trim points of the tessellation (found by the document); premade:
 * the worker's mask of them for this target, or NULL. */
static void
paint_trim_points(
    cairo_t *cr, const Xform *x, const DeditTess *t, cairo_surface_t *premade)
{
	double dx, dy, r = 1.3 * x->px;

	cairo_save(cr);
	cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
	if (premade) {
		paint_premade(cr, premade);
		cairo_restore(cr);
		return;
	}
	for (int i = 0; i < t->ntrim; i++) {
		dedit_domain_to_dev(
		    x, t->trim[2 * i], t->trim[2 * i + 1], &dx, &dy);
		cairo_rectangle(cr, dx - r, dy - r, 2 * r, 2 * r);
	}
	cairo_fill(cr);
	cairo_restore(cr);
}

static void
paint_bad_edges(cairo_t *cr, const Xform *x, const DeditTess *t)
{
	double d0, e0, d1, e1;

	cairo_save(cr);
	cairo_set_source_rgb(cr, 0.95, 0.0, 0.75);
	cairo_set_line_width(cr, 4.0 * x->px);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	for (int i = 0; i < t->nbad; i++) {
		dedit_domain_to_dev(
		    x, t->bad[4 * i], t->bad[4 * i + 1], &d0, &e0);
		dedit_domain_to_dev(
		    x, t->bad[4 * i + 2], t->bad[4 * i + 3], &d1, &e1);
		cairo_move_to(cr, d0, e0);
		cairo_line_to(cr, d1, e1);
	}
	cairo_stroke(cr);
	cairo_restore(cr);
}

static int
tree_depth(const Trimming_tree_t *t)
{
	int d = 0;

	for (int i = 1; i <= t->ncurves; i++)
		d = MAX(d, 1 + tree_depth(&t->curves[i].sub));
	return d;
}

/* One line of the legend: a stroke sample and its text. */
static void
legend_entry(cairo_t *cr, double y, double scale, const double *rgb,
    const double *dash, double width, const char *text)
{
	cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
	cairo_set_line_width(cr, width * scale);
	cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
	if (dash) {
		double d[2] = { dash[0] * scale, dash[1] * scale };
		cairo_set_dash(cr, d, 2, 0);
	}
	cairo_move_to(cr, 10 * scale, y + 6 * scale);
	cairo_line_to(cr, 34 * scale, y + 6 * scale);
	cairo_stroke(cr);
	cairo_set_dash(cr, NULL, 0, 0);
	cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
	cairo_move_to(cr, 40 * scale, y + 10 * scale);
	cairo_show_text(cr, text);
}

static int
legend_lines(const Trimmed_nurbs_t *tn, const DeditTess *t)
{
	return MIN(tree_depth(&tn->tree), N_LEVEL_COLOURS) + 1
	    + (t && t->nbad ? 1 : 0);
}

/* The legend, in device units at the top left. */
static void
paint_legend(
    cairo_t *cr, const Trimmed_nurbs_t *tn, const DeditTess *t, double scale)
{
	static const double hole_dash[2] = { 4, 2 }, knot_dash[2] = { 0.1, 3 };
	static const double knot_rgb[3] = { 0.25, 0.25, 0.25 };
	static const double bad_rgb[3] = { 0.95, 0.0, 0.75 };
	int depth = MIN(tree_depth(&tn->tree), N_LEVEL_COLOURS);
	double y = 8 * scale, lh = 16 * scale;

	cairo_save(cr);
	cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
	cairo_rectangle(cr, 4 * scale, 4 * scale, 200 * scale,
	    (legend_lines(tn, t) * 16 + 8) * scale);
	cairo_fill(cr);
	cairo_select_font_face(
	    cr, "Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, 11 * scale);
	for (int d = 1; d <= depth; d++, y += lh) {
		char *text
		    = g_strdup_printf(_("Level %d: %s"), d, loop_kind(tn, d));
		legend_entry(cr, y, scale, level_rgb[d - 1],
		    level_encloses_active(tn, d) ? NULL : hole_dash, 2, text);
		g_free(text);
	}
	legend_entry(cr, y, scale, knot_rgb, knot_dash, 1.5, _("knot line"));
	y += lh;
	if (t && t->nbad)
		legend_entry(cr, y, scale, bad_rgb, NULL, 4,
		    _("grid edge crossing a trim twice"));
	cairo_restore(cr);
}

static void
paint_hover(cairo_t *cr, const Xform *x, double u, double v)
{
	double dx, dy, r = 7 * x->px;

	dedit_domain_to_dev(x, u, v, &dx, &dy);
	cairo_save(cr);
	cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
	cairo_set_line_width(cr, 1.2 * x->px);
	cairo_move_to(cr, dx - r, dy);
	cairo_line_to(cr, dx + r, dy);
	cairo_move_to(cr, dx, dy - r);
	cairo_line_to(cr, dx, dy + r);
	cairo_stroke(cr);
	cairo_restore(cr);
}

/* A line of text in the middle of the square. */
static void
paint_note(cairo_t *cr, const Xform *x, const char *text)
{
	cairo_text_extents_t ext;

	cairo_save(cr);
	cairo_select_font_face(
	    cr, "Sans", CAIRO_FONT_SLANT_ITALIC, CAIRO_FONT_WEIGHT_NORMAL);
	cairo_set_font_size(cr, 14 * x->px);
	cairo_text_extents(cr, text, &ext);
	cairo_move_to(
	    cr, x->ox + 0.5 * x->s - 0.5 * ext.width, x->oy - 0.5 * x->s);
	cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
	cairo_show_text(cr, text);
	cairo_restore(cr);
}

static void
paint_all(DeditDocument *doc, cairo_t *cr, const Xform *x, double scale,
    const double *hover)
{
	const DeditTess *t = doc ? dedit_document_get_tess(doc) : NULL;
	/* The loops as they are now (an edit is drawn at once), the mesh as
	 * the worker last made it. */
	DeditGeometry *g = doc ? dedit_document_get_geometry(doc) : NULL;
	const Trimmed_nurbs_t *tn = g ? g->tnurbs : NULL;

	paint_square(cr, x, tn);
	if (t && t->tsurf && t->tsurf->grid)
		paint_grid(cr, x, t->tsurf->grid, NULL, NULL);
	if (tn)
		paint_knots(cr, x, tn->nurbs);
	if (t && t->tsurf && tn)
		paint_triangulation(cr, x, t, NULL, NULL);
	if (t && t->ntrim)
		paint_trim_points(cr, x, t, NULL);
	if (tn)
		paint_tree(cr, x, tn, &tn->tree, 1);
	if (t && t->nbad)
		paint_bad_edges(cr, x, t);
	if (hover)
		paint_hover(cr, x, hover[0], hover[1]);
	if (tn)
		paint_legend(cr, tn, t, scale);
	if (g && g->mesh)
		paint_note(cr, x, _("A mesh has no parametric domain."));
}

void
dedit_domain_view_xform(DeditDomainView *view, Xform *x)
{
	int w = gtk_widget_get_allocated_width(GTK_WIDGET(view));
	int h = gtk_widget_get_allocated_height(GTK_WIDGET(view));
	double base = 0.92 * MIN(w, h);

	x->s = base * view->zoom;
	x->ox = 0.5 * w - 0.5 * x->s + view->pan_x;
	x->oy = 0.5 * h + 0.5 * x->s + view->pan_y;
	x->px = 1.0;
}

/* ------------------------------------------------------------------
 * The screen: layers the slider does not change (background, square,
 * active fills; knot lines; loops and legend) are cached per geometry,
 * view and size; the frame (those plus grid, mesh and trim points) per
 * tessellation.  A slider change repaints the frame from the caches and
 * two masks; hover and the editing overlay only composite the frame.
 * ---------------------------------------------------------------- */

struct layer_key {
	DeditGeometry *geom; /* a reference */
	int w, h, sf, legend;
	gboolean bad;
	double ox, oy, s;
};

struct _DeditDomainLayers {
	struct layer_key key;
	cairo_surface_t *base, *knots, *over, *frame, *scratch;
	guint frame_gen; /* tessellation in the frame, 0: none */
	gboolean frame_ok;
};

static void
layers_drop(DeditDomainLayers *l)
{
	g_clear_pointer(&l->base, cairo_surface_destroy);
	g_clear_pointer(&l->knots, cairo_surface_destroy);
	g_clear_pointer(&l->over, cairo_surface_destroy);
	g_clear_pointer(&l->frame, cairo_surface_destroy);
	g_clear_pointer(&l->key.geom, dedit_geometry_unref);
	l->frame_ok = FALSE;
}

void
dedit_domain_layers_free(DeditDomainLayers *l)
{
	if (!l)
		return;
	layers_drop(l);
	g_clear_pointer(&l->scratch, cairo_surface_destroy);
	g_free(l);
}

/* A transparent (or opaque, RGB24) image of the pane in device pixels,
 * drawn in the pane's units; *cr to paint it. */
static cairo_surface_t *
layer_new(const struct layer_key *k, cairo_format_t format, cairo_t **cr)
{
	cairo_surface_t *s
	    = cairo_image_surface_create(format, k->w * k->sf, k->h * k->sf);

	cairo_surface_set_device_scale(s, k->sf, k->sf);
	*cr = cairo_create(s);
	return s;
}

static void
layers_make(DeditDomainLayers *l, const Xform *x, const Trimmed_nurbs_t *tn,
    const DeditTess *t)
{
	cairo_t *cr;

	l->base = layer_new(&l->key, CAIRO_FORMAT_RGB24, &cr);
	cairo_set_source_rgb(cr, 0.78, 0.79, 0.80);
	cairo_paint(cr);
	paint_square(cr, x, tn);
	cairo_destroy(cr);
	if (!tn)
		return;
	l->knots = layer_new(&l->key, CAIRO_FORMAT_ARGB32, &cr);
	paint_knots(cr, x, tn->nurbs);
	cairo_destroy(cr);
	l->over = layer_new(&l->key, CAIRO_FORMAT_ARGB32, &cr);
	paint_tree(cr, x, tn, &tn->tree, 1);
	/* Bad edges go over the loops and under the legend. */
	if (!l->key.bad)
		paint_legend(cr, tn, t, 1.0);
	cairo_destroy(cr);
}

static void
paint_layer(cairo_t *cr, cairo_surface_t *layer)
{
	if (!layer)
		return;
	cairo_set_source_surface(cr, layer, 0, 0);
	cairo_paint(cr);
}

/* The placement of the frame in device pixels, as the worker sees it. */
static void
raster_view(const struct layer_key *k, const Xform *x, DeditRasterView *rv)
{
	memset(rv, 0, sizeof(*rv));
	rv->w = k->w * k->sf;
	rv->h = k->h * k->sf;
	rv->ox = k->sf * x->ox;
	rv->oy = k->sf * x->oy;
	rv->s = k->sf * x->s;
	rv->grid_width = 0.7 * x->px * k->sf;
	rv->point_size = 1.3 * x->px * k->sf;
}

static gboolean
raster_view_equal(const DeditRasterView *a, const DeditRasterView *b)
{
	return a->w == b->w && a->h == b->h && a->ox == b->ox && a->oy == b->oy
	    && a->s == b->s && a->grid_width == b->grid_width
	    && a->point_size == b->point_size;
}

/* premade: t's masks were made for this frame. */
static void
frame_make(DeditDomainLayers *l, const Xform *x, const DeditGeometry *g,
    const DeditTess *t, gboolean premade)
{
	const Trimmed_nurbs_t *tn = g ? g->tnurbs : NULL;
	cairo_t *cr;

	if (!l->frame)
		l->frame = layer_new(&l->key, CAIRO_FORMAT_RGB24, &cr);
	else
		cr = cairo_create(l->frame);
	paint_layer(cr, l->base);
	if (t && t->tsurf && t->tsurf->grid)
		paint_grid(cr, x, t->tsurf->grid, l->scratch,
		    premade ? t->grid_mask : NULL);
	paint_layer(cr, l->knots);
	/* The tessellation may still be that of the last document (a mesh,
	 * with no domain) while g is already the new one: what is painted
	 * goes by the tessellation's own geometry. */
	if (t && t->tsurf && t->tsurf->domain.pt && t->geom && t->geom->tnurbs)
		paint_triangulation(
		    cr, x, t, l->scratch, premade ? t->mesh_mask : NULL);
	if (t && t->ntrim)
		paint_trim_points(cr, x, t, premade ? t->trim_mask : NULL);
	paint_layer(cr, l->over);
	if (t && t->nbad) {
		paint_bad_edges(cr, x, t);
		if (tn)
			paint_legend(cr, tn, t, 1.0);
	}
	if (g && g->mesh)
		paint_note(cr, x, _("A mesh has no parametric domain."));
	cairo_destroy(cr);
	l->frame_gen = t ? t->generation : 0;
	l->frame_ok = TRUE;
}

static gboolean
key_equal(const struct layer_key *a, const struct layer_key *b)
{
	return a->geom == b->geom && a->w == b->w && a->h == b->h
	    && a->sf == b->sf && a->legend == b->legend && a->bad == b->bad
	    && a->ox == b->ox && a->oy == b->oy && a->s == b->s;
}

/* The frame for what the view shows now, remade as little as needed. */
static cairo_surface_t *
view_frame(DeditDomainView *view, const Xform *x, int w, int h)
{
	DeditDomainLayers *l = view->layers;
	const DeditTess *t
	    = view->doc ? dedit_document_get_tess(view->doc) : NULL;
	DeditGeometry *g
	    = view->doc ? dedit_document_get_geometry(view->doc) : NULL;
	const Trimmed_nurbs_t *tn = g ? g->tnurbs : NULL;
	struct layer_key k
	    = { g, w, h, gtk_widget_get_scale_factor(GTK_WIDGET(view)),
		      tn ? legend_lines(tn, t) : 0, t && t->nbad, x->ox, x->oy,
		      x->s };

	DeditRasterView rv;

	if (!l)
		l = view->layers = g_new0(DeditDomainLayers, 1);
	/* The next tessellations are rasterized for this placement. */
	raster_view(&k, x, &rv);
	if (view->doc)
		dedit_document_set_raster_view(view->doc, &rv);
	if (!key_equal(&k, &l->key)) {
		layers_drop(l);
		l->key = k;
		if (g)
			dedit_geometry_ref(g);
		layers_make(l, x, tn, t);
	}
	if (!l->frame_ok || l->frame_gen != (t ? t->generation : 0)) {
		/* One scratch mask of the frame's size serves grid and mesh
		 * (kept: a fresh one per frame costs page faults). */
		if (!l->scratch
		    || cairo_image_surface_get_width(l->scratch) != w * k.sf
		    || cairo_image_surface_get_height(l->scratch) != h * k.sf) {
			g_clear_pointer(&l->scratch, cairo_surface_destroy);
			l->scratch = cairo_image_surface_create(
			    CAIRO_FORMAT_A8, w * k.sf, h * k.sf);
		}
		frame_make(l, x, g, t, t && raster_view_equal(&t->raster, &rv));
	}
	return l->frame;
}

static gboolean
dedit_domain_view_draw(GtkWidget *widget, cairo_t *cr)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);
	int w = gtk_widget_get_allocated_width(widget);
	int h = gtk_widget_get_allocated_height(widget);
	gint64 t0 = g_get_monotonic_time();
	const DeditTess *t;
	Xform x;

	if (w < 1 || h < 1)
		return TRUE;
	dedit_domain_view_xform(view, &x);
	cairo_set_source_surface(cr, view_frame(view, &x, w, h), 0, 0);
	cairo_paint(cr);
	if (view->hover)
		paint_hover(cr, &x, view->hover_u, view->hover_v);
	dedit_domain_edit_paint(view, cr, &x);
	view->draw_ms = (double)(g_get_monotonic_time() - t0) / 1000.0;
	t = view->doc ? dedit_document_get_tess(view->doc) : NULL;
	if (t)
		g_signal_emit(view, signals[SIGNAL_DRAWN], 0, t->generation);
	return TRUE;
}

double
dedit_domain_view_get_draw_ms(DeditDomainView *view)
{
	return view->draw_ms;
}

void
dedit_domain_paint(DeditDocument *doc, cairo_t *cr, int width, int height)
{
	const DeditTess *t = doc ? dedit_document_get_tess(doc) : NULL;
	DeditGeometry *g = t ? t->geom
	    : doc            ? dedit_document_get_geometry(doc)
	                     : NULL;
	double px = MIN(width, height) / 600.0;
	/* A figure keeps the legend clear of the square: room above it. */
	double top = g && g->tnurbs
	    ? (legend_lines(g->tnurbs, t) * 16 + 16) * px
	    : 0.0;
	double base = 0.94 * MIN(width, height - top);
	Xform x;

	x.s = base;
	x.px = px;
	x.ox = 0.5 * width - 0.5 * base;
	x.oy = top + 0.5 * (height - top) + 0.5 * base;
	cairo_save(cr);
	cairo_rectangle(cr, 0, 0, width, height);
	cairo_clip(cr);
	cairo_set_source_rgb(cr, 1, 1, 1);
	cairo_paint(cr);
	paint_all(doc, cr, &x, x.px, NULL);
	cairo_restore(cr);
}

void
dedit_domain_view_paint_export(
    DeditDomainView *view, cairo_t *cr, int width, int height)
{
	dedit_domain_paint(view->doc, cr, width, height);
}

/* ------------------------------------------------------------------
 * Interaction: wheel zooms about the pointer, a drag pans, keys too.
 * ---------------------------------------------------------------- */

static void
zoom_about(DeditDomainView *view, double factor, double px, double py)
{
	int w = gtk_widget_get_allocated_width(GTK_WIDGET(view));
	int h = gtk_widget_get_allocated_height(GTK_WIDGET(view));
	double nz = CLAMP(view->zoom * factor, 0.2, 200.0);
	double cx = 0.5 * w + view->pan_x, cy = 0.5 * h + view->pan_y;

	factor = nz / view->zoom;
	/* Keep the domain point under (px, py) where it is. */
	view->pan_x += (px - cx) * (1 - factor);
	view->pan_y += (py - cy) * (1 - factor);
	view->zoom = nz;
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

void
dedit_domain_view_reset_zoom(DeditDomainView *view)
{
	view->zoom = 1.0;
	view->pan_x = view->pan_y = 0.0;
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

static gboolean
dedit_domain_view_scroll(GtkWidget *widget, GdkEventScroll *ev)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);
	double dy = dedit_scroll_steps(ev);

	if (dy != 0)
		zoom_about(view, pow(1.15, -dy), ev->x, ev->y);
	return TRUE;
}

static gboolean
dedit_domain_view_button_press(GtkWidget *widget, GdkEventButton *ev)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);

	gtk_widget_grab_focus(widget);
	if (dedit_domain_edit_press(view, ev))
		return TRUE;
	if (ev->type == GDK_2BUTTON_PRESS) {
		dedit_domain_view_reset_zoom(view);
		return TRUE;
	}
	view->dragging = TRUE;
	view->drag_x = ev->x;
	view->drag_y = ev->y;
	return TRUE;
}

static gboolean
dedit_domain_view_button_release(GtkWidget *widget, GdkEventButton *ev)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);

	if (!dedit_domain_edit_release(view, ev))
		view->dragging = FALSE;
	return TRUE;
}

static gboolean
dedit_domain_view_motion(GtkWidget *widget, GdkEventMotion *ev)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);
	Xform x;
	gboolean inside;

	if (dedit_domain_edit_motion(view, ev)) {
		/* an edit: no pan */
	} else if (view->dragging) {
		view->pan_x += ev->x - view->drag_x;
		view->pan_y += ev->y - view->drag_y;
		view->drag_x = ev->x;
		view->drag_y = ev->y;
	}
	dedit_domain_view_xform(view, &x);
	view->hover_u = (ev->x - x.ox) / x.s;
	view->hover_v = (x.oy - ev->y) / x.s;
	inside = view->hover_u >= 0 && view->hover_u <= 1 && view->hover_v >= 0
	    && view->hover_v <= 1;
	view->hover = inside;
	g_signal_emit(view, signals[SIGNAL_HOVER], 0, inside, view->hover_u,
	    view->hover_v);
	gtk_widget_queue_draw(widget);
	return TRUE;
}

static gboolean
dedit_domain_view_leave(GtkWidget *widget, GdkEventCrossing *ev)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);

	view->hover = FALSE;
	g_signal_emit(view, signals[SIGNAL_HOVER], 0, FALSE, 0.0, 0.0);
	gtk_widget_queue_draw(widget);
	return FALSE;
}

static gboolean
dedit_domain_view_key_press(GtkWidget *widget, GdkEventKey *ev)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(widget);
	double cx = 0.5 * gtk_widget_get_allocated_width(widget);
	double cy = 0.5 * gtk_widget_get_allocated_height(widget);

	if (dedit_domain_edit_key(view, ev))
		return TRUE;
	switch (ev->keyval) {
	case GDK_KEY_plus:
	case GDK_KEY_KP_Add:
	case GDK_KEY_equal:
		zoom_about(view, 1.25, cx, cy);
		return TRUE;
	case GDK_KEY_minus:
	case GDK_KEY_KP_Subtract:
		zoom_about(view, 0.8, cx, cy);
		return TRUE;
	case GDK_KEY_0:
	case GDK_KEY_KP_0:
	case GDK_KEY_Home:
		dedit_domain_view_reset_zoom(view);
		return TRUE;
	case GDK_KEY_Left:
		view->pan_x += 30;
		break;
	case GDK_KEY_Right:
		view->pan_x -= 30;
		break;
	case GDK_KEY_Up:
		view->pan_y += 30;
		break;
	case GDK_KEY_Down:
		view->pan_y -= 30;
		break;
	default:
		return GTK_WIDGET_CLASS(dedit_domain_view_parent_class)
		    ->key_press_event(widget, ev);
	}
	gtk_widget_queue_draw(widget);
	return TRUE;
}

/* ------------------------------------------------------------------
 * GObject
 * ---------------------------------------------------------------- */

/* Paint the window now instead of at the frame clock's next tick: it
 * ticks at most every 16.7 ms from the slider's own redraw, which would
 * hold a tessellation that came sooner until then. */
static gboolean
paint_now(gpointer data)
{
	DeditDomainView *view = data;
	GtkWidget *top = gtk_widget_get_toplevel(GTK_WIDGET(view));
	GdkWindow *gw = gtk_widget_get_window(top);

	view->paint_id = 0;
	if (gw && gtk_widget_get_mapped(GTK_WIDGET(view))) {
		G_GNUC_BEGIN_IGNORE_DEPRECATIONS
		gdk_window_process_updates(gw, TRUE);
		G_GNUC_END_IGNORE_DEPRECATIONS
	}
	return G_SOURCE_REMOVE;
}

static void
doc_changed_cb(DeditDocument *doc, DeditDomainView *view)
{
	gtk_widget_queue_draw(GTK_WIDGET(view));
	/* After the other panes' handlers have queued theirs. */
	if (!view->paint_id)
		view->paint_id
		    = g_idle_add_full(G_PRIORITY_HIGH, paint_now, view, NULL);
}

static void
geometry_changed_cb(DeditDocument *doc, DeditDomainView *view)
{
	dedit_domain_edit_model_changed(view);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

void
dedit_domain_view_set_document(DeditDomainView *view, DeditDocument *doc)
{
	if (view->doc) {
		g_signal_handler_disconnect(view->doc, view->changed_id);
		g_signal_handler_disconnect(view->doc, view->geometry_id);
		g_clear_object(&view->doc);
	}
	if (doc) {
		view->doc = g_object_ref(doc);
		view->changed_id = g_signal_connect(
		    doc, "changed", G_CALLBACK(doc_changed_cb), view);
		view->geometry_id = g_signal_connect(doc, "geometry-changed",
		    G_CALLBACK(geometry_changed_cb), view);
	}
	dedit_domain_edit_model_changed(view);
	gtk_widget_queue_draw(GTK_WIDGET(view));
}

static void
dedit_domain_view_dispose(GObject *object)
{
	DeditDomainView *view = DEDIT_DOMAIN_VIEW(object);

	if (view->paint_id) {
		g_source_remove(view->paint_id);
		view->paint_id = 0;
	}
	dedit_domain_view_set_document(DEDIT_DOMAIN_VIEW(object), NULL);
	G_OBJECT_CLASS(dedit_domain_view_parent_class)->dispose(object);
}

static void
dedit_domain_view_finalize(GObject *object)
{
	dedit_domain_edit_finalize(DEDIT_DOMAIN_VIEW(object));
	dedit_domain_layers_free(DEDIT_DOMAIN_VIEW(object)->layers);
	G_OBJECT_CLASS(dedit_domain_view_parent_class)->finalize(object);
}

static void
dedit_domain_view_class_init(DeditDomainViewClass *klass)
{
	GObjectClass *oc = G_OBJECT_CLASS(klass);
	GtkWidgetClass *wc = GTK_WIDGET_CLASS(klass);

	oc->dispose = dedit_domain_view_dispose;
	oc->finalize = dedit_domain_view_finalize;
	dedit_domain_edit_class_init(oc);
	wc->draw = dedit_domain_view_draw;
	wc->scroll_event = dedit_domain_view_scroll;
	wc->button_press_event = dedit_domain_view_button_press;
	wc->button_release_event = dedit_domain_view_button_release;
	wc->motion_notify_event = dedit_domain_view_motion;
	wc->leave_notify_event = dedit_domain_view_leave;
	wc->key_press_event = dedit_domain_view_key_press;
	/* hover (inside, u, v): the pointer is over domain point (u, v). */
	signals[SIGNAL_HOVER] = g_signal_new("hover", G_TYPE_FROM_CLASS(klass),
	    G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 3,
	    G_TYPE_BOOLEAN, G_TYPE_DOUBLE, G_TYPE_DOUBLE);
	/* drawn (generation): a tessellation reached the screen. */
	signals[SIGNAL_DRAWN]
	    = g_signal_new("drawn", G_TYPE_FROM_CLASS(klass), G_SIGNAL_RUN_LAST,
	        0, NULL, NULL, NULL, G_TYPE_NONE, 1, G_TYPE_UINT);
}

static void
dedit_domain_view_init(DeditDomainView *view)
{
	view->zoom = 1.0;
	view->sel_point = -1;
	view->draw_pts = g_array_new(FALSE, FALSE, sizeof(point_r2));
	gtk_widget_set_can_focus(GTK_WIDGET(view), TRUE);
	gtk_widget_add_events(GTK_WIDGET(view),
	    GDK_SCROLL_MASK | GDK_SMOOTH_SCROLL_MASK | GDK_BUTTON_PRESS_MASK
	        | GDK_BUTTON_RELEASE_MASK | GDK_POINTER_MOTION_MASK
	        | GDK_LEAVE_NOTIFY_MASK | GDK_KEY_PRESS_MASK);
	gtk_widget_set_size_request(GTK_WIDGET(view), 300, 300);
}

GtkWidget *
dedit_domain_view_new(void)
{
	return g_object_new(DEDIT_TYPE_DOMAIN_VIEW, NULL);
}
