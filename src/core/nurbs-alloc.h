/* nurbs-alloc.h - constructors, copies and destructors of surfaces,
 * trimming curves and trees (internal; owner: core io).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every constructor checks its counts against the limits below before it
 * allocates anything, so a header claiming 10^9 points is refused without
 * touching memory.  Every failure sets the error (_TRIM_ERR_GENERIC for a
 * bad count or no memory) and returns NULL; every destructor takes NULL.
 *
 * The readers allocate through trim_mem_*, which a test can make fail at
 * the Nth call to prove that no failure path leaks or crashes.
 */
#ifndef TRIM_CORE_NURBS_ALLOC_H
#define TRIM_CORE_NURBS_ALLOC_H

#include <stddef.h>

#include <trim/trim-types.h>

/* Documented limits of what the library reads or builds.  They are far
 * beyond any real model and keep every size computation inside int. */
#define TRIM_MAX_DEGREE 64             /* degree of a surface or curve */
#define TRIM_MAX_CP (1 << 24)          /* control points of one object */
#define TRIM_MAX_CURVES (1 << 20)      /* loops on one tree level */
#define TRIM_MAX_TREE_DEPTH 256        /* nesting levels of a tree */
#define TRIM_MAX_POINTS (1 << 24)      /* points of a polyline / mesh */

/* malloc/calloc/realloc with an optional injected failure (tests).
 * Sizes that overflow fail cleanly.  They do not set the error. */
void *trim_mem_alloc(size_t n, size_t size);
void *trim_mem_calloc(size_t n, size_t size);
void *trim_mem_realloc(void *p, size_t n, size_t size);

/* For tests: make the n-th allocation from now on fail (n >= 1), or
 * never (n == 0).  Returns how many allocations happened since the last
 * call. */
long trim_mem_fail_at(long n);

/* A surface with all arrays allocated (knots and control points zeroed;
 * name ""), or NULL with the error set.  Checks 1 <= deg <= TRIM_MAX_DEGREE,
 * ncp > deg and ncpu * ncpv <= TRIM_MAX_CP. */
nurbs_surface *trim_nurbs_new(int degu, int degv, int ncpu, int ncpv);
/* Replace nurbs->name by a copy of name.  0, or the error code. */
int trim_nurbs_set_name(nurbs_surface *nurbs, const char *name);
nurbs_surface *trim_nurbs_copy(const nurbs_surface *nurbs);
void trim_nurbs_free(nurbs_surface *nurbs);

/* A NURBS trimming curve with zeroed arrays, checked like a surface. */
nurbs_curve *trim_curve_new(int deg, int ncp);
nurbs_curve *trim_curve_copy(const nurbs_curve *c);
void trim_curve_free(nurbs_curve *c);

/* A tree level with ncurves zeroed curves [1..ncurves] (each with an
 * empty subtree of the opposite flag).  0, or the error code. */
int trim_tree_init(Trimming_tree_t *tree, BOOL holes, int ncurves);
/* Deep copy of src into *dst (which is overwritten).  0 or error. */
int trim_tree_copy(Trimming_tree_t *dst, const Trimming_tree_t *src);
/* Free what a tree level owns (not the level itself); leaves it empty. */
void trim_tree_clear(Trimming_tree_t *tree);

/* Fill curve->vertices[1..ncp] with the control polygon of curve->nurbs
 * (what trim-types.h promises for NURBS trims).  0 or error. */
int trim_curve_set_polygon(Trimming_curve_t *curve);

#endif /* TRIM_CORE_NURBS_ALLOC_H */
