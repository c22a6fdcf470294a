/* render.c - drawing a prepared scene: the frame's set-up, the vertex
 * stage and the six modes of table 2.2, on every core.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A frame runs in two parallel stages.  The vertex stage transforms and
 * lights each vertex once (split by index range).  The raster stage gives
 * each thread the rows of every nthreads-th band of 16 rows and has it
 * walk the whole primitive list, drawing only into its rows: no locks, no
 * binning, and the same image for any number of threads.
 *
 * The projection is the caller's vis->persp_par / persp_pro.  When those
 * are the built-in Trim_persp3_par / Trim_persp3 the renderer uses the
 * same perspective internally in floating point, which also lets it clip
 * against the near plane in viewer space.  With other functions it calls
 * persp_pro once per vertex (from the calling thread) and drops the
 * primitives that touch a point with no positive depth.
 */
#include "config.h"

#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <trim/trim-core.h>

#include "core/error.h"
#include "render/persp.h"
#include "render/scene.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define MAX_THREADS TRIM_RENDER_MAX_THREADS
/* No libm calls (and no NaN rules) in the per-primitive loops. */
#define MINF(a, b) ((a) < (b) ? (a) : (b))
#define MAXF(a, b) ((a) > (b) ? (a) : (b))
/* Below this much work a second thread costs more than it saves. */
#define PARALLEL_MIN_ITEMS 4096
#define PARALLEL_MIN_VERTICES 32768
/* Parts of each parallel stage, and groups of row bands (band b belongs
 * to group b % NGROUPS): more than the threads, so a thread that runs
 * late or slow leaves its share to the others. */
#define NGROUPS 8

/* Everything the threads of one frame share. */
struct frame {
	struct trim_scene *sc;
	const struct trim_persp *st; /* NULL: custom projection */
	struct trim_persp persp;     /* copy of the caller's thread state */
	double cop[3], znear;        /* its viewer and near plane in the
	                                scene's units (trim_scene.pos) */
	struct trim_shade sh;
	struct trim_raster rs;       /* template; thread fields per thread */
	float light[3];              /* world, towards the light */
	float lut_scale;
	int nthreads;
	int binned;                  /* the raster stage reads the bins */
	int bin_failed[MAX_THREADS]; /* a producer ran out of memory */
};

/* ------------------------------------------------------------------ */
/* Threads */

typedef void (*part_fn)(struct frame *fr, int part, int nparts);

/* One parallel stage: nitems parts, claimed one at a time by whichever
 * thread is free.  The calling thread claims too and waits only for the
 * parts others have claimed, so a worker the scheduler starts late (a
 * busy machine) never holds the frame up: it finds nothing left and
 * exits.  The job lives on the heap until its last thread lets go of it;
 * a late worker touches nothing else. */
struct job {
	pthread_mutex_t lock;
	pthread_cond_t cond;
	int refs, next, done, nitems;
	part_fn fn;
	struct frame *fr;
};

static int
job_claim(struct job *j)
{
	int i = -1;
	pthread_mutex_lock(&j->lock);
	if (j->next < j->nitems)
		i = j->next++;
	pthread_mutex_unlock(&j->lock);
	return i;
}

static void
job_work(struct job *j)
{
	int i;
	while ((i = job_claim(j)) >= 0) {
		j->fn(j->fr, i, j->nitems);
		pthread_mutex_lock(&j->lock);
		if (++j->done == j->nitems)
			pthread_cond_broadcast(&j->cond);
		pthread_mutex_unlock(&j->lock);
	}
}

static void
job_release(struct job *j)
{
	int last;
	pthread_mutex_lock(&j->lock);
	last = --j->refs == 0;
	pthread_mutex_unlock(&j->lock);
	if (last) {
		pthread_cond_destroy(&j->cond);
		pthread_mutex_destroy(&j->lock);
		free(j);
	}
}

static void *
job_main(void *arg)
{
	job_work(arg);
	job_release(arg);
	return NULL;
}

/* Run fn for parts 0..nitems-1 on up to nthreads threads (this one
 * included).  Without memory or threads it all runs here.  A worker that
 * starts late finds nothing left and ends at once; the helpers are
 * joined, so no thread of ours outlives the frame (and valgrind sees no
 * stacks left behind at exit). */
