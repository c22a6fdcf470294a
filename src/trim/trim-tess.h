/* trim-tess.h - libtrim extensions beyond the 2.0 guide: tessellation reports, certified bounds, grid conflicts (owner: tessellation).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 */
#ifndef TRIM_TRIM_TESS_H
#define TRIM_TRIM_TESS_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_TESS_H */
