## tests/tess/local.mk - trim sampling, triangulation, checker, trim-tess.

noinst_HEADERS += tests/tess/trees.h

check_PROGRAMS += tests/tess/test-tess
tests_tess_test_tess_SOURCES = tests/tess/test-tess.c
tests_tess_test_tess_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_tess_test_tess_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/tess/test-tess

check_SCRIPTS += tests/tess/test-trim-tess.sh
TESTS += tests/tess/test-trim-tess.sh
EXTRA_DIST += tests/tess/test-trim-tess.sh

check_PROGRAMS += tests/tess/test-predicates
tests_tess_test_predicates_SOURCES = tests/tess/test-predicates.c
tests_tess_test_predicates_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_tess_test_predicates_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/tess/test-predicates

check_PROGRAMS += tests/tess/test-bounds-cache
tests_tess_test_bounds_cache_SOURCES = tests/tess/test-bounds-cache.c
tests_tess_test_bounds_cache_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_tess_test_bounds_cache_CFLAGS = $(AM_CFLAGS) -pthread
tests_tess_test_bounds_cache_LDADD = $(TESTS_CORE_LIBS) -lpthread
TESTS += tests/tess/test-bounds-cache

check_PROGRAMS += tests/tess/test-triangulate
tests_tess_test_triangulate_SOURCES = tests/tess/test-triangulate.c
tests_tess_test_triangulate_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_tess_test_triangulate_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/tess/test-triangulate

check_PROGRAMS += tests/tess/test-random-trims
tests_tess_test_random_trims_SOURCES = tests/tess/test-random-trims.c
tests_tess_test_random_trims_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_tess_test_random_trims_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/tess/test-random-trims
