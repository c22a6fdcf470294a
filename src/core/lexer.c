/* lexer.c - tokenizer with positions for the text formats.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Reading is one getc() at a time with one character of look-ahead kept
 * in the stream itself (ungetc), so a reader leaves the stream positioned
 * just after what it consumed, as the guide's readers did.
 */
#include "config.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/c-locale.h"
#include "core/error.h"
#include "core/lexer.h"

void
trim_stream_name(FILE *f, char *buf, size_t n)
{
	char link[64];
	ssize_t len;
	int fd = f ? fileno(f) : -1;

	snprintf(buf, n, "<stream>");
	if (fd < 0 || n < 2)
		return;
	snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
	len = readlink(link, buf, n - 1);
	/* Pipes and sockets read as "pipe:[123]": not a name to show. */
	if (len <= 0 || buf[0] != '/') {
		snprintf(buf, n, "<stream>");
		return;
	}
	buf[len] = '\0';
}

void
trim_lex_init(struct trim_lexer *lx, FILE *f, const char *name)
{
	struct stat st;
	long pos;

	memset(lx, 0, sizeof *lx);
	lx->f = f;
	lx->line = 1;
	lx->column = 1;
	lx->remaining = -1;
	if (name)
		snprintf(lx->file, sizeof lx->file, "%s", name);
	else
		trim_stream_name(f, lx->file, sizeof lx->file);
	if (f && fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) {
		pos = ftell(f);
		if (pos >= 0 && (long long)st.st_size >= pos)
			lx->remaining = (long long)st.st_size - pos;
	}
}

int
trim_lex_peek(struct trim_lexer *lx)
{
	int c = getc(lx->f);
	if (c != EOF)
		ungetc(c, lx->f);
	return c;
}

int
trim_lex_getc(struct trim_lexer *lx)
{
	int c = getc(lx->f);
	if (c == EOF)
		return EOF;
	if (lx->remaining > 0)
		lx->remaining--;
	if (c == '\n') {
		lx->line++;
		lx->column = 1;
	} else
		lx->column++;
	return c;
}

static int
lex_verror(const struct trim_lexer *lx, int line, int col, const char *fmt,
           va_list ap)
{
	char msg[TRIM_ERROR_MSG_MAX];
	vsnprintf(msg, sizeof msg, fmt, ap);
	return trim_error_set_file(_TRIM_ERR_FREAD, lx->file, line, col, "%s",
	                           msg);
}

int
trim_lex_error(const struct trim_lexer *lx, const char *fmt, ...)
{
	va_list ap;
	int r;
	va_start(ap, fmt);
	r = lex_verror(lx, lx->tok_line, lx->tok_col, fmt, ap);
	va_end(ap);
	return r;
}

int
trim_lex_error_here(const struct trim_lexer *lx, const char *fmt, ...)
{
	va_list ap;
	int r;
	va_start(ap, fmt);
	r = lex_verror(lx, lx->line, lx->column, fmt, ap);
	va_end(ap);
	return r;
}

/* Bytes that no text file of ours holds: NUL, the C0 controls other than
 * white space, and DEL.  Bytes >= 0x80 are allowed (a FILENAME line may
 * be UTF-8); in a number or keyword they fail the token's own check. */
static int
is_binary(int c)
{
	return (c < 0x20 && !isspace(c)) || c == 0x7f;
}

static int
binary_error(struct trim_lexer *lx, int c)
{
	return trim_lex_error_here(lx, "binary data (byte 0x%02x): not a "
	                           "text file", (unsigned)c);
}

/* Skip white space (and comments).  Returns the next character (not
 * consumed), EOF, '\n' when same_line stops at a line end, or -2 after an
 * error. */
static int
skip_space(struct trim_lexer *lx, int same_line)
{
	for (;;) {
		int c = trim_lex_peek(lx);
		if (c == EOF)
			return EOF;
		if (is_binary(c))
			return binary_error(lx, c), -2;
		if (same_line && c == '\n')
			return '\n';
		if (lx->comments && c == '#') {
			while (c != EOF && c != '\n') {
				if (is_binary(c))
					return binary_error(lx, c), -2;
				trim_lex_getc(lx);
				c = trim_lex_peek(lx);
			}
			continue;
		}
		if (!isspace(c))
			return c;
		trim_lex_getc(lx);
	}
}

