/* trim-eval.h - libtrim extensions beyond the 2.0 guide: surface and curve evaluation (owner: core eval).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 */
#ifndef TRIM_TRIM_EVAL_H
#define TRIM_TRIM_EVAL_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_EVAL_H */
