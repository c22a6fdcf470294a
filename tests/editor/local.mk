## tests/editor/local.mk - tests of the Trim domain editor: the document
## model without widgets, the window under a private Xvfb, and the
## application files against their validators.

EDITOR_TEST_CPPFLAGS = $(DEDIT_CPPFLAGS) -I$(top_srcdir)/src/editor \
	-I$(top_srcdir)/tests -DXVFB=\"$(XVFB)\"
EDITOR_GUI_SOURCES = tests/editor/gui-harness.c tests/editor/gui-harness.h

check_PROGRAMS += tests/editor/test-document
tests_editor_test_document_SOURCES = tests/editor/test-document.c
tests_editor_test_document_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS)
tests_editor_test_document_LDADD = $(DEDIT_LIBS)
TESTS += tests/editor/test-document

check_PROGRAMS += tests/editor/test-domain-raster
tests_editor_test_domain_raster_SOURCES = tests/editor/test-domain-raster.c
tests_editor_test_domain_raster_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS)
tests_editor_test_domain_raster_LDADD = $(DEDIT_LIBS)
TESTS += tests/editor/test-domain-raster

if HAVE_XVFB
check_PROGRAMS += tests/editor/test-gui
tests_editor_test_gui_SOURCES = tests/editor/test-gui.c \
	$(EDITOR_GUI_SOURCES)
tests_editor_test_gui_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS)
tests_editor_test_gui_LDADD = $(DEDIT_LIBS)
TESTS += tests/editor/test-gui

check_PROGRAMS += tests/editor/test-edit-gui
tests_editor_test_edit_gui_SOURCES = tests/editor/test-edit-gui.c \
	$(EDITOR_GUI_SOURCES)
tests_editor_test_edit_gui_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS)
tests_editor_test_edit_gui_LDADD = $(DEDIT_LIBS)
TESTS += tests/editor/test-edit-gui

# One test of screens whose default visual is not TrueColor, built for
# two of them.
check_PROGRAMS += tests/editor/test-pseudocolor tests/editor/test-directcolor
tests_editor_test_pseudocolor_SOURCES = tests/editor/test-visuals.c \
	$(EDITOR_GUI_SOURCES)
tests_editor_test_pseudocolor_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS) \
	-DVISUAL_CLASS=PseudoColor
tests_editor_test_pseudocolor_LDADD = $(DEDIT_LIBS)
tests_editor_test_directcolor_SOURCES = tests/editor/test-visuals.c \
	$(EDITOR_GUI_SOURCES)
tests_editor_test_directcolor_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS) \
	-DVISUAL_CLASS=DirectColor
tests_editor_test_directcolor_LDADD = $(DEDIT_LIBS)
TESTS += tests/editor/test-pseudocolor tests/editor/test-directcolor

check_PROGRAMS += tests/editor/test-hidpi
tests_editor_test_hidpi_SOURCES = tests/editor/test-hidpi.c \
	$(EDITOR_GUI_SOURCES)
tests_editor_test_hidpi_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS)
tests_editor_test_hidpi_LDADD = $(DEDIT_LIBS)
TESTS += tests/editor/test-hidpi
endif

TESTS += tests/editor/test-data-files.sh tests/editor/test-no-display.sh
EXTRA_DIST += tests/editor/test-data-files.sh \
	tests/editor/test-no-display.sh \
	tests/editor/data/wave-islands.tree tests/editor/data/wave.db \
	tests/editor/data/malformed.tree

# bench-editor: slider change to both panes drawn, against the library.
bench_programs += tests/editor/bench-editor
EXTRA_PROGRAMS += tests/editor/bench-editor
tests_editor_bench_editor_SOURCES = tests/editor/bench-editor.c \
	$(EDITOR_GUI_SOURCES)
tests_editor_bench_editor_CPPFLAGS = $(EDITOR_TEST_CPPFLAGS)
tests_editor_bench_editor_LDADD = $(DEDIT_LIBS)
