/* mesh-check.c - the domain tessellation checker.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every test runs in time linear in the mesh plus the trims: edges are
 * matched through per-vertex edge lists, and the point queries (inside
 * the active region? on a trim? a vertex on an edge?) go through bucket
 * grids.
 */
#include "config.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/mesh-check.h"
#include "core/predicates.h"

/* Segments or points bucketed on a g x g grid over the unit square. */
struct buckets {
	int g;
	int *start; /* [g*g + 1] */
	int *item;
};

static int
bucket_of(int g, REAL x)
{
	int b = (int)floor(x * g);
	return b < 0 ? 0 : (b >= g ? g - 1 : b);
}

/* Bucket n boxes [x0,x1] x [y0,y1] (box k from box(k, data, r[4])). */
static int
buckets_build(struct buckets *B, int g, int n,
              void (*box)(int k, const void *data, REAL r[4]),
              const void *data)
{
	int pass, k, total = 0;
	B->g = g;
	B->start = calloc((size_t)g * (size_t)g + 1, sizeof *B->start);
	B->item = NULL;
	if (!B->start)
		return -1;
	for (pass = 0; pass < 2; pass++) {
		for (k = 0; k < n; k++) {
			REAL r[4];
			int i, j, i0, i1, j0, j1;
			box(k, data, r);
			i0 = bucket_of(g, r[0]);
			i1 = bucket_of(g, r[1]);
			j0 = bucket_of(g, r[2]);
			j1 = bucket_of(g, r[3]);
			for (j = j0; j <= j1; j++)
				for (i = i0; i <= i1; i++) {
					if (pass == 0)
						B->start[j * g + i + 1]++;
					else
						B->item[B->start[j * g + i]++] = k;
				}
		}
		if (pass == 0) {
			for (k = 0; k < g * g; k++)
				B->start[k + 1] += B->start[k];
			total = B->start[g * g];
			B->item = malloc((size_t)(total + 1) * sizeof *B->item);
			if (!B->item)
				return -1;
		} else {
			for (k = g * g; k > 0; k--)
				B->start[k] = B->start[k - 1];
			B->start[0] = 0;
		}
	}
	return 0;
}

static void
buckets_free(struct buckets *B)
{
	free(B->start);
	free(B->item);
}

/* ------------------------------------------------------------------
 * The trims as one list of segments.
 * ---------------------------------------------------------------- */

struct trims {
	const struct trim_loops *loops;
	int nseg;
	int (*seg)[2]; /* point indices */
};

static int
trims_build(struct trims *T, const struct trim_loops *L)
{
	int k, i, n = 0;
	T->loops = L;
	for (k = 0; k < L->nloops; k++)
		n += L->loop[k].n >= 3 ? L->loop[k].n : 0;
	T->seg = malloc((size_t)(n + 1) * sizeof *T->seg);
	if (!T->seg)
		return -1;
	T->nseg = 0;
	for (k = 0; k < L->nloops; k++) {
		const struct trim_loop *l = &L->loop[k];
		if (l->n < 3)
			continue;
		for (i = 0; i < l->n; i++) {
			T->seg[T->nseg][0] = l->first + i;
			T->seg[T->nseg][1] = l->first + (i + 1) % l->n;
			T->nseg++;
		}
	}
	return 0;
}

static void
trim_box(int k, const void *data, REAL r[4])
{
	const struct trims *T = data;
	const point_r2 *a = &T->loops->pt[T->seg[k][0]];
	const point_r2 *b = &T->loops->pt[T->seg[k][1]];
	REAL tol = 4 * TRIM_CHECK_ON_TRIM_TOL;
	r[0] = fmin(a->x, b->x) - tol;
	r[1] = fmax(a->x, b->x) + tol;
	r[2] = fmin(a->y, b->y) - tol;
	r[3] = fmax(a->y, b->y) + tol;
}

/* Row buckets for the winding test: one row per y band, full width. */
static void
trim_row_box(int k, const void *data, REAL r[4])
{
	trim_box(k, data, r);
	r[0] = 0.0;
	r[1] = 0.0;
}

