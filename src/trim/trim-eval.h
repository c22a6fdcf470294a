/* trim-eval.h - libtrim extensions beyond the 2.0 guide: surface
 * evaluation (owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 */
#ifndef TRIM_TRIM_EVAL_H
#define TRIM_TRIM_EVAL_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Point p and first partial derivatives ds = dS/ds, dt = dS/dt of the
 * surface at the DOMAIN point (s, t) of the unit square (mapped linearly
 * onto the knot range [ku[degu+1], ku[ncpu+1]] x [kv[degv+1],
 * kv[ncpv+1]]; values outside [0, 1] are clamped).  Any of p, ds, dt may
 * be NULL.  Rational surfaces of degree 1 to 64 in each direction,
 * clamped or unclamped knots.  The surface is assumed valid (as the
 * readers return it); a degree outside [1, 64] gives NaN. */
TRIM_API void Trim_nurbs_eval(const nurbs_surface *nurbs, REAL s, REAL t,
    point_r3 *p, point_r3 *ds, point_r3 *dt);

/* Unit normal dS/ds x dS/dt at the domain point (s, t).  At a degenerate
 * point (a pole, a collapsed edge) it is the limit of the normal
 * approaching (s, t) from inside the domain; (0, 0, 1) only where the
 * surface degenerates all around. */
TRIM_API void Trim_nurbs_normal(
    const nurbs_surface *nurbs, REAL s, REAL t, point_r3 *n);

/* Point p (and derivative dp, may be NULL) of a NURBS trimming curve at
 * x in [0, 1], mapped linearly onto its knot range [knot[deg+1],
 * knot[ncp+1]].  Degrees 1 to 64; outside that, NaN. */
TRIM_API void Trim_curve_eval(
    const nurbs_curve *c, REAL x, point_r2 *p, point_r2 *dp);

/* Flags of Trim_save_obj_ex(). */
#define TRIM_OBJ_TEXCOORDS 1u /* "vt u v": each vertex's domain point */
#define TRIM_OBJ_NORMALS 2u /* "vn x y z": its exact unit normal */
#define TRIM_OBJ_DOMAIN 4u /* the domain tessellation, "v u v 0" */

/* Save a tessellation as Wavefront OBJ text in the file path, atomically
 * (a temporary file in the same directory, fsync, rename: on failure the
 * old file is left as it was).  Without TRIM_OBJ_DOMAIN it writes the
 * surface (after Trim_new_surface): "v x y z" per point, "vt" and "vn"
 * lines as flags ask (one of each per vertex, same index), then faces
 * "f a b c [d]" ("f a/a/a ..." with both).  TRIM_OBJ_NORMALS writes the
 * exact surface normals of a tessellation the library made, and
 * area-weighted mesh normals for one the program made itself.  Numbers have
 * `precision` significant digits (1..17; 0 for 17, which reads back to
 * the same doubles).  Returns 0, _TRIM_ERR_FWRITE (file problems,
 * message naming the file and the system error) or _TRIM_ERR_GENERIC
 * (nothing to save, bad indices).  A mesh from Trim_read_mesh() has no
 * domain: it saves, but not with TRIM_OBJ_TEXCOORDS or TRIM_OBJ_DOMAIN.
 * Trim_save_mbj(tsurf, fn) is Trim_save_obj_ex(tsurf, fn, 0, 17). */
TRIM_API int Trim_save_obj_ex(const Trimmed_surface_t *tsurf, const char *path,
    unsigned flags, int precision);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_EVAL_H */
