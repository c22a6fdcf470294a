/* triangulate-mesh.c - the domain mesh from the trims cut at the final
 * grid (stage 3 of the triangulation; stages 1 and 2 are in
 * triangulate.c).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Points on grid edges are shared by the two cells of the edge; cells
 * with chains are clipped (triangulate-cell.c), cells without inherit
 * active/removed from a neighbour, by flood fill; then the points are
 * numbered and the edges listed.  Every step is linear in grid cells
 * plus trim points (sorting is by buckets).
 */
#include "config.h"

#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/triangulate-cut.h"

struct mesh_state {
	struct trim_cut cut;
	int ng, nedges, nvert;
	point_r2 *pos;
	int *edge_vstart;
	int *rp_vid;
	unsigned char *gv_trim; /* grid vertices that are trim points */
	struct trim_chain *chain;
	int nchain;
	int *cell_chain_start, *chain_order;
	/* 0 unknown, 1 active, 2 removed, 3 cut, BORDER; padded */
	unsigned char *pstatus;
	int pw;
	unsigned char *edge_pts; /* cells with points on their sides */
	int *queue;
	/* One block for the cell tables above (edge_vstart .. queue) and
	 * number_vertices()'s buckets (estart, ep): all are sized from
	 * counts known before the mesh is built and go together. */
	void *arena;
	int *estart;
	struct coord_rp *ep;
};

/* Cell of the refined segment A->B (both in one closed cell), or -1 when
 * it runs along the domain border with the active side outside.  A
 * segment along a grid line belongs to the cell on its left, the active
 * side. */
static int
seg_cell(const struct trim_refined *c, const struct trim_rpt *A,
         const struct trim_rpt *B)
{
	int col, row;
	if (A->ku >= 0 && A->ku == B->ku)
		col = B->y > A->y ? A->ku - 1 : A->ku;
	else if (A->ku >= 0 && B->ku >= 0)
		col = A->ku < B->ku ? A->ku : B->ku;
	else if (A->ku >= 0)
		col = B->x > A->x ? A->ku : A->ku - 1;
	else if (B->ku >= 0)
		col = A->x > B->x ? B->ku : B->ku - 1;
	else
		col = trim_line_below(c->au, A->x);
	if (A->kv >= 0 && A->kv == B->kv)
		row = B->x > A->x ? A->kv : A->kv - 1;
	else if (A->kv >= 0 && B->kv >= 0)
		row = A->kv < B->kv ? A->kv : B->kv;
	else if (A->kv >= 0)
		row = B->y > A->y ? A->kv : A->kv - 1;
	else if (B->kv >= 0)
		row = A->y > B->y ? B->kv : B->kv - 1;
	else
		row = trim_line_below(c->av, A->y);
	if (col < 0 || col >= c->nu - 1 || row < 0 || row >= c->nv - 1)
		return -1;
	return row * (c->nu - 1) + col;
}

struct coord_rp {
	REAL coord;
	int rp;
};

static int
coord_cmp(const void *a, const void *b)
{
	const struct coord_rp *p = a, *q = b;
	return p->coord < q->coord ? -1 : (p->coord > q->coord ? 1 : 0);
}

/* Sort the points of one grid edge by coord.  A trim running along the
 * edge puts them there in loop order, already sorted one way or the
 * other, which is checked first.  Points of equal coord on one edge
 * are the same point, so their order does not matter. */
static void
sort_edge(struct coord_rp *e, int n)
{
	int i, up = 1, down = 1;
	for (i = 1; i < n && (up || down); i++) {
		up = up && e[i - 1].coord <= e[i].coord;
		down = down && e[i - 1].coord >= e[i].coord;
	}
	if (up)
		return;
	if (!down) {
		qsort(e, (size_t)n, sizeof *e, coord_cmp);
		return;
	}
	for (i = 0; i < n / 2; i++) {
		struct coord_rp t = e[i];
		e[i] = e[n - 1 - i];
		e[n - 1 - i] = t;
	}
}

/* Mark the cells on both sides of grid edge e (which holds points):
 * whole active cells among them need their sides' points. */
