/* dedit-headless.h - what the editor shows, rendered without a display.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef DEDIT_HEADLESS_H
#define DEDIT_HEADLESS_H

#include "dedit-document.h"

G_BEGIN_DECLS

/* Render the document's domain (left) and shaded surface (right) side by
 * side into a PNG of width x height pixels at out.  Needs no GTK and no X:
 * libtrim's offscreen renderer and cairo. */
gboolean dedit_headless_render(DeditDocument *doc, int mode, int width,
    int height, const char *out, GError **error);

G_END_DECLS

#endif /* DEDIT_HEADLESS_H */
