/* test-x11.c - the X11 layer under private Xvfb servers: 8-bit
 * PseudoColor, 8-bit TrueColor, 16, 24 and 30 bits, and 24 bits without
 * MIT-SHM.  Pixels are read back with XGetImage.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "testlib.h"
#include "core/nurbs-eval.h"
#include "x11/x11.h"
#include "x11/xvfb.h"

/* Defined only by the temporary stand-in renderer (src/x11/stubs-tmp.c):
 * the tests that need real rendering skip while it is in use. */
extern const int trim_x11_stub_renderer __attribute__((weak));

struct config {
	const char *name;
	const char *screen;
	const char *extra[3];
	int klass;
	int tol_color; /* largest channel error allowed for colours */
	int tol_grey; /* ... and for greys */
	BOOL shm; /* MIT-SHM expected */
};

static const struct config configs[] = {
	{ "8-bit PseudoColor", "320x240x8", { NULL }, PseudoColor, 64, 4,
	    TRUE },
	{ "8-bit TrueColor", "320x240x8", { "-cc", "4", NULL }, TrueColor, 43,
	    43, TRUE },
	{ "16-bit TrueColor", "320x240x16", { NULL }, TrueColor, 5, 5, TRUE },
	{ "24-bit TrueColor", "320x240x24", { NULL }, TrueColor, 1, 1, TRUE },
	{ "30-bit TrueColor", "320x240x30", { NULL }, TrueColor, 1, 1, TRUE },
	{ "24-bit TrueColor without MIT-SHM", "320x240x24",
	    { "-extension", "MIT-SHM", NULL }, TrueColor, 1, 1, FALSE },
};

#define PW 128
#define PH 96

static Display *D;
static const struct config *C;
static TWin_t W; /* a PW x PH pixmap */
static GC G;
static XColor cmap_colors[4096];

/* ---------------------------------------------------------------------
 * Reading pixels back
 * ------------------------------------------------------------------- */
static XImage *shot;

static void
take_shot(Drawable d)
{
	Visual *v = DefaultVisual(D, DefaultScreen(D));
	int i, n = v->map_entries;

	if (shot)
		XDestroyImage(shot);
	shot = XGetImage(D, d, 0, 0, PW, PH, AllPlanes, ZPixmap);
	if (C->klass != TrueColor && n <= 4096) {
		for (i = 0; i < n; i++)
			cmap_colors[i].pixel = (unsigned long)i;
		XQueryColors(
		    D, DefaultColormap(D, DefaultScreen(D)), cmap_colors, n);
	}
}

static unsigned
channel(unsigned long p, unsigned long mask)
{
	unsigned long max;
	int shift = 0;

	while (!(mask & 1)) {
		mask >>= 1;
		shift++;
	}
	max = mask;
	return (unsigned)((((p >> shift) & mask) * 255 + max / 2) / max);
}

static uint32_t
pixel_rgb(unsigned long p)
{
	Visual *v = DefaultVisual(D, DefaultScreen(D));

	if (C->klass == TrueColor)
		return channel(p, v->red_mask) << 16
		    | channel(p, v->green_mask) << 8 | channel(p, v->blue_mask);
	return (uint32_t)(cmap_colors[p].red >> 8) << 16
	    | (uint32_t)(cmap_colors[p].green >> 8) << 8
	    | (uint32_t)(cmap_colors[p].blue >> 8);
}

static uint32_t
rgb_at(int x, int y)
{
	if (!shot || x < 0 || y < 0 || x >= PW || y >= PH)
		return 0xdeadbeef;
	return pixel_rgb(XGetPixel(shot, x, y));
}

static int
chan_diff(uint32_t a, uint32_t b)
{
	int d = 0, k;

	for (k = 0; k < 24; k += 8) {
		int e = abs((int)((a >> k) & 0xff) - (int)((b >> k) & 0xff));
		d = e > d ? e : d;
	}
	return d;
}

static BOOL
is_bg_color(uint32_t c)
{
	return chan_diff(c, TRIM_X11_BACKGROUND) <= C->tol_grey;
}

static int
brightness(uint32_t c)
{
	return (int)((c >> 16) & 0xff) + (int)((c >> 8) & 0xff)
	    + (int)(c & 0xff);
}

static void
fill_pixmap(uint32_t rgb)
{
	XSetForeground(D, G, trim_x11_pixel(rgb));
	XFillRectangle(D, W.pixid, G, 0, 0, PW, PH);
}

/* ---------------------------------------------------------------------
 * Initialization, errors, the grey ramp
 * ------------------------------------------------------------------- */
