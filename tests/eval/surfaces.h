/* surfaces.h - test surfaces built by hand, and a naive reference
 * evaluator (plain Cox-de Boor recursion) to check the library against.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_TESTS_EVAL_SURFACES_H
#define TRIM_TESTS_EVAL_SURFACES_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <trim/trim-types.h>

#define TS_SQRT1_2 0.70710678118654752440

/* A deterministic random number in [0, 1) (xorshift), so failures
 * reproduce. */
static uint64_t ts_rng_state = 88172645463325252ULL;

__attribute__((unused)) static double
ts_rand(void)
{
	ts_rng_state ^= ts_rng_state << 13;
	ts_rng_state ^= ts_rng_state >> 7;
	ts_rng_state ^= ts_rng_state << 17;
	return (double)(ts_rng_state >> 11) * (1.0 / 9007199254740992.0);
}

/* An empty surface with the arrays allocated (knots zero, weights 1). */
__attribute__((unused)) static nurbs_surface *
ts_new(int degu, int degv, int ncpu, int ncpv)
{
	nurbs_surface *s = calloc(1, sizeof *s);
	int i;
	s->name = strdup("test");
	s->degu = degu;
	s->degv = degv;
	s->ncpu = ncpu;
	s->ncpv = ncpv;
	s->nku = ncpu + degu + 1;
	s->nkv = ncpv + degv + 1;
	s->ku = calloc((size_t)s->nku + 1, sizeof *s->ku);
	s->kv = calloc((size_t)s->nkv + 1, sizeof *s->kv);
	s->cp = calloc((size_t)(ncpu * ncpv) + 1, sizeof *s->cp);
	for (i = 1; i <= ncpu * ncpv; i++)
		s->cp[i].w = 1.0;
	return s;
}

__attribute__((unused)) static void
ts_free(nurbs_surface *s)
{
	if (!s)
		return;
	free(s->name);
	free(s->ku);
	free(s->kv);
	free(s->cp);
	free(s);
}

/* Control point (i, j), 1-based. */
#define TS_CP(s, i, j) ((s)->cp[((i)-1) * (s)->ncpv + (j)])

/* Clamped uniform knots on [a, b] with `inner` interior knots. */
__attribute__((unused)) static void
ts_clamped(REAL *k, int deg, int ncp, REAL a, REAL b)
{
	int i, nk = ncp + deg + 1, inner = ncp - deg - 1;
	for (i = 1; i <= nk; i++) {
		if (i <= deg + 1)
			k[i] = a;
		else if (i > ncp)
			k[i] = b;
		else
			k[i] = a + (b - a) * (i - deg - 1) / (inner + 1);
	}
}

/* A bilinear patch over the knot range [2, 5] x [-1, 3] (to exercise the
 * mapping of the unit square onto the knots). */
__attribute__((unused)) static nurbs_surface *
ts_bilinear(void)
{
	static const REAL c[4][3]
	    = { { 0, 0, 0 }, { 0, 2, 1 }, { 3, 0, 0.5 }, { 3.5, 2.5, -1 } };
	nurbs_surface *s = ts_new(1, 1, 2, 2);
	int i;
	ts_clamped(s->ku, 1, 2, 2.0, 5.0);
	ts_clamped(s->kv, 1, 2, -1.0, 3.0);
	for (i = 0; i < 4; i++) {
		s->cp[i + 1].x = c[i][0];
		s->cp[i + 1].y = c[i][1];
		s->cp[i + 1].z = c[i][2];
	}
	return s;
}

/* A bicubic wave z = amp sin(2 pi x) cos(pi y) sampled on an n x n net
 * over [0, 1]^2 (not an interpolant: only a smooth test surface). */
__attribute__((unused)) static nurbs_surface *
ts_wave(int n, REAL amp)
{
	nurbs_surface *s = ts_new(3, 3, n, n);
	int i, j;
	ts_clamped(s->ku, 3, n, 0.0, 1.0);
	ts_clamped(s->kv, 3, n, 0.0, 1.0);
	for (i = 1; i <= n; i++)
		for (j = 1; j <= n; j++) {
			REAL x = (REAL)(i - 1) / (n - 1),
			     y = (REAL)(j - 1) / (n - 1);
			TS_CP(s, i, j).x = x;
			TS_CP(s, i, j).y = y;
			TS_CP(s, i, j).z
			    = amp * sin(2 * M_PI * x) * cos(M_PI * y);
		}
	return s;
}

