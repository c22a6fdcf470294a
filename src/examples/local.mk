## src/examples/local.mk - the guide's example programs (chapter 4),
## built against the public API only: <trim/trim.h> and the helper
## headers <trim/test/xtview_a.h>, <trim/test/xmview.h>.
##
## They are the guide's text unchanged, so a few warnings of our strict
## set are turned off for them alone: their static globals (disp, win,
## gc, map, data) share names with function parameters (-Wshadow), and
## visual_do() computes cop_o without using it.
##
## The guide's code is ANSI C, and it is built as such (-std=c89): so
## are the helper headers, which a program of the guide's kind includes.

EXAMPLES_CFLAGS = $(AM_CFLAGS) $(X11_CFLAGS) -std=c89 \
	-Wno-shadow -Wno-unused-but-set-variable
EXAMPLES_LIBS = src/libtrim.la $(X11_LIBS) $(LIBM)

bin_PROGRAMS += src/examples/xtreeview src/examples/xmview

src_examples_xtreeview_SOURCES = src/examples/xtreeview.c
src_examples_xtreeview_CFLAGS = $(EXAMPLES_CFLAGS)
src_examples_xtreeview_LDADD = $(EXAMPLES_LIBS)

src_examples_xmview_SOURCES = src/examples/xmview.c
src_examples_xmview_CFLAGS = $(EXAMPLES_CFLAGS)
src_examples_xmview_LDADD = $(EXAMPLES_LIBS)
