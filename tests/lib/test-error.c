/* test-error.c - the error functions of section 2.5.
 *
 * Part of libtrim; see COPYING for the licence.
 */
#include "config.h"

#include <trim/trim-core.h>
#include <trim/trim-version.h>

#include "core/error.h"
#include "testlib.h"

static void
error_starts_clear(void)
{
	CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
}

static void
error_set_file_prefixes_position(void)
{
	trim_error_set_file(_TRIM_ERR_FREAD, "plane.db", 7, 12,
	                    "expected a number, found '%s'", "x");
	CHECK_INT(Trim_error_number(), _TRIM_ERR_FREAD);
	CHECK_STR(Trim_error_msg(),
	          "plane.db:7:12: expected a number, found 'x'");
	CHECK_INT(_trim_error.line, 7);
	CHECK_INT(_trim_error.column, 12);
	CHECK_STR(_trim_error.file, "plane.db");
}

static void
error_clear_resets(void)
{
	trim_error_set(_TRIM_ERR_SRT, "too fine");
	Trim_error_clear();
	CHECK_INT(Trim_error_number(), _TRIM_ERR_NONE);
	CHECK_STR(Trim_error_msg(), "no error");
	CHECK_INT(_trim_error.line, 0);
}

static void
error_codes_follow_table_2_5(void)
{
	/* The order of table 2.5, which programs may rely on. */
	CHECK_INT(_TRIM_ERR_NONE, 0);
	CHECK_INT(_TRIM_ERR_FREAD, 1);
	CHECK_INT(_TRIM_ERR_GRID, 6);
	CHECK_INT(_TRIM_ERR_DISP, 11);
	CHECK_STR(trim_error_describe(_TRIM_ERR_CRT), "CRT value too small");
	CHECK_STR(trim_error_describe(99), "unknown error");
}

static void
error_long_message_is_truncated_safely(void)
{
	char big[2000];
	memset(big, 'a', sizeof big - 1);
	big[sizeof big - 1] = '\0';
	trim_error_set_file(_TRIM_ERR_FREAD, big, 1, 1, "%s", big);
	CHECK(strlen(Trim_error_msg()) < TRIM_ERROR_MSG_MAX);
	Trim_error_clear();
}

static void
version_check_compares_the_right_way(void)
{
	CHECK(TRIM_CHECK_VERSION(0, 0, 0));
	CHECK(TRIM_CHECK_VERSION(TRIM_MAJOR_VERSION, TRIM_MINOR_VERSION,
	                         TRIM_MICRO_VERSION));
	CHECK(!TRIM_CHECK_VERSION(TRIM_MAJOR_VERSION + 1, 0, 0));
	CHECK(!TRIM_CHECK_VERSION(TRIM_MAJOR_VERSION, TRIM_MINOR_VERSION + 1,
	                          0));
}

int
main(void)
{
	TL_RUN(error_starts_clear);
	TL_RUN(error_set_file_prefixes_position);
	TL_RUN(error_clear_resets);
	TL_RUN(error_codes_follow_table_2_5);
	TL_RUN(error_long_message_is_truncated_safely);
	TL_RUN(version_check_compares_the_right_way);
	return tl_done();
}
