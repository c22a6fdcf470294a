/* tool-input.h - what the command-line tools share about their input:
 * the extension of a name, the note when it disagrees with what the
 * file holds, and the size of a surface for default tolerances.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_TOOLS_TOOL_INPUT_H
#define TRIM_TOOLS_TOOL_INPUT_H

#include <trim/trim-core.h>
#include <trim/trim-ext.h>

/* Whether path ends in ext (".tree"), case-insensitively. */
int tool_has_ext(const char *path, const char *ext);

/* A note on stderr, "PROG: note: ...", when path's extension (.db,
 * .tree) names another kind than k, what its content says it is: the
 * file is read as k, and the user should know. */
void tool_note_kind(const char *prog, const char *path, Trim_file_kind_t k);

/* The diagonal of the control points' bounding box: hypot(), as sides
 * of 1e160 would overflow their squares.  0 for a point, inf only when
 * the box itself is infinite. */
double tool_nurbs_diagonal(nurbs_surface *nurbs);

#endif /* TRIM_TOOLS_TOOL_INPUT_H */
