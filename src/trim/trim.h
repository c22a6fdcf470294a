/* trim.h - the trim library 2.0: the whole public API.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * This is the header the guide's programs include.  It adds the X11 part
 * of section 2.4 (initialization, domain drawing, 3D visualization) to the
 * display-independent functions of <trim/trim-core.h>, and pulls in the
 * library's own extensions (file writers, evaluation, tessellation
 * reports, headless rendering).
 */
#ifndef TRIM_TRIM_H
#define TRIM_TRIM_H

#include <X11/Xlib.h>

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------------
 * Output windows
 * ------------------------------------------------------------------- */
#define _TRIM_DEFWIN 0   /* TWin_t.flag: draw into winid */
#define _TRIM_DEFPIX 1   /* TWin_t.flag: draw into pixid */
#define _TRIM_NO_ID 0L   /* a window or pixmap id not yet made */

typedef struct {
	int xpos;            /* x screen position */
	int ypos;            /* y screen position */
	int vxmin;           /* x window origin */
	int vymin;           /* y window origin */
	unsigned int width;  /* window width */
	unsigned int height; /* window height */
	Window winid;        /* window id */
	Window pixid;        /* pixmap id */
	Drawable id;         /* default id to be used */
	BOOL flag;           /* set id with winid or pixid */
} TWin_t;

/* The grey ramp: pixel values of _TRIM_NGREY greys from black
 * (_trim_grey[0]) to white (_trim_grey[_TRIM_NGREY-1]) in the colormap
 * given to Trim_init().  Valid between Trim_init() and Trim_close(). */
TRIM_API extern unsigned long _trim_grey[_TRIM_NGREY];

/* =====================================================================
 * 2.4.1 Initialization
 * =================================================================== */

/* Begin using the X11 functions on disp with colormap map (allocates the
 * grey ramp and the shading colours; on an 8-bit PseudoColor map that is
 * full, the nearest existing colours are used).  Trim_close() frees what
 * Trim_init() allocated and destroys every visualization still alive. */
TRIM_API void Trim_init(Display *disp, Colormap map);
TRIM_API void Trim_close(void);

/* =====================================================================
 * 2.4.2 Parametric domain (drawn into win->id, the unit square mapped
 * onto the window's viewport)
 * =================================================================== */
TRIM_API void Trim_draw_domain(TWin_t *win, BOOL fill);
TRIM_API void Trim_draw_curve(TWin_t *win, Trimming_curve_t *curve, BOOL hole,
                              BOOL fill);
TRIM_API void Trim_draw_tree(TWin_t *win, Trimmed_nurbs_t *tnurbs, BOOL fill);
TRIM_API void Trim_draw_grid(TWin_t *win, Grid_par_t *grid);
TRIM_API void Trim_draw_triangulation(TWin_t *win, Trimmed_surface_t *tsurf);
TRIM_API void Trim_draw_trimmed_domain(TWin_t *win, Trimmed_nurbs_t *tnurbs,
                                       Trimmed_surface_t *tsurf);

/* =====================================================================
 * 2.4.3 Tessellated surfaces
 * =================================================================== */

/* Draw the x, y, z axes through view->cs with the projection of vis. */
TRIM_API void Trim_draw_axes(TWin_t *win, Visual_par_t *vis, View_par_t *view);

/* Prepare a visualization of vtsurf[0..nsurf-1] into win with vis and
 * attr; *id names it.  The surfaces are borrowed: they must stay alive
 * and unchanged until Trim_visual_destroy(*id) or a new
 * Trim_visual_create() on the same id.  Calling it with an *id that is
 * already alive replaces that visualization (the guide's programs do this
 * to change mode).  Errors: _TRIM_ERR_INIT, _TRIM_ERR_VIS, _TRIM_ERR_ATTR,
 * _TRIM_ERR_DISP, _TRIM_ERR_GENERIC. */
TRIM_API int Trim_visual_create(TWin_t *win, Visual_par_t *vis,
                                Obj_attrib_t *attr, Trimmed_surface_t **vtsurf,
                                int nsurf, int *id);

/* Render visualization id with view into its window.  Errors:
 * _TRIM_ERR_INIT, _TRIM_ERR_VIS (no such id), _TRIM_ERR_VIEW. */
TRIM_API int Trim_visual_do(int id, View_par_t *view);

/* Free visualization id.  An unknown id is ignored. */
TRIM_API void Trim_visual_destroy(int id);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_H */
