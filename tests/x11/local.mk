## tests/x11/local.mk - the X11 layer and the guide's examples, each
## under its own Xvfb (started with -displayfd, so parallel tests never
## share a display).

TESTS_X11_LIBS = src/x11/libtrim-x11.la src/render/libtrim-render.la \
	src/core/libtrim-core.la $(X11_LIBS) $(LIBM) -lpthread

noinst_HEADERS += tests/x11/xvfb.h

check_PROGRAMS += tests/x11/test-x11
tests_x11_test_x11_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_x11_test_x11_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS)
tests_x11_test_x11_LDADD = $(TESTS_X11_LIBS)
TESTS += tests/x11/test-x11

# The guide's programs, driven with xdotool; keeps its captures as
# tests/x11/xmview.png and tests/x11/xtreeview.png in the build tree.
TESTS += tests/x11/test-examples.sh
EXTRA_DIST += tests/x11/test-examples.sh tests/x11/data/gaps.m
# Captures the screenshots of data/screenshots (not a test).
dist_noinst_SCRIPTS += tests/x11/screenshots.sh
CLEANFILES += tests/x11/xmview.png tests/x11/xmview-gaps.png \
	tests/x11/xtreeview.png