static void
t_uninitialized(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	Trimmed_surface_t *ts = NULL;
	int id = 0;

	Trim_close();
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	memset(&view, 0, sizeof view);
	CHECK_INT(
	    Trim_visual_create(&W, &vis, &attr, &ts, 1, &id), _TRIM_ERR_INIT);
	CHECK_INT(Trim_visual_do(1, &view), _TRIM_ERR_INIT);
	Trim_error_clear();
	Trim_draw_domain(&W, TRUE);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_INIT);
	Trim_visual_destroy(1); /* ignored */
	Trim_error_clear();
	Trim_init(D, DefaultColormap(D, DefaultScreen(D)));
	CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
	CHECK(trim_x11_state.disp == D);
	CHECK_INT(trim_x11_state.klass, C->klass);
}

static void
check_ramp(void)
{
	XColor xc[_TRIM_NGREY];
	int i, prev = -1, mono = 1;

	for (i = 0; i < _TRIM_NGREY; i++)
		xc[i].pixel = _trim_grey[i];
	XQueryColors(D, DefaultColormap(D, DefaultScreen(D)), xc, _TRIM_NGREY);
	for (i = 0; i < _TRIM_NGREY; i++) {
		int v = xc[i].red + xc[i].green + xc[i].blue;
		if (v < prev)
			mono = 0;
		prev = v;
	}
	CHECK_MSG(mono, "grey ramp not monotonic");
	CHECK((xc[0].red | xc[0].green | xc[0].blue) >> 8 <= 20);
	CHECK(xc[100].red >> 8 >= 235 && xc[100].green >> 8 >= 235
	    && xc[100].blue >> 8 >= 235);
	/* Mid grey really is a grey, near 50 %. */
	CHECK(abs((xc[50].red >> 8) - 128) <= C->tol_grey + 1);
}

static void
t_grey_ramp(void)
{
	check_ramp();
}

/* A nearly full shared colormap: Trim_init must still succeed, taking
 * the nearest colours the map has. */
static void
t_palette_full(void)
{
	Colormap map = DefaultColormap(D, DefaultScreen(D));
	unsigned long cells[256], planes[1];
	int n = 0, i;

	Trim_close();
	while (
	    n < 256 && XAllocColorCells(D, map, False, planes, 0, cells + n, 1))
		n++;
	/* Leave 12 cells free; the taken ones hold a coarse grey ramp. */
	for (i = 0; i < 12 && n > 0; i++)
		XFreeColors(D, map, &cells[--n], 1, 0);
	for (i = 0; i < n; i++) {
		XColor c;
		c.pixel = cells[i];
		c.red = c.green = c.blue
		    = (unsigned short)(i * 65535 / (n - 1));
		c.flags = DoRed | DoGreen | DoBlue;
		XStoreColor(D, map, &c);
	}
	CHECK(n > 100);
	Trim_error_clear();
	Trim_init(D, map);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
	CHECK(trim_x11_state.disp == D);
	check_ramp();
	Trim_close();
	XFreeColors(D, map, cells, n, 0);
	Trim_init(D, map);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
}

/* ---------------------------------------------------------------------
 * Presenting a buffer
 * ------------------------------------------------------------------- */
static const uint32_t patch[] = {
	0xff0000,
	0x00ff00,
	0x0000ff,
	0xffffff,
	0x808080,
	0xc87828,
};
#define NPATCH ((int)(sizeof patch / sizeof patch[0]))

static trim_pixbuf *
patch_buffer(void)
{
	trim_pixbuf *pb = trim_pixbuf_new(PW, PH);
	int x, y;

	if (!pb)
		return NULL;
	trim_pixbuf_clear(pb, TRIM_X11_BACKGROUND);
	/* Column band k (16 pixels wide, from x = 16) has patch colour k;
	 * rows below PH / 2 and the first band stay background. */
	for (y = 0; y < PH / 2; y++)
		for (x = 16; x < 16 + 16 * NPATCH; x++)
			pb->pixels[y * (pb->stride / 4) + x]
			    = 0xff000000u | patch[(x - 16) / 16];
	return pb;
}

static void
check_patches(int vx, int vy)
{
	int k;

	for (k = 0; k < NPATCH; k++) {
		uint32_t got = rgb_at(16 + 16 * k + 8, PH / 4);
		int tol = (patch[k] == 0x808080 || patch[k] == 0xffffff)
		    ? C->tol_grey
		    : C->tol_color;
		CHECK_MSG(chan_diff(got, patch[k]) <= tol,
		    "patch %d: want %06x got %06x", k, patch[k], got);
	}
	/* Undrawn pixels of the viewport show the background. */
	CHECK(chan_diff(rgb_at(8, PH / 4), TRIM_X11_BACKGROUND) <= C->tol_grey);
	CHECK(
	    chan_diff(rgb_at(60, PH - 8), TRIM_X11_BACKGROUND) <= C->tol_grey);
	(void)vx;
	(void)vy;
}

