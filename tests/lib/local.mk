## tests/lib/local.mk - unit tests of libtrim's core.

noinst_HEADERS += tests/testlib.h

check_PROGRAMS += tests/lib/test-error
tests_lib_test_error_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_lib_test_error_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/lib/test-error
