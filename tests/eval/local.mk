## tests/eval/local.mk - evaluation, bounds, grids, mapping, OBJ output.

noinst_HEADERS += tests/eval/surfaces.h

check_PROGRAMS += tests/eval/test-nurbs-eval
tests_eval_test_nurbs_eval_SOURCES = tests/eval/test-nurbs-eval.c
tests_eval_test_nurbs_eval_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_eval_test_nurbs_eval_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/eval/test-nurbs-eval

check_PROGRAMS += tests/eval/test-grid
tests_eval_test_grid_SOURCES = tests/eval/test-grid.c
tests_eval_test_grid_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_eval_test_grid_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/eval/test-grid

check_PROGRAMS += tests/eval/test-mapping
tests_eval_test_mapping_SOURCES = tests/eval/test-mapping.c
tests_eval_test_mapping_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_eval_test_mapping_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/eval/test-mapping

check_PROGRAMS += tests/eval/test-data
tests_eval_test_data_SOURCES = tests/eval/test-data.c
tests_eval_test_data_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_eval_test_data_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/eval/test-data