static void
present_once(void)
{
	trim_pixbuf *pb = patch_buffer();

	CHECK(pb != NULL);
	if (!pb)
		return;
	fill_pixmap(0x40a0e0);
	CHECK_INT(trim_x11_present_pixbuf(&W, pb), 0);
	take_shot(W.pixid);
	check_patches(0, 0);
	trim_pixbuf_free(pb);
}

static void
t_present(void)
{
	BOOL had = trim_x11_state.shm;

	present_once();
	CHECK_INT(trim_x11_state.shm, C->shm);
	/* The same through plain XPutImage. */
	trim_x11_state.shm = FALSE;
	present_once();
	trim_x11_state.shm = had;
}

/* Only the viewport (vxmin, vymin, width, height) is written. */
static void
t_viewport(void)
{
	trim_pixbuf *pb = patch_buffer();
	TWin_t w = W;
	uint32_t outside = 0x40a0e0;

	if (!pb)
		return;
	w.vxmin = 20;
	w.vymin = 10;
	w.width = 60;
	w.height = 30;
	fill_pixmap(outside);
	take_shot(W.pixid);
	outside = rgb_at(0, 0);
	CHECK_INT(trim_x11_present_pixbuf(&w, pb), 0);
	take_shot(W.pixid);
	CHECK_INT((int)rgb_at(19, 20), (int)outside);
	CHECK_INT((int)rgb_at(30, 9), (int)outside);
	CHECK_INT((int)rgb_at(80, 20), (int)outside);
	CHECK_INT((int)rgb_at(30, 40), (int)outside);
	/* Inside: band 0 (x 16..31) is red, band 1 green. */
	CHECK(chan_diff(rgb_at(24, 20), 0xff0000) <= C->tol_color);
	CHECK(chan_diff(rgb_at(40, 20), 0x00ff00) <= C->tol_color);
	trim_pixbuf_free(pb);
}

/* ---------------------------------------------------------------------
 * Visualizations
 * ------------------------------------------------------------------- */

/* A square in the plane x = 0, |y|, |z| <= 1, as the guide's xmview
 * builds a surface: only npt, nseg, npol and surface.* are set. */
static point_r3 sq_pt[5]
    = { { 0, 0, 0 }, { 0, -1, -1 }, { 0, 1, -1 }, { 0, 1, 1 }, { 0, -1, 1 } };
static Poledge_t sq_seg[6]
    = { { 0, 0 }, { 1, 2 }, { 2, 3 }, { 3, 4 }, { 4, 1 }, { 1, 3 } };
static Polvert_t sq_pol[3] = { { 0, 0, 0, 0 }, { 1, 2, 3, 0 }, { 1, 3, 4, 0 } };
static Trimmed_surface_t *square;

static Trimmed_surface_t *
make_square(void)
{
	/* Garbage beyond the guide's fields: it must never be read. */
	Trimmed_surface_t *s = malloc(sizeof *s);

	memset(s, 0xa5, sizeof *s);
	s->npt = 4;
	s->nseg = 5;
	s->npol = 2;
	s->surface.pt = sq_pt;
	s->surface.seg = sq_seg;
	s->surface.pol = sq_pol;
	return s;
}

static void
square_view(View_par_t *view)
{
	memset(view, 0, sizeof *view);
	view->r = sqrt(2.0);
	view->cop.x = 4.0 * view->r;
	view->di = 0.0;
	view->da = 0.5 * view->r; /* the guide's framing: the square fills half */
}

