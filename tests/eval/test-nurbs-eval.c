/* test-nurbs-eval.c - NURBS surface and trimming-curve evaluation.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <trim/trim-core.h>
#include <trim/trim-eval.h>

#include "core/nurbs-basis.h"
#include "core/nurbs-eval.h"
#include "eval/surfaces.h"
#include "testlib.h"

/* A bilinear patch is its own bilinear interpolant, on any knot range. */
static void
eval_bilinear_is_exact(void)
{
	nurbs_surface *n = ts_bilinear();
	const point_r4 *c = n->cp;
	int a, b;
	for (a = 0; a <= 10; a++)
		for (b = 0; b <= 10; b++) {
			double s = a / 10.0, t = b / 10.0;
			point_r3 p, ds, dt, q;
			q.x = (1 - s) * (1 - t) * c[1].x + (1 - s) * t * c[2].x
			    + s * (1 - t) * c[3].x + s * t * c[4].x;
			q.y = (1 - s) * (1 - t) * c[1].y + (1 - s) * t * c[2].y
			    + s * (1 - t) * c[3].y + s * t * c[4].y;
			q.z = (1 - s) * (1 - t) * c[1].z + (1 - s) * t * c[2].z
			    + s * (1 - t) * c[3].z + s * t * c[4].z;
			Trim_nurbs_eval(n, s, t, &p, &ds, &dt);
			CHECK(ts_dist(&p, &q) < 1e-14);
			/* dS/ds = (1-t)(P10 - P00) + t (P11 - P01). */
			CHECK_NEAR(ds.x,
			    (1 - t) * (c[3].x - c[1].x) + t * (c[4].x - c[2].x),
			    1e-13);
			CHECK_NEAR(dt.y,
			    (1 - s) * (c[2].y - c[1].y) + s * (c[4].y - c[3].y),
			    1e-13);
			trim_nurbs_point(n, s, t, &q);
			CHECK(ts_dist(&p, &q) < 1e-15);
		}
	ts_free(n);
}

/* Every point of the exact rational sphere lies on it, also on the knot
 * lines (interior multiplicity 2 = degree) and at the poles. */
static void
eval_sphere_points_on_radius(void)
{
	nurbs_surface *n = ts_sphere(2.5, 1.0, -2.0, 0.5);
	double worst = 0.0;
	int a, b;
	for (a = 0; a <= 64; a++)
		for (b = 0; b <= 64; b++) {
			point_r3 p, ds, dt;
			trim_nurbs_deriv1(n, a / 64.0, b / 64.0, &p, &ds, &dt);
			p.x -= 1.0, p.y += 2.0, p.z -= 0.5;
			worst = fmax(worst, fabs(ts_len(&p) - 2.5));
			/* Tangents are orthogonal to the radius. */
			CHECK(
			    fabs(p.x * ds.x + p.y * ds.y + p.z * ds.z) < 1e-11);
			CHECK(
			    fabs(p.x * dt.x + p.y * dt.y + p.z * dt.z) < 1e-11);
		}
	CHECK_MSG(worst <= 1e-12, "radius error %g", worst);
	ts_free(n);
}

