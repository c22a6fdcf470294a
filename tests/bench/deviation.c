/* deviation.c - the deviation measures shared by the benchmarks (see
 * deviation.h for what each one means).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Everything is linear or n log n in the mesh size: the welding, the edge
 * counting and the nearest-segment queries go through hash tables, as
 * the benchmarks measure meshes of millions of triangles.
 */
#include "config.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-ext.h>

#include "core/nurbs-eval.h"
#include "deviation.h"

static void *
xrealloc(void *p, size_t n, size_t size)
{
	void *q;
	if (n && size > SIZE_MAX / n) {
		fprintf(stderr, "deviation: size overflow\n");
		exit(1);
	}
	q = realloc(p, n && size ? n * size : 1);
	if (!q) {
		fprintf(stderr, "deviation: out of memory\n");
		exit(1);
	}
	return q;
}

/* Smallest power of two >= 2 n (hash tables stay at most half full). */
static size_t
table_size(size_t n)
{
	size_t k = 16;
	while (k < 2 * n)
		k *= 2;
	return k;
}

static REAL
dist3(const point_r3 *a, const point_r3 *b)
{
	REAL x = a->x - b->x, y = a->y - b->y, z = a->z - b->z;
	return sqrt(x * x + y * y + z * z);
}

/* ------------------------------------------------------------------
 * The mesh.
 * ---------------------------------------------------------------- */

void
bench_mesh_init(struct bench_mesh *m)
{
	memset(m, 0, sizeof *m);
}

void
bench_mesh_free(struct bench_mesh *m)
{
	free(m->uv);
	free(m->xyz);
	free(m->tri);
	bench_mesh_init(m);
}

void
bench_mesh_clear(struct bench_mesh *m)
{
	m->nv = m->nt = 0;
}

int
bench_mesh_add_vertex(struct bench_mesh *m, REAL u, REAL v)
{
	if (m->nv == m->cap_v) {
		m->cap_v = m->cap_v ? 2 * m->cap_v : 1024;
		m->uv = xrealloc(m->uv, (size_t)m->cap_v, sizeof *m->uv);
		m->xyz = xrealloc(m->xyz, (size_t)m->cap_v, sizeof *m->xyz);
	}
	m->uv[m->nv][0] = u;
	m->uv[m->nv][1] = v;
	return m->nv++;
}

void
bench_mesh_add_tri(struct bench_mesh *m, int a, int b, int c)
{
	if (m->nt == m->cap_t) {
		m->cap_t = m->cap_t ? 2 * m->cap_t : 1024;
		m->tri = xrealloc(m->tri, (size_t)m->cap_t, sizeof *m->tri);
	}
	m->tri[m->nt][0] = a;
	m->tri[m->nt][1] = b;
	m->tri[m->nt][2] = c;
	m->nt++;
}

void
bench_mesh_from_tsurf(struct bench_mesh *m, const Trimmed_surface_t *ts)
{
	int i;
	bench_mesh_clear(m);
	for (i = 1; i <= ts->npt; i++)
		bench_mesh_add_vertex(m, ts->domain.pt[i].x,
		                      ts->domain.pt[i].y);
	for (i = 1; i <= ts->npol; i++) {
		const int *p = ts->domain.pol[i];
		bench_mesh_add_tri(m, p[0] - 1, p[1] - 1, p[2] - 1);
		if (p[3])
			bench_mesh_add_tri(m, p[0] - 1, p[2] - 1, p[3] - 1);
	}
}

void
bench_mesh_map(struct bench_mesh *m, const nurbs_surface *s)
{
	int i, hint[2] = { 0, 0 };
	for (i = 0; i < m->nv; i++)
		trim_nurbs_point_hint(s, m->uv[i][0], m->uv[i][1], hint,
		                      &m->xyz[i]);
}

/* ------------------------------------------------------------------
 * Welding: vertices within eps (in u and in v) of a kept one take its
 * index.  Cells of size eps, so a match is in the 3 x 3 cells around.
 * ---------------------------------------------------------------- */

static size_t
cell_hash2(int64_t i, int64_t j, size_t mask)
{
	uint64_t h = (uint64_t)i * 0x9E3779B97F4A7C15u ^
	             (uint64_t)j * 0xC2B2AE3D27D4EB4Fu;
	return (size_t)(h ^ (h >> 29)) & mask;
}

