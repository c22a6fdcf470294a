/* test-domain-raster.c - the domain pane's hand-made masks against
 * cairo: the one-pixel mesh edges cover what cairo's stroke of the same
 * edges covers (nothing dropped, nothing stray), drawing each edge once
 * gives the same mask as drawing every polygon's outline, and the grid's
 * antialiased iso-lines match cairo's stroke of them within a tolerance.
 * TAP via tests/testlib.h.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dedit-document.h"
#include "dedit-domain-raster.h"
#include "testlib.h"

#define W 240
#define H 200
#define N 13 /* points per side of the test mesh */

/* A jittered N x N grid of points in [-0.1, 1.1]^2 (some outside the
 * mask), split into triangles and quads alternately: pt[1..N*N],
 * pol[1..*npol] consistently oriented. */
static void
make_mesh(point_r2 *pt, Polvert_t *pol, int *npol)
{
	unsigned seed = 12345;

	for (int j = 0; j < N; j++)
		for (int i = 0; i < N; i++) {
			seed = seed * 1103515245u + 12345u;
			double jx = ((seed >> 16) % 1000) / 1000.0 - 0.5;
			seed = seed * 1103515245u + 12345u;
			double jy = ((seed >> 16) % 1000) / 1000.0 - 0.5;
			point_r2 *p = &pt[1 + j * N + i];
			p->x = -0.1 + 1.2 * (i + 0.3 * jx) / (N - 1);
			p->y = -0.1 + 1.2 * (j + 0.3 * jy) / (N - 1);
		}
	*npol = 0;
	for (int j = 0; j + 1 < N; j++)
		for (int i = 0; i + 1 < N; i++) {
			int a = 1 + j * N + i, b = a + 1, c = b + N, d = a + N;
			if ((i + j) % 3 == 0) {
				int *q = pol[++*npol];
				q[0] = a, q[1] = b, q[2] = c, q[3] = d;
				continue;
			}
			int *q = pol[++*npol];
			q[0] = a, q[1] = b, q[2] = c, q[3] = 0;
			q = pol[++*npol];
			q[0] = a, q[1] = c, q[2] = d, q[3] = 0;
		}
}

/* Each edge once: a -> b kept when a < b or no polygon has b -> a. */
static int
unique_edges(const Polvert_t *pol, int npol, int *edges)
{
	int n = 0;

	for (int i = 1; i <= npol; i++) {
		int m = pol[i][3] ? 4 : 3;
		for (int k = 0; k < m; k++) {
			int a = pol[i][k], b = pol[i][(k + 1) % m], twin = 0;
			for (int j = 1; j <= npol && !twin; j++) {
				int mj = pol[j][3] ? 4 : 3;
				for (int l = 0; l < mj; l++)
					twin |= pol[j][l] == b
					    && pol[j][(l + 1) % mj] == a;
			}
			if (a < b || !twin) {
				edges[2 * n] = a;
				edges[2 * n + 1] = b;
				n++;
			}
		}
	}
	return n;
}

static cairo_surface_t *
mask_new(void)
{
	cairo_surface_t *s = cairo_image_surface_create(CAIRO_FORMAT_A8, W, H);

	dedit_raster_clear(s);
	return s;
}

static int
at(cairo_surface_t *s, int x, int y)
{
	if (x < 0 || y < 0 || x >= W || y >= H)
		return 0;
	cairo_surface_flush(s);
	return cairo_image_surface_get_data(
	    s)[y * cairo_image_surface_get_stride(s) + x];
}

/* cairo's antialiased stroke of the polygons' outlines, width px. */
static cairo_surface_t *
cairo_outlines(const struct dedit_raster_xform *x, const point_r2 *pt,
    const Polvert_t *pol, int npol, double width)
{
	cairo_surface_t *s = mask_new();
	cairo_t *cr = cairo_create(s);

	for (int i = 1; i <= npol; i++) {
		int m = pol[i][3] ? 4 : 3;
		for (int k = 0; k < m; k++) {
			const point_r2 *p = &pt[pol[i][k]];
			double dx = x->ox + p->x * x->s,
			       dy = x->oy - p->y * x->s;
			if (k == 0)
				cairo_move_to(cr, dx, dy);
			else
				cairo_line_to(cr, dx, dy);
		}
		cairo_close_path(cr);
	}
	cairo_set_line_width(cr, width);
	cairo_stroke(cr);
	cairo_destroy(cr);
	return s;
}

static const struct dedit_raster_xform view = { 30.5, 185.25, 170.0 };

static void
test_edges_once(void)
{
	static point_r2 pt[N * N + 1];
	static Polvert_t pol[2 * N * N];
	static int edges[8 * N * N];
	int npol, nedges, differ = 0, set = 0;
	cairo_surface_t *once = mask_new(), *twice = mask_new();

	make_mesh(pt, pol, &npol);
	nedges = unique_edges(pol, npol, edges);
	dedit_raster_edges(once, &view, pt, edges, nedges);
	dedit_raster_polygons(twice, &view, pt, pol, npol);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			differ += at(once, x, y) != at(twice, x, y);
			set += at(once, x, y) == 255;
		}
	CHECK(nedges < 3 * npol);
	CHECK(set > 1000);
	CHECK_INT(differ, 0);
	cairo_surface_destroy(once);
	cairo_surface_destroy(twice);
}

