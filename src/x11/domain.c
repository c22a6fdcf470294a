/* domain.c - drawing the parametric domain with Xlib (section 2.4.2):
 * the unit square, trimming curves and trees, grids, triangulations, and
 * the 3D axes of Trim_draw_axes.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The unit square is mapped onto the largest square that fits the
 * viewport of win with a margin, s to the right and t up.  NURBS trims
 * are drawn as their curve, sampled with trim_curve_point(), not as their
 * control polygon.  Filled trees are painted by levels: a loop's region
 * is filled (active colour, or background for a hole) before the loops
 * inside it, so nested regions come out right whatever the winding.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>

#include "core/error.h"
#include "core/nurbs-eval.h"
#include "x11/x11.h"

/* Colours of the drawing (0xRRGGBB). */
#define FRAME_RGB 0xa0a0a0u
#define ACTIVE_RGB 0x28508cu
#define GRID_RGB 0x5a5a5au
#define TRIANGLE_RGB 0xd8d8d8u
#define HOLE_RGB 0xff5050u
#define LOOP_RGB 0x50dc50u

static const uint32_t level_rgb[] = {
	0xffc800u,
	0xff5050u,
	0x50dc50u,
	0x50c8ffu,
	0xff78ffu,
	0xffffffu,
};
#define NLEVELS ((int)(sizeof level_rgb / sizeof level_rgb[0]))

/* Deeper trees are not drawn further: the recursion must stay bounded
 * whatever a file holds. */
#define MAX_DEPTH 256
/* Samples of a NURBS trim per control point, and at most. */
#define SAMPLES_PER_CP 16
#define MAX_SAMPLES 8192

static short
clamp_coord(double v)
{
	if (v < -30000.0)
		return -30000;
	if (v > 30000.0)
		return 30000;
	return (short)lrint(v);
}

/* The square of the viewport the unit square is mapped onto. */
static void
domain_square(const TWin_t *win, double *x0, double *y0, double *side)
{
	int w = (int)win->width, h = (int)win->height;
	int m = (w < h ? w : h) / 20 + 4;
	int s = (w < h ? w : h) - 2 * m;

	if (s < 1)
		s = 1;
	*side = s;
	*x0 = win->vxmin + (w - s) / 2;
	*y0 = win->vymin + (h - s) / 2;
}

void
trim_x11_domain_point(const TWin_t *win, REAL s, REAL t, int *x, int *y)
{
	double x0, y0, side;

	domain_square(win, &x0, &y0, &side);
	*x = clamp_coord(x0 + s * side);
	*y = clamp_coord(y0 + (1.0 - t) * side);
}

static XPoint
to_window(const TWin_t *win, REAL s, REAL t)
{
	XPoint p;
	int x, y;

	trim_x11_domain_point(win, s, t, &x, &y);
	p.x = (short)x;
	p.y = (short)y;
	return p;
}

static void
set_color(uint32_t rgb)
{
	XSetForeground(
	    trim_x11_state.disp, trim_x11_state.gc, trim_x11_pixel(rgb));
}

/* Initialized, a drawable of the right depth: 0 or the error set. */
static int
begin(const TWin_t *win, const char *fn)
{
	int rc = trim_x11_check_init(fn);

	if (!rc)
		rc = trim_x11_check_drawable(win, fn);
	if (!rc)
		XSetLineAttributes(trim_x11_state.disp, trim_x11_state.gc, 0,
		    LineSolid, CapButt, JoinMiter);
	return rc;
}

/* ---------------------------------------------------------------------
 * Curves as point lists
 * ------------------------------------------------------------------- */
static BOOL
nurbs_ok(const nurbs_curve *c)
{
	return c->deg >= 1 && c->ncp > c->deg && c->nk == c->ncp + c->deg + 1
	    && c->cp && c->knot;
}

/* The closed window polyline of curve (last point = first); NULL when it
 * has none.  Free the result. */
