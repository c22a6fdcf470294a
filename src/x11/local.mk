## src/x11/local.mk - the x11 layer of libtrim (a convenience library).

noinst_LTLIBRARIES += src/x11/libtrim-x11.la
src_x11_libtrim_x11_la_CPPFLAGS = $(AM_CPPFLAGS) -DTRIM_BUILDING_LIBRARY
src_x11_libtrim_x11_la_CFLAGS = $(AM_CFLAGS) -fvisibility=hidden $(X11_CFLAGS)
src_x11_libtrim_x11_la_SOURCES = \
	src/x11/x11.h \
	src/x11/grey.c \
	src/x11/init.c \
	src/x11/colors.c \
	src/x11/present.c \
	src/x11/visual.c \
	src/x11/domain.c