/* An exact sphere of radius r centred at (cx, cy, cz): a full circle in
 * u (9 points, knots of multiplicity 2) swept along a half circle in v
 * from the south pole to the north pole (5 points), biquadratic rational
 * with weights sqrt(2)/2.  Both v edges collapse to the poles. */
__attribute__((unused)) static nurbs_surface *
ts_sphere(REAL r, REAL cx, REAL cy, REAL cz)
{
	static const REAL cu[9][3] = { /* x, y, w of the unit circle */
		{ 1, 0, 1 }, { 1, 1, TS_SQRT1_2 }, { 0, 1, 1 },
		{ -1, 1, TS_SQRT1_2 }, { -1, 0, 1 }, { -1, -1, TS_SQRT1_2 },
		{ 0, -1, 1 }, { 1, -1, TS_SQRT1_2 }, { 1, 0, 1 }
	};
	static const REAL pv[5][3] = { /* radius, z, w of the profile */
		{ 0, -1, 1 }, { 1, -1, TS_SQRT1_2 }, { 1, 0, 1 },
		{ 1, 1, TS_SQRT1_2 }, { 0, 1, 1 }
	};
	static const REAL knu[]
	    = { 0, 0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1 };
	static const REAL knv[] = { 0, 0, 0, 0, .5, .5, 1, 1, 1 };
	nurbs_surface *s = ts_new(2, 2, 9, 5);
	int i, j;
	memcpy(s->ku, knu, sizeof knu);
	memcpy(s->kv, knv, sizeof knv);
	for (i = 1; i <= 9; i++)
		for (j = 1; j <= 5; j++) {
			point_r4 *c = &TS_CP(s, i, j);
			c->x = cx + r * pv[j - 1][0] * cu[i - 1][0];
			c->y = cy + r * pv[j - 1][0] * cu[i - 1][1];
			c->z = cz + r * pv[j - 1][1];
			c->w = cu[i - 1][2] * pv[j - 1][2];
		}
	return s;
}

/* A random surface of the given degrees: control points and weights in
 * [0.5, 2] at random, knots random (clamped or not), with one interior
 * knot of multiplicity `mult` when there is room. */
__attribute__((unused)) static void
ts_random_knots(REAL *k, int deg, int ncp, int clamped, int mult)
{
	int i, nk = ncp + deg + 1;
	REAL x = 0.0;
	for (i = 1; i <= nk; i++) {
		x += 0.2 + ts_rand();
		k[i] = x;
	}
	if (clamped) {
		for (i = 1; i <= deg + 1; i++)
			k[i] = k[deg + 1];
		for (i = ncp + 1; i <= nk; i++)
			k[i] = k[ncp + 1];
	}
	if (mult > 1 && ncp - deg >= mult + 1) {
		int m0 = deg + 2;
		for (i = 1; i < mult; i++)
			k[m0 + i] = k[m0];
	}
}

__attribute__((unused)) static nurbs_surface *
ts_random(int degu, int degv, int ncpu, int ncpv, int clamped, int mult)
{
	nurbs_surface *s = ts_new(degu, degv, ncpu, ncpv);
	int i;
	ts_random_knots(s->ku, degu, ncpu, clamped, mult);
	ts_random_knots(s->kv, degv, ncpv, clamped, mult);
	for (i = 1; i <= ncpu * ncpv; i++) {
		s->cp[i].x = ts_rand() * 4 - 2;
		s->cp[i].y = ts_rand() * 4 - 2;
		s->cp[i].z = ts_rand() * 4 - 2;
		s->cp[i].w = 0.5 + 1.5 * ts_rand();
	}
	return s;
}

/* Greville abscissa i (1-based) of a knot vector. */
__attribute__((unused)) static double
ts_greville(const REAL *k, int deg, int i)
{
	double g = 0.0;
	int r;
	for (r = 1; r <= deg; r++)
		g += k[i + r];
	return g / deg;
}

/* A degree (degu, degv) surface over random clamped knots whose control
 * points sit at the Greville abscissae, lifted by z = amp f(x, y) with
 * f a fixed smooth bump: amp = 0 gives the plane S(u, v) = (u, v, 0)
 * exactly (linear precision). */
__attribute__((unused)) static nurbs_surface *
ts_graph(int degu, int degv, int ncpu, int ncpv, double amp)
{
	nurbs_surface *s = ts_new(degu, degv, ncpu, ncpv);
	int i, j;
	ts_random_knots(s->ku, degu, ncpu, 1, 1);
	ts_random_knots(s->kv, degv, ncpv, 1, 1);
	for (i = 1; i <= ncpu; i++)
		for (j = 1; j <= ncpv; j++) {
			point_r4 *c = &TS_CP(s, i, j);
			c->x = ts_greville(s->ku, degu, i);
			c->y = ts_greville(s->kv, degv, j);
			c->z = amp * sin(c->x) * cos(0.7 * c->y);
		}
	return s;
}