static void
t_vis_errors(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	TWin_t bad = W;
	Polvert_t badpol[2] = { { 0, 0, 0, 0 }, { 1, 2, 9, 0 } };
	Trimmed_surface_t s2;
	Trimmed_surface_t *p2 = &s2;
	int id = 0;

	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	square_view(&view);
	CHECK_INT(Trim_visual_create(&W, NULL, &attr, &square, 1, &id),
	    _TRIM_ERR_VIS);
	CHECK_INT(Trim_visual_create(&W, &vis, NULL, &square, 1, &id),
	    _TRIM_ERR_ATTR);
	vis.mode = (Drawing_mode_t)42;
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &id),
	    _TRIM_ERR_VIS);
	Trim_default_visual(&vis);
	attr.Diffuse_rfl = 2.0;
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &id),
	    _TRIM_ERR_ATTR);
	Trim_default_attrib(&attr);
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 0, &id),
	    _TRIM_ERR_VIS);
	s2 = *square;
	s2.surface.pol = badpol;
	s2.npol = 1;
	CHECK_INT(
	    Trim_visual_create(&W, &vis, &attr, &p2, 1, &id), _TRIM_ERR_VIS);
	CHECK_CONTAINS(Trim_error_msg(), "point 9");
	bad.id = 0x7ffffff0; /* no such drawable */
	CHECK_INT(Trim_visual_create(&bad, &vis, &attr, &square, 1, &id),
	    _TRIM_ERR_VIS);
	CHECK_INT(id, 0);
	CHECK_INT(trim_x11_nviews(), 0);
	/* A drawable of another depth cannot take our images. */
	bad.id = XCreatePixmap(D, DefaultRootWindow(D), 8, 8, 1);
	CHECK_INT(Trim_visual_create(&bad, &vis, &attr, &square, 1, &id),
	    _TRIM_ERR_DISP);
	XFreePixmap(D, bad.id);
	CHECK_INT(Trim_visual_do(12345, &view), _TRIM_ERR_VIS);
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &id), 0);
	CHECK_INT(Trim_visual_do(id, NULL), _TRIM_ERR_VIEW);
	Trim_visual_destroy(id);
	CHECK_INT(trim_x11_nviews(), 0);
}

static void
t_ids(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	TWin_t w2 = W;
	int a = 0, b = 0, c = 0, a0;

	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &a), 0);
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &b), 0);
	CHECK_INT(Trim_visual_create(&w2, &vis, &attr, &square, 1, &c), 0);
	CHECK(a > 0 && b > 0 && c > 0 && a != b && b != c && a != c);
	CHECK_INT(trim_x11_nviews(), 3);
	/* The guide's programs change mode this way: same id, no leak. */
	a0 = a;
	vis.mode = _TRIM_WIREFRAME;
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &a), 0);
	CHECK_INT(a, a0);
	CHECK_INT(trim_x11_nviews(), 3);
	/* A failed replacement keeps the old visualization. */
	CHECK_INT(
	    Trim_visual_create(&W, &vis, NULL, &square, 1, &a), _TRIM_ERR_ATTR);
	CHECK_INT(a, a0);
	CHECK_INT(trim_x11_nviews(), 3);
	/* An id alive on another window is not taken over. */
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &c), 0);
	CHECK(c != a && c != b);
	CHECK_INT(trim_x11_nviews(), 4);
	Trim_visual_destroy(a);
	Trim_visual_destroy(a); /* twice: ignored */
	CHECK_INT(trim_x11_nviews(), 3);
	/* Trim_close frees the rest (ASan/valgrind see a leak otherwise). */
	Trim_close();
	CHECK_INT(trim_x11_nviews(), 0);
	Trim_error_clear();
	Trim_init(D, DefaultColormap(D, DefaultScreen(D)));
	CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
}

/* Render the square into W with vis; the frame is read back. */
static int
render_square(Visual_par_t *vis, Obj_attrib_t *attr)
{
	View_par_t view;
	int id = 0, rc;

	square_view(&view);
	fill_pixmap(0x40a0e0); /* overwritten: Trim_visual_do clears */
	rc = Trim_visual_create(&W, vis, attr, &square, 1, &id);
	if (!rc)
		rc = Trim_visual_do(id, &view);
	Trim_visual_destroy(id);
	take_shot(W.pixid);
	return rc;
}

/* Where the square's corner k lands, by the same projection. */
static void
project(Visual_par_t *vis, const point_r3 *p, int *x, int *y)
{
	View_par_t view;
	point_r3 q = *p;
	REAL z;

	square_view(&view);
	vis->persp_par(&view, W.vxmin, W.vymin, W.width, W.height);
	vis->persp_pro(&q, x, y, &z);
}

static void
t_render_flat(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	int x1, y1, x3, y3, cx, cy;
	uint32_t in, out;

	if (&trim_x11_stub_renderer)
		TL_SKIP("renderer not merged yet");
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	vis.mode = _TRIM_FLAT;
	vis.sys = _TRIM_COPSYS;
	vis.pos.teta = vis.pos.fi = 0.0;
	attr.color.c[0] = 220;
	attr.color.c[1] = 60;
	attr.color.c[2] = 60;
	CHECK_INT(render_square(&vis, &attr), 0);
	project(&vis, &sq_pt[1], &x1, &y1);
	project(&vis, &sq_pt[3], &x3, &y3);
	cx = (x1 + x3) / 2;
	cy = (y1 + y3) / 2;
	CHECK_MSG(abs(x3 - x1) > 10 && abs(x3 - x1) < PW - 4,
	    "square spans %d..%d", x1, x3);
	in = rgb_at(cx, cy);
	out = rgb_at(1, 1);
	CHECK_MSG(chan_diff(out, TRIM_X11_BACKGROUND) <= C->tol_grey,
	    "background %06x", out);
	/* The surface shows its (red) colour. */
	CHECK_MSG(((in >> 16) & 0xff) > ((in >> 8) & 0xff) + 40
	        && ((in >> 16) & 0xff) > (in & 0xff) + 40,
	    "surface pixel %06x", in);
}

