/* triangulate-edges.c - the unique edges of the domain triangulation.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <stdlib.h>

#include "core/triangulate-cut.h"

/* Unique edges of the triangles: every triangle side a-b goes into the
 * bucket of its smaller end, as the larger one, and each bucket drops
 * its repeats with a stamp (an interior edge comes twice, once from
 * each side).  Edges come out ordered by their smaller end; a vertex of
 * high degree (a fan centre) costs its degree, not its square.  Memory:
 * one int per triangle side and two per vertex. */
int
trim_tri_unique_edges(struct trim_tri_result *res, int *start)
{
	int n = res->npt, t, k, nseg = 0, ntri = res->ntri;
	int *stamp = calloc((size_t)n + 2, sizeof *stamp);
	int *big = malloc((size_t)(3 * ntri + 1) * sizeof *big);
	const Polvert_t *tri = res->tri;
	Poledge_t *seg;
	if (!stamp || !big)
		goto fail;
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
	seg = malloc((size_t)(3 * ntri + 2) * sizeof *seg);
	if (!seg)
		goto fail;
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
	free(start);
	free(stamp);
	free(big);
	/* Give back the room of the edges that came twice. */
	res->seg = realloc(seg, (size_t)(nseg + 1) * sizeof *seg);
	if (!res->seg)
		res->seg = seg;
	res->nseg = nseg;
	return 0;
fail:
	free(start);
	free(stamp);
	free(big);
	return -1;
}