/* First and second partials against central differences. */
static void
check_derivs_fd(const nurbs_surface *n, int samples)
{
	const double h = 1e-5;
	int k;
	for (k = 0; k < samples; k++) {
		double s = 0.02 + 0.96 * ts_rand(), t = 0.02 + 0.96 * ts_rand();
		point_r3 p, ds, dt, a, b, d[3][3], dsa, dta, dsb, dtb;
		double scale;
		trim_nurbs_deriv1(n, s, t, &p, &ds, &dt);
		trim_nurbs_point(n, s + h, t, &a);
		trim_nurbs_point(n, s - h, t, &b);
		scale = 1.0 + ts_len(&ds) + ts_len(&dt);
		CHECK_NEAR(ds.x, (a.x - b.x) / (2 * h), 1e-5 * scale);
		CHECK_NEAR(ds.z, (a.z - b.z) / (2 * h), 1e-5 * scale);
		trim_nurbs_point(n, s, t + h, &a);
		trim_nurbs_point(n, s, t - h, &b);
		CHECK_NEAR(dt.y, (a.y - b.y) / (2 * h), 1e-5 * scale);
		CHECK_NEAR(dt.z, (a.z - b.z) / (2 * h), 1e-5 * scale);
		trim_nurbs_deriv2(n, s, t, d);
		CHECK(ts_dist(&d[0][0], &p) < 1e-12 * (1 + ts_len(&p)));
		CHECK(ts_dist(&d[1][0], &ds) < 1e-10 * scale);
		CHECK(ts_dist(&d[0][1], &dt) < 1e-10 * scale);
		trim_nurbs_deriv1(n, s + h, t, NULL, &dsa, &dta);
		trim_nurbs_deriv1(n, s - h, t, NULL, &dsb, &dtb);
		scale += ts_len(&d[2][0]) + ts_len(&d[1][1]);
		CHECK_NEAR(d[2][0].x, (dsa.x - dsb.x) / (2 * h), 1e-4 * scale);
		CHECK_NEAR(d[1][1].y, (dta.y - dtb.y) / (2 * h), 1e-4 * scale);
		trim_nurbs_deriv1(n, s, t + h, NULL, &dsa, &dta);
		trim_nurbs_deriv1(n, s, t - h, NULL, &dsb, &dtb);
		scale += ts_len(&d[0][2]);
		CHECK_NEAR(d[0][2].z, (dta.z - dtb.z) / (2 * h), 1e-4 * scale);
		CHECK_NEAR(d[1][1].x, (dsa.x - dsb.x) / (2 * h), 1e-4 * scale);
	}
}

static void
eval_derivatives_match_finite_differences(void)
{
	nurbs_surface *n[4];
	int i;
	n[0] = ts_wave(8, 0.3);
	n[1] = ts_sphere(1.0, 0, 0, 0);
	n[2] = ts_random(5, 4, 9, 8, 1, 1);
	n[3] = ts_random(3, 2, 7, 6, 0, 1); /* unclamped, rational */
	for (i = 0; i < 4; i++) {
		check_derivs_fd(n[i], 40);
		ts_free(n[i]);
	}
}

/* High degree, unclamped knots and multiple interior knots against the
 * plain Cox-de Boor recursion. */
static void
check_against_reference(const nurbs_surface *n, int samples)
{
	double worst = 0.0, size = 0.0;
	int k;
	for (k = 0; k < samples; k++) {
		double s = 1e-9 + (1 - 2e-9) * ts_rand();
		double t = 1e-9 + (1 - 2e-9) * ts_rand();
		point_r3 p, q;
		trim_nurbs_point(n, s, t, &p);
		ts_reference(n, s, t, &q);
		worst = fmax(worst, ts_dist(&p, &q));
		size = fmax(size, ts_len(&q));
	}
	CHECK_MSG(worst <= 1e-12 * (1 + size), "deg %d x %d: error %g", n->degu,
	    n->degv, worst);
}

static void
eval_high_degree_and_unclamped_match_reference(void)
{
	static const int cases[][6] = {
		/* degu degv ncpu ncpv clamped multiplicity */
		{ 12, 12, 16, 15, 1, 1 },
		{ 12, 3, 14, 9, 0, 1 },
		{ 4, 5, 12, 12, 1, 4 },
		{ 3, 3, 10, 10, 0, 3 },
		{ 1, 2, 5, 6, 0, 1 },
		{ 20, 2, 22, 4, 1, 1 },
	};
	size_t i;
	for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const int *c = cases[i];
		nurbs_surface *n
		    = ts_random(c[0], c[1], c[2], c[3], c[4], c[5]);
		CHECK_INT(trim_nurbs_check(n), 0);
		check_against_reference(n, c[0] > 10 ? 30 : 200);
		check_derivs_fd(n, 10);
		ts_free(n);
	}
}

/* Degree 30 evaluates (the limit is TRIM_NURBS_MAX_DEGREE, 64, as the
 * readers'); degree 65 is refused by the check and evaluates to NaN
 * without touching memory. */