/* Winding number of all trims around p plus the square when the root
 * level is of holes: positive inside the active region.  Rows of the
 * bucket grid hold every segment crossing them in column 0. */
static int
active_winding(const struct trims *T, const struct buckets *rows,
               const point_r2 *p)
{
	int g = rows->g, b = bucket_of(g, p->y) * g, k;
	int w = T->loops->root_holes ? 1 : 0;
	for (k = rows->start[b]; k < rows->start[b + 1]; k++) {
		int s = rows->item[k];
		const point_r2 *a = &T->loops->pt[T->seg[s][0]];
		const point_r2 *c = &T->loops->pt[T->seg[s][1]];
		if (a->y <= p->y) {
			if (c->y > p->y && trim_orient2d_pt(a, c, p) > 0)
				w++;
		} else if (c->y <= p->y && trim_orient2d_pt(a, c, p) < 0)
			w--;
	}
	return w;
}

static REAL
seg_dist(const point_r2 *a, const point_r2 *b, const point_r2 *p)
{
	REAL dx = b->x - a->x, dy = b->y - a->y, l2 = dx * dx + dy * dy, t;
	REAL ex, ey;
	t = l2 > 0.0 ? ((p->x - a->x) * dx + (p->y - a->y) * dy) / l2 : 0.0;
	t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
	ex = a->x + t * dx - p->x;
	ey = a->y + t * dy - p->y;
	return sqrt(ex * ex + ey * ey);
}

/* Whether segment pq lies on one trim segment (within tolerance). */
static int
on_trims(const struct trims *T, const struct buckets *B, const point_r2 *p,
         const point_r2 *q)
{
	point_r2 m;
	int g = B->g, b, k;
	m.x = 0.5 * (p->x + q->x);
	m.y = 0.5 * (p->y + q->y);
	b = bucket_of(g, m.y) * g + bucket_of(g, m.x);
	for (k = B->start[b]; k < B->start[b + 1]; k++) {
		int s = B->item[k];
		const point_r2 *a = &T->loops->pt[T->seg[s][0]];
		const point_r2 *c = &T->loops->pt[T->seg[s][1]];
		if (seg_dist(a, c, p) <= TRIM_CHECK_ON_TRIM_TOL &&
		    seg_dist(a, c, q) <= TRIM_CHECK_ON_TRIM_TOL &&
		    seg_dist(a, c, &m) <= TRIM_CHECK_ON_TRIM_TOL)
			return 1;
	}
	return 0;
}

/* Whether p lies within TRIM_CHECK_ON_TRIM_TOL of a trim. */
static int
near_trims(const struct trims *T, const struct buckets *B, const point_r2 *p)
{
	int g = B->g, b = bucket_of(g, p->y) * g + bucket_of(g, p->x), k;
	for (k = B->start[b]; k < B->start[b + 1]; k++) {
		int s = B->item[k];
		if (seg_dist(&T->loops->pt[T->seg[s][0]],
		             &T->loops->pt[T->seg[s][1]], p) <=
		    TRIM_CHECK_ON_TRIM_TOL)
			return 1;
	}
	return 0;
}

static int
on_square(const point_r2 *p, const point_r2 *q)
{
	return (p->x == 0.0 && q->x == 0.0) || (p->x == 1.0 && q->x == 1.0) ||
	       (p->y == 0.0 && q->y == 0.0) || (p->y == 1.0 && q->y == 1.0);
}

/* ------------------------------------------------------------------
 * The checks.
 * ---------------------------------------------------------------- */

struct check {
	const Trimmed_surface_t *ts;
	struct trims T;
	struct buckets rows, near, verts;
	int *start, *to; /* directed edges by origin */
};