/* Two visualizations alive at once, in two pixmaps and two modes, each
 * drawn again after the other. */
static void
t_two_alive(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	View_par_t view;
	TWin_t w2 = W;
	int a = 0, b = 0, x1, y1, x3, y3, cx, cy;
	uint32_t ca, cb;

	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	square_view(&view);
	w2.pixid = XCreatePixmap(D, DefaultRootWindow(D), PW, PH,
	    (unsigned)DefaultDepth(D, DefaultScreen(D)));
	w2.id = w2.pixid;
	vis.mode = _TRIM_FLAT;
	CHECK_INT(Trim_visual_create(&W, &vis, &attr, &square, 1, &a), 0);
	vis.mode = _TRIM_WIREFRAME;
	CHECK_INT(Trim_visual_create(&w2, &vis, &attr, &square, 1, &b), 0);
	CHECK_INT(Trim_visual_do(a, &view), 0);
	CHECK_INT(Trim_visual_do(b, &view), 0);
	CHECK_INT(Trim_visual_do(a, &view), 0);
	project(&vis, &sq_pt[1], &x1, &y1);
	project(&vis, &sq_pt[3], &x3, &y3);
	cx = (x1 + 3 * x3) / 4;
	cy = (y1 + y3) / 2 + 3;
	take_shot(W.pixid);
	ca = rgb_at(cx, cy);
	take_shot(w2.pixid);
	cb = rgb_at(cx, cy);
	CHECK_MSG(!is_bg_color(ca), "flat: %06x", ca);
	CHECK_MSG(is_bg_color(cb), "wireframe inside: %06x", cb);
	Trim_visual_destroy(a);
	Trim_visual_destroy(b);
	XFreePixmap(D, w2.pixid);
}

static void
t_render_light(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	int x1, y1, x3, y3, cx, cy;
	uint32_t front, side;

	if (&trim_x11_stub_renderer)
		TL_SKIP("renderer not merged yet");
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	vis.mode = _TRIM_FLAT;
	vis.sys = _TRIM_COPSYS;
	project(&vis, &sq_pt[1], &x1, &y1);
	project(&vis, &sq_pt[3], &x3, &y3);
	cx = (x1 + x3) / 2;
	cy = (y1 + y3) / 2;
	vis.pos.teta = vis.pos.fi = 0.0;
	CHECK_INT(render_square(&vis, &attr), 0);
	front = rgb_at(cx, cy);
	vis.pos.teta = 75.0;
	CHECK_INT(render_square(&vis, &attr), 0);
	side = rgb_at(cx, cy);
	/* A grey surface stays grey, and is darker in grazing light. */
	CHECK(chan_diff(front, (front & 0xff) * 0x010101u) <= C->tol_color);
	CHECK_MSG(brightness(front) > brightness(side),
	    "head-on %06x, grazing %06x", front, side);
	CHECK(brightness(side) > brightness(TRIM_X11_BACKGROUND));
}

static void
t_render_wire(void)
{
	Visual_par_t vis;
	Obj_attrib_t attr;
	int x1, y1, x2, y2, x4, y4, mx, my, dx, dy, hit = 0;

	if (&trim_x11_stub_renderer)
		TL_SKIP("renderer not merged yet");
	Trim_default_visual(&vis);
	Trim_default_attrib(&attr);
	vis.mode = _TRIM_WIREFRAME;
	CHECK_INT(render_square(&vis, &attr), 0);
	project(&vis, &sq_pt[1], &x1, &y1);
	project(&vis, &sq_pt[2], &x2, &y2);
	project(&vis, &sq_pt[4], &x4, &y4);
	/* The middle of edge 1-2 is drawn (give or take a pixel)... */
	mx = (x1 + x2) / 2;
	my = (y1 + y2) / 2;
	for (dy = -1; dy <= 1; dy++)
		for (dx = -1; dx <= 1; dx++)
			hit |= brightness(rgb_at(mx + dx, my + dy)) > 60;
	CHECK_MSG(hit, "no line near (%d, %d)", mx, my);
	/* ... while the inside of a triangle (off the diagonal) is not. */
	CHECK_MSG(
	    chan_diff(rgb_at((x1 + 2 * x2 + x4) / 4, (y1 + 2 * y2 + y4) / 4),
	        TRIM_X11_BACKGROUND)
	        <= C->tol_grey,
	    "triangle inside drawn");
}

