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
