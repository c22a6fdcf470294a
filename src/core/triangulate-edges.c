/* triangulate-edges.c - the unique edges of the domain triangulation.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "core/triangulate-cut.h"

/* Unique edges of the triangles: every triangle side a-b goes into the
 * bucket of its smaller end, as the larger one, and each bucket drops
 * its repeats with a stamp (an interior edge comes twice, once from
 * each side).  Edges come out ordered by their smaller end; a vertex of
 * high degree (a fan centre) costs its degree, not its square.  The
 * buckets live in the top of the edge array: edge k is written at most
 * as far as bucket entry k has been read, which lies far above it, so
 * one block serves both (2 ints per triangle side, 2 per vertex). */
int
trim_tri_unique_edges(struct trim_tri_result *res, int *start, int *stamp)
{
	int n = res->npt, t, k, nseg = 0, ntri = res->ntri;
	size_t nsides = 3 * (size_t)ntri;
	const Polvert_t *tri = res->tri;
	Poledge_t *seg = malloc((nsides + 2) * sizeof *seg);
	int *big;
	if (!seg)
		return -1;
	/* Entry e at int nsides + 4 + e; edge k (k <= e + 1) ends at int
	 * 2 k + 1 < nsides + 4 + e. */
	big = &seg[0][0] + nsides + 4;
	for (k = 1; k <= n + 1; k++)
		start[k] += start[k - 1];
	/* start[v] ends v's bucket; filling backwards leaves it at its
	 * start. */
	for (t = 1; t <= ntri; t++) {
		int a = tri[t][0], b = tri[t][1], c = tri[t][2];
		big[--start[trim_min_int(a, b)]] = trim_max_int(a, b);
		big[--start[trim_min_int(b, c)]] = trim_max_int(b, c);
		big[--start[trim_min_int(c, a)]] = trim_max_int(c, a);
	}
	memset(stamp, 0, ((size_t)n + 2) * sizeof *stamp);
	for (k = 1; k <= n; k++) {
		int e, end = start[k + 1];
		for (e = start[k]; e < end; e++) {
			int v = big[e];
			if (stamp[v] == k)
				continue;
			stamp[v] = k;
			nseg++;
			seg[nseg][0] = k;
			seg[nseg][1] = v;
		}
	}
	/* Give back the room of the buckets and of the edges that came
	 * twice. */
	res->seg = realloc(seg, (size_t)(nseg + 1) * sizeof *seg);
	if (!res->seg)
		res->seg = seg;
	res->nseg = nseg;
	return 0;
}