/* ---------------------------------------------------------------------
 * Domain drawing
 * ------------------------------------------------------------------- */
static uint32_t
domain_rgb(REAL s, REAL t)
{
	int x, y;

	trim_x11_domain_point(&W, s, t, &x, &y);
	return rgb_at(x, y);
}

static point_r2 sq_loop[5] = { { 0, 0 }, { 0.25, 0.25 }, { 0.75, 0.25 },
	{ 0.75, 0.75 }, { 0.25, 0.75 } };
static point_r2 hole_loop[4]
    = { { 0, 0 }, { 0.4, 0.4 }, { 0.6, 0.4 }, { 0.5, 0.6 } };

static void
t_domain_curve(void)
{
	Trimming_curve_t c;

	memset(&c, 0, sizeof c);
	c.num_vertices = 4;
	c.vertices = sq_loop;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_error_clear();
	Trim_draw_curve(&W, &c, FALSE, FALSE);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.25, 0.5))); /* on the left edge */
	CHECK(!is_bg_color(domain_rgb(0.5, 0.75))); /* on the top edge */
	CHECK(is_bg_color(domain_rgb(0.5, 0.5))); /* not filled */
	CHECK(is_bg_color(domain_rgb(0.1, 0.1)));
	Trim_draw_curve(&W, &c, FALSE, TRUE);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.5, 0.5))); /* filled */
	CHECK(is_bg_color(domain_rgb(0.1, 0.5)));
	/* y is up: a point high in the domain is high in the window. */
	{
		int x, ylo, yhi;
		trim_x11_domain_point(&W, 0.5, 0.1, &x, &ylo);
		trim_x11_domain_point(&W, 0.5, 0.9, &x, &yhi);
		CHECK(yhi < ylo);
	}
}

static void
t_domain_tree(void)
{
	Trimming_curve_t outer[2], hole[2];
	Trimmed_nurbs_t tn;

	memset(outer, 0, sizeof outer);
	memset(hole, 0, sizeof hole);
	memset(&tn, 0, sizeof tn);
	hole[1].num_vertices = 3;
	hole[1].vertices = hole_loop;
	hole[1].sub.holes = FALSE;
	outer[1].num_vertices = 4;
	outer[1].vertices = sq_loop;
	outer[1].sub.holes = TRUE;
	outer[1].sub.ncurves = 1;
	outer[1].sub.curves = hole;
	tn.tree.holes = FALSE;
	tn.tree.ncurves = 1;
	tn.tree.curves = outer;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_error_clear();
	Trim_draw_tree(&W, &tn, TRUE);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.3, 0.6))); /* active region */
	CHECK(is_bg_color(domain_rgb(0.5, 0.47))); /* inside the hole */
	CHECK(is_bg_color(domain_rgb(0.1, 0.5))); /* outside: trimmed away */
	/* Levels in different colours. */
	CHECK(domain_rgb(0.25, 0.5) != domain_rgb(0.45, 0.4));
	/* The hole-level tree: the whole domain is active around it. */
	tn.tree.holes = TRUE;
	outer[1].sub.ncurves = 0;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_draw_tree(&W, &tn, TRUE);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.1, 0.5)));
	CHECK(is_bg_color(domain_rgb(0.5, 0.5)));
}

static void
t_domain_grid_tess(void)
{
	REAL u[3] = { 0, 0.5, 0.8 }, v[2] = { 0, 0.3 };
	Grid_par_t g = { u, v, 2, 1 };
	point_r2 pt[4] = { { 0, 0 }, { 0.2, 0.2 }, { 0.8, 0.2 }, { 0.5, 0.8 } };
	Polvert_t pol[2] = { { 0, 0, 0, 0 }, { 1, 2, 3, 0 } };
	Trimmed_surface_t ts;

	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_error_clear();
	Trim_draw_grid(&W, &g);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.5, 0.6)));
	CHECK(!is_bg_color(domain_rgb(0.2, 0.3)));
	CHECK(is_bg_color(domain_rgb(0.65, 0.6)));
	memset(&ts, 0, sizeof ts);
	ts.npt = 3;
	ts.npol = 1;
	ts.domain.pt = pt;
	ts.domain.pol = pol;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_draw_triangulation(&W, &ts);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.5, 0.2)));
	CHECK(is_bg_color(domain_rgb(0.5, 0.4)));
	Trim_draw_domain(&W, TRUE);
	take_shot(W.pixid);
	CHECK(!is_bg_color(domain_rgb(0.9, 0.9)));
	pol[1][2] = 7;
	Trim_draw_triangulation(&W, &ts);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	Trim_error_clear();
}

