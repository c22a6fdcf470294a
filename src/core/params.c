/* params.c - the tessellation parameters of table 2.1.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Trim_set_params() always fills par, so a program that passes a value
 * it does not use (an SRT for a uniform grid, a CRT for an untrimmed
 * surface) still gets a usable par.  A value outside table 2.1 that
 * matters is reported through the error state (_TRIM_ERR_SRT for an
 * adaptive SRT that is not > 0, _TRIM_ERR_CRT for a CRT that is not > 0,
 * _TRIM_ERR_GENERIC for an unknown grid type or a NULL par), and the
 * tessellation functions check again before they use it (an unknown
 * type is kept in par for that).  nu and nv are
 * clamped to [_TRIM_MINISO, _TRIM_MAXISO] without an error, as the guide
 * describes them as adjusted.
 */
#include "config.h"

#include <math.h>

#include <trim/trim-core.h>

#include "core/error.h"

static int
clamp_iso(int n)
{
	if (n < _TRIM_MINISO)
		return _TRIM_MINISO;
	return n > _TRIM_MAXISO ? _TRIM_MAXISO : n;
}

void
Trim_set_params(
    Sub_type_t sub, int nu, int nv, REAL srt, REAL crt, Trim_par_t *par)
{
	if (!par) {
		trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_set_params: par is NULL");
		return;
	}
	if (sub != _TRIM_UNIFORM && sub != _TRIM_ADAPTIVE)
		trim_error_set(_TRIM_ERR_GENERIC,
		    "Trim_set_params: unknown grid type %d", (int)sub);
	/* An unknown type stays in par, so that a tessellation with it
	 * fails too (a program that checks return codes only would
	 * otherwise get a grid it never asked for). */
	par->sub_type = sub;
	if (sub != _TRIM_ADAPTIVE) {
		par->sub_par.niso.nu = clamp_iso(nu);
		par->sub_par.niso.nv = clamp_iso(nv);
	} else {
		par->sub_par.srt = srt;
		if (!(srt > 0.0) || !isfinite(srt))
			trim_error_set(_TRIM_ERR_SRT,
			    "SRT %g is not a positive number", srt);
	}
	par->crt = crt;
	if (!(crt > 0.0) || !isfinite(crt))
		trim_error_set(
		    _TRIM_ERR_CRT, "CRT %g is not a positive number", crt);
}

/* The union of Trim_par_t holds either the iso-line counts or the SRT:
 * the other is returned as 0. */
void
Trim_get_params(
    Trim_par_t *par, Sub_type_t *sub, int *nu, int *nv, REAL *srt, REAL *crt)
{
	int uniform;
	if (!par) {
		trim_error_set(
		    _TRIM_ERR_GENERIC, "Trim_get_params: par is NULL");
		return;
	}
	uniform = par->sub_type != _TRIM_ADAPTIVE;
	if (sub)
		*sub = par->sub_type;
	if (nu)
		*nu = uniform ? par->sub_par.niso.nu : 0;
	if (nv)
		*nv = uniform ? par->sub_par.niso.nv : 0;
	if (srt)
		*srt = uniform ? 0.0 : par->sub_par.srt;
	if (crt)
		*crt = par->crt;
}
