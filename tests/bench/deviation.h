/* deviation.h - how far a tessellation is from the trimmed surface it
 * stands for: the measuring code shared by the benchmarks (bench-tess,
 * bench-occt) and checked by tests/bench/test-deviation.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every tool's mesh is brought to one form, struct bench_mesh: domain
 * points (u, v) in the unit square and triangles, and the 3D vertices
 * are S(u, v) evaluated by libtrim in double precision (so the three
 * tools are measured with the same evaluator).  Three deviations:
 * - interior: max |S(bary(uv)) - bary(S(corners))| over edge midpoints
 *   and centroids, the "interpolate uv and evaluate" bound libtrim
 *   certifies;
 * - boundary: the exact trimmed boundary (trim curves, and the domain
 *   square when the root level is holes, mapped onto the surface) sampled
 *   densely, max distance of the samples to the 3D polyline of the mesh's
 *   boundary edges (edges of one triangle), found through a spatial hash;
 * - closest: max distance of edge midpoints and centroids of the 3D
 *   triangles to the surface, by Newton closest-point projection from the
 *   interpolated (u, v) (the geometric error; corners are on the surface).
 * Benchmarks match tools on max(interior, boundary).
 */
#ifndef TRIM_TESTS_BENCH_DEVIATION_H
#define TRIM_TESTS_BENCH_DEVIATION_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

struct bench_mesh {
	int nv, nt;          /* vertices, triangles */
	int cap_v, cap_t;
	REAL (*uv)[2];       /* [0..nv-1] domain points */
	point_r3 *xyz;       /* [0..nv-1] S(uv), after bench_mesh_map */
	int (*tri)[3];       /* [0..nt-1] 0-based vertex indices */
};

struct bench_dev {
	REAL interior;  /* uv-interpolation bound */
	REAL boundary;  /* exact boundary to mesh boundary */
	REAL closest;   /* closest-point geometric deviation (or -1) */
	int nbedges;    /* boundary edges of the mesh */
};

void bench_mesh_init(struct bench_mesh *m);
void bench_mesh_free(struct bench_mesh *m);
/* Forget the vertices and triangles, keep the memory. */
void bench_mesh_clear(struct bench_mesh *m);
/* Index of the new vertex (u, v).  Exits on running out of memory. */
int bench_mesh_add_vertex(struct bench_mesh *m, REAL u, REAL v);
void bench_mesh_add_tri(struct bench_mesh *m, int a, int b, int c);
/* The domain tessellation of a libtrim result (quads split in two). */
void bench_mesh_from_tsurf(struct bench_mesh *m, const Trimmed_surface_t *ts);
/* Merge vertices closer than eps in (u, v) (a triangle soup's seams). */
void bench_mesh_weld(struct bench_mesh *m, REAL eps);
/* xyz = S(uv) for every vertex. */
void bench_mesh_map(struct bench_mesh *m, const nurbs_surface *s);

/* The deviations; the mesh must be mapped.  bench_dev_boundary returns
 * the number of boundary edges in *nbedges (may be NULL). */
REAL bench_dev_interior(const nurbs_surface *s, const struct bench_mesh *m);
REAL bench_dev_boundary(const nurbs_surface *s, const Trimming_tree_t *tree,
    const struct bench_mesh *m, int *nbedges);
REAL bench_dev_closest(const nurbs_surface *s, const struct bench_mesh *m);
/* interior and boundary (closest = -1, as it is slower). */
void bench_dev_measure(const nurbs_surface *s, const Trimming_tree_t *tree,
    const struct bench_mesh *m, struct bench_dev *d);

/* The building blocks, for the test: max over the points p[0..np-1] of
 * the distance to the nearest of the segments (a[k], b[k]), k < ns. */
REAL bench_points_to_segments(const point_r3 *p, int np, const point_r3 *a,
    const point_r3 *b, int ns);
/* Distance from q to the surface by Newton closest-point projection
 * started at the domain point (u, v); *su, *sv (may be NULL) get the
 * foot's domain point. */
REAL bench_closest_point(const nurbs_surface *s, const point_r3 *q, REAL u,
    REAL v, REAL *su, REAL *sv);

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TESTS_BENCH_DEVIATION_H */
