/* error.h - setting the library's error state (internal).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * Every failing function sets the calling thread's error with one of these
 * before it returns, so Trim_error_msg() always explains the failure.
 */
#ifndef TRIM_CORE_ERROR_H
#define TRIM_CORE_ERROR_H

#include <trim/trim-types.h>

/* Set the error `number` with a printf-style message.  Returns number so
 * that a caller can write `return trim_error_set(...)`. */
#define trim_error_set(number, ...) \
	trim_error_set_at(__LINE__, (number), NULL, 0, 0, __VA_ARGS__)

/* The same, for a problem at line:column of the named file; the message
 * is prefixed with "file:line:column: ". */
#define trim_error_set_file(number, file, line, column, ...) \
	trim_error_set_at(__LINE__, (number), (file), (line), (column), \
	                  __VA_ARGS__)

int trim_error_set_at(int code_line, int number, const char *file, int line,
                      int column, const char *fmt, ...)
	__attribute__((format(printf, 6, 7)));

/* Short, fixed description of an error number (table 2.5). */
const char *trim_error_describe(int number);

#endif /* TRIM_CORE_ERROR_H */