static void
mark_edge_cells(const struct trim_refined *c, struct mesh_state *m, int e)
{
	int nve = c->nu * (c->nv - 1), ncol = c->nu - 1;
	if (e < nve) {
		int ku = e / (c->nv - 1), row = e % (c->nv - 1);
		if (ku > 0)
			m->edge_pts[row * ncol + ku - 1] = 1;
		if (ku < ncol)
			m->edge_pts[row * ncol + ku] = 1;
	} else {
		int kv = (e - nve) / ncol, col = (e - nve) % ncol;
		if (kv > 0)
			m->edge_pts[(kv - 1) * ncol + col] = 1;
		if (kv < c->nv - 1)
			m->edge_pts[kv * ncol + col] = 1;
	}
}

/* The points on grid edges bucketed by edge (m->ep, bounds in
 * m->estart), and room for all vertices (m->pos, with gv_trim after
 * them).  -1 out of memory. */
static int
bucket_edge_points(const struct trim_refined *c, struct mesh_state *m)
{
	int i, e, nep = 0, nin = 0;
	int *estart = m->estart;
	/* rp_edge is the last round's: that round changed no line. */
	for (i = 0; i < c->nrp; i++) {
		if (c->rp_edge[i] >= 0)
			estart[c->rp_edge[i] + 1]++, nep++;
		else if (c->rp[i].ku < 0 && c->rp[i].kv < 0)
			nin++;
	}
	for (e = 0; e < m->nedges; e++)
		estart[e + 1] += estart[e];
	/* gv_trim lives in pos's block, after the points. */
	m->pos = malloc((size_t)(m->ng + nep + nin + 1) * sizeof *m->pos +
	                (size_t)m->ng);
	if (!m->pos)
		return -1;
	m->gv_trim = (unsigned char *)(m->pos + m->ng + nep + nin + 1);
	memset(m->gv_trim, 0, (size_t)m->ng);
	for (i = 0; i < c->nrp; i++) {
		e = c->rp_edge[i];
		if (e >= 0) {
			struct coord_rp *q = &m->ep[estart[e]++];
			q->coord = c->rp[i].ku >= 0 ? c->rp[i].y : c->rp[i].x;
			q->rp = i;
		}
	}
	return 0;
}

/* The edges' points numbered from id along each edge (equal ones once),
 * edge by edge; returns the next id. */
static int
number_edge_points(const struct trim_refined *c, struct mesh_state *m,
                   int id)
{
	struct coord_rp *ep = m->ep;
	int e, a;
	/* estart[e] now ends bucket e; it starts where e - 1's ends.  Most
	 * edges hold no point. */
	for (e = 0, a = 0; e < m->nedges; e++) {
		int b = m->estart[e], k;
		m->edge_vstart[e] = id;
		if (b == a)
			continue;
		if (b - a > 1)
			sort_edge(ep + a, b - a);
		mark_edge_cells(c, m, e);
		for (k = a; k < b; k++) {
			if (k == a || ep[k].coord != ep[k - 1].coord) {
				m->pos[id].x = c->rp[ep[k].rp].x;
				m->pos[id].y = c->rp[ep[k].rp].y;
				id++;
			}
			m->rp_vid[ep[k].rp] = id - 1;
		}
		a = b;
	}
	m->edge_vstart[m->nedges] = id;
	return id;
}

/* The grid vertices (ids 0 .. ng - 1, u-line by u-line), and the trim
 * points on them; then the points inside cells from id. */
static int
number_grid_and_inner(const struct trim_refined *c, struct mesh_state *m,
                      int id)
{
	int i, j;
	for (i = 0; i < c->nu; i++) {
		point_r2 *p = m->pos + i * c->nv;
		for (j = 0; j < c->nv; j++) {
			p[j].x = c->U[i];
			p[j].y = c->V[j];
		}
	}
	for (i = 0; i < c->nrp; i++) {
		const struct trim_rpt *r = &c->rp[i];
		if (r->ku >= 0 && r->kv >= 0) {
			m->rp_vid[i] = r->ku * c->nv + r->kv;
			m->gv_trim[m->rp_vid[i]] = 1;
		} else if (r->ku < 0 && r->kv < 0) {
			m->pos[id].x = r->x;
			m->pos[id].y = r->y;
			m->rp_vid[i] = id++;
		}
	}
	return id;
}