/* One octant of the unit sphere: a single biquadratic rational patch,
 * its v = 1 edge collapsed to the pole. */
__attribute__((unused)) static nurbs_surface *
ts_octant(void)
{
	static const REAL cu[3][3]
	    = { { 1, 0, 1 }, { 1, 1, TS_SQRT1_2 }, { 0, 1, 1 } };
	static const REAL pv[3][3]
	    = { { 1, 0, 1 }, { 1, 1, TS_SQRT1_2 }, { 0, 1, 1 } };
	nurbs_surface *s = ts_new(2, 2, 3, 3);
	int i, j;
	ts_clamped(s->ku, 2, 3, 0.0, 1.0);
	ts_clamped(s->kv, 2, 3, 0.0, 1.0);
	for (i = 1; i <= 3; i++)
		for (j = 1; j <= 3; j++) {
			point_r4 *c = &TS_CP(s, i, j);
			c->x = pv[j - 1][0] * cu[i - 1][0];
			c->y = pv[j - 1][0] * cu[i - 1][1];
			c->z = pv[j - 1][1];
			c->w = cu[i - 1][2] * pv[j - 1][2];
		}
	return s;
}

/* Cox-de Boor recursion, written plainly (0/0 = 0), 1-based knots: all
 * the ncp basis functions of degree p at u into out[1..ncp], built up
 * degree by degree over the whole knot vector. */
__attribute__((unused)) static void
ts_basis_all(const REAL *k, int nk, int p, double u, double *out)
{
	double *n = malloc(((size_t)nk + 1) * sizeof *n);
	int i, d;
	for (i = 1; i < nk; i++)
		n[i] = (k[i] <= u && u < k[i + 1]) ? 1.0 : 0.0;
	for (d = 1; d <= p; d++)
		for (i = 1; i + d < nk; i++) {
			double a = 0.0, b = 0.0;
			if (k[i + d] > k[i])
				a = (u - k[i]) / (k[i + d] - k[i]) * n[i];
			if (k[i + d + 1] > k[i + 1])
				b = (k[i + d + 1] - u)
				    / (k[i + d + 1] - k[i + 1]) * n[i + 1];
			n[i] = a + b;
		}
	for (i = 1; i <= nk - p - 1; i++)
		out[i] = n[i];
	free(n);
}

/* Reference point at the domain point (s, t), 0 < s, t < 1 (the half-open
 * recursion is wrong exactly at the end of the range). */
__attribute__((unused)) static void
ts_reference(const nurbs_surface *n, double s, double t, point_r3 *p)
{
	double u = n->ku[n->degu + 1]
	    + s * (n->ku[n->ncpu + 1] - n->ku[n->degu + 1]);
	double v = n->kv[n->degv + 1]
	    + t * (n->kv[n->ncpv + 1] - n->kv[n->degv + 1]);
	double a[4] = { 0, 0, 0, 0 };
	double *bv = malloc(((size_t)n->nkv + 1) * sizeof *bv);
	double *bu = malloc(((size_t)n->nku + 1) * sizeof *bu);
	int i, j;
	ts_basis_all(n->kv, n->nkv, n->degv, v, bv);
	ts_basis_all(n->ku, n->nku, n->degu, u, bu);
	for (i = 1; i <= n->ncpu; i++) {
		if (bu[i] == 0.0)
			continue;
		for (j = 1; j <= n->ncpv; j++) {
			const point_r4 *c = &TS_CP(n, i, j);
			double b = bu[i] * bv[j] * c->w;
			a[0] += b * c->x;
			a[1] += b * c->y;
			a[2] += b * c->z;
			a[3] += b;
		}
	}
	free(bu);
	free(bv);
	p->x = a[0] / a[3];
	p->y = a[1] / a[3];
	p->z = a[2] / a[3];
}

__attribute__((unused)) static double
ts_dist(const point_r3 *a, const point_r3 *b)
{
	return sqrt((a->x - b->x) * (a->x - b->x)
	    + (a->y - b->y) * (a->y - b->y) + (a->z - b->z) * (a->z - b->z));
}

__attribute__((unused)) static double
ts_len(const point_r3 *a)
{
	return sqrt(a->x * a->x + a->y * a->y + a->z * a->z);
}

#endif /* TRIM_TESTS_EVAL_SURFACES_H */