static int
weld_find(const struct bench_mesh *m, const int *head, const int *next,
          size_t mask, REAL eps, REAL u, REAL v)
{
	int64_t ci = (int64_t)floor(u / eps), cj = (int64_t)floor(v / eps);
	int di, dj, k;
	for (di = -1; di <= 1; di++)
		for (dj = -1; dj <= 1; dj++)
			for (k = head[cell_hash2(ci + di, cj + dj, mask)];
			     k >= 0; k = next[k])
				if (fabs(m->uv[k][0] - u) <= eps &&
				    fabs(m->uv[k][1] - v) <= eps)
					return k;
	return -1;
}

void
bench_mesh_weld(struct bench_mesh *m, REAL eps)
{
	size_t nb = table_size((size_t)m->nv), mask = nb - 1, h;
	int *head = xrealloc(NULL, nb, sizeof *head);
	int *next = xrealloc(NULL, (size_t)m->nv + 1, sizeof *next);
	int *map = xrealloc(NULL, (size_t)m->nv + 1, sizeof *map);
	int i, j, n = 0;
	for (h = 0; h < nb; h++)
		head[h] = -1;
	for (i = 0; i < m->nv; i++) {
		REAL u = m->uv[i][0], v = m->uv[i][1];
		int k = weld_find(m, head, next, mask, eps, u, v);
		if (k >= 0) {
			map[i] = map[k];
			continue;
		}
		/* i is kept: it becomes vertex n (n <= i, so the copy is
		 * safe) but stays findable under its old index i. */
		map[i] = n;
		h = cell_hash2((int64_t)floor(u / eps),
		               (int64_t)floor(v / eps), mask);
		next[i] = head[h];
		head[h] = i;
		n++;
	}
	/* Compact: kept vertices in order. */
	for (i = 0, j = 0; i < m->nv; i++)
		if (map[i] == j) {
			m->uv[j][0] = m->uv[i][0];
			m->uv[j][1] = m->uv[i][1];
			j++;
		}
	for (i = 0; i < m->nt; i++)
		for (j = 0; j < 3; j++)
			m->tri[i][j] = map[m->tri[i][j]];
	m->nv = n;
	free(head);
	free(next);
	free(map);
}

/* ------------------------------------------------------------------
 * Interior (uv interpolation) deviation.
 * ---------------------------------------------------------------- */

/* Edge midpoints and centroid; corners are exact by construction. */
static const REAL sample_w[4][3] = { { .5, .5, 0 }, { 0, .5, .5 },
	                             { .5, 0, .5 },
	                             { 1. / 3, 1. / 3, 1. / 3 } };

static void
tri_sample(const struct bench_mesh *m, int t, int k, REAL uv[2], point_r3 *x)
{
	int j;
	uv[0] = uv[1] = 0.0;
	x->x = x->y = x->z = 0.0;
	for (j = 0; j < 3; j++) {
		int v = m->tri[t][j];
		REAL w = sample_w[k][j];
		uv[0] += w * m->uv[v][0];
		uv[1] += w * m->uv[v][1];
		x->x += w * m->xyz[v].x;
		x->y += w * m->xyz[v].y;
		x->z += w * m->xyz[v].z;
	}
}

REAL
bench_dev_interior(const nurbs_surface *s, const struct bench_mesh *m)
{
	REAL worst = 0.0;
	int t, k, hint[2] = { 0, 0 };
	for (t = 0; t < m->nt; t++)
		for (k = 0; k < 4; k++) {
			REAL uv[2], d;
			point_r3 x, p;
			tri_sample(m, t, k, uv, &x);
			trim_nurbs_point_hint(s, uv[0], uv[1], hint, &p);
			d = dist3(&p, &x);
			worst = d > worst ? d : worst;
		}
	return worst;
}

/* ------------------------------------------------------------------
 * Closest-point (geometric) deviation.
 * ---------------------------------------------------------------- */

static REAL
dot3(const point_r3 *a, const point_r3 *b)
{
	return a->x * b->x + a->y * b->y + a->z * b->z;
}

static REAL
clamp01(REAL x)
{
	return x < 0.0 ? 0.0 : x > 1.0 ? 1.0 : x;
}

/* The Newton step for min |S(u, v) - q|^2 from the derivatives d, with r
 * = S - q; Gauss-Newton (no curvature terms) where the Hessian is not
 * positive definite.  0 when the surface is degenerate there. */