static void
run_parts(struct frame *fr, part_fn fn, int nitems, int nthreads)
{
	struct job *j = nthreads > 1 ? calloc(1, sizeof *j) : NULL;
	pthread_t helpers[MAX_THREADS];
	int i, nhelpers = 0;
	if (!j) {
		for (i = 0; i < nitems; i++)
			fn(fr, i, nitems);
		return;
	}
	pthread_mutex_init(&j->lock, NULL);
	pthread_cond_init(&j->cond, NULL);
	j->refs = 1;
	j->nitems = nitems;
	j->fn = fn;
	j->fr = fr;
	for (i = 1; i < nthreads && i < MAX_THREADS; i++) {
		pthread_mutex_lock(&j->lock);
		j->refs++;
		pthread_mutex_unlock(&j->lock);
		if (pthread_create(&helpers[nhelpers], NULL, job_main, j) == 0)
			nhelpers++;
		else
			job_release(j); /* cannot be the last reference */
	}
	job_work(j);
	pthread_mutex_lock(&j->lock);
	while (j->done < j->nitems)
		pthread_cond_wait(&j->cond, &j->lock);
	pthread_mutex_unlock(&j->lock);
	for (i = 0; i < nhelpers; i++)
		pthread_join(helpers[i], NULL);
	job_release(j);
}

/* Both are read by every render and may be set from any thread (the
 * editor renders on its main thread while tests or tools set the count),
 * so they are atomics; the default is computed once. */
static _Atomic int forced_threads;
static pthread_once_t default_threads_once = PTHREAD_ONCE_INIT;
static int default_threads;

void
trim_render_set_threads(int n)
{
	forced_threads = n < 0 ? 0 : n > MAX_THREADS ? MAX_THREADS : n;
}

/* TRIM_RENDER_THREADS if set, else the online cores. */
static void
compute_default_threads(void)
{
	const char *env = getenv("TRIM_RENDER_THREADS");
	long c = env ? strtol(env, NULL, 10) : sysconf(_SC_NPROCESSORS_ONLN);
	default_threads = c < 1 ? 1 : c > MAX_THREADS ? MAX_THREADS : (int)c;
}

/* Threads to use for one render. */
static int
thread_count(void)
{
	int forced = forced_threads;
	if (forced > 0)
		return forced;
	pthread_once(&default_threads_once, compute_default_threads);
	return default_threads;
}

/* ------------------------------------------------------------------ */
/* Shading set-up */

static void
sph(double teta, double elev, const double x[3], const double y[3],
    const double z[3], float out[3])
{
	double ct = cos(teta), st = sin(teta), ce = cos(elev), se = sin(elev);
	int k;
	for (k = 0; k < 3; k++)
		out[k] = (float)(ce * ct * x[k] + ce * st * y[k] + se * z[k]);
}

/* The light direction (towards the light), in world coordinates.  teta
 * turns from the x axis towards y, fi from the xy plane; a negative fi
 * raises the light above that plane, so the default (-30, -15) lights a
 * z-up object from above.  _TRIM_OBJSYS: world axes.  _TRIM_COPSYS: x
 * towards the viewer, y to the viewer's right, z up on the screen, so
 * (0, 0) is a head light. */
static void
light_direction(const Visual_par_t *vis, const struct trim_frame *f,
                float out[3])
{
	static const double ex[3] = { 1, 0, 0 }, ey[3] = { 0, 1, 0 },
	                    ez[3] = { 0, 0, 1 };
	double teta = vis->pos.teta * M_PI / 180.0;
	double elev = -vis->pos.fi * M_PI / 180.0;
	double back[3] = { -f->fwd[0], -f->fwd[1], -f->fwd[2] };
	if (vis->sys == _TRIM_COPSYS)
		sph(teta, elev, back, f->right, f->up, out);
	else
		sph(teta, elev, ex, ey, ez, out);
}

static uint32_t
pack(double r, double g, double b)
{
	int R = (int)(r < 255.0 ? r : 255.0), G = (int)(g < 255.0 ? g : 255.0);
	int B = (int)(b < 255.0 ? b : 255.0);
	return 0xff000000u | (uint32_t)R << 16 | (uint32_t)G << 8 | (uint32_t)B;
}

static void
setup_shade(struct frame *fr, const View_par_t *view, uint32_t background)
{
	struct trim_shade *sh = &fr->sh;
	const Obj_attrib_t *at = &fr->sc->attr;
	struct trim_frame f;
	double imax = at->Ambient_rfl + at->Diffuse_rfl, c[3];
	int i, k;
	int lines = fr->sc->vis.mode <= _TRIM_HIDDENLINE;
	trim_persp_frame(view, &f);
	light_direction(&fr->sc->vis, &f, sh->light);
	for (k = 0; k < 3; k++) {
		c[k] = at->color.c[k];
		sh->color[k] = (float)c[k];
		sh->view[k] = (float)-f.fwd[k];
	}
	sh->lv = sh->light[0] * sh->view[0] + sh->light[1] * sh->view[1] +
	         sh->light[2] * sh->view[2];
	sh->ka = (float)at->Ambient_rfl;
	sh->kd = (float)at->Diffuse_rfl;
	sh->ks = (float)(at->Specular_rfl * 255.0);
	/* The LUT spans intensities 0..imax (line modes: 0..1) so that no
	 * lit value is clipped before the colour is. */
	if (lines || imax < 1e-6)
		imax = 1.0;
	sh->lut_scale = (float)((TRIM_RASTER_LUT - 1) / imax);
	for (i = 0; i < TRIM_RASTER_LUT; i++) {
		double I = i / (double)sh->lut_scale;
		sh->lut[i] = pack(c[0] * I, c[1] * I, c[2] * I);
	}
	for (i = 0; i <= TRIM_RASTER_LUT; i++)
		sh->spec[i] = (float)(at->Specular_rfl * 255.0 *
		                      (at->Gloss == 0.0 ? 1.0
		                       : pow(i / (double)TRIM_RASTER_LUT,
		                             at->Gloss)));
	sh->line_color = pack(c[0], c[1], c[2]);
	sh->background = 0xff000000u | background;
	sh->persp_correct = 1;
}