/* Vertex ids: grid vertices, then the points on grid edges (shared by
 * both cells of the edge, deduplicated, in increasing coordinate per
 * edge), then the trim points inside cells. */
static int
number_vertices(const struct trim_refined *c, struct mesh_state *m)
{
	if (bucket_edge_points(c, m))
		return -1;
	m->nvert = number_grid_and_inner(c, m, number_edge_points(c, m, m->ng));
	return 0;
}

/* Split the refined loops at their points on grid lines into chains and
 * bucket the chains by cell. */
static int
build_chains(const struct trim_refined *c, struct mesh_state *m)
{
	int ncells = (c->nu - 1) * (c->nv - 1), k, i, q;
	/* chain, chain_order: room for c->nrp chains (a chain starts at a
	 * point on a grid line); cell_chain_start zeroed, in the arena. */
	m->nchain = 0;
	for (k = 0; k < c->loops->nloops; k++) {
		int f = c->loop_first[k], len = c->loop_n[k], s0 = -1, a;
		for (i = 0; i < len && s0 < 0; i++)
			if (c->rp[f + i].ku >= 0 || c->rp[f + i].kv >= 0)
				s0 = i;
		if (s0 < 0)
			continue; /* cannot happen after stage 2 */
		a = s0;
		do {
			int b = a, cell;
			/* no % in the walk: a division a point showed */
			do
				b = b + 1 < len ? b + 1 : 0;
			while (c->rp[f + b].ku < 0 && c->rp[f + b].kv < 0);
			cell = seg_cell(c, &c->rp[f + a],
			                &c->rp[f + (a + 1 < len ? a + 1 : 0)]);
			if (cell >= 0) {
				struct trim_chain *ch = &m->chain[m->nchain++];
				ch->cell = cell;
				ch->first = f + a;
				ch->nseg = (b - a + len) % len;
				if (ch->nseg == 0)
					ch->nseg = len;
				ch->loop = k;
				ch->next = -1;
				m->cell_chain_start[cell]++;
			}
			a = b;
		} while (a != s0);
	}
	/* Counts to bucket ends, then filled from the back: each bucket
	 * holds its chains in increasing order and its start is left. */
	for (i = 1; i <= ncells; i++)
		m->cell_chain_start[i] += m->cell_chain_start[i - 1];
	for (q = m->nchain - 1; q >= 0; q--)
		m->chain_order[--m->cell_chain_start[m->chain[q].cell]] = q;
	return 0;
}

/* Cell statuses live in a grid with a border of one cell on each side
 * (pstatus, row length pw = ncol + 2), set to BORDER, so a neighbour is
 * an index step with no range test. */
#define BORDER 4

static void
status_init(struct mesh_state *m, int ncol, int nrow)
{
	int pw = ncol + 2, i, j;
	m->pw = pw;
	for (i = 0; i < pw; i++) {
		m->pstatus[i] = BORDER;
		m->pstatus[(nrow + 1) * pw + i] = BORDER;
	}
	for (j = 1; j <= nrow; j++) {
		m->pstatus[j * pw] = BORDER;
		m->pstatus[j * pw + ncol + 1] = BORDER;
	}
}

/* Give status st to padded cell p when it is still unknown, and queue
 * it. */
static inline void
spread(struct mesh_state *m, int p, unsigned char st, int *qtail)
{
	if (m->pstatus[p] == 0) {
		m->pstatus[p] = st;
		m->queue[(*qtail)++] = p;
	}
}

/* Spread statuses from the queued cells to their trim-free neighbours
 * (bottom, right, top, left): no trim lies between two such cells, so
 * they agree. */
static void
flood(struct mesh_state *m, int qhead, int qtail)
{
	int pw = m->pw;
	while (qhead < qtail) {
		int p = m->queue[qhead++];
		unsigned char st = m->pstatus[p];
		spread(m, p - pw, st, &qtail);
		spread(m, p + 1, st, &qtail);
		spread(m, p + pw, st, &qtail);
		spread(m, p - 1, st, &qtail);
	}
}

/* The cells without chains, in cell order: the tree decides those no
 * neighbour did, whole active cells give two triangles (or their
 * polygon when their sides carry points). */
