/* trim-render.h - libtrim extensions beyond the 2.0 guide: headless rendering into a pixel buffer (owner: render).
 *
 * Part of libtrim; see COPYING for the licence.
 * Included by <trim/trim-ext.h>; needs no X11.
 */
#ifndef TRIM_TRIM_RENDER_H
#define TRIM_TRIM_RENDER_H

#include <trim/trim-types.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef __cplusplus
}
#endif

#endif /* TRIM_TRIM_RENDER_H */
