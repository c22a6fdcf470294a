/* lexer.h - a small tokenizer for the text formats, tracking the file
 * name, line and column of every token (internal; owner: core io).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The readers of .db, .tree and .m files pull white-space separated
 * tokens from a stdio stream.  Each token remembers where it started, so
 * every error names "file:line:column".  The lexer also refuses input that
 * cannot be text (NUL and other control bytes) at the first such byte, and
 * tokens longer than TRIM_LEX_TOKEN_MAX, so binary garbage fails at once.
 */
#ifndef TRIM_CORE_LEXER_H
#define TRIM_CORE_LEXER_H

#include <stdio.h>

#include <trim/trim-types.h>

/* Longest token (a number, a keyword) the formats need, and longest
 * remark line kept for a .db FILENAME line. */
#define TRIM_LEX_TOKEN_MAX 128
#define TRIM_LEX_LINE_MAX 4096

struct trim_lexer {
	FILE *f;
	char file[TRIM_ERROR_FILE_MAX]; /* name used in messages */
	int line, column;      /* position of the next character */
	int tok_line, tok_col; /* start of the last token read */
	int comments;          /* '#' starts a comment to end of line */
	int line_mode;         /* trim_lex_int/real stay on the line */
	long long remaining;   /* bytes left in the file, -1 if unknown */
	char tok[TRIM_LEX_TOKEN_MAX + 1]; /* the last token */
};

/* Start reading f.  name is the file name for messages; when NULL it is
 * found from /proc/self/fd (or "<stream>").  remaining is taken from the
 * file size when f is a regular file. */
void trim_lex_init(struct trim_lexer *lx, FILE *f, const char *name);

/* Read the next token into lx->tok, skipping white space (and comments
 * when lx->comments).  Returns 1 for a token, 0 at end of file, -1 on an
 * error (set, _TRIM_ERR_FREAD).  With same_line, the token must be on the
 * current line: 0 is returned at the end of the line too. */
int trim_lex_next(struct trim_lexer *lx, int same_line);

/* Skip white space; then read the rest of that line (without the end of
 * line and trailing white space) into buf of size n.  Returns 1, 0 at end
 * of file, -1 on error.  The line starts at lx->tok_line:tok_col. */
int trim_lex_line(struct trim_lexer *lx, char *buf, size_t n);

/* Skip the rest of the current line.  Returns 0 or -1 on error. */
int trim_lex_skip_line(struct trim_lexer *lx);

/* Peek at the next character without consuming it (EOF at the end). */
int trim_lex_peek(struct trim_lexer *lx);
/* Consume one character (EOF at the end); tracks line and column. */
int trim_lex_getc(struct trim_lexer *lx);

/* The next token, which must be an integer in [min, max] / a finite
 * real.  what names the value in the message ("the degree in u").
 * Return 0, or the error code (set) with the token's position. */
int trim_lex_int(struct trim_lexer *lx, long min, long max, const char *what,
                 int *out);
int trim_lex_real(struct trim_lexer *lx, const char *what, REAL *out);

/* The next token, which must be the keyword kw (case-insensitive). */
int trim_lex_keyword(struct trim_lexer *lx, const char *kw);

/* Set a read error at the last token / at the current position. */
int trim_lex_error(const struct trim_lexer *lx, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
int trim_lex_error_here(const struct trim_lexer *lx, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));

/* Whether `count` items of at least `min_bytes` characters each can
 * still be in the file (always true when the size is unknown). */
int trim_lex_room_for(const struct trim_lexer *lx, long long count,
                      long long min_bytes);

/* The name of the file behind f, for messages: from /proc/self/fd/N
 * when possible, else "<stream>". */
void trim_stream_name(FILE *f, char *buf, size_t n);

#endif /* TRIM_CORE_LEXER_H */
