/* x11.h - the X11 layer's state and its internal functions (internal;
 * owner: x11).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Everything Trim_init() learns about the display lives in one
 * struct trim_x11: the visual and its pixel format, the palette of an
 * 8-bit colormap, whether MIT-SHM works, and the table of live
 * visualizations.  The public functions of trim.h are thin wrappers.
 */
#ifndef TRIM_X11_X11_H
#define TRIM_X11_X11_H

#include <stdint.h>

#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

#include <trim/trim.h>
#include "render/render.h"

/* Palette visuals (PseudoColor, GrayScale, StaticColor, StaticGray):
 * a colour cube of TRIM_X11_CUBE^3 entries beside the grey ramp, and a
 * 15-bit RGB lookup table into the nearest of them. */
#define TRIM_X11_CUBE 4
#define TRIM_X11_LUT_BITS 5
#define TRIM_X11_LUT_SIZE (1 << (3 * TRIM_X11_LUT_BITS))

/* The background of Trim_visual_do() and of the domain drawings: the
 * colour of _trim_grey[0]. */
#define TRIM_X11_BACKGROUND 0x000000u

struct trim_x11_view; /* one visualization (visual.c) */

struct trim_x11 {
	Display *disp; /* NULL until Trim_init() succeeds */
	Colormap map;
	int screen;
	Visual *visual;
	int klass; /* TrueColor, PseudoColor, ... */
	int depth;
	int bpp; /* bits per pixel of ZPixmap images */
	BOOL wrap; /* images can wrap 0xAARRGGBB buffers */
	BOOL shm; /* MIT-SHM usable (cleared when attach fails) */
	GC gc; /* for images and domain drawing */

	/* TrueColor: pixel = red[r] | green[g] | blue[b] | opaque. */
	unsigned long red[256], green[256], blue[256];
	unsigned long opaque; /* bits of no channel (alpha of depth 32) */

	/* Palette visuals. */
	BOOL palette;
	unsigned long *lut; /* TRIM_X11_LUT_SIZE pixels */
	unsigned long *owned; /* pixels Trim_init() allocated, to free */
	int nowned;

	/* Live visualizations. */
	struct trim_x11_view **views;
	int nviews, maxviews;
	int next_id;
};

/* The one state of the library's X11 layer. */
extern struct trim_x11 trim_x11_state;

/* _TRIM_ERR_INIT with a message naming fn when Trim_init() has not
 * succeeded; 0 otherwise. */
int trim_x11_check_init(const char *fn);

/* The viewport of win must be sane and win->id a drawable of the
 * initialized depth: 0, _TRIM_ERR_VIS or _TRIM_ERR_DISP (fn names the
 * caller in the message). */
int trim_x11_check_drawable(const TWin_t *win, const char *fn);

/* The pixel value of 0x00RRGGBB in the initialized visual. */
unsigned long trim_x11_pixel(uint32_t rgb);

/* Catch X errors between push and pop (Xlib's handler is global; these
 * do not nest).  pop returns the first error code seen, 0 if none. */
void trim_x11_trap_push(Display *disp);
int trim_x11_trap_pop(Display *disp);

/* Colours (init.c): fill the grey ramp and the palette of a palette
 * visual, or the channel tables of TrueColor.  0 or an error code. */
int trim_x11_colors_init(struct trim_x11 *x);
void trim_x11_colors_free(struct trim_x11 *x);

/* Presenting (present.c).  A target holds the render buffer of one
 * visualization and the XImage that shows it. */
struct trim_x11_target {
	int width, height; /* of the buffer: vxmin + w, vymin + h */
	trim_pixbuf *pb; /* what the renderer draws into */
	trim_pixbuf shm_pb; /* pb when its pixels live in shared memory */
	XImage *img; /* wraps pb, or the converted pixels */
	XShmSegmentInfo seg; /* shmid < 0: no segment */
	BOOL use_shm;
	BOOL pending; /* an XShmPutImage may still read the memory */
};

void trim_x11_target_init(struct trim_x11_target *t);
/* (Re)make t for a viewport ending at (xend, yend).  0 or an error. */
int trim_x11_target_size(struct trim_x11_target *t, int xend, int yend);
/* Wait until the server no longer reads t's memory, then clear it. */
void trim_x11_target_begin(struct trim_x11_target *t);
/* Show the viewport of t->pb in d.  0 or an error code. */
int trim_x11_target_show(struct trim_x11_target *t, Drawable d, int vxmin,
    int vymin, int width, int height);
void trim_x11_target_free(struct trim_x11_target *t);

/* For tests: show pb's viewport (vxmin, vymin, width, height of win) in
 * win->id through a temporary target, as Trim_visual_do() would. */
int trim_x11_present_pixbuf(const TWin_t *win, const trim_pixbuf *pb);

/* Visualizations (visual.c). */
void trim_x11_views_free(struct trim_x11 *x);
/* Number of live visualizations (for tests). */
int trim_x11_nviews(void);

/* Domain drawing (domain.c): the window point of domain point (s, t). */
void trim_x11_domain_point(const TWin_t *win, REAL s, REAL t, int *x, int *y);

#endif /* TRIM_X11_X11_H */