/* Depth cueing: intensity 0.98 at depth zn down to 0.18 at zf (the
 * original library's 81 grey levels from 18 to 98 of 100). */
static void
setup_depthcue(struct trim_shade *sh, double zn, double zf)
{
	double span = zf - zn > 1e-30 ? zf - zn : 1e-30;
	sh->dc_b = (float)((double)sh->lut_scale * 0.8 / span);
	sh->dc_a = (float)((double)sh->lut_scale * (0.98 + 0.8 * zn / span));
}

/* ------------------------------------------------------------------ */
/* Vertex stage */

static void
light_vertex(const struct frame *fr, const float *n, struct trim_pvert *v)
{
	const struct trim_shade *sh = &fr->sh;
	int mode = fr->sc->vis.mode;
	if (mode == _TRIM_GOURAUD) {
		float nl = n[0] * sh->light[0] + n[1] * sh->light[1] +
		           n[2] * sh->light[2];
		v->r.a[0] = (sh->ka + sh->kd * (nl > 0 ? nl : 0)) * sh->lut_scale;
		v->r.a[1] = (sh->ka + sh->kd * (nl < 0 ? -nl : 0)) * sh->lut_scale;
	} else if (mode == _TRIM_PHONG) {
		v->r.a[0] = n[0];
		v->r.a[1] = n[1];
		v->r.a[2] = n[2];
	} else {
		/* Unused, but clipping interpolates them. */
		v->r.a[0] = v->r.a[1] = v->r.a[2] = 0.0f;
	}
}

/* The viewer and the near plane in the scene's units, so that the eye
 * coordinates come out in them: a mesh 1e154 across stays in float
 * range, and q = 1 / ze does not underflow for a mesh 1e20 across; the
 * projection, a ratio, is the same in any unit. */
static void
scene_viewer(struct frame *fr)
{
	int k;
	for (k = 0; k < 3; k++)
		fr->cop[k] = (fr->st->f.cop[k] - fr->sc->origin[k]) /
		             fr->sc->unit;
	fr->znear = fr->st->znear / fr->sc->unit;
}

static void
vertex_part(struct frame *fr, int part, int nparts)
{
	const struct trim_persp *st = fr->st;
	const struct trim_frame *f = &st->f;
	long n = fr->sc->npt, lo = n * part / nparts, hi = n * (part + 1) / nparts;
	long i;
	for (i = lo; i < hi; i++) {
		const float *p = fr->sc->pos + 3 * i;
		struct trim_pvert *v = fr->sc->verts + i;
		double d0 = (double)p[0] - fr->cop[0];
		double d1 = (double)p[1] - fr->cop[1];
		double d2 = (double)p[2] - fr->cop[2];
		double xe = d0 * f->right[0] + d1 * f->right[1] + d2 * f->right[2];
		double ye = d0 * f->up[0] + d1 * f->up[1] + d2 * f->up[2];
		double ze = d0 * f->fwd[0] + d1 * f->fwd[1] + d2 * f->fwd[2];
		v->xe = (float)xe;
		v->ye = (float)ye;
		v->ze = (float)ze;
		v->flags = 0;
		v->r.x = v->r.y = v->r.q = 0.0f;
		if (!isfinite(xe) || !isfinite(ye) || !isfinite(ze)) {
			v->flags = TRIM_PV_INVALID; /* NaN or infinite input */
		} else if (ze < fr->znear) {
			v->flags = TRIM_PV_NEAR;
		} else {
			double k = st->scale * st->di / ze;
			double x = st->cx + k * xe - st->scale * st->ox;
			double y = st->cy - k * ye + st->scale * st->oy;
			v->r.x = (float)x;
			v->r.y = (float)y;
			v->r.q = (float)(1.0 / ze);
			if (!(fabs(x) < (double)TRIM_RASTER_GUARD) ||
			    !(fabs(y) < (double)TRIM_RASTER_GUARD))
				v->flags = TRIM_PV_GUARD;
		}
		light_vertex(fr, fr->sc->nrm + 3 * i, v);
		fr->sc->hot[i] = (struct trim_vhot){ v->r.x, v->r.y, v->flags };
	}
}

