/* scene.h - a prepared visualization (internal; owner: render).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * trim_scene_new() flattens the surfaces of a visualization into one
 * vertex list with unit normals, one triangle list (quads split, every
 * triangle wound so that its face normal agrees with its vertex normals)
 * and, for the line modes, one edge list.
 */
#ifndef TRIM_RENDER_SCENE_H
#define TRIM_RENDER_SCENE_H

#include <pthread.h>
#include <stdint.h>

#include "render/raster.h"
#include "render/render.h"

/* Per-frame state of one vertex.  r comes first so that it can be handed
 * to the rasteriser as it is. */
struct trim_pvert {
	struct trim_rvert r;
	uint32_t flags; /* TRIM_PV_* */
	float xe, ye, ze; /* viewer coordinates (built-in perspective) */
};

/* What the culling tests read, apart from the rest so that rejecting
 * the many sub-pixel triangles of a dense mesh touches little memory. */
struct trim_vhot {
	float x, y;
	uint32_t flags;
};

#define TRIM_PV_NEAR 1u    /* in front of the near plane: clip */
#define TRIM_PV_GUARD 2u   /* projects outside the guard band: clip */
#define TRIM_PV_INVALID 4u /* a custom projection gave no depth > 0 */

#define TRIM_RENDER_MAX_THREADS 16

/* Primitives one thread found for another (ids; TRIM_BIN_CLIP marks one
 * that needs clipping). */
struct trim_bin {
	uint32_t *id;
	size_t n, cap;
};

#define TRIM_BIN_CLIP 0x80000000u

struct trim_scene {
	Visual_par_t vis;
	Obj_attrib_t attr;
	int npt, ntri, nedge;
	/* [3 npt] (world - origin) / unit: the scene's box centred on 0
	 * and about 1 across, so that single precision keeps a model far
	 * from the world's origin (or very large or small) as exact as one
	 * near it; the vertex stage maps back in double. */
	float *pos;
	double origin[3], unit;
	float *nrm;     /* [3 npt] unit normals */
	uint32_t *tri;  /* [3 ntri] 0-based vertex indices */
	float *fnrm;    /* [3 ntri] unit face normals */
	uint32_t *edge; /* [2 nedge] */
	pthread_mutex_t lock;     /* guards verts: one frame at a time */
	struct trim_pvert *verts; /* [npt] scratch of the frame */
	struct trim_vhot *hot;    /* [npt] the same, culling part */
	/* [producer][consumer]: triangles and edges binned by the threads
	 * of the frame for the threads owning their rows. */
	struct trim_bin tbin[TRIM_RENDER_MAX_THREADS][TRIM_RENDER_MAX_THREADS];
	struct trim_bin ebin[TRIM_RENDER_MAX_THREADS][TRIM_RENDER_MAX_THREADS];
};

/* 0 or _TRIM_ERR_VIS / _TRIM_ERR_ATTR with the error set. */
int trim_scene_check_visual(const Visual_par_t *vis);
int trim_scene_check_attrib(const Obj_attrib_t *attr);

#endif /* TRIM_RENDER_SCENE_H */