static int
newton_step(point_r3 d[3][3], const point_r3 *r, REAL *du, REAL *dv)
{
	REAL g0 = dot3(r, &d[1][0]), g1 = dot3(r, &d[0][1]);
	REAL a = dot3(&d[1][0], &d[1][0]), b = dot3(&d[1][0], &d[0][1]);
	REAL c = dot3(&d[0][1], &d[0][1]);
	REAL ha = a + dot3(r, &d[2][0]), hb = b + dot3(r, &d[1][1]);
	REAL hc = c + dot3(r, &d[0][2]), det = ha * hc - hb * hb;
	if (!(ha > 0.0 && det > 1e-12 * ha * hc)) {
		ha = a, hb = b, hc = c;
		det = ha * hc - hb * hb;
		if (!(det > 1e-14 * ha * hc) || !(ha > 0.0))
			return 0;
	}
	*du = -(hc * g0 - hb * g1) / det;
	*dv = -(ha * g1 - hb * g0) / det;
	return 1;
}

REAL
bench_closest_point(const nurbs_surface *s, const point_r3 *q, REAL u, REAL v,
                    REAL *su, REAL *sv)
{
	point_r3 d[3][3], r;
	REAL best;
	int it;
	u = clamp01(u), v = clamp01(v);
	trim_nurbs_deriv2(s, u, v, d);
	best = dist3(&d[0][0], q);
	for (it = 0; it < 30 && best > 0.0; it++) {
		REAL du, dv, step = 1.0, nu = u, nv = v;
		int ls, moved = 0;
		r.x = d[0][0].x - q->x, r.y = d[0][0].y - q->y;
		r.z = d[0][0].z - q->z;
		if (!newton_step(d, &r, &du, &dv))
			break;
		/* Halve the step until it gets closer (and stays in the
		 * square): plain Newton may overshoot on a curved patch. */
		for (ls = 0; ls < 40; ls++, step *= 0.5) {
			point_r3 p;
			REAL dd;
			nu = clamp01(u + step * du);
			nv = clamp01(v + step * dv);
			trim_nurbs_point(s, nu, nv, &p);
			dd = dist3(&p, q);
			if (dd < best) {
				best = dd;
				moved = 1;
				break;
			}
		}
		if (!moved)
			break;
		if (fabs(nu - u) + fabs(nv - v) < 1e-15) {
			u = nu, v = nv;
			break;
		}
		u = nu, v = nv;
		trim_nurbs_deriv2(s, u, v, d);
	}
	if (su)
		*su = u;
	if (sv)
		*sv = v;
	return best;
}

REAL
bench_dev_closest(const nurbs_surface *s, const struct bench_mesh *m)
{
	REAL worst = 0.0;
	int t, k;
	for (t = 0; t < m->nt; t++)
		for (k = 0; k < 4; k++) {
			REAL uv[2], d;
			point_r3 x;
			tri_sample(m, t, k, uv, &x);
			d = bench_closest_point(s, &x, uv[0], uv[1], NULL,
			                        NULL);
			worst = d > worst ? d : worst;
		}
	return worst;
}

/* ------------------------------------------------------------------
 * Nearest segment through a spatial hash: cells of size h, each listing
 * the segments whose pieces (at most h long) overlap it.  A query looks
 * at shells of cells around its own; after shell r every unseen segment
 * is farther than r h.
 * ---------------------------------------------------------------- */

struct seg_grid {
	const point_r3 *a, *b;
	int ns;
	REAL h, org[3];
	size_t mask;
	size_t *start; /* [mask + 2]: items of bucket k are start[k..k+1) */
	int *item;
};

#define GRID_MAX_SHELL 4

static size_t
cell_hash3(int64_t i, int64_t j, int64_t k, size_t mask)
{
	uint64_t h = (uint64_t)i * 0x9E3779B97F4A7C15u ^
	             (uint64_t)j * 0xC2B2AE3D27D4EB4Fu ^
	             (uint64_t)k * 0x165667B19E3779F9u;
	return (size_t)(h ^ (h >> 31)) & mask;
}

static int64_t
cell_of(const struct seg_grid *g, REAL x, int axis)
{
	return (int64_t)floor((x - g->org[axis]) / g->h);
}