static int
emit_whole_cells(const struct trim_refined *c, struct mesh_state *m,
                 struct trim_tri_out *out, unsigned char *cell_used)
{
	int ncol = c->nu - 1, nrow = c->nv - 1, nv = c->nv, i, j;
	for (j = 0; j < nrow; j++) {
		unsigned char *st = m->pstatus + (j + 1) * m->pw + 1;
		for (i = 0; i < ncol; i++) {
			int cell = j * ncol + i, before = out->ntri, v00, v10;
			if (st[i] == 0) {
				/* No trim anywhere near: ask the tree. */
				point_r2 p;
				p.x = 0.5 * (c->U[i] + c->U[i + 1]);
				p.y = 0.5 * (c->V[j] + c->V[j + 1]);
				st[i] = trim_tree_point_active(c->loops, &p) ==
				                1 ? 1 : 2;
				m->queue[0] = (int)(st + i - m->pstatus);
				flood(m, 0, 1);
			}
			if (st[i] != 1)
				continue;
			if (m->edge_pts[cell]) {
				if (trim_cut_full_cell(&m->cut, cell, out))
					return -1;
				cell_used[cell] = out->ntri > before;
				continue;
			}
			if (out->ntri + 2 >= out->cap && trim_tri_grow(out))
				return -1;
			v00 = i * nv + j;
			v10 = v00 + nv;
			trim_tri_push(out, v00, v10, v10 + 1);
			trim_tri_push(out, v00, v10 + 1, v00 + 1);
			cell_used[cell] = 1;
		}
	}
	return 0;
}

/* Cut cells first (in cell order: chain_order is sorted by cell), their
 * sides seeding the statuses of the cells around them, then the rest. */
static int
emit_cells(const struct trim_refined *c, struct mesh_state *m,
           struct trim_tri_out *out, unsigned char *cell_used)
{
	int ncol = c->nu - 1, pw = m->pw, q, qtail = 0, prev = -1;
	for (q = 0; q < m->nchain; q++) {
		int cell = m->chain[m->chain_order[q]].cell;
		m->pstatus[(cell / ncol + 1) * pw + cell % ncol + 1] = 3;
	}
	for (q = 0; q < m->nchain; q++) {
		int cell = m->chain[m->chain_order[q]].cell, side[4], before, p;
		if (cell == prev)
			continue;
		prev = cell;
		before = out->ntri;
		if (trim_cut_cell(&m->cut, cell, out, side))
			return -1;
		cell_used[cell] = out->ntri > before;
		p = (cell / ncol + 1) * pw + cell % ncol + 1;
		spread(m, p - pw, (unsigned char)side[0], &qtail);
		spread(m, p + 1, (unsigned char)side[1], &qtail);
		spread(m, p + pw, (unsigned char)side[2], &qtail);
		spread(m, p - 1, (unsigned char)side[3], &qtail);
	}
	flood(m, 0, qtail);
	return emit_whole_cells(c, m, out, cell_used);
}

/* The vertices the triangles use, renumbered from 1 in id order
 * (map[old] = new; map zeroed), into res. */
static int
compact_points(struct mesh_state *m, const struct trim_tri_out *out,
               struct trim_tri_result *res, int *map)
{
	const Polvert_t *tri = out->tri;
	int v, t;
	for (t = 1; t <= out->ntri; t++) {
		map[tri[t][0]] = 1;
		map[tri[t][1]] = 1;
		map[tri[t][2]] = 1;
	}
	/* The points in one pass, into room for all vertices that is
	 * given back after (the used ones are most of them). */
	res->pt = malloc((size_t)(m->nvert + 1) * sizeof *res->pt);
	if (!res->pt)
		return -1;
	res->pt[0].x = res->pt[0].y = 0.0;
	res->npt = 0;
	res->ntrim_points = 0;
	for (v = 0; v < m->nvert; v++)
		if (map[v]) {
			map[v] = ++res->npt;
			res->pt[res->npt] = m->pos[v];
			if (v >= m->ng || m->gv_trim[v])
				res->ntrim_points++;
		}
	if (res->npt < m->nvert) {
		point_r2 *p = realloc(res->pt, (size_t)(res->npt + 1) *
		                               sizeof *p);
		if (p)
			res->pt = p;
	}
	return 0;
}