/* The caller's projection, one point at a time on this thread.  Returns
 * the depth range of the points it accepted. */
static void
vertex_custom(struct frame *fr, double *zmin, double *zmax)
{
	long i;
	*zmin = INFINITY;
	*zmax = -INFINITY;
	for (i = 0; i < fr->sc->npt; i++) {
		const float *p = fr->sc->pos + 3 * i;
		struct trim_pvert *v = fr->sc->verts + i;
		point_r3 pt = { fr->sc->origin[0] + fr->sc->unit * (double)p[0],
			        fr->sc->origin[1] + fr->sc->unit * (double)p[1],
			        fr->sc->origin[2] + fr->sc->unit * (double)p[2] };
		int vx = 0, vy = 0;
		REAL pz = 0.0;
		fr->sc->vis.persp_pro(&pt, &vx, &vy, &pz);
		v->flags = 0;
		v->r.x = v->r.y = v->r.q = 0.0f;
		if (!(pz > 0.0) || !isfinite(pz)) {
			v->flags = TRIM_PV_INVALID;
		} else {
			v->r.x = (float)vx + 0.5f;
			v->r.y = (float)vy + 0.5f;
			v->r.q = (float)(fr->sc->unit / pz);
			if (!trim_rvert_in_guard(&v->r))
				v->flags = TRIM_PV_GUARD;
			*zmin = pz < *zmin ? pz : *zmin;
			*zmax = pz > *zmax ? pz : *zmax;
		}
		light_vertex(fr, fr->sc->nrm + 3 * i, v);
		fr->sc->hot[i] = (struct trim_vhot){ v->r.x, v->r.y, v->flags };
	}
}

/* ------------------------------------------------------------------ */
/* Clipping (rare: only primitives crossing the near plane or the guard
 * band come here) */

#define CLIP_MAX 12

struct cvert {
	double xe, ye, ze;
	struct trim_rvert r;
};

/* Keep the part of polygon in[0..n-1] where dist(v) >= 0. */
static int
clip_near(const struct cvert *in, int n, struct cvert *out, double znear)
{
	int i, m = 0;
	for (i = 0; i < n; i++) {
		const struct cvert *a = &in[i], *b = &in[(i + 1) % n];
		double da = a->ze - znear, db = b->ze - znear;
		if (da >= 0)
			out[m++] = *a;
		if ((da >= 0) != (db >= 0) && m < CLIP_MAX) {
			double t = da / (da - db);
			struct cvert *c = &out[m++];
			int k;
			c->xe = a->xe + t * (b->xe - a->xe);
			c->ye = a->ye + t * (b->ye - a->ye);
			c->ze = znear;
			for (k = 0; k < 3; k++)
				c->r.a[k] = (float)((double)a->r.a[k] +
				                    t * (double)(b->r.a[k] - a->r.a[k]));
		}
	}
	return m;
}

/* Eye coordinates, and so q, are in the scene's units
 * (scene_viewer()). */
static void
project(const struct trim_persp *st, struct cvert *c)
{
	double k = st->scale * st->di / c->ze;
	c->r.x = (float)(st->cx + k * c->xe - st->scale * st->ox);
	c->r.y = (float)(st->cy - k * c->ye + st->scale * st->oy);
	c->r.q = (float)(1.0 / c->ze);
}

/* Keep the part of in[0..n-1] with s * coord(axis) <= lim, where x, y and
 * q interpolate linearly on the screen and attributes through a q. */
static int
clip_screen(const struct trim_rvert *in, int n, struct trim_rvert *out,
            int axis, float s, float lim)
{
	int i, m = 0, k;
	for (i = 0; i < n; i++) {
		const struct trim_rvert *a = &in[i], *b = &in[(i + 1) % n];
		float ca = axis ? a->y : a->x, cb = axis ? b->y : b->x;
		float da = lim - s * ca, db = lim - s * cb;
		if (da >= 0)
			out[m++] = *a;
		if ((da >= 0) != (db >= 0) && m < CLIP_MAX) {
			float t = da / (da - db);
			struct trim_rvert *c = &out[m++];
			c->x = a->x + t * (b->x - a->x);
			c->y = a->y + t * (b->y - a->y);
			c->q = a->q + t * (b->q - a->q);
			for (k = 0; k < 3; k++)
				c->a[k] = (a->a[k] * a->q +
				           t * (b->a[k] * b->q - a->a[k] * a->q)) / c->q;
		}
	}
	return m;
}

