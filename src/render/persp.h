/* persp.h - the built-in perspective of Trim_persp3_par / Trim_persp3 and
 * the viewer frame the renderer shares with it (internal; owner: render).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The view (table 2.4) looks from the centre of projection cop towards the
 * scene centre cs.  Viewer coordinates: xe to the right, ye up, ze along
 * the line of sight (ze > 0 in front of the viewer).  Automatic values:
 * di = r, da = the half window that just holds the sphere of radius r.  World +z is "up"
 * unless the line of sight is nearly vertical, then world +y is.  A point
 * projects onto the plane at distance di, whose square window of half
 * edge da centred on (ox, oy) fills the shorter side of the viewport.
 */
#ifndef TRIM_RENDER_PERSP_H
#define TRIM_RENDER_PERSP_H

#include <trim/trim-types.h>

/* Orthonormal viewer frame of a view. */
struct trim_frame {
	double cop[3];
	double right[3], up[3], fwd[3]; /* fwd: from cop towards cs */
	double dist;                    /* |cs - cop| */
};

/* The state Trim_persp3_par() sets up (one per thread). */
struct trim_persp {
	int valid;
	struct trim_frame f;
	double di, da, ox, oy, r;
	double scale;  /* pixels per unit of the projection plane */
	double cx, cy; /* pixel position of the window centre */
	double znear;  /* nearest ze drawn: closer geometry is clipped */
};

/* |v|, also where its squares overflow or underflow (a view of a mesh
 * 1e160 or 1e-160 across): the plain formula where it is exact enough,
 * components scaled to the largest where not. */
double trim_length3(const double v[3]);

/* 0, or _TRIM_ERR_VIEW with the error set for a view no perspective can
 * use: a NaN or infinite field, r <= 0, di or da < 0, cop == cs. */
int trim_persp_check_view(const View_par_t *view);

/* The viewer frame of a valid view (trim_persp_check_view() == 0). */
void trim_persp_frame(const View_par_t *view, struct trim_frame *f);

/* The calling thread's state as the last Trim_persp3_par() left it. */
const struct trim_persp *trim_persp_current(void);

#endif /* TRIM_RENDER_PERSP_H */