/* The triangles renumbered by map, their sides counted by their smaller
 * end (start[], for trim_tri_unique_edges()), moved into res. */
static int
compact_triangles(struct trim_tri_out *out, struct trim_tri_result *res,
                  const int *map, int *start)
{
	Polvert_t *tri = out->tri;
	int t;
	for (t = 1; t <= out->ntri; t++) {
		int a = map[tri[t][0]], b = map[tri[t][1]], c = map[tri[t][2]];
		tri[t][0] = a;
		tri[t][1] = b;
		tri[t][2] = c;
		start[trim_min_int(a, b)]++;
		start[trim_min_int(b, c)]++;
		start[trim_min_int(c, a)]++;
	}
	if (!out->tri && !(out->tri = calloc(1, sizeof *out->tri)))
		return -1;
	memset(out->tri[0], 0, sizeof out->tri[0]);
	/* The room made for the estimate goes back. */
	if (out->cap > out->ntri + 1) {
		Polvert_t *p = realloc(out->tri, (size_t)(out->ntri + 1) *
		                                 sizeof *p);
		if (p)
			out->tri = p;
	}
	res->tri = out->tri;
	res->ntri = out->ntri;
	out->tri = NULL;
	return 0;
}

/* What the cell clipper sees of the refined trims and the mesh so far. */
static void
cut_view(const struct trim_refined *c, struct mesh_state *m,
         struct trim_cell_scratch *scratch)
{
	m->cut.U = c->U;
	m->cut.V = c->V;
	m->cut.nu = c->nu;
	m->cut.nv = c->nv;
	m->cut.ncol = c->nu - 1;
	m->cut.nrow = c->nv - 1;
	m->cut.pos = m->pos;
	m->cut.edge_vstart = m->edge_vstart;
	m->cut.nve = c->nu * (c->nv - 1);
	m->cut.rp = c->rp;
	m->cut.rp_vid = m->rp_vid;
	m->cut.loop_first = c->loop_first;
	m->cut.loop_n = c->loop_n;
	m->cut.chain = m->chain;
	m->cut.cell_chain_start = m->cell_chain_start;
	m->cut.chain_order = m->chain_order;
	m->cut.scratch = scratch;
}

/* Keep only the vertices the triangles use, renumbered from 1 in id
 * order.  blk: 2 (nvert + 2) zeroed ints, the renumbering map and then
 * start, which gets the side counts for trim_tri_unique_edges(). */
static int
compact(struct mesh_state *m, struct trim_tri_out *out,
        struct trim_tri_result *res, int *blk)
{
	int *map = blk, *start = blk + m->nvert + 2;
	return compact_points(m, out, res, map) ||
	       compact_triangles(out, res, map, start) ? -1 : 0;
}

/* Everything but the vertices (pos, with gv_trim); NULLs left behind. */
static void
mesh_free_cells(struct mesh_state *m)
{
	free(m->arena);
	m->arena = NULL;
	m->estart = NULL;
	m->ep = NULL;
	m->edge_vstart = m->rp_vid = NULL;
	m->chain = NULL;
	m->cell_chain_start = m->chain_order = NULL;
	m->pstatus = m->edge_pts = NULL;
	m->queue = NULL;
}

static void
mesh_free(struct mesh_state *m)
{
	mesh_free_cells(m);
	free(m->pos);
	m->pos = NULL;
	m->gv_trim = NULL;
}

/* Bytes for n items of size sz, rounded up to keep 8-byte alignment. */
static size_t
room(size_t n, size_t sz)
{
	return (n * sz + 7) & ~(size_t)7;
}

/* The cell tables and the vertex buckets in one block (m->arena),
 * the counted and status parts zeroed. */
