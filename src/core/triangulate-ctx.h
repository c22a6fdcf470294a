/* triangulate-ctx.h - what the two halves of the trim cut share: the
 * context of one triangulation (triangulate.c: the cut, and the entry)
 * and the refinement's state (triangulate-refine.c: the check, the gap
 * cover and the planning).  Internal to those two files.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_TRIANGULATE_CTX_H
#define TRIM_CORE_TRIANGULATE_CTX_H

#include "core/triangulate.h"
#include "core/triangulate-cut.h"

/* Points closer than this to a grid line are moved onto it (trim points
 * and crossings alike), and a segment passing closer than this to a grid
 * vertex passes through it.  Exact predicates alone would keep the
 * topology right, but leave triangles of width 1e-17 where real data
 * puts a trim at 0.3 and a grid line at 0.30000000000000004.  The unit
 * square's grid lines are at least 1/_TRIM_MAXISO apart, so moving by
 * 1e-12 changes no decision that matters and the trims by far less than
 * any tolerance. */
#define SNAP 1e-12

struct tri_ctx {
	const struct trim_loops *loops;
	Grid_par_t *g;
	int maxiso; /* line limit per direction for the refinement */
	const REAL *U, *V; /* 0-based views of g->u, g->v */
	int nu, nv;
	int capu, capv;    /* room of g->u, g->v (entries, with [0]) */
	struct trim_rpt *rp;
	int nrp, caprp;
	int *loop_first, *loop_n; /* refined loops */
	int *rp_edge;             /* edge of each refined point, or -1 */
	int caprp_edge;
	struct trim_axis au, av;       /* lookups on U and V */
	/* For cutting again after a refinement round: where each trim
	 * point's piece starts in rp, a second buffer, and the grid the
	 * pieces were cut against. */
	int *pt_rp;               /* [loops->npts] */
	struct trim_rpt *rp2;
	int caprp2;
	REAL *old;                /* old U (onu values), then old V */
	int onu, onv, capold;
	int *rbuf;                /* recut_loops()'s tables */
	int caprbuf;
};

/* The refinement's state, kept from round to round (its arrays are the
 * refinement's own, freed by trim_tri_check_free()). */
struct check_state {
	int *count;             /* contacts per edge */
	int capcount;           /* room of count */
	struct contact *ct;     /* contacts on bad edges (or planned) */
	int nct, capct;         /* kept from round to round, as are */
	int capbad;             /* bad_seg and ins */
	struct insertion *ins;
	int nins, capins;
	struct gap *gap;
	int ngap, capgap;
	REAL (*box)[4]; /* the loops' extents, for planning */
	int nbad;
	point_r2 (*bad_seg)[2]; /* the bad edges, as domain segments */
};

/* triangulate.c: the grid views and lookups again after lines went in
 * (the arrays may have moved), and one line's insertion (0, or
 * _TRIM_ERR_GRID beyond the line limit or out of memory). */
void trim_tri_ctx_grid(struct tri_ctx *c);
int trim_tri_grid_insert(struct tri_ctx *c, int dir, REAL x);

/* triangulate-refine.c: one round of the check (0 when the grid is
 * valid, 1 when lines went in, or an error code); the planning before
 * the first cut and after a round that inserted lines; the error with
 * the bad edges handed to res; and the state's arrays freed. */
int trim_tri_check_round(struct tri_ctx *c, struct check_state *s,
                         int dense);
void trim_tri_plan_grid(struct tri_ctx *c, struct check_state *s);
void trim_tri_plan_rounds(struct tri_ctx *c, struct check_state *s);
int trim_tri_fail_grid(struct check_state *s, struct trim_tri_result *res,
                       int rounds);
void trim_tri_check_free(struct check_state *s);

#endif /* TRIM_CORE_TRIANGULATE_CTX_H */
