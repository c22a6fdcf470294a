## tests/render/local.mk - the renderer's tests.

noinst_HEADERS += tests/render/meshes.h tests/render/image.h

TESTS_RENDER_LIBS = src/render/libtrim-render.la $(TESTS_CORE_LIBS) -lpthread

check_PROGRAMS += tests/render/test-render
tests_render_test_render_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_render_test_render_LDADD = $(TESTS_RENDER_LIBS)
TESTS += tests/render/test-render

check_PROGRAMS += tests/render/test-golden
tests_render_test_golden_CPPFLAGS = $(TESTS_CPPFLAGS) $(PNG_CFLAGS)
tests_render_test_golden_LDADD = $(TESTS_RENDER_LIBS) $(PNG_LIBS)
TESTS += tests/render/test-golden
EXTRA_DIST += $(wildcard $(srcdir)/tests/golden/*.png)

TESTS += tests/render/test-trim-render.sh
dist_noinst_SCRIPTS += tests/render/test-trim-render.sh