static void
eval_degree_limits(void)
{
	nurbs_surface *n = ts_random(30, 30, 31, 32, 1, 1);
	point_r3 p, q;
	CHECK_INT(trim_nurbs_check(n), 0);
	trim_nurbs_point(n, 0.37, 0.61, &p);
	ts_reference(n, 0.37, 0.61, &q);
	CHECK(ts_dist(&p, &q) < 1e-10);
	ts_free(n);
	n = ts_random(
	    TRIM_NURBS_MAX_DEGREE + 1, 2, TRIM_NURBS_MAX_DEGREE + 2, 3, 1, 1);
	CHECK_INT(trim_nurbs_check(n), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "65");
	trim_nurbs_point(n, 0.5, 0.5, &p);
	CHECK(isnan(p.x));
	ts_free(n);
}

static void
eval_check_rejects_bad_surfaces(void)
{
	nurbs_surface *n = ts_wave(5, 0.1);
	CHECK_INT(trim_nurbs_check(n), 0);
	n->cp[7].w = 0.0;
	CHECK_INT(trim_nurbs_check(n), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "weight");
	n->cp[7].w = 1.0;
	n->ku[6] = -1.0;
	CHECK_INT(trim_nurbs_check(n), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "knot 6");
	n->ku[6] = 0.5;
	n->nkv = 3;
	CHECK_INT(trim_nurbs_check(n), _TRIM_ERR_GENERIC);
	n->nkv = 9;
	n->kv[5] = 0.0; /* unusual but valid: range [kv[4], kv[6]] */
	CHECK_INT(trim_nurbs_check(n), 0);
	n->kv[6] = 0.0;
	CHECK_INT(trim_nurbs_check(n), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "empty");
	/* Huge counts are refused before any array is read. */
	n->ncpu = n->ncpv = 100000;
	n->nku = n->nkv = 100004;
	CHECK_INT(trim_nurbs_check(n), _TRIM_ERR_GENERIC);
	CHECK_CONTAINS(Trim_error_msg(), "100000 x 100000");
	n->ncpu = n->ncpv = 5;
	n->nku = n->nkv = 9;
	ts_free(n);
}

/* Out-of-range and NaN parameters are clamped, never read out of
 * bounds. */
static void
eval_clamps_parameters(void)
{
	nurbs_surface *n = ts_wave(6, 0.2);
	point_r3 p, q;
	trim_nurbs_point(n, -3.0, 7.0, &p);
	trim_nurbs_point(n, 0.0, 1.0, &q);
	CHECK(ts_dist(&p, &q) == 0.0);
	trim_nurbs_point(n, NAN, NAN, &p);
	trim_nurbs_point(n, 0.0, 0.0, &q);
	CHECK(ts_dist(&p, &q) == 0.0);
	/* The corners of a clamped surface are its corner control points. */
	CHECK(ts_dist(&q, &(point_r3) { n->cp[1].x, n->cp[1].y, n->cp[1].z })
	    < 1e-15);
	trim_nurbs_point(n, 1.0, 1.0, &q);
	CHECK(fabs(q.x - 1.0) < 1e-15 && fabs(q.y - 1.0) < 1e-15);
	ts_free(n);
}

/* The surfaces the prepared evaluator is checked on: a wave, a
 * rational sphere and a random surface. */
static void
prepared_cases(nurbs_surface *n[3])
{
	n[0] = ts_wave(9, 0.3);
	n[1] = ts_sphere(1.0, 0.2, 0, 0);
	n[2] = ts_random(5, 7, 11, 12, 0, 2);
}

/* The prepared evaluator gives the plain evaluator's values, in rows and
 * at random points. */
static void
eval_prepared_matches_plain(void)
{
	nurbs_surface *n[3];
	int i, k;
	prepared_cases(n);
	for (i = 0; i < 3; i++) {
		struct trim_nurbs_prepared pr;
		double worst = 0.0;
		CHECK_INT(trim_nurbs_prepare(&pr, n[i]), 0);
		for (k = 0; k < 600; k++) {
			double s = ts_rand(),
			       t = k < 300 ? (k / 30) / 9.0 : ts_rand();
			point_r3 p, ds, dt, q, qs, qt, nn, nq;
			trim_nurbs_prepared_eval(&pr, s, t, &p, &ds, &dt);
			trim_nurbs_deriv1(n[i], s, t, &q, &qs, &qt);
			worst = fmax(worst, ts_dist(&p, &q));
			worst = fmax(
			    worst, ts_dist(&ds, &qs) / (1 + ts_len(&qs)));
			worst = fmax(
			    worst, ts_dist(&dt, &qt) / (1 + ts_len(&qt)));
			trim_nurbs_prepared_normal(&pr, s, t, &p, &nn);
			trim_nurbs_normal(n[i], s, t, &nq);
			worst = fmax(worst, ts_dist(&nn, &nq) * 1e-3);
		}
		CHECK_MSG(worst < 1e-11, "surface %d: difference %g", i, worst);
		trim_nurbs_prepared_free(&pr);
		ts_free(n[i]);
	}
}

