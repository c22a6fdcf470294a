/* trim-tess.h - libtrim extensions beyond the 2.0 guide: tessellation
 * reports, certified bounds, grid conflicts (owner: tessellation).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 */
#ifndef TRIM_TRIM_TESS_H
#define TRIM_TRIM_TESS_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Most points the trimming curves may be sampled into, over all loops of
 * a surface; a CRT that would need more fails with _TRIM_ERR_CRT. */
#define TRIM_MAX_TRIM_POINTS 2000000

/* Most cells an adaptive grid may have (2^24: some 33 million triangles
 * and 2 GB of mesh); an SRT that would need more fails with
 * _TRIM_ERR_SRT rather than exhaust the machine's memory. */
#define TRIM_MAX_GRID_CELLS 16777216

/* What a tessellation did, for tools and the editor. */
typedef struct Trim_tess_report {
	REAL bound;       /* certified bound of |S(uv) - mesh(uv)| over every
	                     triangle: the largest bound of the grid cells
	                     that hold triangles; -1 on failure */
	int iso_u, iso_v; /* iso-lines of the grid used (after refinement;
	                     above _TRIM_MAXISO when an adaptive SRT
	                     needs grid cells cut into sub-cells, or when
	                     the refinement of a grid near that many needs
	                     room: it inserts up to _TRIM_MAXISO lines) */
	int iso_added;    /* iso-lines the local refinement inserted */
	int trim_samples; /* points the CRT sampling produced */
	REAL sample_crt;  /* the CRT the trims were sampled at: the one
	                     asked, or a quarter of it (up to three times)
	                     when NURBS trims passing closer than their
	                     chord error crossed as polygons */
	int ntrim_points; /* mesh points that lie on the trims */
	int npt, nseg, npol; /* the tessellation's counts */
	double ms;        /* wall time of the tessellation, milliseconds */
	/* On _TRIM_ERR_GRID: the grid edges that still meet the trims more
	 * than once, as domain segments bad[k][0] - bad[k][1],
	 * k = 0..nbad-1 (plain 0-based C array), for the editor to
	 * highlight.  NULL otherwise. */
	int nbad;
	point_r2 (*bad)[2];
} Trim_tess_report;

/* Trim_triangulation() and Trim_nurbs_triangulation() with a report
 * (report may be NULL).  The report is filled on success and on failure
 * (then bound = -1 and, for _TRIM_ERR_GRID, the offending edges); free
 * its arrays with Trim_tess_report_free(). */
TRIM_API int Trim_triangulation_ex(Trimmed_nurbs_t *tnurbs, Trim_par_t *par,
                                   Trimmed_surface_t **tsurf,
                                   Trim_tess_report *report);
TRIM_API int Trim_nurbs_triangulation_ex(nurbs_surface *nurbs,
                                         Trim_par_t *par,
                                         Trimmed_surface_t **tsurf,
                                         Trim_tess_report *report);

/* Free the arrays of a report (not the report) and zero it.  NULL is
 * allowed. */
TRIM_API void Trim_tess_report_free(Trim_tess_report *report);

/* The certified deviation bound of a tessellation the library made: every
 * point of every triangle, mapped through the barycentric interpolation
 * of its corners' surface points, lies within this distance of the
 * surface point at the same (u, v).  -1 for a surface the library did
 * not make. */
TRIM_API REAL Trim_surface_bound(const Trimmed_surface_t *tsurf);

/* Check that a domain tessellation covers exactly the active region of
 * tnurbs (NULL: the whole unit square): counter-clockwise triangles,
 * none flat (corners on the line of one trim segment but for rounding),
 * every interior edge shared by two triangles with opposite orientation,
 * boundary edges on the trims or the square, no T-junction, total area
 * equal to the polygonal active area, no triangle outside.
 * Returns 0, or _TRIM_ERR_GENERIC with the first problem in the error
 * message (also for a surface or tree the readers would refuse, named as
 * Trim_check_trimmed_nurbs() names it). */
TRIM_API int Trim_tess_check(const Trimmed_surface_t *tsurf,
                             const Trimmed_nurbs_t *tnurbs);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_TESS_H */
