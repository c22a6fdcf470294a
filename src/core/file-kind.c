/* file-kind.c - Trim_file_kind: what a file holds, from its content.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The tools and the editor used to go by the extension: a .tree named
 * .txt (or .db) was read as a plain surface and lost its trims without a
 * word.  Two of the formats name themselves:
 *
 *   .m     the first line that is not a '#' comment starts with a record
 *          keyword (Vertex, Face, Corner, Edge);
 *   .tree  a .db block, then the word TRIMMING_TREE (looked for as a
 *          whole word after the first line, the FILENAME line, which may
 *          name anything).
 *
 * A .db has no word of its own (its first lines are remarks).  So a file
 * that names neither kind is taken for what its extension says, and its
 * reader then reports what is wrong (a .tree whose keyword is misspelt
 * must not open as an untrimmed surface, to be saved so); with another
 * extension it is a .db.  A file that is not a regular one (a pipe,
 * /dev/stdin) is not read here at all, since its reader could not read
 * it again: its extension decides.
 */
#include "config.h"

#include <ctype.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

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

#define TRIM_FILE_NONE ((Trim_file_kind_t)-2) /* no kind named itself */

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
	return TRIM_FILE_NONE;
}

static int
has_ext(const char *path, const char *ext)
{
	size_t n = strlen(path), e = strlen(ext);
	return n > e && strcasecmp(path + n - e, ext) == 0;
}

/* What the name says: .tree, .m, else a .db. */
static Trim_file_kind_t
kind_of_name(const char *path)
{
	if (has_ext(path, ".tree"))
		return TRIM_FILE_TREE;
	return has_ext(path, ".m") ? TRIM_FILE_MESH : TRIM_FILE_DB;
}

static int
is_regular(FILE *f)
{
	struct stat st;
	return fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode);
}

Trim_file_kind_t
Trim_file_kind(const char *path)
{
	FILE *f = trim_open_read(path);
	Trim_file_kind_t k = TRIM_FILE_NONE;
	if (!f)
		return TRIM_FILE_UNREADABLE;
	if (is_regular(f))
		k = kind_of(f);
	fclose(f);
	return k == TRIM_FILE_NONE ? kind_of_name(path) : k;
}
