/* tree.h - trimming-tree utilities (internal; owner: tessellation).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A trimming tree alternates levels: the loops of a level with
 * holes == FALSE bound active regions, those of a level with holes ==
 * TRUE bound holes, and the loops inside a loop form the next level.  The
 * tessellator flattens the tree into a list of loops (pre-order) that
 * know their depth, their parent and which side of them is active.
 */
#ifndef TRIM_CORE_TREE_H
#define TRIM_CORE_TREE_H

#include <trim/trim-types.h>

/* Deepest tree the utilities accept; deeper input is refused (a guard
 * against stack exhaustion on hostile files). */
#define TRIM_TREE_MAX_DEPTH 10000

/* One flattened loop: its sampled points live in a shared array. */
struct trim_loop {
	const Trimming_curve_t *curve; /* the loop it came from */
	int first;         /* index of its first point in the shared array */
	int n;             /* its point count (closed implicitly), 0: dropped */
	int depth;         /* 0 for the root level */
	int parent;        /* index of the enclosing loop, -1 at the root */
	int active_inside; /* 1: bounds an active region (oriented CCW),
	                      0: bounds a hole (oriented CW) */
};

/* The sampled, oriented loops of a tree: the active region is on the
 * left of every loop. */
struct trim_loops {
	int nloops;
	struct trim_loop *loop; /* [0..nloops-1], pre-order */
	int npts;
	point_r2 *pt; /* [0..npts-1] */
	BOOL root_holes; /* the root level's flag: TRUE = square active */
};

/* Called for every curve of a tree in pre-order; index counts from 0,
 * parent is the index of the enclosing curve or -1.  A non-zero return
 * stops the walk and is returned by trim_tree_walk(). */
typedef int (*trim_tree_visit_fn)(const Trimming_curve_t *curve, int index,
                                  int depth, int parent, int active_inside,
                                  void *data);

/* Walk the tree.  Returns 0, the visitor's non-zero value, or
 * _TRIM_ERR_GENERIC (error set) for a malformed tree (negative counts,
 * NULL arrays, depth over TRIM_TREE_MAX_DEPTH). */
int trim_tree_walk(const Trimming_tree_t *tree, trim_tree_visit_fn fn,
                   void *data);

/* Number of curves and the number of levels (0 for an empty tree);
 * -1 for a malformed tree (error set). */
int trim_tree_count(const Trimming_tree_t *tree);
int trim_tree_depth(const Trimming_tree_t *tree);

/* Winding number of the closed polygon pt[0..n-1] around p, computed
 * with exact predicates; *on_boundary (may be NULL) is set when p lies on
 * the polygon. */
int trim_tree_winding(const point_r2 *pt, int n, const point_r2 *p,
                      int *on_boundary);

/* Whether p lies in the active region of the sampled loops: 1 active,
 * 0 removed, -1 on a loop. */
int trim_tree_point_active(const struct trim_loops *loops,
                           const point_r2 *p);

/* Signed area of the polygonal active region bounded by the loops (the
 * unit square counts when root_holes is set): sum of the loops' signed
 * areas, which their orientation makes positive for active regions and
 * negative for holes. */
REAL trim_tree_active_area(const struct trim_loops *loops);

/* 0 when no loop lies inside a sibling (a loop of the same level), else
 * _TRIM_ERR_GRID (the tessellation's error for trims it cannot mesh:
 * no valid grid exists for them) with the error naming both curves. */
int trim_loops_check_siblings(const struct trim_loops *loops);

/* 1 with *child the index of a loop that lies outside its parent (the
 * loop it is filed under), else 0.  Linear in the children times their
 * parents' sizes: a diagnosis for a tessellation that failed. */
int trim_loops_find_stray(const struct trim_loops *loops, int *child);

/* Signed area of the polygon pt[0..n-1] (positive: counter-clockwise). */
REAL trim_polygon_area(const point_r2 *pt, int n);

#endif /* TRIM_CORE_TREE_H */