static int
check_indices(const Trimmed_surface_t *ts)
{
	int k, j;
	if (ts->npt < 0 || ts->npol < 0 || ts->nseg < 0 ||
	    (ts->npt > 0 && !ts->domain.pt) ||
	    (ts->npol > 0 && !ts->domain.pol))
		return trim_error_set(_TRIM_ERR_GENERIC, "bad counts");
	for (k = 1; k <= ts->npt; k++) {
		const point_r2 *p = &ts->domain.pt[k];
		if (!(p->x >= 0.0 && p->x <= 1.0 && p->y >= 0.0 && p->y <= 1.0))
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "point %d (%g, %g) outside the "
			                      "unit square", k, p->x, p->y);
	}
	for (k = 1; k <= ts->npol; k++) {
		for (j = 0; j < 3; j++)
			if (ts->domain.pol[k][j] < 1 ||
			    ts->domain.pol[k][j] > ts->npt)
				return trim_error_set(_TRIM_ERR_GENERIC,
				                      "polygon %d: bad index %d",
				                      k, ts->domain.pol[k][j]);
		if (ts->domain.pol[k][3] != 0)
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "polygon %d is not a triangle", k);
	}
	return 0;
}

static const point_r2 *
corner(const Trimmed_surface_t *ts, int t, int j)
{
	return &ts->domain.pt[ts->domain.pol[t][j % 3]];
}

/* Distance from p to the line through a and b (a != b). */
static REAL
line_dist(const point_r2 *a, const point_r2 *b, const point_r2 *p)
{
	REAL dx = b->x - a->x, dy = b->y - a->y;
	return fabs((p->x - a->x) * dy - (p->y - a->y) * dx) / hypot(dx, dy);
}

/* Whether the corners t[0..2] all lie within TRIM_CHECK_FLAT_TOL of the
 * line of one trim segment in bucket b. */
static int
on_one_trim_line(const struct trims *T, const struct buckets *B, int b,
                 const point_r2 *const t[3])
{
	int k;
	for (k = B->start[b]; k < B->start[b + 1]; k++) {
		const int *s = T->seg[B->item[k]];
		const point_r2 *p = &T->loops->pt[s[0]], *q = &T->loops->pt[s[1]];
		if ((p->x != q->x || p->y != q->y) &&
		    line_dist(p, q, t[0]) <= TRIM_CHECK_FLAT_TOL &&
		    line_dist(p, q, t[1]) <= TRIM_CHECK_FLAT_TOL &&
		    line_dist(p, q, t[2]) <= TRIM_CHECK_FLAT_TOL)
			return 1;
	}
	return 0;
}

/* Whether triangle t[0..2] is flat: its corners all on the line of one
 * trim segment, within TRIM_CHECK_FLAT_TOL.  The orientation test is
 * exact, so three points of one straight trim segment, collinear but for
 * the rounding of their coordinates, pass it; this catches them.  A
 * height threshold could not: the needles of a real sliver 1e-12 wide
 * are as low.  Only nearly collinear triangles (height below 1e-9 of
 * the longest side) are looked up, in the buckets of corners 0 and 1
 * (a segment lying along a bucket border may be in only one of them). */
static int
is_flat(const struct trims *T, const struct buckets *B,
        const point_r2 *const t[3])
{
	REAL l = 0.0, area2;
	int g = B->g, j, b0, b1;
	for (j = 0; j < 3; j++) {
		const point_r2 *p = t[j], *q = t[(j + 1) % 3];
		REAL d = (q->x - p->x) * (q->x - p->x) +
		         (q->y - p->y) * (q->y - p->y);
		l = d > l ? d : l;
	}
	area2 = (t[1]->x - t[0]->x) * (t[2]->y - t[0]->y) -
	        (t[2]->x - t[0]->x) * (t[1]->y - t[0]->y);
	if (!(area2 < 1e-9 * l))
		return 0;
	b0 = bucket_of(g, t[0]->y) * g + bucket_of(g, t[0]->x);
	b1 = bucket_of(g, t[1]->y) * g + bucket_of(g, t[1]->x);
	return on_one_trim_line(T, B, b0, t) ||
	       (b1 != b0 && on_one_trim_line(T, B, b1, t));
}

