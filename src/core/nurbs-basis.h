/* nurbs-basis.h - the B-spline basis functions and their first
 * derivatives, inlined into each evaluator that needs them (the general
 * one of nurbs-eval.c and the mapping's direct path), so that constant
 * degrees unroll.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_NURBS_BASIS_H
#define TRIM_CORE_NURBS_BASIS_H

#include <stddef.h>

#include <trim/trim-types.h>

#include "core/nurbs-eval.h"

/* The p + 1 basis functions N[0..p] non-zero on span k at u (function
 * k - p + r is N[r]), and their first derivatives dN when dN != NULL.
 * The derivatives come from the degree p - 1 values of the last step:
 * N'_{i,p} = p (N_{i,p-1} / (U[i+p] - U[i]) - N_{i+1,p-1} / (U[i+p+1] -
 * U[i+1])), and the quotients are the ones the last step divides by. */
static inline __attribute__((always_inline)) void
trim_nurbs_basis(const REAL *U, int p, int k, REAL u, REAL *N, REAL *dN)
{
	REAL left[TRIM_NURBS_MAX_DEGREE + 1], right[TRIM_NURBS_MAX_DEGREE + 1], saved, prev;
	int j, r, last = dN ? p - 1 : p;
	N[0] = 1.0;
#pragma GCC unroll 8
	for (j = 1; j <= last; j++) {
		saved = 0.0;
		left[j] = u - U[k + 1 - j];
		right[j] = U[k + j] - u;
#pragma GCC unroll 8
		for (r = 0; r < j; r++) {
			REAL temp = N[r] / (right[r + 1] + left[j - r]);
			N[r] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		N[j] = saved;
	}
	if (!dN)
		return;
	saved = prev = 0.0;
	left[p] = u - U[k + 1 - p];
	right[p] = U[k + p] - u;
#pragma GCC unroll 8
	for (r = 0; r < p; r++) {
		REAL temp = N[r] / (right[r + 1] + left[p - r]);
		dN[r] = p * (prev - temp);
		prev = temp;
		N[r] = saved + right[r + 1] * temp;
		saved = left[p - r] * temp;
	}
	N[p] = saved;
	dN[p] = p * prev;
}

/* trim_nurbs_basis for two directions of the same degree p at once:
 * lane 0 the basis of u in span ku of knots U, lane 1 that of v in span
 * kv of V, each lane with the scalar function's operations (so the same
 * values) and half its instructions.  N[r][0], N[r][1] (and dN).  Its
 * own type, not vec3.h's trim_pair: these live in registers and local
 * arrays, which keep their natural alignment of 16. */
typedef double trim_basis_pair __attribute__((vector_size(16)));

/* right[1..p] and left[1..p] are all set before they are read (steps
 * 1..p-1 set entries 1..p-1, the last step entry p), which GCC cannot
 * always see for a variable degree. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
static inline __attribute__((always_inline)) void
trim_nurbs_basis2(const REAL *U, int ku, REAL u, const REAL *V, int kv,
                  REAL v, int p, trim_basis_pair *N, trim_basis_pair *dN)
{
	trim_basis_pair left[TRIM_NURBS_MAX_DEGREE + 1];
	trim_basis_pair right[TRIM_NURBS_MAX_DEGREE + 1], saved, prev;
	const trim_basis_pair zero = { 0.0, 0.0 }, x = { u, v };
	const trim_basis_pair pp = { (REAL)p, (REAL)p };
	int j, r, last = dN ? p - 1 : p;
	N[0] = (trim_basis_pair){ 1.0, 1.0 };
#pragma GCC unroll 8
	for (j = 1; j <= last; j++) {
		saved = zero;
		left[j] = x - (trim_basis_pair){ U[ku + 1 - j], V[kv + 1 - j] };
		right[j] = (trim_basis_pair){ U[ku + j], V[kv + j] } - x;
#pragma GCC unroll 8
		for (r = 0; r < j; r++) {
			trim_basis_pair temp =
			    N[r] / (right[r + 1] + left[j - r]);
			N[r] = saved + right[r + 1] * temp;
			saved = left[j - r] * temp;
		}
		N[j] = saved;
	}
	if (!dN)
		return;
	saved = prev = zero;
	left[p] = x - (trim_basis_pair){ U[ku + 1 - p], V[kv + 1 - p] };
	right[p] = (trim_basis_pair){ U[ku + p], V[kv + p] } - x;
#pragma GCC unroll 8
	for (r = 0; r < p; r++) {
		trim_basis_pair temp = N[r] / (right[r + 1] + left[p - r]);
		dN[r] = pp * (prev - temp);
		prev = temp;
		N[r] = saved + right[r + 1] * temp;
		saved = left[p - r] * temp;
	}
	N[p] = saved;
	dN[p] = pp * prev;
}
#pragma GCC diagnostic pop

#endif /* TRIM_CORE_NURBS_BASIS_H */
