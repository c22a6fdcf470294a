/* mesh-check.h - validity checker of domain tessellations (internal;
 * owner: tessellation).  Used by the tests and, in debug builds
 * (--enable-debug=yes), on every tessellation the library returns.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_MESH_CHECK_H
#define TRIM_CORE_MESH_CHECK_H

#include <trim/trim-types.h>

#include "core/tree.h"

/* Tolerances of the checks that cannot be exact. */
#define TRIM_CHECK_AREA_TOL 1e-9   /* total area vs the trims' area */
#define TRIM_CHECK_ON_TRIM_TOL 1e-11 /* boundary edge end to a trim:
                                        the triangulation snaps points
                                        within 1e-12 onto grid lines */
#define TRIM_CHECK_FLAT_TOL 1e-14  /* a triangle whose corners are all
                                      this close to the line of one
                                      trim segment is flat: a hundred
                                      ulps of a unit-square coordinate */

/* Check that the domain triangulation of ts covers exactly the active
 * region of the sampled loops: indices valid, every triangle
 * counter-clockwise with positive area (exact test) and not flat (three
 * points of one straight trim segment, collinear but for rounding, make
 * no triangle; a thin trimmed sliver of width 1e-12 may still make
 * needles), every directed edge
 * used once and every edge shared by at most two triangles with opposite
 * orientation, edges without a twin lying on the trims or the border of
 * the square, no vertex inside another edge (T-junction), no triangle
 * centroid outside the active region, and total area equal to the
 * polygonal active area within TRIM_CHECK_AREA_TOL.  Returns 0, or
 * _TRIM_ERR_GENERIC with the first problem in the error message. */
int trim_tess_check(const Trimmed_surface_t *ts,
                    const struct trim_loops *loops);

#endif /* TRIM_CORE_MESH_CHECK_H */
