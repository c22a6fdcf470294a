/* c-locale.c - numbers read and written in the "C" locale (see
 * c-locale.h for why).
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/c-locale.h"

/* Made once for the whole process and never freed (like the C library's
 * own locale data); read-only once made. */
static locale_t c_locale;
static pthread_once_t c_locale_once = PTHREAD_ONCE_INIT;

static void
make_c_locale(void)
{
	/* Fails only without memory: then numbers follow the program's
	 * locale, which is what the C library would do anyway. */
	c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0);
}

locale_t
trim_c_locale_push(void)
{
	pthread_once(&c_locale_once, make_c_locale);
	if (c_locale == (locale_t)0)
		return (locale_t)0;
	return uselocale(c_locale);
}

void
trim_c_locale_pop(locale_t old)
{
	if (old != (locale_t)0)
		uselocale(old);
}

double
trim_c_strtod(const char *s, char **end)
{
	locale_t old = trim_c_locale_push();
	double v;
	int e;
	errno = 0;
	v = strtod(s, end);
	e = errno; /* strtod's ERANGE, whatever uselocale does */
	trim_c_locale_pop(old);
	errno = e;
	return v;
}

const char *
trim_c_fmt_real(char *buf, size_t n, double v)
{
	locale_t old = trim_c_locale_push();
	int prec;
	for (prec = 15; prec < 17; prec++) {
		snprintf(buf, n, "%.*g", prec, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	if (prec == 17)
		snprintf(buf, n, "%.17g", v);
	trim_c_locale_pop(old);
	return buf;
}
