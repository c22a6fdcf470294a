## src/x11/local.mk - the x11 layer of libtrim (a convenience library).

noinst_LTLIBRARIES += src/x11/libtrim-x11.la
src_x11_libtrim_x11_la_CPPFLAGS = $(AM_CPPFLAGS) -DTRIM_BUILDING_LIBRARY
src_x11_libtrim_x11_la_CFLAGS = $(AM_CFLAGS) -fvisibility=hidden $(X11_CFLAGS)
src_x11_libtrim_x11_la_SOURCES = \
	src/x11/grey.c