static XPoint *
curve_points(const TWin_t *win, const Trimming_curve_t *c, int *n)
{
	XPoint *p;
	int i, m;

	if (c->nurbs && nurbs_ok(c->nurbs)) {
		m = c->nurbs->ncp * SAMPLES_PER_CP;
		m = m > MAX_SAMPLES ? MAX_SAMPLES : m;
		if (!(p = malloc((size_t)(m + 1) * sizeof *p)))
			return NULL;
		for (i = 0; i <= m; i++) {
			point_r2 q;
			trim_curve_point(c->nurbs, (REAL)i / m, &q, NULL);
			p[i] = to_window(win, q.x, q.y);
		}
		*n = m + 1;
		return p;
	}
	if (c->num_vertices < 1 || !c->vertices)
		return NULL;
	m = c->num_vertices;
	if (!(p = malloc((size_t)(m + 1) * sizeof *p)))
		return NULL;
	for (i = 1; i <= m; i++)
		p[i - 1] = to_window(win, c->vertices[i].x, c->vertices[i].y);
	p[m] = p[0];
	*n = m + 1;
	return p;
}

/* The most points one request may carry (BIG-REQUESTS when there). */
static long
max_points(void)
{
	Display *d = trim_x11_state.disp;
	long n = XExtendedMaxRequestSize(d);

	if (n == 0)
		n = XMaxRequestSize(d);
	return n - 16;
}

static void
stroke(const TWin_t *win, XPoint *p, int n)
{
	Display *d = trim_x11_state.disp;
	const int chunk = 4096;
	int i;

	/* Chunks overlap by one point, so the line stays joined. */
	for (i = 0; i < n - 1; i += chunk - 1) {
		int k = n - i < chunk ? n - i : chunk;
		XDrawLines(
		    d, win->id, trim_x11_state.gc, p + i, k, CoordModeOrigin);
	}
}

static void
fill(const TWin_t *win, XPoint *p, int n)
{
	long max = max_points();
	int i, step = 1, m = 0;

	/* A loop too long for one request is thinned, not dropped. */
	while (n / step > max)
		step++;
	for (i = 0; i < n; i += step)
		p[m++] = p[i];
	XFillPolygon(trim_x11_state.disp, win->id, trim_x11_state.gc, p, m,
	    Complex, CoordModeOrigin);
}

static void
draw_loop(const TWin_t *win, const Trimming_curve_t *c, uint32_t line,
    BOOL filled, uint32_t area)
{
	int n = 0;
	XPoint *p = curve_points(win, c, &n);

	if (!p)
		return;
	if (filled) {
		set_color(area);
		fill(win, p, n);
		/* fill() may thin the list: rebuild it for the outline. */
		free(p);
		if (!(p = curve_points(win, c, &n)))
			return;
	}
	set_color(line);
	stroke(win, p, n);
	free(p);
}

/* ---------------------------------------------------------------------
 * The domain, curves and trees
 * ------------------------------------------------------------------- */
static void
frame(const TWin_t *win, BOOL filled)
{
	XPoint p[5];

	p[0] = to_window(win, 0.0, 0.0);
	p[1] = to_window(win, 1.0, 0.0);
	p[2] = to_window(win, 1.0, 1.0);
	p[3] = to_window(win, 0.0, 1.0);
	p[4] = p[0];
	if (filled) {
		set_color(ACTIVE_RGB);
		XFillPolygon(trim_x11_state.disp, win->id, trim_x11_state.gc, p,
		    4, Convex, CoordModeOrigin);
	}
	set_color(FRAME_RGB);
	XDrawLines(trim_x11_state.disp, win->id, trim_x11_state.gc, p, 5,
	    CoordModeOrigin);
}

void
Trim_draw_domain(TWin_t *win, BOOL fill_it)
{
	if (begin(win, "Trim_draw_domain"))
		return;
	frame(win, fill_it);
}

void
Trim_draw_curve(TWin_t *win, Trimming_curve_t *curve, BOOL hole, BOOL fill_it)
{
	if (begin(win, "Trim_draw_curve"))
		return;
	if (!curve) {
		trim_error_set(_TRIM_ERR_GENERIC, "Trim_draw_curve: no curve");
		return;
	}
	draw_loop(win, curve, hole ? HOLE_RGB : LOOP_RGB, fill_it,
	    hole ? TRIM_X11_BACKGROUND : ACTIVE_RGB);
}

/* Paint the regions of tree, outer levels first. */
static void
fill_tree(const TWin_t *win, const Trimming_tree_t *tree, int depth)
{
	int i;

	if (depth > MAX_DEPTH || !tree->curves)
		return;
	for (i = 1; i <= tree->ncurves; i++) {
		const Trimming_curve_t *c = &tree->curves[i];
		int n = 0;
		XPoint *p = curve_points(win, c, &n);

		if (p) {
			set_color(
			    tree->holes ? TRIM_X11_BACKGROUND : ACTIVE_RGB);
			fill(win, p, n);
			free(p);
		}
		fill_tree(win, &c->sub, depth + 1);
	}
}