static void
test_edges_vs_cairo(void)
{
	static point_r2 pt[N * N + 1];
	static Polvert_t pol[2 * N * N];
	static int edges[8 * N * N];
	int npol, nedges, dropped = 0, stray = 0, mine = 0, ref = 0;
	cairo_surface_t *m = mask_new(), *thin, *wide;

	make_mesh(pt, pol, &npol);
	nedges = unique_edges(pol, npol, edges);
	dedit_raster_edges(m, &view, pt, edges, nedges);
	/* Pixels a one-pixel line through their middle would cover more than
	 * half, and every pixel within a pixel of some edge. */
	thin = cairo_outlines(&view, pt, pol, npol, 1.0);
	wide = cairo_outlines(&view, pt, pol, npol, 3.0);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			int near = 0;
			for (int dy = -1; dy <= 1; dy++)
				for (int dx = -1; dx <= 1; dx++)
					near |= at(m, x + dx, y + dy) == 255;
			if (at(thin, x, y) >= 160) {
				ref++;
				dropped += !near;
			}
			if (at(m, x, y)) {
				mine++;
				stray += at(wide, x, y) == 0;
			}
		}
	printf("# mesh: %d pixels set, cairo covers %d over half\n", mine, ref);
	CHECK(ref > 1000);
	CHECK_INT(dropped, 0);
	CHECK_INT(stray, 0);
	/* About one pixel per pixel of length, as the stroke. */
	CHECK(mine > ref / 2 && mine < 2 * ref);
	cairo_surface_destroy(m);
	cairo_surface_destroy(thin);
	cairo_surface_destroy(wide);
}

/* Ends far outside (a deep zoom), zero length, NaN: clipped or skipped,
 * never out of the mask. */
static void
test_edges_clip(void)
{
	point_r2 pt[8] = { { 0, 0 }, { -500, 0.5 }, { 500, 0.6 }, { 0.5, 0.5 },
		{ 0.5, 0.5 }, { NAN, 0.2 }, { 0.25, 1e9 }, { 0.25, 0.1 } };
	int edges[] = { 1, 2, 3, 4, 5, 3, 7, 6 };
	cairo_surface_t *m = mask_new();
	int row = (int)floor(view.oy - 0.55 * view.s), across = 0, total = 0;

	dedit_raster_edges(m, &view, pt, edges, 4);
	for (int x = 0; x < W; x++)
		across
		    += at(m, x, row) || at(m, x, row - 1) || at(m, x, row + 1);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			total += at(m, x, y) != 0;
	/* the long edge crosses the whole mask; the point is one pixel */
	CHECK_INT(across, W);
	CHECK(at(m, (int)floor(view.ox + 0.5 * view.s),
	          (int)floor(view.oy - 0.5 * view.s))
	    == 255);
	/* the vertical edge to v = 1e9 runs from its start to the top */
	CHECK(at(m, (int)floor(view.ox + 0.25 * view.s), 0) == 255);
	CHECK(total < W + 2 * H);
	cairo_surface_destroy(m);
}

/* How mask m differs from the reference ref: the largest pixel
 * difference, the sum of the differences, and each mask's total ink. */
static void
compare_ink(cairo_surface_t *m, cairo_surface_t *ref, int *worst,
    double *sum, double *ink_mine, double *ink_ref)
{
	*worst = 0;
	*sum = *ink_mine = *ink_ref = 0;
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++) {
			int d = abs(at(m, x, y) - at(ref, x, y));
			*worst = d > *worst ? d : *worst;
			*sum += d;
			*ink_mine += at(m, x, y);
			*ink_ref += at(ref, x, y);
		}
}

static void
test_grid_vs_cairo(void)
{
	REAL u[40], v[40];
	int nu = 0, nv = 0, worst;
	double sum, ink_mine, ink_ref;
	cairo_surface_t *m = mask_new(), *ref = mask_new();
	cairo_t *cr = cairo_create(ref);

	/* uneven spacing, some lines closer than their width */
	for (double t = 0.0; t <= 1.0 && nu < 39; t += 0.013 + 0.03 * t)
		u[++nu] = t;
	for (double t = 0.02; t <= 1.0 && nv < 39; t += 0.05 - 0.04 * t)
		v[++nv] = t;
	dedit_raster_grid(m, &view, u, nu, v, nv, 0.7);
	for (int i = 1; i <= nu; i++) {
		cairo_move_to(cr, view.ox + u[i] * view.s, view.oy - view.s);
		cairo_line_to(cr, view.ox + u[i] * view.s, view.oy);
	}
	for (int i = 1; i <= nv; i++) {
		cairo_move_to(cr, view.ox, view.oy - v[i] * view.s);
		cairo_line_to(cr, view.ox + view.s, view.oy - v[i] * view.s);
	}
	cairo_set_line_width(cr, 0.7);
	cairo_stroke(cr);
	cairo_destroy(cr);
	compare_ink(m, ref, &worst, &sum, &ink_mine, &ink_ref);
	printf("# grid: worst pixel %d/255, mean %.3f, ink %.0f vs %.0f\n",
	    worst, sum / (W * H), ink_mine, ink_ref);
	CHECK(ink_ref > 0);
	CHECK(worst <= 16);
	CHECK(sum / (W * H) < 0.5);
	CHECK_NEAR(ink_mine / ink_ref, 1.0, 0.03);
	cairo_surface_destroy(m);
	cairo_surface_destroy(ref);
}