/* A NURBS trim is drawn as its curve, not as its control polygon. */
static void
t_domain_nurbs(void)
{
	point_r3 cp[7]
	    = { { 0, 0, 0 }, { 0.5, 0.2, 1 }, { 0.8, 0.2, 1 }, { 0.8, 0.8, 1 },
		      { 0.2, 0.8, 1 }, { 0.2, 0.2, 1 }, { 0.5, 0.2, 1 } };
	REAL knot[10] = { 0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1 };
	nurbs_curve nc = { 2, 6, 9, cp, knot };
	Trimming_curve_t c;
	point_r2 p;
	int x, y, dx, dy, hit = 0;

	memset(&c, 0, sizeof c);
	c.nurbs = &nc;
	c.num_vertices = 0;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_error_clear();
	Trim_draw_curve(&W, &c, TRUE, FALSE);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	trim_curve_point(&nc, 0.375, &p, NULL);
	trim_x11_domain_point(&W, p.x, p.y, &x, &y);
	for (dy = -1; dy <= 1; dy++)
		for (dx = -1; dx <= 1; dx++)
			hit |= !is_bg_color(rgb_at(x + dx, y + dy));
	CHECK_MSG(hit, "curve point (%g, %g) not drawn", p.x, p.y);
	/* The control polygon's corner is cut off by the curve. */
	CHECK(is_bg_color(domain_rgb(0.8, 0.8)));
	CHECK(is_bg_color(domain_rgb(0.79, 0.79)));
}

static void
t_trimmed_domain(void)
{
	Trimming_curve_t outer[2];
	Trimmed_nurbs_t tn;
	point_r2 pt[4] = { { 0, 0 }, { 0.3, 0.3 }, { 0.7, 0.3 }, { 0.5, 0.7 } };
	Polvert_t pol[2] = { { 0, 0, 0, 0 }, { 1, 2, 3, 0 } };
	Trimmed_surface_t ts;

	memset(outer, 0, sizeof outer);
	memset(&tn, 0, sizeof tn);
	memset(&ts, 0, sizeof ts);
	outer[1].num_vertices = 4;
	outer[1].vertices = sq_loop;
	outer[1].sub.holes = TRUE;
	tn.tree.ncurves = 1;
	tn.tree.curves = outer;
	ts.npt = 3;
	ts.npol = 1;
	ts.domain.pt = pt;
	ts.domain.pol = pol;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_error_clear();
	Trim_draw_trimmed_domain(&W, &tn, &ts);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	/* Triangle edge, active fill, and the trimmed-away outside differ. */
	CHECK(!is_bg_color(domain_rgb(0.5, 0.3)));
	CHECK(!is_bg_color(domain_rgb(0.3, 0.65)));
	CHECK(domain_rgb(0.5, 0.3) != domain_rgb(0.3, 0.65));
	CHECK(is_bg_color(domain_rgb(0.1, 0.1)));
	Trim_draw_trimmed_domain(&W, &tn, NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_GENERIC);
	Trim_error_clear();
}

static void
t_axes(void)
{
	Visual_par_t vis;
	View_par_t view;
	int n = 0, x, y;

	if (&trim_x11_stub_renderer)
		TL_SKIP("projection not merged yet");
	Trim_default_visual(&vis);
	square_view(&view);
	view.cop.z = 2.0;
	fill_pixmap(TRIM_X11_BACKGROUND);
	Trim_error_clear();
	Trim_draw_axes(&W, &vis, &view);
	CHECK_INT(Trim_error_number(), 0);
	take_shot(W.pixid);
	for (y = 0; y < PH; y++)
		for (x = 0; x < PW; x++)
			n += !is_bg_color(rgb_at(x, y));
	CHECK_MSG(n > 20, "%d axis pixels", n);
	Trim_draw_axes(&W, &vis, NULL);
	CHECK_INT(Trim_error_number(), _TRIM_ERR_VIEW);
	Trim_error_clear();
}

/* ---------------------------------------------------------------------
 * Running every test on every server
 * ------------------------------------------------------------------- */
static void
run(const char *test, void (*fn)(void))
{
	char name[160];

	snprintf(name, sizeof name, "%s: %s", C->name, test);
	tl_run(name, fn);
}

static void
no_server(void)
{
	TL_SKIP("Xvfb cannot start");
}