static int
clip_guard(struct trim_rvert *p, int n)
{
	struct trim_rvert tmp[CLIP_MAX];
	const float g = TRIM_RASTER_GUARD / 2;
	n = clip_screen(p, n, tmp, 0, 1.0f, g);
	n = clip_screen(tmp, n, p, 0, -1.0f, g);
	n = clip_screen(p, n, tmp, 1, 1.0f, g);
	n = clip_screen(tmp, n, p, 1, -1.0f, g);
	return n;
}

/* ------------------------------------------------------------------ */
/* Raster stage */

static void
flat_colors(const struct frame *fr, long t, uint32_t out[2])
{
	const struct trim_shade *sh = &fr->sh;
	const float *n = fr->sc->fnrm + 3 * t;
	float nl = n[0] * sh->light[0] + n[1] * sh->light[1] + n[2] * sh->light[2];
	int f = (int)((sh->ka + sh->kd * (nl > 0 ? nl : 0)) * sh->lut_scale);
	int b = (int)((sh->ka + sh->kd * (nl < 0 ? -nl : 0)) * sh->lut_scale);
	out[0] = sh->lut[f < TRIM_RASTER_LUT ? f : TRIM_RASTER_LUT - 1];
	out[1] = sh->lut[b < TRIM_RASTER_LUT ? b : TRIM_RASTER_LUT - 1];
}

static void
triangle_clipped(const struct frame *fr, const struct trim_raster *rs,
                 enum trim_raster_kind kind, const struct trim_pvert *v[3],
                 const uint32_t flat[2])
{
	struct cvert c[3], cn[CLIP_MAX];
	struct trim_rvert p[CLIP_MAX];
	int i, n = 3;
	if ((v[0]->flags | v[1]->flags | v[2]->flags) & TRIM_PV_INVALID)
		return;
	if (!fr->st) {
		for (i = 0; i < 3; i++)
			p[i] = v[i]->r;
	} else {
		for (i = 0; i < 3; i++) {
			c[i].xe = v[i]->xe;
			c[i].ye = v[i]->ye;
			c[i].ze = v[i]->ze;
			c[i].r = v[i]->r;
		}
		n = clip_near(c, 3, cn, fr->znear);
		for (i = 0; i < n; i++) {
			project(fr->st, &cn[i]);
			p[i] = cn[i].r;
		}
	}
	n = clip_guard(p, n);
	for (i = 1; i + 1 < n; i++)
		trim_raster_triangle(rs, kind, &p[0], &p[i], &p[i + 1], flat);
}

static inline int
floor_i(float v)
{
	int i = (int)v;
	return i - (v < (float)i);
}

/* Whether a primitive spanning [lo, hi] may touch a pixel centre of the
 * rows or columns [c0, c1), and for rows, of this thread's bands.
 * Conservative by more than the 1/512 pixel the rasteriser's snapping
 * can move a vertex. */
static inline int
span_may_touch(float lo, float hi, int c0, int c1)
{
	int a = -floor_i(0.5f + 1.0f / 128 - lo), b = floor_i(hi - 0.5f + 1.0f / 128);
	return a <= b && a < c1 && b >= c0;
}

static inline __attribute__((always_inline)) int
may_touch(const struct trim_raster *rs, const float *x, const float *y)
{
	float xlo = x[0] < x[1] ? x[0] : x[1], xhi = x[0] > x[1] ? x[0] : x[1];
	float ylo = y[0] < y[1] ? y[0] : y[1], yhi = y[0] > y[1] ? y[0] : y[1];
	int b0, b1;
	xlo = xlo < x[2] ? xlo : x[2];
	xhi = xhi > x[2] ? xhi : x[2];
	ylo = ylo < y[2] ? ylo : y[2];
	yhi = yhi > y[2] ? yhi : y[2];
	if (!span_may_touch(xlo, xhi, rs->x0, rs->x1) ||
	    !span_may_touch(ylo, yhi, rs->y0, rs->y1))
		return 0;
	if (rs->nthreads == 1)
		return 1;
	b0 = (ylo < 0.0f ? 0 : (int)ylo) >> TRIM_RASTER_BAND_SHIFT;
	b1 = (yhi < 0.0f ? 0 : (int)yhi + 1) >> TRIM_RASTER_BAND_SHIFT;
	if (b1 - b0 >= rs->nthreads)
		return 1;
	for (; b0 <= b1; b0++)
		if (b0 % rs->nthreads == rs->thread)
			return 1;
	return 0;
}

