/* search.h - searches in sorted arrays (internal).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_SEARCH_H
#define TRIM_CORE_SEARCH_H

#include <trim/trim-types.h>

/* Largest k with X[k] <= x (0 when x < X[0]). */
static inline int
trim_index_below(const REAL *X, int n, REAL x)
{
	int lo = 0, hi = n - 1;
	if (x >= X[n - 1])
		return n - 1;
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (X[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	return lo;
}

#endif /* TRIM_CORE_SEARCH_H */