/* The paired basis (two directions of one degree at once) gives the
 * bits of the scalar one in each lane, with and without derivatives,
 * on random clamped and unclamped knots. */
static void
eval_paired_basis_exact(void)
{
	int p, trial, same = 1;
	for (p = 1; p <= 7; p++)
		for (trial = 0; trial < 200; trial++) {
			REAL U[40], V[40], nu[8], dnu[8], nv[8], dnv[8], u, v;
			trim_basis_pair B[TRIM_NURBS_MAX_DEGREE + 1];
			trim_basis_pair dB[TRIM_NURBS_MAX_DEGREE + 1];
			int n = p + 4, ku, kv, r;
			ts_random_knots(U, p, n, trial % 2, 1 + trial % p);
			ts_random_knots(V, p, n, 1, 1);
			/* 0-based knots: U + 1; a parameter in the range */
			u = U[p + 1] + ts_rand() * (U[n + 1] - U[p + 1]);
			v = V[p + 1] + ts_rand() * (V[n + 1] - V[p + 1]);
			ku = trim_nurbs_span0(U + 1, p, n - 1, u);
			kv = trim_nurbs_span0(V + 1, p, n - 1, v);
			trim_nurbs_basis(U + 1, p, ku, u, nu, dnu);
			trim_nurbs_basis(V + 1, p, kv, v, nv, dnv);
			trim_nurbs_basis2(U + 1, ku, u, V + 1, kv, v, p, B, dB);
			for (r = 0; r <= p; r++)
				same &= B[r][0] == nu[r] && B[r][1] == nv[r] &&
				        dB[r][0] == dnu[r] && dB[r][1] == dnv[r];
			trim_nurbs_basis(U + 1, p, ku, u, nu, NULL);
			trim_nurbs_basis2(U + 1, ku, u, V + 1, kv, v, p, B, NULL);
			for (r = 0; r <= p; r++)
				same &= B[r][0] == nu[r];
		}
	CHECK(same);
}

/* The prepared evaluator's values depend on (s, t) alone, not on what
 * it evaluated before: its row and column caches (the column cache is
 * direct-mapped, so more than its 256 entries of distinct s collide)
 * give the bits a fresh evaluator gives, in grid order, shuffled, and
 * for s = -0 and 0. */
