## tests/io/local.mk - tests of the readers, writers and validation.

noinst_HEADERS += tests/io/io-util.h

io_tests = \
	tests/io/test-read \
	tests/io/test-write \
	tests/io/test-mesh \
	tests/io/test-validate \
	tests/io/test-bad-files \
	tests/io/test-alloc-fail \
	tests/io/test-mutations \
	tests/io/test-locale
check_PROGRAMS += $(io_tests)
TESTS += $(io_tests) tests/io/test-trim-info.sh
dist_noinst_SCRIPTS += tests/io/test-trim-info.sh

tests_io_test_read_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_read_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_write_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_write_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_mesh_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_mesh_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_validate_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_validate_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_bad_files_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_bad_files_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_alloc_fail_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_alloc_fail_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_mutations_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_mutations_LDADD = $(TESTS_CORE_LIBS) -lpthread
tests_io_test_locale_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_io_test_locale_LDADD = $(TESTS_CORE_LIBS) -lpthread

# The malformed corpus (each file's expected error is in test-bad-files.c).
EXTRA_DIST += tests/data/bad tests/data/hole-near-circle.tree \
	tests/data/stray-hole.tree

