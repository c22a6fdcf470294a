## tests/editor-model/local.mk - tests of the editor's document model
## (no display needed).  Included from tests/local.mk when the editor is
## built.

EDITOR_MODEL_TESTS_CPPFLAGS = $(TESTS_CPPFLAGS) $(GLIB_CFLAGS)
EDITOR_MODEL_TESTS_LIBS = src/editor/model/libdedit-model.la \
	$(TESTS_CORE_LIBS) $(GLIB_LIBS) -lm
noinst_HEADERS += tests/editor-model/fixtures.h

check_PROGRAMS += tests/editor-model/test-model
tests_editor_model_test_model_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_test_model_LDADD = $(EDITOR_MODEL_TESTS_LIBS)
TESTS += tests/editor-model/test-model

check_PROGRAMS += tests/editor-model/test-geom
tests_editor_model_test_geom_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_test_geom_LDADD = $(EDITOR_MODEL_TESTS_LIBS)
TESTS += tests/editor-model/test-geom

check_PROGRAMS += tests/editor-model/test-validate
tests_editor_model_test_validate_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_test_validate_LDADD = $(EDITOR_MODEL_TESTS_LIBS)
TESTS += tests/editor-model/test-validate

check_PROGRAMS += tests/editor-model/test-snap
tests_editor_model_test_snap_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_test_snap_LDADD = $(EDITOR_MODEL_TESTS_LIBS)
TESTS += tests/editor-model/test-snap

check_PROGRAMS += tests/editor-model/test-file
tests_editor_model_test_file_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_test_file_LDADD = $(EDITOR_MODEL_TESTS_LIBS)
TESTS += tests/editor-model/test-file

# `make bench`: one drag update against testing all pairs of segments.
bench_programs += tests/editor-model/bench-validate
EXTRA_PROGRAMS += tests/editor-model/bench-validate
tests_editor_model_bench_validate_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_bench_validate_LDADD = $(EDITOR_MODEL_TESTS_LIBS)

check_PROGRAMS += tests/editor-model/test-examples
tests_editor_model_test_examples_CPPFLAGS = $(EDITOR_MODEL_TESTS_CPPFLAGS)
tests_editor_model_test_examples_LDADD = $(EDITOR_MODEL_TESTS_LIBS)
TESTS += tests/editor-model/test-examples
