## tests/tess/local.mk - trim sampling, triangulation, checker, trim-tess.

noinst_HEADERS += tests/tess/trees.h

check_PROGRAMS += tests/tess/test-tess
tests_tess_test_tess_SOURCES = tests/tess/test-tess.c
tests_tess_test_tess_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_tess_test_tess_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/tess/test-tess
