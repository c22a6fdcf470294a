/* triangulate-cut.h - shared state of the triangulation's parts
 * (internal to triangulate.c: cutting and refinement, triangulate-mesh.c:
 * the mesh, and triangulate-cell.c: one cut cell).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_TRIANGULATE_CUT_H
#define TRIM_CORE_TRIANGULATE_CUT_H

#include <trim/trim-types.h>

#include "core/search.h"
#include "core/triangulate.h"

/* A point of a loop after cutting it at the grid lines. */
struct trim_rpt {
	REAL x, y;
	int ku; /* index (0-based) of the u iso-line it lies on, or -1 */
	int kv; /* the same for v */
};

/* A piece of a loop inside one cell, from a point on the cell boundary
 * to the next one. */
struct trim_chain {
	int cell;  /* j * (nu - 1) + i */
	int first; /* index of its first point in rp[] (absolute) */
	int nseg;  /* its segments; points first .. first + nseg (cyclic
	              within the loop) */
	int loop;  /* the loop it belongs to */
	int next;  /* next chain starting at the same boundary point, -1 */
};

/* One direction of the grid for fast lookups: lut[b] is a line index
 * near the largest one at or below b / nb, so trim_index_below takes a step
 * or two instead of a binary search. */
struct trim_axis {
	const REAL *X; /* 0-based iso-values */
	int n;
	int nb;   /* buckets; 0 when lut is missing */
	int *lut; /* [nb + 1] */
	int cap;  /* room of lut */
};

/* trim_index_below through the bucket table: the same answer (the search
 * corrects whatever the table says), in O(1) for grids whose lines are
 * not crowded into few buckets. */
static inline __attribute__((always_inline)) int
trim_line_below(const struct trim_axis *a, REAL x)
{
	const REAL *X = a->X;
	int k, n = a->n;
	if (!a->nb || !(x >= 0.0) || !(x < 1.0))
		return trim_index_below(X, n, x);
	k = a->lut[(int)(x * a->nb)];
	while (k > 0 && X[k] > x)
		k--;
	while (k + 1 < n && X[k + 1] <= x)
		k++;
	return k;
}

/* The trims cut at the final grid, from which the mesh is built. */
struct trim_refined {
	const struct trim_loops *loops;
	const REAL *U, *V; /* iso-values, 0-based */
	int nu, nv;
	const struct trim_rpt *rp; /* the cut loops' points */
	int nrp;
	const int *loop_first, *loop_n; /* each loop's points in rp */
	const int *rp_edge;        /* grid edge of each point, or -1 */
	const struct trim_axis *au, *av; /* lookups on U and V */
};

/* Stage 3: the domain mesh of r into res (points, triangles, edges,
 * cells used).  Returns 0, _TRIM_ERR_GRID (a cut cell could not be
 * triangulated) or _TRIM_ERR_GENERIC (out of memory), error set. */
int trim_tri_build_mesh(const struct trim_refined *r,
                        struct trim_tri_result *res);

/* Growable triangle output, 1-based as the guide's arrays: triangle k
 * (1 <= k <= ntri) is tri[k] = { a, b, c, 0 }; cap counts element 0. */
struct trim_tri_out {
	Polvert_t *tri;
	int ntri, cap;
	int failed; /* out of memory or a cell the clipper could not do */
};

/* Scratch of the cell clipper, kept from one cell to the next so that a
 * cell allocates nothing once the buffers have grown to the biggest
 * cell.  Zero it before the first cell; trim_cell_scratch_free(). */
struct trim_cell_scratch {
	void *bp;
	int capbp;
	int *ints;   /* per boundary point and per chain */
	int capints;
	int *poly;
	int cappoly;
};

void trim_cell_scratch_free(struct trim_cell_scratch *s);

/* What the cell clipper needs. */
struct trim_cut {
	const REAL *U, *V; /* iso-values, 0-based */
	int nu, nv;
	int ncol, nrow;    /* cells: nu - 1, nv - 1 */
	const point_r2 *pos;    /* vertex positions by id */
	const int *edge_vstart; /* edge e holds vertex ids
	                           edge_vstart[e] .. edge_vstart[e+1]-1,
	                           in increasing coordinate */
	int nve;                /* vertical edges: nu * (nv - 1) */
	const struct trim_rpt *rp;
	const int *rp_vid;      /* vertex id of each refined point */
	const int *loop_first, *loop_n; /* refined loops */
	struct trim_chain *chain;
	const int *cell_chain_start; /* chains of cell c: chain_order[
	                                cell_chain_start[c] .. [c+1]-1] */
	const int *chain_order;
	struct trim_cell_scratch *scratch; /* written by the clipper */
};

/* Clip cell `cell` (which has chains) to its active polygons and
 * triangulate them into out.  side_status[0..3] (bottom, right, top,
 * left) receives 1 where the region just across that side is active
 * and 2 where it is removed, for cells next to it that hold no trim.
 * Returns 0 or -1 (out->failed set) when the cell is inconsistent. */
int trim_cut_cell(const struct trim_cut *cut, int cell,
                  struct trim_tri_out *out, int side_status[4]);

/* Triangulate a whole active cell whose sides carry extra points. */
int trim_cut_full_cell(const struct trim_cut *cut, int cell,
                       struct trim_tri_out *out);

/* Ear-clip the simple (or weakly simple: touching itself at vertices)
 * counter-clockwise polygon of vertex ids poly[0..n-1].  Returns 0 or -1
 * when no ear could be found in a polygon of positive area. */
int trim_ear_clip(const point_r2 *pos, const int *poly, int n,
                  struct trim_tri_out *out);

static inline int
trim_min_int(int a, int b)
{
	return a < b ? a : b;
}

static inline int
trim_max_int(int a, int b)
{
	return a < b ? b : a;
}

/* The unique edges of res's triangles into res->seg / res->nseg, ordered
 * by their smaller end.  start[0 .. npt + 1] holds how many triangle
 * sides have each vertex as their smaller end (counted as the triangles
 * were renumbered); it is used up here.  stamp: scratch of npt + 2 ints.
 * Both stay the caller's.  Returns 0 or -1 (out of memory). */
int trim_tri_unique_edges(struct trim_tri_result *res, int *start,
                          int *stamp);

/* Room for more triangles: 0, or -1 (out->failed set). */
int trim_tri_grow(struct trim_tri_out *out);

/* Append triangle a b c (inline: one call per triangle adds up). */
static inline int
trim_tri_push(struct trim_tri_out *out, int a, int b, int c)
{
	if (out->ntri + 1 >= out->cap && trim_tri_grow(out))
		return -1;
	out->ntri++;
	out->tri[out->ntri][0] = a;
	out->tri[out->ntri][1] = b;
	out->tri[out->ntri][2] = c;
	out->tri[out->ntri][3] = 0;
	return 0;
}

#endif /* TRIM_CORE_TRIANGULATE_CUT_H */
