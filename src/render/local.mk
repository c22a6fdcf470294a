## src/render/local.mk - the render layer of libtrim (a convenience library).

noinst_LTLIBRARIES += src/render/libtrim-render.la
src_render_libtrim_render_la_CPPFLAGS = $(AM_CPPFLAGS) -DTRIM_BUILDING_LIBRARY
src_render_libtrim_render_la_CFLAGS = $(AM_CFLAGS) -fvisibility=hidden -pthread
src_render_libtrim_render_la_SOURCES = \
	src/render/defaults.c src/render/render.h
