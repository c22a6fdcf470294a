/* trim-ext.h - libtrim's own extensions to the 2.0 API.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Everything the guide does not name but a real application needs: path
 * based readers with precise errors, writers, evaluation, tessellation
 * reports and headless rendering.  None of it needs X11.  Names keep the
 * Trim_ prefix so they read like the rest of the API.
 */
#ifndef TRIM_TRIM_EXT_H
#define TRIM_TRIM_EXT_H

#include <trim/trim-core.h>
#include <trim/trim-version.h>
#include <trim/trim-io.h>
#include <trim/trim-eval.h>
#include <trim/trim-tess.h>
#include <trim/trim-render.h>

#endif /* TRIM_TRIM_EXT_H */
