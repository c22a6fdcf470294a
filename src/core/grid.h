/* grid.h - tessellation grids and their certified bounds
 * (internal; owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A grid is a Grid_par_t: increasing iso-values u[1..nu], v[1..nv] in the
 * unit square with u[1] = v[1] = 0 and u[nu] = v[nv] = 1, always
 * containing every distinct knot value (mapped to the unit square).
 *
 * The certificate (Filip, Magedson, Markot 1986): over a grid cell of size
 * h x k, |S(p) - L(p)| <= (h^2 Muu + 2 h k Muv + k^2 Mvv) / 8 for the
 * linear interpolant L on ANY triangle contained in the cell, where Muu,
 * Muv, Mvv bound |S_ss|, |S_st|, |S_tt| over the cell.  So a triangulation
 * whose triangles never straddle a cell boundary inherits the cell bounds.
 */
#ifndef TRIM_CORE_GRID_H
#define TRIM_CORE_GRID_H

#include <stddef.h>

#include <trim/trim-types.h>

/* Second-derivative bounds of a surface over a domain rectangle. */
typedef struct {
	REAL muu, muv, mvv;
} trim_bound2;

/* Allocate g->u[1..nu], g->v[1..nv] (g->nu, g->nv set).  Returns 0 or
 * _TRIM_ERR_GENERIC (error set) when nu or nv is out of range. */
int trim_grid_alloc(Grid_par_t *g, int nu, int nv);

/* Free the arrays of g (not g itself) and zero it; Grid_par_t made by the
 * library on the heap is freed with trim_grid_clear(g); free(g).  The
 * arrays hold exactly nu + 1 and nv + 1 values ([0] unused), so
 * trim_grid_insert() may move them. */
void trim_grid_clear(Grid_par_t *g);

/* dst = a copy of grid src (dst allocated as by trim_grid_alloc()).
 * Returns 0 or _TRIM_ERR_GENERIC (error set). */
int trim_grid_copy(Grid_par_t *dst, const Grid_par_t *src);

/* Uniform grid: at most nu x nv iso-lines (clamped to
 * [_TRIM_MINISO, _TRIM_MAXISO], and at least 2), containing every knot,
 * spread as evenly as the knots allow (the widest cell is as narrow as it
 * can be).  It has exactly nu x nv lines unless the knots force more: a
 * direction with K distinct knot values gets max(nu, K) lines, and
 * _TRIM_ERR_GRID when K > _TRIM_MAXISO.  Returns 0 or an error code. */
int trim_grid_uniform(
    const nurbs_surface *nurbs, int nu, int nv, Grid_par_t *g);

/* The same from a bounds table (bounds.h; its knot breaks), without
 * working them out again. */
struct trim_bounds;
int trim_grid_uniform_table(
    const struct trim_bounds *t, int nu, int nv, Grid_par_t *g);

/* Adaptive certified grid: the fewest iso-lines (per knot span) such that
 * every cell's bound is <= srt.  _TRIM_ERR_SRT (error set, naming the
 * count needed) when a direction would need more than _TRIM_MAXISO. */
int trim_grid_adaptive(const nurbs_surface *nurbs, REAL srt, Grid_par_t *g);

/* The same from a bounds table (bounds.h) the caller keeps, to plan many
 * grids of one surface (an SRT slider) without recomputing the bounds. */
struct trim_bounds;
int trim_grid_adaptive_table(
    const struct trim_bounds *t, REAL srt, Grid_par_t *g);

/* What planning precomputes on a bounds table (maxima of its bounds
 * over blocks; grid.c), made with the table by trim_bounds_new().
 * NULL (error set) when out of memory. */
struct trim_grid_aid;
struct trim_grid_aid *trim_grid_aid_new(const struct trim_bounds *t);
void trim_grid_aid_free(struct trim_grid_aid *a);
/* The bytes trim_grid_aid_new() takes for table t. */
size_t trim_grid_aid_bytes(const struct trim_bounds *t);

/* When SRT needs more than _TRIM_MAXISO lines (a full cylinder at 1e-5
 * of its diagonal needs about 380 around), a tessellator may cut each
 * grid cell into fu x fv equal sub-cells (triangles inside cells, no new
 * iso-lines).  This gives the grid g (at most _TRIM_MAXISO lines, every
 * knot) and the factors: the sub-cells' bounds are all <= srt.  It is
 * trim_grid_adaptive_table() with fu = fv = 1 whenever that succeeds;
 * _TRIM_ERR_SRT only when even TRIM_GRID_MAX_REFINE sub-cells per cell
 * would not do. */
#define TRIM_GRID_MAX_REFINE 64
int trim_grid_adaptive_refined(
    const struct trim_bounds *t, REAL srt, Grid_par_t *g, int *fu, int *fv);

/* The largest bound over the sub-cells of such a refined grid. */
REAL trim_grid_bound_refined(
    const struct trim_bounds *t, const Grid_par_t *g, int fu, int fv);

/* Bounds of the second derivatives over [s0,s1] x [t0,t1] (which must lie
 * inside one knot span in each direction, as grid cells do), and the
 * resulting certified deviation bound of the cell.  Computed on the
 * cell's own Bezier sub-patch: the tightest bound offered.  A cell
 * crossing knot lines gets the largest bound of its pieces (valid where
 * the surface is C1 there).  HUGE_VAL (error set) for a bad surface. */
void trim_grid_cell_derivs(const nurbs_surface *nurbs, REAL s0, REAL s1,
    REAL t0, REAL t1, trim_bound2 *b);
REAL trim_grid_cell_bound(
    const nurbs_surface *nurbs, REAL s0, REAL s1, REAL t0, REAL t1);

/* Largest cell bound over the whole grid, each cell bounded from the
 * table of bounds.h (up to 8 x 8 sub-rectangles per span): certified, cheap
 * (no patch extraction per cell), possibly a little above the largest
 * trim_grid_cell_bound().  HUGE_VAL (error set) for an invalid surface. */
REAL trim_grid_bound(const nurbs_surface *nurbs, const Grid_par_t *g);
REAL trim_grid_bound_table(const struct trim_bounds *t, const Grid_par_t *g);

/* Insert iso-value x into the u (dir 0) or v (dir 1) list, keeping it
 * sorted (the array grows, so g->u or g->v may move); no-op when already
 * present.  Returns 0, or _TRIM_ERR_GRID when the list would exceed
 * _TRIM_MAXISO, _TRIM_ERR_GENERIC out of memory (g unchanged). */
int trim_grid_insert(Grid_par_t *g, int dir, REAL x);

#endif /* TRIM_CORE_GRID_H */
