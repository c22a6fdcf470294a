/* file-kind.c - Trim_file_kind: what a file holds, from its content.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The tools and the editor used to go by the extension: a .tree named
 * .txt (or .db) was read as a plain surface and lost its trims without a
 * word.  The three formats tell themselves apart by their words:
 *
 *   .m     the first line that is not a '#' comment starts with a record
 *          keyword (Vertex, Face, Corner, Edge);
 *   .tree  a .db block, then the word TRIMMING_TREE;
 *   .db    anything else (its first line is the FILENAME line, or a
 *          remark, which may start with '#' too).
 *
 * TRIMMING_TREE is looked for as a whole word after the first line (the
 * FILENAME line may name anything).  Reading stops at the first mesh
 * keyword or at TRIMMING_TREE; a .db is read to its end, which is what
 * its reader does anyway.
 */
#include "config.h"

#include <ctype.h>
#include <stdio.h>
#include <strings.h>

#include <trim/trim-io.h>

#include "core/read.h"

#define WORD_MAX 16 /* longer words are no keyword: kept cut short */

/* The next word of f into w (cut to WORD_MAX - 1 characters), and in
 * *line_start whether it was the first of its line; 0 at the end. */
static int
next_word(FILE *f, char w[WORD_MAX], int *line_start, int *newline)
{
	int c, n = 0;
	while ((c = getc(f)) != EOF && isspace(c))
		*newline |= c == '\n';
	if (c == EOF)
		return 0;
	*line_start = *newline;
	*newline = 0;
	for (; c != EOF && !isspace(c); c = getc(f))
		if (n < WORD_MAX - 1)
			w[n++] = (char)c;
	if (c == '\n')
		*newline = 1;
	w[n] = '\0';
	return 1;
}

static int
is_mesh_keyword(const char *w)
{
	return strcasecmp(w, "Vertex") == 0 || strcasecmp(w, "Face") == 0 ||
	       strcasecmp(w, "Corner") == 0 || strcasecmp(w, "Edge") == 0;
}

/* Skip to the end of the line (after a '#' word at a line start). */
static void
skip_line(FILE *f, int *newline)
{
	int c;
	while ((c = getc(f)) != EOF && c != '\n')
		;
	*newline = 1;
}

static Trim_file_kind_t
kind_of(FILE *f)
{
	char w[WORD_MAX];
	int first = 1, line_start = 1, newline = 1, line = 0;
	while (next_word(f, w, &line_start, &newline)) {
		if (line_start)
			line++;
		if (first && line_start && w[0] == '#') {
			skip_line(f, &newline); /* a mesh comment, or a remark */
			continue;
		}
		if (first) {
			if (is_mesh_keyword(w))
				return TRIM_FILE_MESH;
			first = 0;
		}
		if (line > 1 && strcasecmp(w, "TRIMMING_TREE") == 0)
			return TRIM_FILE_TREE;
	}
	return TRIM_FILE_DB;
}

Trim_file_kind_t
Trim_file_kind(const char *path)
{
	FILE *f = trim_open_read(path);
	Trim_file_kind_t k;
	if (!f)
		return TRIM_FILE_UNREADABLE;
	k = kind_of(f);
	fclose(f);
	return k;
}
