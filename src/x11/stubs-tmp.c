/* stubs-tmp.c - TEMPORARY weak stand-ins for the public function of
 * the tess branch that the guide's xtreeview calls (Trim_triangulation),
 * until that branch is merged.  Delete this file at that merge (a weak
 * stub in a static archive could otherwise shadow the real code).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <string.h>

#include <trim/trim-core.h>
#include "core/error.h"

#define WEAK __attribute__((weak))

WEAK int
Trim_triangulation(Trimmed_nurbs_t *tnurbs, Trim_par_t *par,
                   Trimmed_surface_t **tsurf)
{
	return trim_error_set(_TRIM_ERR_GENERIC, "tess not merged yet");
}