int
trim_lex_next(struct trim_lexer *lx, int same_line)
{
	size_t n = 0;
	int c = skip_space(lx, same_line);

	lx->tok[0] = '\0';
	lx->tok_line = lx->line;
	lx->tok_col = lx->column;
	if (c == -2)
		return -1;
	if (c == EOF || c == '\n')
		return 0;
	for (;;) {
		c = trim_lex_peek(lx);
		if (c == EOF || isspace(c) || (lx->comments && c == '#'))
			break;
		if (is_binary(c))
			return binary_error(lx, c), -1;
		if (n == TRIM_LEX_TOKEN_MAX)
			return trim_lex_error(lx, "a token longer than %d "
			                      "characters", TRIM_LEX_TOKEN_MAX),
			       -1;
		lx->tok[n++] = (char)trim_lex_getc(lx);
		/* A line-mode record that starts with '#' is a comment line
		 * (.m): a token of its own, the rest left for skipping,
		 * however long its first word. */
		if (n == 1 && lx->line_mode && lx->tok[0] == '#')
			break;
	}
	lx->tok[n] = '\0';
	return 1;
}

int
trim_lex_skip_line(struct trim_lexer *lx)
{
	int c;
	while ((c = trim_lex_peek(lx)) != EOF) {
		if (is_binary(c))
			return binary_error(lx, c), -1;
		trim_lex_getc(lx);
		if (c == '\n')
			break;
	}
	return 0;
}

int
trim_lex_line(struct trim_lexer *lx, char *buf, size_t n)
{
	size_t len = 0;
	int c = skip_space(lx, 0);

	lx->tok_line = lx->line;
	lx->tok_col = lx->column;
	buf[0] = '\0';
	if (c == -2)
		return -1;
	if (c == EOF)
		return 0;
	while ((c = trim_lex_peek(lx)) != EOF && c != '\n') {
		if (is_binary(c))
			return binary_error(lx, c), -1;
		if (len + 1 >= n || len >= TRIM_LEX_LINE_MAX)
			return trim_lex_error(lx, "a line longer than %zu "
			                      "characters", len), -1;
		buf[len++] = (char)trim_lex_getc(lx);
	}
	while (len > 0 && isspace((unsigned char)buf[len - 1]))
		len--;
	buf[len] = '\0';
	return 1;
}

/* Describe the token just read, or its absence, for "found ..." */
static const char *
found_text(struct trim_lexer *lx, int r, char *buf, size_t n)
{
	if (r == 0)
		return lx->line_mode && trim_lex_peek(lx)
		                        != EOF ? "the end of the line"
		                               : "the end of the file";
	snprintf(buf, n, "'%s'", lx->tok);
	return buf;
}

int
trim_lex_int(struct trim_lexer *lx, long min, long max, const char *what,
             int *out)
{
	char buf[TRIM_LEX_TOKEN_MAX + 3], *end;
	long v;
	int r = trim_lex_next(lx, lx->line_mode);

	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r == 0)
		return trim_lex_error(lx, "expected %s (an integer), found %s",
		                      what, found_text(lx, r, buf, sizeof buf));
	errno = 0;
	v = strtol(lx->tok, &end, 10);
	if (end == lx->tok || *end != '\0')
		return trim_lex_error(lx, "expected %s (an integer), found %s",
		                      what, found_text(lx, r, buf, sizeof buf));
	if (errno == ERANGE || v < min || v > max)
		return trim_lex_error(lx, "%s is %s, outside [%ld, %ld]", what,
		                      lx->tok, min, max);
	*out = (int)v;
	return 0;
}

int
trim_lex_real(struct trim_lexer *lx, const char *what, REAL *out)
{
	char buf[TRIM_LEX_TOKEN_MAX + 3], *end;
	double v;
	int r = trim_lex_next(lx, lx->line_mode);

	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r == 0)
		return trim_lex_error(lx, "expected %s (a number), found %s",
		                      what, found_text(lx, r, buf, sizeof buf));
	errno = 0;
	v = trim_c_strtod(lx->tok, &end);
	if (end == lx->tok || *end != '\0')
		return trim_lex_error(lx, "expected %s (a number), found %s",
		                      what, found_text(lx, r, buf, sizeof buf));
	if (!isfinite(v) || (errno == ERANGE && fabs(v) > 1.0))
		return trim_lex_error(lx, "%s is '%s': numbers must be finite",
		                      what, lx->tok);
	*out = v;
	return 0;
}

int
trim_lex_keyword(struct trim_lexer *lx, const char *kw)
{
	char buf[TRIM_LEX_TOKEN_MAX + 3];
	int r = trim_lex_next(lx, 0);
	if (r < 0)
		return _TRIM_ERR_FREAD;
	if (r == 0 || strcasecmp(lx->tok, kw) != 0)
		return trim_lex_error(lx, "expected %s, found %s", kw,
		                      found_text(lx, r, buf, sizeof buf));
	return 0;
}

int
trim_lex_room_for(const struct trim_lexer *lx, long long count,
                  long long min_bytes)
{
	if (lx->remaining < 0 || count <= 0)
		return 1;
	/* +1: the last item needs no separator after it. */
	return count <= (lx->remaining + 1) / min_bytes;
}