/* Visit (count or fill) the cells of segment k's pieces. */
static void
grid_segment(struct seg_grid *g, int k, int fill)
{
	const point_r3 *a = &g->a[k], *b = &g->b[k];
	int npc = (int)ceil(dist3(a, b) / g->h), p;
	npc = npc < 1 ? 1 : npc;
	for (p = 0; p < npc; p++) {
		REAL t0 = (REAL)p / npc, t1 = (REAL)(p + 1) / npc;
		REAL lo[3], hi[3];
		int64_t c0[3], c1[3], i, j, l;
		int ax;
		for (ax = 0; ax < 3; ax++) {
			REAL ea = ax == 0 ? a->x : ax == 1 ? a->y : a->z;
			REAL eb = ax == 0 ? b->x : ax == 1 ? b->y : b->z;
			REAL x0 = ea + t0 * (eb - ea), x1 = ea + t1 * (eb - ea);
			lo[ax] = x0 < x1 ? x0 : x1;
			hi[ax] = x0 < x1 ? x1 : x0;
			c0[ax] = cell_of(g, lo[ax], ax);
			c1[ax] = cell_of(g, hi[ax], ax);
		}
		for (i = c0[0]; i <= c1[0]; i++)
			for (j = c0[1]; j <= c1[1]; j++)
				for (l = c0[2]; l <= c1[2]; l++) {
					size_t hh =
					        cell_hash3(i, j, l, g->mask);
					if (fill)
						g->item[--g->start[hh]] = k;
					else
						g->start[hh]++;
				}
	}
}

static void
grid_build(struct seg_grid *g, const point_r3 *a, const point_r3 *b, int ns)
{
	REAL len = 0.0, lo[3] = { HUGE_VAL, HUGE_VAL, HUGE_VAL }, ext = 0.0;
	size_t nb, k, total = 0;
	int i;
	g->a = a, g->b = b, g->ns = ns;
	for (i = 0; i < ns; i++) {
		const point_r3 *e[2] = { &a[i], &b[i] };
		int j;
		len += dist3(&a[i], &b[i]);
		for (j = 0; j < 2; j++) {
			lo[0] = e[j]->x < lo[0] ? e[j]->x : lo[0];
			lo[1] = e[j]->y < lo[1] ? e[j]->y : lo[1];
			lo[2] = e[j]->z < lo[2] ? e[j]->z : lo[2];
			ext = fmax(ext, fabs(e[j]->x) + fabs(e[j]->y) +
			                    fabs(e[j]->z));
		}
	}
	/* About one segment a cell; never so small that cell indices get
	 * silly. */
	g->h = fmax(ns ? len / ns : 1.0, 1e-9 * fmax(ext, 1e-300));
	memcpy(g->org, lo, sizeof lo);
	nb = table_size((size_t)ns * 4);
	g->mask = nb - 1;
	g->start = xrealloc(NULL, nb + 1, sizeof *g->start);
	memset(g->start, 0, (nb + 1) * sizeof *g->start);
	for (i = 0; i < ns; i++)
		grid_segment(g, i, 0);
	for (k = 0; k < nb; k++) {
		total += g->start[k];
		g->start[k] = total;
	}
	g->start[nb] = total;
	g->item = xrealloc(NULL, total, sizeof *g->item);
	for (i = 0; i < ns; i++)
		grid_segment(g, i, 1);
}

static void
grid_free(struct seg_grid *g)
{
	free(g->start);
	free(g->item);
}

static REAL
point_segment(const point_r3 *p, const point_r3 *a, const point_r3 *b)
{
	REAL ex = b->x - a->x, ey = b->y - a->y, ez = b->z - a->z;
	REAL px = p->x - a->x, py = p->y - a->y, pz = p->z - a->z;
	REAL ee = ex * ex + ey * ey + ez * ez, t = 0.0;
	if (ee > 0.0) {
		t = (px * ex + py * ey + pz * ez) / ee;
		t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
	}
	px -= t * ex, py -= t * ey, pz -= t * ez;
	return sqrt(px * px + py * py + pz * pz);
}

static REAL
grid_cell_min(const struct seg_grid *g, const point_r3 *p, int64_t i,
              int64_t j, int64_t l, REAL best)
{
	size_t hh = cell_hash3(i, j, l, g->mask), k;
	for (k = g->start[hh]; k < g->start[hh + 1]; k++) {
		int e = g->item[k];
		REAL d = point_segment(p, &g->a[e], &g->b[e]);
		best = d < best ? d : best;
	}
	return best;
}