static void
run_config(const struct config *cfg)
{
	struct xvfb x;

	C = cfg;
	if (xvfb_start(&x, cfg->screen, cfg->extra) != 0
	    || !(D = XOpenDisplay(x.display))) {
		run("server", no_server);
		xvfb_stop(&x);
		return;
	}
	W.pixid = XCreatePixmap(D, DefaultRootWindow(D), PW, PH,
	    (unsigned)DefaultDepth(D, DefaultScreen(D)));
	W.winid = _TRIM_NO_ID;
	W.id = W.pixid;
	W.flag = _TRIM_DEFPIX;
	W.vxmin = W.vymin = 0;
	W.width = PW;
	W.height = PH;
	G = XCreateGC(D, W.pixid, 0, NULL);
	run("uninitialized use, then Trim_init", t_uninitialized);
	run("grey ramp", t_grey_ramp);
	if (cfg->klass == PseudoColor)
		run("nearly full colormap", t_palette_full);
	run("presenting a buffer", t_present);
	run("viewport", t_viewport);
	run("visualization errors", t_vis_errors);
	run("several ids, replacing an id", t_ids);
	run("flat rendering", t_render_flat);
	run("light", t_render_light);
	run("two visualizations alive", t_two_alive);
	run("wireframe rendering", t_render_wire);
	run("domain curve", t_domain_curve);
	run("domain tree", t_domain_tree);
	run("grid and triangulation", t_domain_grid_tess);
	run("NURBS trim", t_domain_nurbs);
	run("trimmed domain", t_trimmed_domain);
	run("axes", t_axes);
	Trim_close();
	if (shot)
		XDestroyImage(shot);
	shot = NULL;
	XFreeGC(D, G);
	XFreePixmap(D, W.pixid);
	XCloseDisplay(D);
	D = NULL;
	xvfb_stop(&x);
}

/* Brightness of pixel p in d's default colormap (0..765). */
static int
pixel_level(Display *d, unsigned long p)
{
	XColor c;

	c.pixel = p;
	XQueryColor(d, DefaultColormap(d, DefaultScreen(d)), &c);
	return (c.red >> 8) + (c.green >> 8) + (c.blue >> 8);
}

/* The other palette classes at 8 bits (-cc 0 StaticGray, 1 GrayScale,
 * 2 StaticColor) work; DirectColor (-cc 5) is refused with
 * _TRIM_ERR_DISP.  (Xvfb has no 1- or 4-bit screens.) */
static void
t_odd_visuals(void)
{
	static const char *const cc[4][3]
	    = { { "-cc", "0", NULL }, { "-cc", "1", NULL },
		      { "-cc", "2", NULL }, { "-cc", "5", NULL } };
	static const char *const screen[4]
	    = { "64x64x8", "64x64x8", "64x64x8", "64x64x24" };
	struct xvfb x;
	Display *d;
	TWin_t w;
	Visual_par_t vis;
	Obj_attrib_t attr;
	int id = 0, k, i, mono;

	for (k = 0; k < 4; k++) {
		CHECK_INT(xvfb_start(&x, screen[k], cc[k]), 0);
		if (!(d = XOpenDisplay(x.display))) {
			CHECK(d != NULL);
			xvfb_stop(&x);
			continue;
		}
		CHECK_INT(DefaultVisual(d, DefaultScreen(d))->class,
		    k < 3 ? k : DirectColor);
		Trim_error_clear();
		Trim_init(d, DefaultColormap(d, DefaultScreen(d)));
		if (k < 3) {
			CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
			for (i = 1, mono = 1; i < _TRIM_NGREY; i++)
				mono &= pixel_level(d, _trim_grey[i])
				    >= pixel_level(d, _trim_grey[i - 1]);
			CHECK_MSG(mono, "class %d: ramp not monotonic", k);
			CHECK(pixel_level(d, _trim_grey[100]) > 700);
			CHECK(pixel_level(d, _trim_grey[0]) < 60);
		} else {
			CHECK_INT(Trim_error_number(), _TRIM_ERR_DISP);
			CHECK_CONTAINS(Trim_error_msg(), "DirectColor");
			memset(&w, 0, sizeof w);
			Trim_default_visual(&vis);
			Trim_default_attrib(&attr);
			CHECK_INT(Trim_visual_create(
			              &w, &vis, &attr, &square, 1, &id),
			    _TRIM_ERR_INIT);
		}
		Trim_close();
		XCloseDisplay(d);
		xvfb_stop(&x);
	}
}

static void
no_xvfb(void)
{
	TL_SKIP("Xvfb is not installed (.ci/setup installs it)");
}

int
main(void)
{
	size_t i;

	if (!xvfb_path()) {
		fprintf(stderr, "test-x11: Xvfb not found on PATH\n");
		TL_RUN(no_xvfb);
		return tl_done();
	}
	square = make_square();
	for (i = 0; i < sizeof configs / sizeof configs[0]; i++)
		run_config(&configs[i]);
	TL_RUN(t_odd_visuals);
	free(square);
	return tl_done();
}
