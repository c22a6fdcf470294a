## src/render/local.mk - the render layer of libtrim (a convenience library).

noinst_LTLIBRARIES += src/render/libtrim-render.la
src_render_libtrim_render_la_CPPFLAGS = $(AM_CPPFLAGS) -DTRIM_BUILDING_LIBRARY
src_render_libtrim_render_la_CFLAGS = $(AM_CFLAGS) -fvisibility=hidden -pthread \
	-O3 -fno-math-errno
src_render_libtrim_render_la_LIBADD = $(LIBM)
src_render_libtrim_render_la_SOURCES = \
	src/render/defaults.c src/render/render.h \
	src/render/persp.c src/render/persp.h \
	src/render/pixbuf.c \
	src/render/raster.c src/render/raster.h \
	src/render/scene.c src/render/scene.h \
	src/render/render.c \
	src/render/offscreen.c