static void
eval_prepared_caches_exact(void)
{
	nurbs_surface *n[3];
	int i, k;
	prepared_cases(n);
	for (i = 0; i < 3; i++) {
		struct trim_nurbs_prepared pr;
		int same = 1;
		CHECK_INT(trim_nurbs_prepare(&pr, n[i]), 0);
		for (k = 0; k < 3000; k++) {
			/* 600 columns, rows of 10; then random repeats */
			double s = k < 2000 ? (k % 600) / 599.0
			                    : ((int)(ts_rand() * 600)) / 599.0;
			double t = k < 2000 ? (k / 200) / 9.0 : ts_rand();
			struct trim_nurbs_prepared fresh;
			point_r3 p, ds, dt, q, qs, qt, nn, nq;
			if (k % 97 == 0)
				s = k % 2 ? -0.0 : 0.0;
			trim_nurbs_prepared_eval(&pr, s, t, &p, &ds, &dt);
			trim_nurbs_prepared_normal(&pr, s, t, NULL, &nn);
			trim_nurbs_prepare(&fresh, n[i]);
			trim_nurbs_prepared_eval(&fresh, s, t, &q, &qs, &qt);
			trim_nurbs_prepared_normal(&fresh, s, t, NULL, &nq);
			trim_nurbs_prepared_free(&fresh);
			same &= memcmp(&p, &q, sizeof p) == 0 &&
			        memcmp(&ds, &qs, sizeof ds) == 0 &&
			        memcmp(&dt, &qt, sizeof dt) == 0 &&
			        memcmp(&nn, &nq, sizeof nn) == 0;
		}
		CHECK_MSG(same, "surface %d: cached values differ", i);
		/* a row in one call: each point's prepared_normal */
		{
			point_r2 dom[41];
			point_r3 p[41], nn[41], q, nq;
			int idx[20];
			for (k = 0; k < 20; k++) {
				idx[k] = 40 - 2 * k; /* any order, gaps */
				dom[idx[k]].x = ts_rand();
				dom[idx[k]].y = 0.375;
			}
			trim_nurbs_prepared_row(&pr, dom, idx, 20, p, nn);
			for (k = 0; k < 20; k++) {
				const point_r2 *dd = &dom[idx[k]];
				trim_nurbs_prepared_normal(&pr, dd->x, dd->y, &q,
				                           &nq);
				same &= memcmp(&p[idx[k]], &q, sizeof q) == 0 &&
				        memcmp(&nn[idx[k]], &nq, sizeof nq) == 0;
			}
			trim_nurbs_prepared_row(&pr, dom, idx, 20, p, NULL);
			for (k = 0; k < 20; k++) {
				const point_r2 *dd = &dom[idx[k]];
				trim_nurbs_prepared_eval(&pr, dd->x, dd->y, &q,
				                         NULL, NULL);
				same &= memcmp(&p[idx[k]], &q, sizeof q) == 0;
			}
			CHECK_MSG(same, "surface %d: row values differ", i);
		}
		trim_nurbs_prepared_free(&pr);
		ts_free(n[i]);
	}
}

/* On the sphere the normal is the radius direction everywhere, poles
 * and seams included: finite, unit, and pointing the right way. */
static void
eval_normals_at_poles_and_seams(void)
{
	nurbs_surface *n = ts_sphere(2.0, 0, 0, 0);
	struct trim_nurbs_prepared pr;
	double worst = 0.0;
	int a, b, inward = 0;
	CHECK_INT(trim_nurbs_prepare(&pr, n), 0);
	for (a = 0; a <= 32; a++)
		for (b = 0; b <= 32; b++) {
			point_r3 p, nn, np;
			double s = a / 32.0, t = b / 32.0, sign;
			trim_nurbs_point(n, s, t, &p);
			Trim_nurbs_normal(n, s, t, &nn);
			CHECK(
			    isfinite(nn.x) && isfinite(nn.y) && isfinite(nn.z));
			CHECK_NEAR(ts_len(&nn), 1.0, 1e-14);
			/* Along the radius, poles included. */
			sign = (p.x * nn.x + p.y * nn.y + p.z * nn.z) / 2.0;
			worst = fmax(worst, fabs(fabs(sign) - 1.0));
			inward += sign < 0;
			trim_nurbs_prepared_normal(&pr, s, t, NULL, &np);
			CHECK(ts_dist(&np, &nn) < 1e-9);
		}
	CHECK_MSG(worst < 1e-9, "normal off the radius by %g", worst);
	CHECK_INT(inward, 0); /* this net's S_s x S_t points outwards */
	trim_nurbs_prepared_free(&pr);
	ts_free(n);
}

/* A cone with a collapsed edge at its apex: the apex normal is finite
 * and unit, and it is the limit of the normals along the ruling. */
static void
eval_normal_at_collapsed_edge(void)
{
	nurbs_surface *n = ts_new(2, 1, 3, 2);
	point_r3 nn, near;
	int i;
	ts_clamped(n->ku, 2, 3, 0, 1);
	ts_clamped(n->kv, 1, 2, 0, 1);
	for (i = 1; i <= 3; i++) {
		/* v = 0: the apex (0, 0, 1); v = 1: a quarter circle. */
		TS_CP(n, i, 1)
		    = (point_r4) { 0, 0, 1, i == 2 ? TS_SQRT1_2 : 1 };
		TS_CP(n, i, 2) = (point_r4) { i < 3 ? 1 : 0, i > 1 ? 1 : 0, 0,
			i == 2 ? TS_SQRT1_2 : 1 };
	}
	for (i = 0; i <= 8; i++) {
		double s = i / 8.0;
		Trim_nurbs_normal(n, s, 0.0, &nn);
		CHECK(isfinite(nn.x) && isfinite(nn.y) && isfinite(nn.z));
		CHECK_NEAR(ts_len(&nn), 1.0, 1e-14);
		Trim_nurbs_normal(n, s, 1e-3, &near);
		CHECK_MSG(ts_dist(&nn, &near) < 1e-6, "s = %g: %g", s,
		    ts_dist(&nn, &near));
	}
	ts_free(n);
}

