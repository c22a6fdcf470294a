/* trim-core.h - the functions of the trim library 2.0 that need no X11.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Reading surfaces (2.1), tessellation (2.2), information (2.3), the
 * display-independent visualization helpers of 2.4.3, and the error
 * functions (2.5), with the guide's names and argument lists.  A program
 * that renders no X window (a converter, a headless renderer) may include
 * only this header; <trim/trim.h> includes it.
 *
 * Conventions:
 * - Arrays are 1-based (see trim-types.h).
 * - A function returning int returns 0 on success and one of the
 *   _TRIM_ERR_* codes on failure; a void function reports failure through
 *   Trim_error_number().  On failure an out-pointer is set to NULL.
 * - The error state (2.5) is set by a failure and kept until the next
 *   failure or Trim_error_clear(): a success does not reset it.  To see
 *   whether a void function failed, call Trim_error_clear() before it.
 * - Every object a function allocates has a paired free function; free
 *   functions accept NULL.
 */
#ifndef TRIM_TRIM_CORE_H
#define TRIM_TRIM_CORE_H

#include <stdio.h>

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* =====================================================================
 * 2.1 Read surfaces
 * =================================================================== */

/* Read a NURBS surface (.db) from the open stream f.  On success *nurbs
 * is a new surface that the caller frees with Trim_free_nurbs().  On
 * failure *nurbs is NULL and the error (file, line, column, what was
 * expected) is in Trim_error_msg().  The stream is not closed. */
TRIM_API int Trim_read_nurbs(FILE *f, nurbs_surface **nurbs);

/* Read a trimmed NURBS surface (.tree) from f; as Trim_read_nurbs(),
 * the result is freed with Trim_free_trimmed_nurbs(). */
TRIM_API int Trim_read_trimmed_nurbs(FILE *f, Trimmed_nurbs_t **tnurbs);

/* Free what the readers made.  NULL is allowed. */
TRIM_API void Trim_free_nurbs(nurbs_surface *nurbs);
TRIM_API void Trim_free_trimmed_nurbs(Trimmed_nurbs_t *tnurbs);

/* =====================================================================
 * 2.2 Tessellation
 * =================================================================== */

/* Fill par.  sub is _TRIM_UNIFORM (nu x nv iso-lines, each clamped to
 * [_TRIM_MINISO, _TRIM_MAXISO]) or _TRIM_ADAPTIVE (iso-lines from srt);
 * crt is the trimming-curve tolerance.  Tolerances are in the units of
 * the surface's coordinates.  A uniform grid goes through every distinct
 * knot (so a surface with more knots than nu gets more lines), and any
 * grid gains lines between the crossings of a grid edge that meets the
 * trims more than once (up to _TRIM_MAXISO; _TRIM_ERR_GRID past it):
 * tsurf->grid and tsurf->par hold what was used. */
TRIM_API void Trim_set_params(Sub_type_t sub, int nu, int nv, REAL srt,
                              REAL crt, Trim_par_t *par);

/* Read back the parameters of par (as set, or as computed by a
 * tessellation: tsurf->par holds the values actually used). */
TRIM_API void Trim_get_params(Trim_par_t *par, Sub_type_t *sub, int *nu,
                              int *nv, REAL *srt, REAL *crt);

/* Tessellate the domain of an untrimmed surface (the whole unit square)
 * or of a trimmed one.  On success *tsurf is new, owned by the caller
 * (Trim_delete_surface()), and holds the domain points, segments and
 * polygons, the grid used and the parameters; its surface.* arrays are
 * NULL until Trim_new_surface().  Errors: _TRIM_ERR_SRT, _TRIM_ERR_CRT,
 * _TRIM_ERR_GRID, _TRIM_ERR_GENERIC (bad argument, out of memory, or a
 * surface or tree the readers would refuse: the message names the knot,
 * point or curve, as Trim_check_trimmed_nurbs() does). */
TRIM_API int Trim_nurbs_triangulation(nurbs_surface *nurbs, Trim_par_t *par,
                                      Trimmed_surface_t **tsurf);
TRIM_API int Trim_triangulation(Trimmed_nurbs_t *tnurbs, Trim_par_t *par,
                                Trimmed_surface_t **tsurf);

/* Map the domain tessellation onto the surface nurbs (for a trimmed
 * surface, tnurbs->nurbs): fills tsurf->surface.* (and the exact surface
 * normals, kept inside the library).  Calling it again recomputes them. */
TRIM_API void Trim_new_surface(nurbs_surface *nurbs, Trimmed_surface_t *tsurf);

/* Save the surface tessellation as Wavefront OBJ text in the file named
 * fn (the guide's ".mbj").  The file is written atomically. */
TRIM_API void Trim_save_mbj(Trimmed_surface_t *tsurf, char *fn);

/* Free a tessellation made by Trim_triangulation() or
 * Trim_nurbs_triangulation().  NULL is allowed. */
TRIM_API void Trim_delete_surface(Trimmed_surface_t *tsurf);

/* =====================================================================
 * 2.3 Information
 * =================================================================== */

/* Bounding box of a surface (it encloses every point of the surface). */
TRIM_API void Trim_nurbs_bbox(nurbs_surface *nurbs, Bbox_t *bb);

/* Bounding box of one tessellated surface, or of nsurf of them
 * (vtsurf[0..nsurf-1], a plain C array): of the points surface.pt[] its
 * polygons and segments use (a mesh file's unused vertices do not
 * count), or of all surface.pt[1..npt] when it has neither. */
TRIM_API void Trim_surface_bbox(Trimmed_surface_t *tsurf, Bbox_t *bb);
TRIM_API void Trim_surface_list_bbox(Trimmed_surface_t **vtsurf, int nsurf,
                                     Bbox_t *bb);

/* =====================================================================
 * 2.4.3 Visualization helpers that need no display
 * =================================================================== */

/* Defaults of table 2.2 (mode, light system and position, projection
 * functions Trim_persp3_par / Trim_persp3) and table 2.3. */
TRIM_API void Trim_default_visual(Visual_par_t *vis);
TRIM_API void Trim_default_attrib(Obj_attrib_t *attr);

/* The built-in perspective: Trim_persp3_par() sets up the projection of
 * view onto the viewport (vxmin, vymin, width, height), filling view->di
 * and view->da when they are 0.0; Trim_persp3() then projects one point
 * to pixel coordinates and a depth (larger is farther).  The state is
 * per thread. */
TRIM_API void Trim_persp3_par(View_par_t *view, int vxmin, int vymin,
                              unsigned int width, unsigned int height);
TRIM_API void Trim_persp3(point_r3 *pt, int *vx, int *vy, REAL *pz);

/* =====================================================================
 * 2.5 Error functions
 * =================================================================== */

/* The calling thread's last error, _TRIM_ERR_NONE if none. */
TRIM_API int Trim_error_number(void);

/* Its message, e.g. "plane.db:7:12: expected a number, found 'x'".  The
 * string belongs to the library and stays valid until the next call into
 * the library from the same thread. */
TRIM_API char *Trim_error_msg(void);

/* Reset the calling thread's error state. */
TRIM_API void Trim_error_clear(void);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_CORE_H */
