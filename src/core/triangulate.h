/* triangulate.h - the trimmed-domain triangulation (internal; owner:
 * tessellation).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Input: the sampled, oriented trimming loops and a grid.  The loops are
 * cut at every grid line they cross (the crossings decided by exact
 * orientation tests against the grid vertices, so the cut polyline runs
 * through the cells in exactly the order the true segments do); the grid
 * is refined locally until every grid edge meets the trims at most once
 * and every loop meets a grid line; then each cell is kept whole, clipped
 * to the polygons the trims cut out of it, or dropped.  Trim points and
 * crossings are vertices shared by the cells on both sides, and every
 * triangle lies inside one grid cell, so the certificate of grid.h holds
 * for each triangle with the bound of its cell.
 */
#ifndef TRIM_CORE_TRIANGULATE_H
#define TRIM_CORE_TRIANGULATE_H

#include <trim/trim-types.h>

#include "core/tree.h"

/* The result, in the guide's 1-based arrays (element 0 unused), ready
 * to move into a Trimmed_surface_t. */
struct trim_tri_result {
	int npt;
	point_r2 *pt;       /* [1..npt] */
	int ntri;
	Polvert_t *tri;     /* [1..ntri], counter-clockwise, [3] = 0 */
	int nseg;
	Poledge_t *seg;     /* the unique edges, [1..nseg] */
	unsigned char *cell_used; /* [(nu-1)*(nv-1)] of the final grid,
	                             cell (i, j) at j * (nu - 1) + i */
	int ntrim_points;   /* points that lie on the trims */
	int nbad;           /* on _TRIM_ERR_GRID: offending grid edges */
	point_r2 (*bad)[2]; /* [0..nbad-1], as domain segments */
	int rounds;         /* grid refinement rounds used */
};

/* Triangulate the active region of loops over grid g.  g is refined in
 * place (iso-lines inserted between the contacts) where a grid edge
 * meets the trims more than once.  Returns 0, _TRIM_ERR_GRID (res->bad
 * lists the edges that could not be fixed within _TRIM_MAXISO) or
 * _TRIM_ERR_GENERIC; the error is set.  Free res with
 * trim_tri_result_clear() in every case. */
int trim_triangulate(const struct trim_loops *loops, Grid_par_t *g,
                     struct trim_tri_result *res);

void trim_tri_result_clear(struct trim_tri_result *res);

#endif /* TRIM_CORE_TRIANGULATE_H */