/* A rational quadratic circle as a trimming curve. */
static void
eval_trimming_curve_circle(void)
{
	static const REAL k[]
	    = { 0, 0, 0, 0, .25, .25, .5, .5, .75, .75, 1, 1, 1 };
	static const REAL c[9][3] = { { 1, 0, 1 }, { 1, 1, TS_SQRT1_2 },
		{ 0, 1, 1 }, { -1, 1, TS_SQRT1_2 }, { -1, 0, 1 },
		{ -1, -1, TS_SQRT1_2 }, { 0, -1, 1 }, { 1, -1, TS_SQRT1_2 },
		{ 1, 0, 1 } };
	nurbs_curve cv;
	point_r3 cp[10];
	REAL knot[13];
	int i;
	cv.deg = 2, cv.ncp = 9, cv.nk = 12, cv.cp = cp, cv.knot = knot;
	memcpy(knot, k, sizeof k);
	for (i = 0; i < 9; i++)
		cp[i + 1] = (point_r3) { 0.5 + 0.3 * c[i][0],
			0.5 + 0.3 * c[i][1], c[i][2] };
	CHECK_INT(trim_curve_check(&cv), 0);
	for (i = 0; i <= 100; i++) {
		point_r2 p, dp, a, b;
		double x = i / 100.0, h = 1e-6;
		trim_curve_point(&cv, x, &p, &dp);
		CHECK_NEAR(hypot(p.x - 0.5, p.y - 0.5), 0.3, 1e-14);
		/* a point alone (no derivative sums) is the same point, and
		 * so is one found from any span hint */
		trim_curve_point(&cv, x, &a, NULL);
		CHECK(a.x == p.x && a.y == p.y);
		{
			int hint = (i * 7) % 12 - 1; /* stale, wrong, -1 */
			trim_curve_point_hint(&cv, x, &hint, &b, NULL);
			CHECK(b.x == p.x && b.y == p.y);
		}
		if (i > 0 && i < 100 && i % 25 != 0) {
			trim_curve_point(&cv, x + h, &a, NULL);
			trim_curve_point(&cv, x - h, &b, NULL);
			CHECK_NEAR(dp.x, (a.x - b.x) / (2 * h), 1e-6);
			CHECK_NEAR(dp.y, (a.y - b.y) / (2 * h), 1e-6);
		}
	}
	cp[3].z = -1;
	CHECK_INT(trim_curve_check(&cv), _TRIM_ERR_GENERIC);
}

/* The distance between the prepared curve's point at x and
 * trim_curve_point()'s: 0 when they are the same bits, HUGE_VAL when
 * they differ and one is not finite. */
static double
prepared_curve_gap(struct trim_curve_prepared *pc, const nurbs_curve *cv,
                   double x)
{
	point_r2 a, b;
	double d;
	trim_curve_point(cv, x, &a, NULL);
	trim_curve_prepared_point(pc, x, &b);
	if (memcmp(&a, &b, sizeof a) == 0)
		return 0.0;
	d = hypot(a.x - b.x, a.y - b.y);
	return d < 1.0 ? d : HUGE_VAL; /* NaN too */
}

/* The largest such distance over [0, 1] in steps of 1/200, at each
 * interior knot (mapped as the sampler maps it) and next to it, and at
 * parameters outside [0, 1]. */