/* Outline every loop of tree, in the colour of its level. */
static void
stroke_tree(const TWin_t *win, const Trimming_tree_t *tree, int depth)
{
	int i;

	if (depth > MAX_DEPTH || !tree->curves)
		return;
	for (i = 1; i <= tree->ncurves; i++) {
		const Trimming_curve_t *c = &tree->curves[i];
		draw_loop(win, c, level_rgb[depth % NLEVELS], FALSE, 0);
		stroke_tree(win, &c->sub, depth + 1);
	}
}

/* The domain is active outside the first level when that level is made
 * of holes, or when there are no loops at all (an untrimmed surface). */
static BOOL
outside_active(const Trimming_tree_t *tree)
{
	return tree->holes || tree->ncurves < 1 || !tree->curves;
}

static int
check_tnurbs(const Trimmed_nurbs_t *tn, const char *fn)
{
	if (tn)
		return 0;
	return trim_error_set(_TRIM_ERR_GENERIC, "%s: no surface", fn);
}

void
Trim_draw_tree(TWin_t *win, Trimmed_nurbs_t *tnurbs, BOOL fill_it)
{
	if (begin(win, "Trim_draw_tree")
	    || check_tnurbs(tnurbs, "Trim_draw_tree"))
		return;
	frame(win, fill_it && outside_active(&tnurbs->tree));
	if (fill_it)
		fill_tree(win, &tnurbs->tree, 0);
	stroke_tree(win, &tnurbs->tree, 0);
}

/* ---------------------------------------------------------------------
 * Grids and triangulations
 * ------------------------------------------------------------------- */
void
Trim_draw_grid(TWin_t *win, Grid_par_t *grid)
{
	int i;

	if (begin(win, "Trim_draw_grid"))
		return;
	if (!grid || grid->nu < 0 || grid->nv < 0 || (grid->nu > 0 && !grid->u)
	    || (grid->nv > 0 && !grid->v)) {
		trim_error_set(_TRIM_ERR_GRID, "Trim_draw_grid: no grid");
		return;
	}
	set_color(GRID_RGB);
	for (i = 1; i <= grid->nu; i++) {
		XPoint a = to_window(win, grid->u[i], 0.0);
		XPoint b = to_window(win, grid->u[i], 1.0);
		XDrawLine(trim_x11_state.disp, win->id, trim_x11_state.gc, a.x,
		    a.y, b.x, b.y);
	}
	for (i = 1; i <= grid->nv; i++) {
		XPoint a = to_window(win, 0.0, grid->v[i]);
		XPoint b = to_window(win, 1.0, grid->v[i]);
		XDrawLine(trim_x11_state.disp, win->id, trim_x11_state.gc, a.x,
		    a.y, b.x, b.y);
	}
}

#define SEG_BATCH 2048

struct segs {
	const TWin_t *win;
	XSegment s[SEG_BATCH];
	int n;
};

static void
flush_segs(struct segs *b)
{
	if (b->n)
		XDrawSegments(trim_x11_state.disp, b->win->id,
		    trim_x11_state.gc, b->s, b->n);
	b->n = 0;
}

static void
add_seg(struct segs *b, const point_r2 *p, const point_r2 *q)
{
	XPoint a = to_window(b->win, p->x, p->y);
	XPoint c = to_window(b->win, q->x, q->y);

	if (b->n == SEG_BATCH)
		flush_segs(b);
	b->s[b->n].x1 = a.x;
	b->s[b->n].y1 = a.y;
	b->s[b->n].x2 = c.x;
	b->s[b->n].y2 = c.y;
	b->n++;
}

/* The edges of polygon i; FALSE if it names a point tsurf lacks. */
static BOOL
polygon_edges(struct segs *b, const Trimmed_surface_t *ts, int i)
{
	const int *v = ts->domain.pol[i];
	int n = v[3] ? 4 : 3, k;

	for (k = 0; k < n; k++)
		if (v[k] < 1 || v[k] > ts->npt)
			return FALSE;
	for (k = 0; k < n; k++)
		add_seg(
		    b, &ts->domain.pt[v[k]], &ts->domain.pt[v[(k + 1) % n]]);
	return TRUE;
}