static void
line_clipped(const struct frame *fr, const struct trim_raster *rs,
             enum trim_line_kind kind, const struct trim_pvert *a,
             const struct trim_pvert *b)
{
	struct cvert c[2];
	double zn;
	if ((a->flags | b->flags) & TRIM_PV_INVALID)
		return;
	if (!fr->st) {
		trim_raster_line(rs, kind, &a->r, &b->r);
		return;
	}
	zn = fr->znear;
	if ((double)a->ze < zn && (double)b->ze < zn)
		return;
	c[0] = (struct cvert){ a->xe, a->ye, a->ze, a->r };
	c[1] = (struct cvert){ b->xe, b->ye, b->ze, b->r };
	if (c[0].ze < zn || c[1].ze < zn) {
		struct cvert *in = c[0].ze < zn ? &c[0] : &c[1];
		const struct cvert *o = in == &c[0] ? &c[1] : &c[0];
		double t = (o->ze - zn) / (o->ze - in->ze);
		in->xe = o->xe + t * (in->xe - o->xe);
		in->ye = o->ye + t * (in->ye - o->ye);
		in->ze = zn;
	}
	project(fr->st, &c[0]);
	project(fr->st, &c[1]);
	trim_raster_line(rs, kind, &c[0].r, &c[1].r);
}

/* Draw triangle t (already culled) on this thread's rows. */
static inline void
draw_triangle(const struct frame *fr, const struct trim_raster *rs,
              enum trim_raster_kind kind, uint32_t t, int clip)
{
	const struct trim_scene *sc = fr->sc;
	const uint32_t *tr = sc->tri + 3 * (size_t)t;
	const struct trim_pvert *v[3] = { sc->verts + tr[0], sc->verts + tr[1],
		                          sc->verts + tr[2] };
	uint32_t flat[2] = { 0, 0 };
	if (kind == TRIM_RK_FLAT)
		flat_colors(fr, t, flat);
	if (clip)
		triangle_clipped(fr, rs, kind, v, flat);
	else
		trim_raster_triangle(rs, kind, &v[0]->r, &v[1]->r, &v[2]->r, flat);
}

static inline void
draw_edge(const struct frame *fr, const struct trim_raster *rs,
          enum trim_line_kind kind, uint32_t e, int clip)
{
	const struct trim_scene *sc = fr->sc;
	const struct trim_pvert *a = sc->verts + sc->edge[2 * (size_t)e];
	const struct trim_pvert *b = sc->verts + sc->edge[2 * (size_t)e + 1];
	if (clip)
		line_clipped(fr, rs, kind, a, b);
	else
		trim_raster_line(rs, kind, &a->r, &b->r);
}

/* Cull triangle t: 0 when it draws nothing, 1 when it may, with the
 * rows [*y0, *y1] it may touch, 2 when it must be clipped first. */
static inline int
cull_triangle(const struct trim_scene *sc, const struct trim_raster *rs,
              uint32_t t, float *y0, float *y1)
{
	const uint32_t *tr = sc->tri + 3 * (size_t)t;
	const struct trim_vhot *h0 = sc->hot + tr[0], *h1 = sc->hot + tr[1],
	                       *h2 = sc->hot + tr[2];
	float x[3] = { h0->x, h1->x, h2->x }, y[3] = { h0->y, h1->y, h2->y };
	if (h0->flags | h1->flags | h2->flags)
		return 2;
	*y0 = MINF(y[0], MINF(y[1], y[2]));
	*y1 = MAXF(y[0], MAXF(y[1], y[2]));
	return may_touch(rs, x, y);
}

static inline int
cull_edge(const struct trim_scene *sc, const struct trim_raster *rs,
          uint32_t e, float *y0, float *y1)
{
	const struct trim_vhot *ha = sc->hot + sc->edge[2 * (size_t)e];
	const struct trim_vhot *hb = sc->hot + sc->edge[2 * (size_t)e + 1];
	/* A line also draws the rows and columns it passes through between
	 * pixel centres: widen its bounds. */
	float x[3] = { MINF(ha->x, hb->x) - 1, MAXF(ha->x, hb->x) + 1, ha->x };
	float y[3] = { MINF(ha->y, hb->y) - 1, MAXF(ha->y, hb->y) + 1, ha->y };
	if (ha->flags | hb->flags)
		return 2;
	*y0 = y[0];
	*y1 = y[1];
	return may_touch(rs, x, y);
}

/* Without bins: walk every primitive, keep what meets this thread. */
static void
scan_triangles(const struct frame *fr, const struct trim_raster *rs,
               enum trim_raster_kind kind)
{
	float y0, y1;
	uint32_t t;
	for (t = 0; t < (uint32_t)fr->sc->ntri; t++) {
		int c = cull_triangle(fr->sc, rs, t, &y0, &y1);
		if (c)
			draw_triangle(fr, rs, kind, t, c == 2);
	}
}

static void
scan_edges(const struct frame *fr, const struct trim_raster *rs,
           enum trim_line_kind kind)
{
	float y0, y1;
	uint32_t e;
	for (e = 0; e < (uint32_t)fr->sc->nedge; e++) {
		int c = cull_edge(fr->sc, rs, e, &y0, &y1);
		if (c)
			draw_edge(fr, rs, kind, e, c == 2);
	}
}

