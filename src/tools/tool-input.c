/* tool-input.c - see tool-input.h.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "tools/tool-input.h"

int
tool_has_ext(const char *path, const char *ext)
{
	size_t n = strlen(path), e = strlen(ext);
	return n > e && strcasecmp(path + n - e, ext) == 0;
}

void
tool_note_kind(const char *prog, const char *path, Trim_file_kind_t k)
{
	if (k == TRIM_FILE_TREE && tool_has_ext(path, ".db"))
		fprintf(stderr, "%s: note: %s holds a trimming tree; read as "
		        "a .tree\n", prog, path);
	else if (k == TRIM_FILE_MESH &&
	         (tool_has_ext(path, ".db") || tool_has_ext(path, ".tree")))
		fprintf(stderr, "%s: note: %s holds a mesh; read as a .m\n",
		        prog, path);
}

double
tool_nurbs_diagonal(nurbs_surface *nurbs)
{
	Bbox_t bb;
	Trim_nurbs_bbox(nurbs, &bb);
	return hypot(hypot(bb.xmax - bb.xmin, bb.ymax - bb.ymin),
	             bb.zmax - bb.zmin);
}
