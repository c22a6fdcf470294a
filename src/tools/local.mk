## src/tools/local.mk - command-line programs.

# What the tools share about their input (extensions, kinds, sizes).
TOOL_INPUT = src/tools/tool-input.c src/tools/tool-input.h

# trim-info: read, validate and describe .db, .tree and .m files.
bin_PROGRAMS += src/tools/trim-info
src_tools_trim_info_SOURCES = src/tools/trim-info.c $(TOOL_INPUT)
# It needs only the core layer (no X11, no renderer), so it links that
# layer directly and runs on a machine without X libraries.
src_tools_trim_info_LDADD = src/core/libtrim-core.la $(LIBM) -lpthread
dist_man_MANS += src/tools/trim-info.1

# trim-mkexamples: writes the files of data/ (`make regen-examples`).
# It uses internal constructors, so it links the core layer directly.
noinst_PROGRAMS += src/tools/trim-mkexamples
src_tools_trim_mkexamples_SOURCES = src/tools/trim-mkexamples.c
src_tools_trim_mkexamples_LDADD = src/core/libtrim-core.la $(LIBM) -lpthread

# trim-tess: tessellate a .db or .tree file, write OBJ, print statistics
# (owner: tessellation).  Core layer only, like trim-info.
bin_PROGRAMS += src/tools/trim-tess
src_tools_trim_tess_SOURCES = src/tools/trim-tess.c $(TOOL_INPUT)
src_tools_trim_tess_LDADD = src/core/libtrim-core.la $(LIBM) -lpthread
dist_man_MANS += src/tools/trim-tess.1

# trim-render: render a .db, .tree or .m file to PNG with no X display.
# It links the core and render layers directly (no X libraries needed).
bin_PROGRAMS += src/tools/trim-render
src_tools_trim_render_SOURCES = src/tools/trim-render.c $(TOOL_INPUT)
src_tools_trim_render_CPPFLAGS = $(AM_CPPFLAGS) $(PNG_CFLAGS)
src_tools_trim_render_LDADD = src/render/libtrim-render.la \
	src/core/libtrim-core.la $(PNG_LIBS) $(LIBM) -lpthread
dist_man_MANS += src/tools/trim-render.1