static double
prepared_curve_error(struct trim_curve_prepared *pc, const nurbs_curve *cv)
{
	static const double outside[] = { -0.5, 1.5, NAN };
	const REAL *k = cv->knot;
	double worst = 0.0, k0 = k[cv->deg + 1], k1 = k[cv->ncp + 1];
	int i;
	trim_curve_prepare(pc, cv);
	for (i = 0; i <= 200; i++)
		worst = fmax(worst, prepared_curve_gap(pc, cv, i / 200.0));
	for (i = cv->deg + 2; i <= cv->ncp; i++) {
		double x = (k[i] - k0) / (k1 - k0);
		worst = fmax(worst, prepared_curve_gap(pc, cv, x));
		worst = fmax(worst, prepared_curve_gap(pc, cv, nextafter(x, 0)));
		worst = fmax(worst, prepared_curve_gap(pc, cv, nextafter(x, 1)));
	}
	for (i = 0; i < 3; i++)
		worst = fmax(worst, prepared_curve_gap(pc, cv, outside[i]));
	return worst;
}

/* Curves of degree 1 to 3 (rational, uneven and repeated knots, many
 * spans) are prepared as polynomials and give trim_curve_point()'s
 * points to rounding, at their knots too; degree 4 is left to the plain
 * evaluator (the same points exactly), and so are bad knots.  One
 * prepared curve serves curves of any size in turn. */
static void
eval_prepared_curve_matches_plain(void)
{
	struct trim_curve_prepared pc;
	REAL knot[40];
	point_r3 cp[30];
	nurbs_curve cv;
	int deg, i, ncp;
	memset(&pc, 0, sizeof pc);
	cv.cp = cp, cv.knot = knot;
	for (deg = 1; deg <= 4; deg++) {
		for (ncp = deg + 1; ncp <= 20; ncp += 19 - deg) {
			cv.deg = deg, cv.ncp = ncp, cv.nk = ncp + deg + 1;
			for (i = 1; i <= cv.nk; i++) {
				int j = i - deg - 1; /* interior knots 1.. */
				knot[i] = j <= 0 ? 0.0
				        : i > ncp ? 1.0
				                  : (j + (j % 3 == 0 ? 0.0 : 0.3 * (j % 2)))
				                        / (ncp - deg + 1.0);
			}
			if (ncp > 10) /* a repeated interior knot */
				knot[deg + 5] = knot[deg + 4];
			for (i = 1; i <= ncp; i++)
				cp[i] = (point_r3) { 0.5 + 0.4 * cos(i * 1.3),
					0.5 + 0.4 * sin(i * 0.7), 0.5 + 0.25 * (i % 3) };
			CHECK_INT(trim_curve_check(&cv), 0);
			CHECK_MSG(prepared_curve_error(&pc, &cv) <= 1e-14,
			    "degree %d, %d points: %g", deg, ncp,
			    prepared_curve_error(&pc, &cv));
			CHECK_INT(pc.deg, deg <= TRIM_CURVE_PREP_DEGREE ? deg : 0);
			if (deg > TRIM_CURVE_PREP_DEGREE)
				CHECK(prepared_curve_error(&pc, &cv) == 0.0);
		}
	}
	/* decreasing knots: not prepared, left to the plain evaluator
	 * (whose span search then depends on its hint) */
	cv.deg = 2, cv.ncp = 5, cv.nk = 8;
	for (i = 1; i <= 8; i++)
		knot[i] = i <= 3 ? 0.0 : i >= 6 ? 1.0 : (i == 4 ? 0.6 : 0.4);
	trim_curve_prepare(&pc, &cv);
	CHECK_INT(pc.deg, 0);
	trim_curve_prepared_free(&pc);
}

int
main(void)
{
	TL_RUN(eval_bilinear_is_exact);
	TL_RUN(eval_sphere_points_on_radius);
	TL_RUN(eval_derivatives_match_finite_differences);
	TL_RUN(eval_high_degree_and_unclamped_match_reference);
	TL_RUN(eval_degree_limits);
	TL_RUN(eval_check_rejects_bad_surfaces);
	TL_RUN(eval_clamps_parameters);
	TL_RUN(eval_prepared_matches_plain);
	TL_RUN(eval_prepared_caches_exact);
	TL_RUN(eval_paired_basis_exact);
	TL_RUN(eval_normals_at_poles_and_seams);
	TL_RUN(eval_normal_at_collapsed_edge);
	TL_RUN(eval_trimming_curve_circle);
	TL_RUN(eval_prepared_curve_matches_plain);
	return tl_done();
}
