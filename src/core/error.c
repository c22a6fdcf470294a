/* error.c - the per-thread error state of section 2.5.
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * The guide keeps the last error in a global structure.  The editor
 * tessellates on a worker thread while the main thread reads files, so
 * each thread has its own copy; _trim_error (trim-types.h) names it.
 */
#include "config.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <trim/trim-core.h>

#include "core/error.h"

static _Thread_local Trim_error_t thread_error;

Trim_error_t *
Trim_error_state(void)
{
	return &thread_error;
}

const char *
trim_error_describe(int number)
{
	static const char *const text[] = {
		[_TRIM_ERR_NONE] = "no error",
		[_TRIM_ERR_FREAD] = "reading error",
		[_TRIM_ERR_FWRITE] = "writing error",
		[_TRIM_ERR_GENERIC] = "generic error",
		[_TRIM_ERR_SRT] = "SRT value too small",
		[_TRIM_ERR_CRT] = "CRT value too small",
		[_TRIM_ERR_GRID] = "grid not valid",
		[_TRIM_ERR_VIS] = "visualization parameters not valid",
		[_TRIM_ERR_ATTR] = "object attributes not valid",
		[_TRIM_ERR_VIEW] = "view parameters not valid",
		[_TRIM_ERR_INIT] = "visual not initialized",
		[_TRIM_ERR_DISP] = "display depth not supported",
	};
	if (number < 0 || (size_t)number >= sizeof text / sizeof text[0])
		return "unknown error";
	return text[number];
}

int
trim_error_set_at(int code_line, int number, const char *file, int line,
                  int column, const char *fmt, ...)
{
	Trim_error_t *e = &thread_error;
	size_t used = 0;
	va_list ap;

	e->number = number;
	e->code_line = code_line;
	e->line = line;
	e->column = column;
	snprintf(e->file, sizeof e->file, "%s", file ? file : "");

	/* "file:line:column: " in the style of compilers, so editors and
	 * terminals can jump to the place. */
	if (file && line > 0 && column > 0)
		used = (size_t)snprintf(e->msg, sizeof e->msg, "%s:%d:%d: ",
		                        file, line, column);
	else if (file && line > 0)
		used = (size_t)snprintf(e->msg, sizeof e->msg, "%s:%d: ",
		                        file, line);
	else if (file && *file)
		used = (size_t)snprintf(e->msg, sizeof e->msg, "%s: ", file);
	if (used >= sizeof e->msg)
		used = sizeof e->msg - 1;

	va_start(ap, fmt);
	vsnprintf(e->msg + used, sizeof e->msg - used, fmt, ap);
	va_end(ap);
	return number;
}

int
Trim_error_number(void)
{
	return thread_error.number;
}

char *
Trim_error_msg(void)
{
	if (thread_error.number == _TRIM_ERR_NONE)
		return (char *)"no error";
	if (thread_error.msg[0] == '\0')
		return (char *)trim_error_describe(thread_error.number);
	return thread_error.msg;
}

void
Trim_error_clear(void)
{
	memset(&thread_error, 0, sizeof thread_error);
}
