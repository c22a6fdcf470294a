/* grey.c - the grey ramp the guide's programs read (_trim_grey).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Filled by Trim_init() with pixel values of the colormap it was given.
 */
#include "config.h"

#include <trim/trim.h>

unsigned long _trim_grey[_TRIM_NGREY];