/* Trim point squares against cairo's fill of all the rectangles: the
 * squares left out as off the mask take nothing with them. */
static void
test_boxes_vs_cairo(void)
{
	double uv[2 * 70];
	int n = 0, worst;
	double sum, ink_mine, ink_ref;
	cairo_surface_t *m = mask_new(), *ref = mask_new();
	cairo_t *cr = cairo_create(ref);

	/* points along a circle, some overlapping, some off the mask */
	for (int i = 0; i < 60; i++, n++) {
		double a = 2 * G_PI * i / 45.0, rad = 0.3 + 0.5 * (i >= 45);
		uv[2 * n] = 0.5 + rad * cos(a);
		uv[2 * n + 1] = 0.5 + rad * sin(a);
	}
	/* and a run of squares overlapping by three quarters */
	for (int i = 0; i < 10; i++, n++) {
		uv[2 * n] = 0.1 + i * 0.004;
		uv[2 * n + 1] = 0.52;
	}
	dedit_raster_boxes(m, &view, uv, n, 1.3);
	for (int i = 0; i < n; i++)
		cairo_rectangle(cr, view.ox + uv[2 * i] * view.s - 1.3,
		    view.oy - uv[2 * i + 1] * view.s - 1.3, 2.6, 2.6);
	cairo_fill(cr);
	cairo_destroy(cr);
	compare_ink(m, ref, &worst, &sum, &ink_mine, &ink_ref);
	printf("# boxes: worst pixel %d/255, mean %.4f, ink %.0f vs %.0f\n",
	    worst, sum / (W * H), ink_mine, ink_ref);
	CHECK(ink_ref > 60 * 255);
	CHECK_INT(worst, 0);
	cairo_surface_destroy(m);
	cairo_surface_destroy(ref);
}

static int
mask_differences(cairo_surface_t *a, cairo_surface_t *b)
{
	int n = 0;

	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
			n += at(a, x, y) != at(b, x, y);
	return n;
}

/* The worker's masks (made beside the mapping, each edge once) are the
 * ones the pane would make itself from the polygons. */
static void
test_document_masks(void)
{
	DeditDocument *doc = dedit_document_new();
	DeditRasterView rv = { W, H, view.ox, view.oy, view.s, 0.7, 1.3 };
	const DeditTess *t;
	cairo_surface_t *mesh = mask_new(), *grid = mask_new();
	GError *error = NULL;
	int directed = 0, nedges = 0;

	dedit_document_set_raster_view(doc, &rv);
	CHECK(dedit_document_load(
	    doc, tl_srcpath("tests/editor/data/wave-islands.tree"), &error));
	dedit_document_wait(doc);
	t = dedit_document_get_tess(doc);
	CHECK(t && t->tsurf && t->mesh_mask && t->grid_mask);
	if (!t || !t->mesh_mask || !t->grid_mask || !t->tsurf->grid)
		return;
	for (int i = 1; i <= t->tsurf->npol; i++)
		directed += t->tsurf->domain.pol[i][3] ? 4 : 3;
	CHECK(dedit_tess_edges(t, &nedges) != NULL);
	CHECK(nedges > directed / 2 && nedges < directed);
	dedit_raster_polygons(mesh, &view, t->tsurf->domain.pt,
	    t->tsurf->domain.pol, t->tsurf->npol);
	CHECK_INT(mask_differences(mesh, t->mesh_mask), 0);
	dedit_raster_grid(grid, &view, t->tsurf->grid->u, t->tsurf->grid->nu,
	    t->tsurf->grid->v, t->tsurf->grid->nv, 0.7);
	CHECK_INT(mask_differences(grid, t->grid_mask), 0);
	CHECK(t->ntrim > 0 && t->trim_mask);
	dedit_raster_clear(grid);
	dedit_raster_boxes(grid, &view, t->trim, t->ntrim, 1.3);
	CHECK_INT(mask_differences(grid, t->trim_mask), 0);
	cairo_surface_destroy(mesh);
	cairo_surface_destroy(grid);
	g_object_unref(doc);
}

int
main(void)
{
	TL_RUN(test_edges_once);
	TL_RUN(test_edges_vs_cairo);
	TL_RUN(test_edges_clip);
	TL_RUN(test_grid_vs_cairo);
	TL_RUN(test_boxes_vs_cairo);
	TL_RUN(test_document_masks);
	return tl_done();
}
