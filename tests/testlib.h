/* testlib.h - a small TAP test harness for the C tests (header only).
 *
 * Part of libtrim; see COPYING for the licence.
 *
 * A test program is a list of functions run by TL_RUN(); each CHECK that
 * fails marks the current test "not ok" with the file, line and the
 * expression, and the test goes on so one run shows every failure.
 *
 *     static void eval_sphere_radius(void) { CHECK_NEAR(r, 1.0, 1e-12); }
 *     int main(void) { TL_RUN(eval_sphere_radius); return tl_done(); }
 *
 * TL_SKIP("why") inside a test reports it as skipped (TAP "# SKIP").
 */
#ifndef TRIM_TESTS_TESTLIB_H
#define TRIM_TESTS_TESTLIB_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int tl_count, tl_failed_tests, tl_current_failed, tl_current_skipped;
static char tl_skip_reason[256];

#define CHECK(expr)                                                       \
	do {                                                              \
		if (!(expr))                                              \
			tl_fail(__FILE__, __LINE__, "%s", #expr);         \
	} while (0)

#define CHECK_MSG(expr, ...)                                              \
	do {                                                              \
		if (!(expr))                                              \
			tl_fail(__FILE__, __LINE__, __VA_ARGS__);         \
	} while (0)

#define CHECK_INT(a, b)                                                   \
	do {                                                              \
		long long tl_a = (long long)(a), tl_b = (long long)(b);   \
		if (tl_a != tl_b)                                         \
			tl_fail(__FILE__, __LINE__, "%s == %s (%lld != %lld)", \
			        #a, #b, tl_a, tl_b);                      \
	} while (0)

#define CHECK_NEAR(a, b, eps)                                             \
	do {                                                              \
		double tl_a = (double)(a), tl_b = (double)(b);            \
		if (!(fabs(tl_a - tl_b) <= (eps)))                        \
			tl_fail(__FILE__, __LINE__,                       \
			        "%s ~ %s (%.17g vs %.17g, eps %g)", #a, #b, \
			        tl_a, tl_b, (double)(eps));               \
	} while (0)

#define CHECK_STR(a, b)                                                   \
	do {                                                              \
		const char *tl_a = (a), *tl_b = (b);                      \
		if (!tl_a || !tl_b || strcmp(tl_a, tl_b) != 0)            \
			tl_fail(__FILE__, __LINE__, "%s == %s (\"%s\" vs \"%s\")", \
			        #a, #b, tl_a ? tl_a : "(null)",          \
			        tl_b ? tl_b : "(null)");                  \
	} while (0)

/* True when haystack contains needle. */
#define CHECK_CONTAINS(haystack, needle)                                  \
	do {                                                              \
		const char *tl_h = (haystack), *tl_n = (needle);          \
		if (!tl_h || !strstr(tl_h, tl_n))                         \
			tl_fail(__FILE__, __LINE__, "\"%s\" contains \"%s\"", \
			        tl_h ? tl_h : "(null)", tl_n);            \
	} while (0)

#define TL_SKIP(...)                                                      \
	do {                                                              \
		tl_current_skipped = 1;                                   \
		snprintf(tl_skip_reason, sizeof tl_skip_reason, __VA_ARGS__); \
		return;                                                   \
	} while (0)

#define TL_RUN(fn) tl_run(#fn, fn)

static void tl_fail(const char *file, int line, const char *fmt, ...)
	__attribute__((format(printf, 3, 4), unused));

static void
tl_fail(const char *file, int line, const char *fmt, ...)
{
	va_list ap;
	printf("# %s:%d: check failed: ", file, line);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	printf("\n");
	tl_current_failed = 1;
}

__attribute__((unused)) static void
tl_run(const char *name, void (*fn)(void))
{
	tl_current_failed = 0;
	tl_current_skipped = 0;
	fn();
	tl_count++;
	if (tl_current_skipped && !tl_current_failed)
		printf("ok %d - %s # SKIP %s\n", tl_count, name, tl_skip_reason);
	else if (tl_current_failed) {
		printf("not ok %d - %s\n", tl_count, name);
		tl_failed_tests++;
	} else
		printf("ok %d - %s\n", tl_count, name);
	fflush(stdout);
}

__attribute__((unused)) static int
tl_done(void)
{
	printf("1..%d\n", tl_count);
	return tl_failed_tests ? 1 : 0;
}

/* Path of a file in the source tree (tests run from the build tree). */
__attribute__((unused)) static const char *
tl_srcpath(const char *relative)
{
	static char buf[4][4096];
	static int next;
	const char *top = getenv("TRIM_SRCDIR");
	char *out = buf[next++ % 4];
	snprintf(out, sizeof buf[0], "%s/%s", top ? top : TRIM_SRCDIR,
	         relative);
	return out;
}

#endif /* TRIM_TESTS_TESTLIB_H */