static REAL
grid_nearest(const struct seg_grid *g, const point_r3 *p)
{
	int64_t c[3] = { cell_of(g, p->x, 0), cell_of(g, p->y, 1),
		         cell_of(g, p->z, 2) };
	REAL best = HUGE_VAL;
	int r, e;
	for (r = 0; r <= GRID_MAX_SHELL; r++) {
		int64_t i, j, l;
		for (i = -r; i <= r; i++)
			for (j = -r; j <= r; j++)
				for (l = -r; l <= r; l++) {
					if (labs((long)i) != r &&
					    labs((long)j) != r &&
					    labs((long)l) != r)
						continue; /* inner shells */
					best = grid_cell_min(g, p, c[0] + i,
					                     c[1] + j, c[2] + l,
					                     best);
				}
		if (best <= r * g->h)
			return best;
	}
	/* Far from every segment (a loop the mesh lost): look at all. */
	for (e = 0; e < g->ns; e++) {
		REAL d = point_segment(p, &g->a[e], &g->b[e]);
		best = d < best ? d : best;
	}
	return best;
}

REAL
bench_points_to_segments(const point_r3 *p, int np, const point_r3 *a,
                         const point_r3 *b, int ns)
{
	struct seg_grid g;
	REAL worst = 0.0;
	int i;
	if (ns <= 0)
		return np > 0 ? HUGE_VAL : 0.0;
	grid_build(&g, a, b, ns);
	for (i = 0; i < np; i++) {
		REAL d = grid_nearest(&g, &p[i]);
		worst = d > worst ? d : worst;
	}
	grid_free(&g);
	return worst;
}

/* ------------------------------------------------------------------
 * Boundary deviation.
 * ---------------------------------------------------------------- */

/* The boundary edges (used by exactly one non-degenerate triangle), as
 * 3D segments in *a, *b; returns their number. */
static int
boundary_edges(const struct bench_mesh *m, point_r3 **a, point_r3 **b)
{
	size_t nb = table_size((size_t)m->nt * 3), mask = nb - 1, h;
	uint64_t *key = xrealloc(NULL, nb, sizeof *key);
	unsigned char *cnt = xrealloc(NULL, nb, 1);
	int t, j, n = 0;
	memset(key, 0, nb * sizeof *key);
	for (t = 0; t < m->nt; t++) {
		const int *v = m->tri[t];
		if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
			continue;
		for (j = 0; j < 3; j++) {
			uint64_t p = (uint64_t)v[j] + 1;
			uint64_t q = (uint64_t)v[(j + 1) % 3] + 1;
			uint64_t k = p < q ? p << 32 | q : q << 32 | p;
			h = (size_t)((k * 0x9E3779B97F4A7C15u) >> 17) & mask;
			while (key[h] && key[h] != k)
				h = (h + 1) & mask;
			if (!key[h]) {
				key[h] = k;
				cnt[h] = 0;
			}
			cnt[h] = cnt[h] < 255 ? cnt[h] + 1 : 255;
		}
	}
	for (h = 0; h < nb; h++)
		n += key[h] && cnt[h] == 1;
	*a = xrealloc(NULL, (size_t)n + 1, sizeof **a);
	*b = xrealloc(NULL, (size_t)n + 1, sizeof **b);
	for (h = 0, n = 0; h < nb; h++)
		if (key[h] && cnt[h] == 1) {
			(*a)[n] = m->xyz[(key[h] >> 32) - 1];
			(*b)[n] = m->xyz[(key[h] & 0xffffffffu) - 1];
			n++;
		}
	free(key);
	free(cnt);
	return n;
}

/* One loop of the exact boundary: a NURBS trim (one piece), or a closed
 * polyline (1-based points as in Trimming_curve_t; piece k is the segment
 * k -> k + 1, the last one closing the loop). */
struct loop {
	const nurbs_curve *nurbs;
	const point_r2 *pt;
	int n;
};

struct loops {
	struct loop *l;
	int n, cap;
};

static const point_r2 unit_square[5] = {
	{ 0, 0 }, { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }
};

static void
add_loop(struct loops *c, const nurbs_curve *nc, const point_r2 *pt, int n)
{
	struct loop *l;
	/* The closing point may repeat the first one. */
	while (!nc && n > 1 && pt[n].x == pt[1].x && pt[n].y == pt[1].y)
		n--;
	if (!nc && n < 2)
		return;
	if (c->n == c->cap) {
		c->cap = c->cap ? 2 * c->cap : 16;
		c->l = xrealloc(c->l, (size_t)c->cap, sizeof *c->l);
	}
	l = &c->l[c->n++];
	l->nurbs = nc;
	l->pt = pt;
	l->n = n;
}

