/* init.c - Trim_init() and Trim_close(): the display, its visual and its
 * pixel format, MIT-SHM, and the X error trap.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The library draws with the default visual of the display's default
 * screen, the one the guide's programs create their windows and pixmaps
 * with (DefaultDepth).  Supported: TrueColor at any depth, and the
 * palette classes (PseudoColor, GrayScale, StaticColor, StaticGray) up
 * to 12 bits.  DirectColor would need writable channel ramps in a
 * colormap the caller gave us, so it is refused with _TRIM_ERR_DISP.
 */
#include "config.h"

#include <string.h>

#include "core/error.h"
#include "x11/x11.h"

struct trim_x11 trim_x11_state;

int
trim_x11_check_init(const char *fn)
{
	if (trim_x11_state.disp)
		return 0;
	return trim_error_set(_TRIM_ERR_INIT,
	    "%s: Trim_init() has not been called (or failed)", fn);
}

/* ---------------------------------------------------------------------
 * The error trap
 * ------------------------------------------------------------------- */
static int trap_code;
static XErrorHandler trap_old;

static int
trap_handler(Display *disp, XErrorEvent *ev)
{
	(void)disp;
	if (!trap_code)
		trap_code = ev->error_code;
	return 0;
}

void
trim_x11_trap_push(Display *disp)
{
	XSync(disp, False);
	trap_code = 0;
	trap_old = XSetErrorHandler(trap_handler);
}

int
trim_x11_trap_pop(Display *disp)
{
	XSync(disp, False);
	XSetErrorHandler(trap_old);
	trap_old = NULL;
	return trap_code;
}

int
trim_x11_check_drawable(const TWin_t *win, const char *fn)
{
	struct trim_x11 *x = &trim_x11_state;
	Window root;
	int gx, gy, failed;
	unsigned gw, gh, border, depth = 0;

	if (!win || win->id == _TRIM_NO_ID || win->width < 1 || win->height < 1
	    || win->vxmin < 0 || win->vymin < 0 || win->width > 16384
	    || win->height > 16384)
		return trim_error_set(
		    _TRIM_ERR_VIS, "%s: no window, or a bad viewport", fn);
	trim_x11_trap_push(x->disp);
	XGetGeometry(
	    x->disp, win->id, &root, &gx, &gy, &gw, &gh, &border, &depth);
	failed = trim_x11_trap_pop(x->disp);
	if (failed)
		return trim_error_set(_TRIM_ERR_VIS,
		    "%s: drawable 0x%lx does not exist", fn,
		    (unsigned long)win->id);
	if ((int)depth != x->depth)
		return trim_error_set(_TRIM_ERR_DISP,
		    "%s: drawable of depth %u, the display's "
		    "is %d",
		    fn, depth, x->depth);
	return 0;
}

/* ---------------------------------------------------------------------
 * Pixel format
 * ------------------------------------------------------------------- */
static int
pixmap_bpp(Display *disp, int depth)
{
	int n, i, bpp = 0;
	XPixmapFormatValues *f = XListPixmapFormats(disp, &n);

	for (i = 0; f && i < n; i++)
		if (f[i].depth == depth)
			bpp = f[i].bits_per_pixel;
	if (f)
		XFree(f);
	return bpp;
}

static int
host_byte_order(void)
{
	const uint32_t one = 1;
	unsigned char first;

	memcpy(&first, &one, 1);
	return first ? LSBFirst : MSBFirst;
}

/* Whether a ZPixmap image of x's visual has the layout of 0x00RRGGBB
 * words in host order, so it can wrap the renderer's buffer.  Depth 32
 * is left out: its top byte is alpha and must be opaque everywhere. */
static BOOL
can_wrap(const struct trim_x11 *x)
{
	return x->klass == TrueColor && x->depth == 24 && x->bpp == 32
	    && x->visual->red_mask == 0xff0000
	    && x->visual->green_mask == 0xff00 && x->visual->blue_mask == 0xff
	    && ImageByteOrder(x->disp) == host_byte_order();
}

static BOOL
shm_usable(Display *disp)
{
	int major, minor;
	Bool pixmaps;

	if (!XShmQueryExtension(disp))
		return FALSE;
	return XShmQueryVersion(disp, &major, &minor, &pixmaps) ? TRUE : FALSE;
}

static int
check_visual(const struct trim_x11 *x)
{
	switch (x->klass) {
	case TrueColor:
		return 0;
	case PseudoColor:
	case GrayScale:
	case StaticColor:
	case StaticGray:
		if (x->depth <= 12)
			return 0;
		break;
	default:
		break;
	}
	return trim_error_set(_TRIM_ERR_DISP,
	    "Trim_init: %d-bit %s visual not supported", x->depth,
	    x->klass == DirectColor ? "DirectColor" : "palette");
}

void
Trim_init(Display *disp, Colormap map)
{
	struct trim_x11 *x = &trim_x11_state;

	if (x->disp)
		Trim_close();
	if (!disp) {
		trim_error_set(_TRIM_ERR_DISP, "Trim_init: no display");
		return;
	}
	memset(x, 0, sizeof *x);
	x->disp = disp;
	x->map = map;
	x->screen = DefaultScreen(disp);
	x->visual = DefaultVisual(disp, x->screen);
	x->klass = x->visual->class;
	x->depth = DefaultDepth(disp, x->screen);
	x->bpp = pixmap_bpp(disp, x->depth);
	x->next_id = 1;
	if (!check_visual(x) && x->bpp == 0)
		trim_error_set(_TRIM_ERR_DISP,
		    "Trim_init: no pixmap format of depth %d", x->depth);
	if (check_visual(x) || x->bpp == 0 || trim_x11_colors_init(x)) {
		trim_x11_colors_free(x);
		memset(x, 0, sizeof *x);
		return;
	}
	x->wrap = can_wrap(x);
	x->shm = shm_usable(disp);
	x->gc = XCreateGC(disp, RootWindow(disp, x->screen), 0, NULL);
}

void
Trim_close(void)
{
	struct trim_x11 *x = &trim_x11_state;

	if (!x->disp)
		return;
	trim_x11_views_free(x);
	trim_x11_colors_free(x);
	if (x->gc)
		XFreeGC(x->disp, x->gc);
	XSync(x->disp, False);
	memset(x, 0, sizeof *x);
	memset(_trim_grey, 0, sizeof _trim_grey);
}
