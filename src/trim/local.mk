## src/trim/local.mk - the public headers, installed as <trim/...>.

trimincludedir = $(includedir)/trim
triminclude_HEADERS = \
	src/trim/trim.h \
	src/trim/trim-types.h \
	src/trim/trim-core.h \
	src/trim/trim-ext.h \
	src/trim/trim-io.h \
	src/trim/trim-eval.h \
	src/trim/trim-tess.h \
	src/trim/trim-render.h
# The helper headers of the guide's example programs (chapter 4).
trimtestincludedir = $(includedir)/trim/test
trimtestinclude_HEADERS = \
	src/trim/test/xtview_a.h \
	src/trim/test/xmview.h
nodist_triminclude_HEADERS = src/trim/trim-version.h
DISTCLEANFILES += src/trim/trim-version.h
