/* grid-stub.c - TEMPORARY stand-in for eval's grid.c (removed on merge). */
#include "config.h"
#include <stdlib.h>
#include <math.h>
#include "core/grid.h"
#include "core/error.h"

int trim_grid_alloc(Grid_par_t *g, int nu, int nv)
{
	g->u = calloc((size_t)nu + 1, sizeof(REAL));
	g->v = calloc((size_t)nv + 1, sizeof(REAL));
	g->nu = nu; g->nv = nv;
	return 0;
}
void trim_grid_clear(Grid_par_t *g) { free(g->u); free(g->v); g->u = g->v = NULL; g->nu = g->nv = 0; }
int trim_grid_uniform(const nurbs_surface *n, int nu, int nv, Grid_par_t *g)
{
	int i;
	(void)n;
	if (nu < 2) nu = 2;
	if (nv < 2) nv = 2;
	trim_grid_alloc(g, nu, nv);
	for (i = 1; i <= nu; i++) g->u[i] = (REAL)(i - 1) / (nu - 1);
	for (i = 1; i <= nv; i++) g->v[i] = (REAL)(i - 1) / (nv - 1);
	return 0;
}
int trim_grid_adaptive(const nurbs_surface *n, REAL srt, Grid_par_t *g)
{
	int k = (int)(1.0 / sqrt(srt)) + 2;
	if (k > _TRIM_MAXISO) return trim_error_set(_TRIM_ERR_SRT, "stub");
	return trim_grid_uniform(n, k, k, g);
}
REAL trim_grid_cell_bound(const nurbs_surface *n, REAL s0, REAL s1, REAL t0, REAL t1)
{
	(void)n;
	return ((s1 - s0) * (s1 - s0) + (t1 - t0) * (t1 - t0)) * 10;
}
int trim_grid_insert(Grid_par_t *g, int dir, REAL x)
{
	REAL **a = dir ? &g->v : &g->u;
	int *n = dir ? &g->nv : &g->nu, i, j;
	for (i = 1; i <= *n; i++) if ((*a)[i] == x) return 0;
	if (*n >= _TRIM_MAXISO) return _TRIM_ERR_GRID;
	*a = realloc(*a, (size_t)(*n + 2) * sizeof(REAL));
	for (i = 1; i <= *n && (*a)[i] < x; i++) ;
	for (j = *n; j >= i; j--) (*a)[j + 1] = (*a)[j];
	(*a)[i] = x;
	(*n)++;
	return 0;
}
