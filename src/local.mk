## src/local.mk - libtrim (core <- render <- x11), then its programs.

include src/trim/local.mk
include src/core/local.mk
include src/render/local.mk
include src/x11/local.mk

# The installed library: every layer, exporting only the Trim_ API.
lib_LTLIBRARIES += src/libtrim.la
src_libtrim_la_SOURCES =
src_libtrim_la_LIBADD = \
	src/core/libtrim-core.la \
	src/render/libtrim-render.la \
	src/x11/libtrim-x11.la \
	$(X11_LIBS) $(LIBM) -lpthread
src_libtrim_la_LDFLAGS = $(AM_LDFLAGS) \
	-version-info $(LIBTRIM_LT_VERSION) -no-undefined \
	-export-symbols-regex '^(Trim_|_trim_)'
# An empty C file makes libtool link the library with the C compiler.
nodist_EXTRA_src_libtrim_la_SOURCES = dummy.c

include src/tools/local.mk
include src/examples/local.mk
if BUILD_EDITOR
include src/editor/local.mk
endif