static BOOL
segment_edge(struct segs *b, const Trimmed_surface_t *ts, int i)
{
	const int *v = ts->domain.seg[i];

	if (v[0] < 1 || v[0] > ts->npt || v[1] < 1 || v[1] > ts->npt)
		return FALSE;
	add_seg(b, &ts->domain.pt[v[0]], &ts->domain.pt[v[1]]);
	return TRUE;
}

static void
triangulation(const TWin_t *win, const Trimmed_surface_t *ts)
{
	struct segs *b = malloc(sizeof *b);
	BOOL ok = TRUE;
	int i;

	if (!b) {
		trim_error_set(_TRIM_ERR_GENERIC, "out of memory");
		return;
	}
	b->win = win;
	b->n = 0;
	set_color(TRIANGLE_RGB);
	/* Polygons when there are any; otherwise the segment list. */
	if (ts->npol > 0 && ts->domain.pol)
		for (i = 1; i <= ts->npol && ok; i++)
			ok = polygon_edges(b, ts, i);
	else if (ts->nseg > 0 && ts->domain.seg)
		for (i = 1; i <= ts->nseg && ok; i++)
			ok = segment_edge(b, ts, i);
	flush_segs(b);
	free(b);
	if (!ok)
		trim_error_set(_TRIM_ERR_GENERIC,
		    "Trim_draw_triangulation: polygon or segment %d "
		    "names a point outside 1..%d",
		    i - 1, ts->npt);
}

static int
check_tsurf(const Trimmed_surface_t *ts, const char *fn)
{
	if (ts && ts->npt >= 0 && (ts->npt == 0 || ts->domain.pt))
		return 0;
	return trim_error_set(
	    _TRIM_ERR_GENERIC, "%s: no domain tessellation", fn);
}

void
Trim_draw_triangulation(TWin_t *win, Trimmed_surface_t *tsurf)
{
	if (begin(win, "Trim_draw_triangulation")
	    || check_tsurf(tsurf, "Trim_draw_triangulation"))
		return;
	triangulation(win, tsurf);
}

void
Trim_draw_trimmed_domain(
    TWin_t *win, Trimmed_nurbs_t *tnurbs, Trimmed_surface_t *tsurf)
{
	const char *fn = "Trim_draw_trimmed_domain";

	if (begin(win, fn) || check_tnurbs(tnurbs, fn)
	    || check_tsurf(tsurf, fn))
		return;
	frame(win, outside_active(&tnurbs->tree));
	fill_tree(win, &tnurbs->tree, 0);
	triangulation(win, tsurf);
	stroke_tree(win, &tnurbs->tree, 0);
}

/* ---------------------------------------------------------------------
 * Axes
 * ------------------------------------------------------------------- */
void
Trim_draw_axes(TWin_t *win, Visual_par_t *vis, View_par_t *view)
{
	static const uint32_t rgb[3] = { 0xff4040u, 0x40ff40u, 0x6080ffu };
	static const char *name[3] = { "x", "y", "z" };
	point_r3 o, e;
	int ox, oy, ex, ey, k;
	REAL z, r;

	if (begin(win, "Trim_draw_axes"))
		return;
	if (!vis || !vis->persp_par || !vis->persp_pro) {
		trim_error_set(_TRIM_ERR_VIS, "Trim_draw_axes: no projection");
		return;
	}
	if (!view || !(view->r > 0.0)) {
		trim_error_set(_TRIM_ERR_VIEW, "Trim_draw_axes: no view");
		return;
	}
	vis->persp_par(view, win->vxmin, win->vymin, win->width, win->height);
	o = view->cs;
	r = view->r;
	vis->persp_pro(&o, &ox, &oy, &z);
	for (k = 0; k < 3; k++) {
		e = view->cs;
		if (k == 0)
			e.x += r;
		else if (k == 1)
			e.y += r;
		else
			e.z += r;
		vis->persp_pro(&e, &ex, &ey, &z);
		set_color(rgb[k]);
		XDrawLine(trim_x11_state.disp, win->id, trim_x11_state.gc,
		    clamp_coord(ox), clamp_coord(oy), clamp_coord(ex),
		    clamp_coord(ey));
		XDrawString(trim_x11_state.disp, win->id, trim_x11_state.gc,
		    clamp_coord(ex + 4), clamp_coord(ey - 4), name[k], 1);
	}
}