static int
check_triangles(struct check *C)
{
	const Trimmed_surface_t *ts = C->ts;
	REAL area = 0.0, want = trim_tree_active_area(C->T.loops);
	int t;
	for (t = 1; t <= ts->npol; t++) {
		const point_r2 *a = corner(ts, t, 0), *b = corner(ts, t, 1),
		               *c = corner(ts, t, 2);
		const point_r2 *const abc[3] = { a, b, c };
		point_r2 m;
		int o = trim_orient2d_pt(a, b, c);
		if (o <= 0)
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "triangle %d (%g %g, %g %g, %g %g) "
			                      "is %s", t, a->x, a->y, b->x, b->y,
			                      c->x, c->y,
			                      o ? "clockwise" : "degenerate");
		if (is_flat(&C->T, &C->near, abc))
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "triangle %d (%.17g %.17g, %.17g "
			                      "%.17g, %.17g %.17g) is flat: its "
			                      "corners lie on one trim segment",
			                      t, a->x, a->y, b->x, b->y, c->x,
			                      c->y);
		area += 0.5 * ((b->x - a->x) * (c->y - a->y) -
		               (c->x - a->x) * (b->y - a->y));
		m.x = (a->x + b->x + c->x) / 3.0;
		m.y = (a->y + b->y + c->y) / 3.0;
		/* A sliver along a trim may have its rounded centroid a hair
		 * outside; anything farther is a real error. */
		if (active_winding(&C->T, &C->rows, &m) <= 0 &&
		    !near_trims(&C->T, &C->near, &m))
			return trim_error_set(_TRIM_ERR_GENERIC,
			                      "triangle %d (centroid %.17g %.17g) "
			                      "lies outside the active region",
			                      t, m.x, m.y);
	}
	if (!(fabs(area - want) <= TRIM_CHECK_AREA_TOL))
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "triangle area %.17g differs from the "
		                      "active area %.17g by %g", area, want,
		                      area - want);
	return 0;
}

static int
build_edges(struct check *C)
{
	const Trimmed_surface_t *ts = C->ts;
	int n = ts->npt, t, j;
	C->start = calloc((size_t)n + 2, sizeof *C->start);
	C->to = malloc((size_t)(3 * ts->npol + 1) * sizeof *C->to);
	if (!C->start || !C->to)
		return -1;
	for (t = 1; t <= ts->npol; t++)
		for (j = 0; j < 3; j++)
			C->start[ts->domain.pol[t][j]]++;
	for (j = 1; j <= n + 1; j++)
		C->start[j] += C->start[j - 1];
	/* start[v] now ends v's list; fill backwards. */
	for (t = 1; t <= ts->npol; t++)
		for (j = 0; j < 3; j++)
			C->to[--C->start[ts->domain.pol[t][j]]] =
				ts->domain.pol[t][(j + 1) % 3];
	return 0;
}

static int
count_to(const struct check *C, int a, int b)
{
	int k, n = 0;
	for (k = C->start[a]; k < C->start[a + 1]; k++)
		n += C->to[k] == b;
	return n;
}

static int
check_edges(struct check *C)
{
	const Trimmed_surface_t *ts = C->ts;
	const point_r2 *P = ts->domain.pt;
	int a, k, unique = 0;
	for (a = 1; a <= ts->npt; a++)
		for (k = C->start[a]; k < C->start[a + 1]; k++) {
			int b = C->to[k], twin;
			if (count_to(C, a, b) != 1)
				return trim_error_set(_TRIM_ERR_GENERIC,
				                      "edge %d-%d used twice in "
				                      "the same direction "
				                      "(overlap)", a, b);
			twin = count_to(C, b, a);
			unique += twin ? a < b : 1;
			if (twin)
				continue;
			if (!on_square(&P[a], &P[b]) &&
			    !on_trims(&C->T, &C->near, &P[a], &P[b]))
				return trim_error_set(_TRIM_ERR_GENERIC,
				                      "boundary edge %d-%d "
				                      "(%.17g %.17g)-(%.17g %.17g) "
				                      "is on no trim (gap)",
				                      a, b, P[a].x, P[a].y,
				                      P[b].x, P[b].y);
		}
	if (ts->domain.seg && ts->nseg != unique)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "%d segments listed, %d unique edges",
		                      ts->nseg, unique);
	return 0;
}