static void
collect_loops(struct loops *c, const Trimming_tree_t *t)
{
	int i;
	for (i = 1; i <= t->ncurves; i++) {
		const Trimming_curve_t *tc = &t->curves[i];
		add_loop(c, tc->nurbs, tc->vertices, tc->num_vertices);
		collect_loops(c, &tc->sub);
	}
}

static int
loop_pieces(const struct loop *l)
{
	return l->nurbs ? 1 : l->n;
}

/* Surface point of piece k of loop l at x in [0, 1]. */
static void
piece_point(const nurbs_surface *s, const struct loop *l, int k, REAL x,
            point_r3 *p)
{
	point_r2 uv;
	if (l->nurbs) {
		Trim_curve_eval(l->nurbs, x, &uv, NULL);
	} else {
		const point_r2 *a = &l->pt[k];
		const point_r2 *b = &l->pt[k < l->n ? k + 1 : 1];
		uv.x = a->x + x * (b->x - a->x);
		uv.y = a->y + x * (b->y - a->y);
	}
	trim_nurbs_point(s, uv.x, uv.y, p);
}

/* 3D length of a piece, from a 32-point polyline (only to share the
 * samples out). */
static REAL
piece_len(const nurbs_surface *s, const struct loop *l, int k)
{
	point_r3 p, q;
	REAL len = 0.0;
	int i;
	piece_point(s, l, k, 0.0, &p);
	for (i = 1; i <= 32; i++) {
		piece_point(s, l, k, (REAL)i / 32, &q);
		len += dist3(&p, &q);
		p = q;
	}
	return len;
}

/* Largest distance from the samples of piece k of loop l (ns of them,
 * evenly spaced in its parameter) to the mesh boundary in g. */
static REAL
piece_max_dist(const nurbs_surface *s, const struct loop *l, int k, int ns,
               const struct seg_grid *g)
{
	REAL worst = 0.0;
	int j;
	for (j = 0; j < ns; j++) {
		point_r3 p;
		REAL d;
		piece_point(s, l, k, (REAL)j / ns, &p);
		d = grid_nearest(g, &p);
		worst = d > worst ? d : worst;
	}
	return worst;
}

/* At least 16 samples per mesh boundary edge on average (and 8192), so
 * the largest distance between two samples is found to about 1 / 256 of
 * itself (it is parabolic there); polyline corners are always samples.
 * The samples are shared out by the pieces' lengths. */
REAL
bench_dev_boundary(const nurbs_surface *s, const Trimming_tree_t *tree,
                   const struct bench_mesh *m, int *nbedges)
{
	struct loops c = { NULL, 0, 0 };
	struct seg_grid g;
	point_r3 *a, *b;
	REAL total = 0.0, worst = 0.0;
	int ne = boundary_edges(m, &a, &b), i, k;
	double want = fmin(fmax(16.0 * ne, 8192.0), 4e6);
	if (nbedges)
		*nbedges = ne;
	if (tree->holes || tree->ncurves == 0)
		add_loop(&c, NULL, unit_square, 4);
	collect_loops(&c, tree);
	for (i = 0; i < c.n; i++)
		for (k = 1; k <= loop_pieces(&c.l[i]); k++)
			total += piece_len(s, &c.l[i], k);
	if (ne == 0) {
		worst = c.n ? HUGE_VAL : 0.0;
	} else {
		grid_build(&g, a, b, ne);
		for (i = 0; i < c.n; i++)
			for (k = 1; k <= loop_pieces(&c.l[i]); k++) {
				REAL len = piece_len(s, &c.l[i], k);
				int ns = total > 0.0 ? (int)ceil(want * len /
				                                 total) : 1;
				worst = fmax(worst, piece_max_dist(s, &c.l[i],
				             k, ns < 2 ? 2 : ns, &g));
			}
		grid_free(&g);
	}
	free(a);
	free(b);
	free(c.l);
	return worst;
}

void
bench_dev_measure(const nurbs_surface *s, const Trimming_tree_t *tree,
                  const struct bench_mesh *m, struct bench_dev *d)
{
	d->interior = bench_dev_interior(s, m);
	d->boundary = bench_dev_boundary(s, tree, m, &d->nbedges);
	d->closest = -1.0;
}
