/* xtview_a.h - what the guide's xtreeview.c (section 4.1) takes from its
 * helper header: the window geometry, SQR, the rotation step, and the
 * prototypes of its static functions, which it calls before defining.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Installed as <trim/test/xtview_a.h> so the guide's program compiles
 * unchanged against an installed libtrim.  Include it after <trim/trim.h>
 * and <X11/Xlib.h>, as the guide does.
 */
#ifndef TRIM_TEST_XTVIEW_A_H
#define TRIM_TEST_XTVIEW_A_H

#include <X11/Xlib.h>

#include <trim/trim.h>

/* Window position and size (pixels). */
#define XW 100
#define YW 100
#define WW 600
#define HW 600

/* The square of a number. */
#define SQR(x) ((x) * (x))

/* An arrow key rotates the centre of projection by M_PI / ROTSTEP. */
#define ROTSTEP 36

/* The guide's programs take M_PI from <math.h> through __USE_BSD, which
 * a strict ANSI or C99 compiler does not honour: pi is here then. */
#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void init_X(Display **disp, Colormap *map);
static void new_window(Display *disp, TWin_t *win, GC *gc, Colormap cmap);
static BOOL new_cop(point_r3 *cop, point_r3 *cs, int dir);
static void visual_do(
    Display *disp, TWin_t *win, GC gc, Trimmed_surface_t **data);

#endif /* TRIM_TEST_XTVIEW_A_H */