static void
vert_box(int k, const void *data, REAL r[4])
{
	const point_r2 *p = &((const point_r2 *)data)[k + 1];
	r[0] = r[1] = p->x;
	r[2] = r[3] = p->y;
}

/* A vertex strictly inside edge ab (exactly on it). */
static int
tjunction(const struct check *C, int a, int b)
{
	const point_r2 *P = C->ts->domain.pt, *pa = &P[a], *pb = &P[b];
	int g = C->verts.g, i, j;
	int i0 = bucket_of(g, fmin(pa->x, pb->x));
	int i1 = bucket_of(g, fmax(pa->x, pb->x));
	int j0 = bucket_of(g, fmin(pa->y, pb->y));
	int j1 = bucket_of(g, fmax(pa->y, pb->y));
	for (j = j0; j <= j1; j++)
		for (i = i0; i <= i1; i++) {
			int k, bk = j * g + i;
			for (k = C->verts.start[bk]; k < C->verts.start[bk + 1];
			     k++) {
				int v = C->verts.item[k] + 1;
				const point_r2 *p = &P[v];
				if (v == a || v == b ||
				    trim_orient2d_pt(pa, pb, p) != 0)
					continue;
				if (p->x >= fmin(pa->x, pb->x) &&
				    p->x <= fmax(pa->x, pb->x) &&
				    p->y >= fmin(pa->y, pb->y) &&
				    p->y <= fmax(pa->y, pb->y))
					return v;
			}
		}
	return 0;
}

static int
check_tjunctions(struct check *C)
{
	int a, k;
	for (a = 1; a <= C->ts->npt; a++)
		for (k = C->start[a]; k < C->start[a + 1]; k++) {
			int b = C->to[k], v;
			if (b < a && count_to(C, b, a))
				continue; /* seen from the other side */
			v = tjunction(C, a, b);
			if (v)
				return trim_error_set(_TRIM_ERR_GENERIC,
				                      "T-junction: vertex %d "
				                      "(%.17g %.17g) inside edge "
				                      "%d-%d", v,
				                      C->ts->domain.pt[v].x,
				                      C->ts->domain.pt[v].y, a, b);
		}
	return 0;
}

static int
grid_size(int n)
{
	int g = (int)sqrt((double)n / 2.0);
	return g < 4 ? 4 : (g > 2048 ? 2048 : g);
}

int
trim_tess_check(const Trimmed_surface_t *ts, const struct trim_loops *loops)
{
	struct check C;
	int rc;
	memset(&C, 0, sizeof C);
	C.ts = ts;
	if (!ts || !loops)
		return trim_error_set(_TRIM_ERR_GENERIC, "nothing to check");
	if ((rc = check_indices(ts)) != 0)
		return rc;
	rc = _TRIM_ERR_GENERIC;
	if (trims_build(&C.T, loops) ||
	    buckets_build(&C.rows, grid_size(C.T.nseg * 4), C.T.nseg,
	                  trim_row_box, &C.T) ||
	    buckets_build(&C.near, grid_size(C.T.nseg), C.T.nseg, trim_box,
	                  &C.T) ||
	    buckets_build(&C.verts, grid_size(ts->npt), ts->npt, vert_box,
	                  ts->domain.pt) ||
	    build_edges(&C)) {
		trim_error_set(_TRIM_ERR_GENERIC, "out of memory checking");
		goto done;
	}
	rc = check_triangles(&C);
	if (rc == 0)
		rc = check_edges(&C);
	if (rc == 0)
		rc = check_tjunctions(&C);
done:
	free(C.T.seg);
	buckets_free(&C.rows);
	buckets_free(&C.near);
	buckets_free(&C.verts);
	free(C.start);
	free(C.to);
	return rc;
}