static int
mesh_arena(const struct trim_refined *c, struct mesh_state *m, int ncells)
{
	size_t nrp = (size_t)c->nrp + 1, ne = (size_t)m->nedges;
	size_t nc = (size_t)ncells, ns = (size_t)(c->nu + 1) *
	                                 (size_t)(c->nv + 1) + nc + 1;
	size_t o_ep = room(nrp, sizeof *m->chain);
	size_t o_ev = o_ep + room(nrp, sizeof *m->ep);
	size_t o_rv = o_ev + room(ne + 1, sizeof(int));
	size_t o_co = o_rv + room(nrp, sizeof(int));
	size_t o_q = o_co + room(nrp, sizeof(int));
	size_t o_es = o_q + room(nc + 1, sizeof(int));
	size_t o_cs = o_es + room(ne + 2, sizeof(int));
	size_t o_ps = o_cs + room(nc + 2, sizeof(int));
	char *b = malloc(o_ps + ns);
	if (!b)
		return -1;
	m->arena = b;
	m->chain = (struct trim_chain *)b;
	m->ep = (struct coord_rp *)(b + o_ep);
	m->edge_vstart = (int *)(b + o_ev);
	m->rp_vid = (int *)(b + o_rv);
	m->chain_order = (int *)(b + o_co);
	m->queue = (int *)(b + o_q);
	m->estart = (int *)(b + o_es);
	m->cell_chain_start = (int *)(b + o_cs);
	m->pstatus = (unsigned char *)(b + o_ps);
	/* estart, cell_chain_start and pstatus are counted into. */
	memset(b + o_es, 0, o_ps + ns - o_es);
	m->edge_pts = m->pstatus + (c->nu + 1) * (c->nv + 1);
	return 0;
}

/* The error of a build that ended with rc: 1 a cell that could not be
 * triangulated, else out of memory. */
static int
mesh_error(int rc)
{
	if (rc == 1)
		return trim_error_set(_TRIM_ERR_GRID,
		                      "no valid grid: a cut grid cell could not "
		                      "be triangulated (self-intersecting or "
		                      "overlapping trims?)");
	if (rc)
		return trim_error_set(_TRIM_ERR_GENERIC,
		                      "out of memory triangulating the domain");
	return 0;
}

int
trim_tri_build_mesh(const struct trim_refined *c, struct trim_tri_result *res)
{
	struct mesh_state m;
	struct trim_tri_out out;
	struct trim_cell_scratch scratch;
	int *blk = NULL;
	int ncells = (c->nu - 1) * (c->nv - 1), rc = -1;
	memset(&m, 0, sizeof m);
	memset(&out, 0, sizeof out);
	memset(&scratch, 0, sizeof scratch);
	m.ng = c->nu * c->nv;
	m.nedges = c->nu * (c->nv - 1) + c->nv * (c->nu - 1);
	if (mesh_arena(c, &m, ncells) == 0)
		status_init(&m, c->nu - 1, c->nv - 1);
	res->cell_used = calloc((size_t)ncells + 1, 1);
	if (!m.arena || !res->cell_used ||
	    number_vertices(c, &m) || build_chains(c, &m))
		goto done;
	cut_view(c, &m, &scratch);
	/* Room for the usual count: two triangles a cell, about one a
	 * trim point (a cut cell's polygon of n points gives n - 2); the
	 * rare excess grows the array, and compact() gives back the
	 * rest. */
	out.cap = 2 * ncells + c->nrp + c->nrp / 8 + 64;
	out.tri = malloc((size_t)out.cap * sizeof *out.tri);
	if (!out.tri)
		goto done;
	rc = emit_cells(c, &m, &out, res->cell_used) || out.failed;
	trim_cell_scratch_free(&scratch);
	if (rc) {
		rc = 1;
		goto done;
	}
	/* Only the vertices are left to number: the cut pieces and the
	 * cell tables go first, so that they never sit beside the edge
	 * lists (the peak of the whole tessellation). */
	mesh_free_cells(&m);
	blk = calloc(2 * ((size_t)m.nvert + 2), sizeof *blk);
	rc = blk && compact(&m, &out, res, blk) == 0 ? 0 : -1;
	/* The map is done with: its room is the edges' stamp. */
	if (rc == 0)
		rc = trim_tri_unique_edges(res, blk + m.nvert + 2, blk);
	free(blk);
done:
	trim_cell_scratch_free(&scratch);
	free(out.tri);
	mesh_free(&m);
	return mesh_error(rc);
}
