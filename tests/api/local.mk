## tests/api/local.mk - the public API matches the guide (compile-time).

check_PROGRAMS += tests/api/test-api
tests_api_test_api_CPPFLAGS = $(TESTS_CPPFLAGS) $(X11_CFLAGS)
tests_api_test_api_LDADD = $(LIBM)
TESTS += tests/api/test-api
