/* c-locale.h - numbers read and written in the "C" locale.
 *
 * The file formats use a decimal point, but a program may run under the
 * user's locale (every GTK program calls setlocale(LC_ALL, "")), where
 * strtod() and printf("%g") use a decimal comma.  These helpers switch
 * the calling thread to the C locale for the duration of the call, so
 * they are thread-safe and leave the program's locale alone.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#ifndef TRIM_CORE_C_LOCALE_H
#define TRIM_CORE_C_LOCALE_H

#include <locale.h>
#include <stddef.h>

/* Make the calling thread use the C locale; returns what it used before
 * (for trim_c_locale_pop), or (locale_t)0 when nothing was changed. */
locale_t trim_c_locale_push(void);
void trim_c_locale_pop(locale_t old);

/* strtod() in the C locale. */
double trim_c_strtod(const char *s, char **end);

/* v with the fewest digits (15 to 17, %g) that read back exactly, in
 * the C locale; returns buf. */
const char *trim_c_fmt_real(char *buf, size_t n, double v);

#endif