static int
bin_push(struct trim_bin *b, uint32_t id)
{
	if (b->n == b->cap) {
		size_t cap = b->cap ? 2 * b->cap : 4096;
		uint32_t *p = realloc(b->id, cap * sizeof *p);
		if (!p)
			return -1;
		b->id = p;
		b->cap = cap;
	}
	b->id[b->n++] = id;
	return 0;
}

/* Give primitive id to the threads owning rows [y0, y1] (all of them
 * when it must be clipped). */
static int
bin_item(struct trim_bin *row, int n, uint32_t id, int c, float y0, float y1)
{
	int b0, b1, err = 0, k;
	if (c == 2) {
		for (k = 0; k < n; k++)
			err |= bin_push(&row[k], id | TRIM_BIN_CLIP);
		return err;
	}
	b0 = (y0 < 0.0f ? 0 : (int)y0) >> TRIM_RASTER_BAND_SHIFT;
	b1 = (y1 < 0.0f ? 0 : (int)y1 + 1) >> TRIM_RASTER_BAND_SHIFT;
	if (b1 - b0 + 1 >= n) {
		for (k = 0; k < n; k++)
			err |= bin_push(&row[k], id);
		return err;
	}
	for (; b0 <= b1; b0++)
		err |= bin_push(&row[b0 % n], id);
	return err;
}

/* The binning stage: part k culls its share of the primitives once and
 * sorts the survivors out to the threads whose rows they touch, in
 * order, so that the raster stage keeps the primitives' order. */
static void
bin_part(struct frame *fr, int part, int nparts)
{
	struct trim_scene *sc = fr->sc;
	struct trim_raster rs = fr->rs;
	int lines = sc->vis.mode <= _TRIM_HIDDENLINE;
	int tris = sc->vis.mode >= _TRIM_HIDDENLINE;
	uint32_t i, lo, hi;
	float y0 = 0, y1 = 0;
	int k, err = 0;
	rs.thread = 0;
	rs.nthreads = 1; /* cull against the whole target */
	for (k = 0; k < nparts; k++)
		sc->tbin[part][k].n = sc->ebin[part][k].n = 0;
	lo = (uint32_t)((long)sc->ntri * part / nparts);
	hi = (uint32_t)((long)sc->ntri * (part + 1) / nparts);
	for (i = lo; tris && i < hi && !err; i++) {
		int c = cull_triangle(sc, &rs, i, &y0, &y1);
		if (c)
			err = bin_item(sc->tbin[part], nparts, i, c, y0, y1);
	}
	lo = (uint32_t)((long)sc->nedge * part / nparts);
	hi = (uint32_t)((long)sc->nedge * (part + 1) / nparts);
	for (i = lo; lines && i < hi && !err; i++) {
		int c = cull_edge(sc, &rs, i, &y0, &y1);
		if (c)
			err = bin_item(sc->ebin[part], nparts, i, c, y0, y1);
	}
	fr->bin_failed[part] = err != 0;
}

static void
binned_triangles(const struct frame *fr, const struct trim_raster *rs,
                 enum trim_raster_kind kind)
{
	int k;
	size_t j;
	for (k = 0; k < rs->nthreads; k++) {
		const struct trim_bin *b = &fr->sc->tbin[k][rs->thread];
		for (j = 0; j < b->n; j++)
			draw_triangle(fr, rs, kind, b->id[j] & ~TRIM_BIN_CLIP,
			              (b->id[j] & TRIM_BIN_CLIP) != 0);
	}
}

static void
binned_edges(const struct frame *fr, const struct trim_raster *rs,
             enum trim_line_kind kind)
{
	int k;
	size_t j;
	for (k = 0; k < rs->nthreads; k++) {
		const struct trim_bin *b = &fr->sc->ebin[k][rs->thread];
		for (j = 0; j < b->n; j++)
			draw_edge(fr, rs, kind, b->id[j] & ~TRIM_BIN_CLIP,
			          (b->id[j] & TRIM_BIN_CLIP) != 0);
	}
}

static void
draw_triangles(const struct frame *fr, const struct trim_raster *rs,
               enum trim_raster_kind kind)
{
	if (fr->binned)
		binned_triangles(fr, rs, kind);
	else
		scan_triangles(fr, rs, kind);
}

static void
draw_lines(const struct frame *fr, const struct trim_raster *rs,
           enum trim_line_kind kind)
{
	if (fr->binned)
		binned_edges(fr, rs, kind);
	else
		scan_edges(fr, rs, kind);
}

