/* read.h - pieces shared by the readers (internal; owner: core io).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_READ_H
#define TRIM_CORE_READ_H

#include <stdio.h>

#include <trim/trim-types.h>

#include "core/lexer.h"

/* Read the .db block at lx into a new surface.  0, or the error code
 * (set, with the position) and *out NULL. */
int trim_read_db_block(struct trim_lexer *lx, nurbs_surface **out);

/* Read a knot vector of nk = ncp + deg + 1 knots into k[1..nk] and check
 * it (validate.h), naming `what` ("knot 3 in u") in messages.  0 or the
 * error code with the offending knot's position. */
int trim_read_knots(struct trim_lexer *lx, const char *dir, int deg, int ncp,
                    REAL *k);

/* fopen() path for reading; NULL with the error (_TRIM_ERR_FREAD) set. */
FILE *trim_open_read(const char *path);

#endif /* TRIM_CORE_READ_H */