static void
raster_part(struct frame *fr, int part, int nparts)
{
	struct trim_raster rs = fr->rs;
	rs.thread = part;
	rs.nthreads = nparts;
	switch (fr->sc->vis.mode) {
	case _TRIM_WIREFRAME:
		draw_lines(fr, &rs, TRIM_LK_WIRE);
		break;
	case _TRIM_DEPTHCUEING:
		draw_lines(fr, &rs, TRIM_LK_DEPTHCUE);
		break;
	case _TRIM_HIDDENLINE:
		draw_triangles(fr, &rs, TRIM_RK_DEPTH);
		draw_lines(fr, &rs, TRIM_LK_HIDDEN);
		break;
	case _TRIM_FLAT:
		draw_triangles(fr, &rs, TRIM_RK_FLAT);
		break;
	case _TRIM_GOURAUD:
		draw_triangles(fr, &rs, TRIM_RK_GOURAUD);
		break;
	case _TRIM_PHONG:
		draw_triangles(fr, &rs, TRIM_RK_PHONG);
		break;
	}
}

/* ------------------------------------------------------------------ */
/* The frame */

static int
setup_target(struct frame *fr, trim_pixbuf *pb, int vxmin, int vymin,
             int width, int height)
{
	struct trim_raster *rs = &fr->rs;
	rs->pix = pb->pixels;
	rs->depth = pb->depth;
	rs->pitch = pb->stride / 4;
	rs->x0 = vxmin > 0 ? vxmin : 0;
	rs->y0 = vymin > 0 ? vymin : 0;
	rs->x1 = (long)vxmin + width < pb->width ? vxmin + width : pb->width;
	rs->y1 = (long)vymin + height < pb->height ? vymin + height : pb->height;
	rs->sh = &fr->sh;
	return rs->x0 < rs->x1 && rs->y0 < rs->y1;
}

static int
project_vertices(struct frame *fr, const View_par_t *view, int nthreads)
{
	double zmin, zmax;
	if (fr->st) {
		struct trim_frame f;
		double zc;
		trim_persp_frame(view, &f);
		zc = (view->cs.x - f.cop[0]) * f.fwd[0] +
		     (view->cs.y - f.cop[1]) * f.fwd[1] +
		     (view->cs.z - f.cop[2]) * f.fwd[2];
		zmin = zc - view->r > fr->st->znear ? zc - view->r : fr->st->znear;
		zmax = zc + view->r;
		/* A small vertex list is done before a thread could start:
		 * each parallel stage is a point where a frame can wait. */
		if (fr->sc->npt < PARALLEL_MIN_VERTICES)
			nthreads = 1;
		run_parts(fr, vertex_part, nthreads > 1 ? NGROUPS : 1, nthreads);
	} else {
		vertex_custom(fr, &zmin, &zmax);
		if (!(zmin <= zmax))
			zmin = zmax = 1.0;
	}
	/* Depths in the units of q (project()). */
	setup_depthcue(&fr->sh, zmin / fr->sc->unit, zmax / fr->sc->unit);
	return 0;
}

int
trim_scene_render(trim_scene *sc, View_par_t *view, trim_pixbuf *pb,
                  int vxmin, int vymin, int width, int height)
{
	struct frame fr;
	int nthreads, ngroups, work;
	if (!sc || !pb)
		return trim_error_set(_TRIM_ERR_GENERIC, "no scene or buffer");
	if (trim_persp_check_view(view) != 0)
		return _TRIM_ERR_VIEW;
	if (width <= 0 || height <= 0)
		return trim_error_set(_TRIM_ERR_VIEW, "viewport %dx%d is empty",
		                      width, height);
	memset(&fr, 0, sizeof fr);
	fr.sc = sc;
	sc->vis.persp_par(view, vxmin, vymin, (unsigned)width, (unsigned)height);
	if (sc->vis.persp_par == Trim_persp3_par &&
	    sc->vis.persp_pro == Trim_persp3) {
		if (!trim_persp_current()->valid)
			return _TRIM_ERR_VIEW; /* error set by Trim_persp3_par */
		/* The worker threads have their own (empty) state. */
		fr.persp = *trim_persp_current();
		fr.st = &fr.persp;
		scene_viewer(&fr);
	}
	if (!setup_target(&fr, pb, vxmin, vymin, width, height))
		return 0;
	setup_shade(&fr, view, pb->background);
	work = sc->npt + sc->ntri + sc->nedge;
	nthreads = work < PARALLEL_MIN_ITEMS ? 1 : thread_count();
	pthread_mutex_lock(&sc->lock);
	project_vertices(&fr, view, nthreads);
	ngroups = nthreads > 1 ? NGROUPS : 1;
	if (ngroups > 1) {
		int k, failed = 0;
		run_parts(&fr, bin_part, ngroups, nthreads);
		for (k = 0; k < ngroups; k++)
			failed |= fr.bin_failed[k];
		fr.binned = !failed; /* out of memory: scan instead */
	}
	run_parts(&fr, raster_part, ngroups, nthreads);
	pthread_mutex_unlock(&sc->lock);
	return 0;
}
