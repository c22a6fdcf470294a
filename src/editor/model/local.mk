## src/editor/model/local.mk - the editor's document model: plain C with
## GLib, no GTK, so it can be tested without a display.  The editor links
## the convenience library; included from src/editor/local.mk.

noinst_LTLIBRARIES += src/editor/model/libdedit-model.la
# GLib 2.56 is what configure asks for: newer API is an error here.
src_editor_model_libdedit_model_la_CPPFLAGS = $(AM_CPPFLAGS) $(GLIB_CFLAGS) \
	-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_56 \
	-DGLIB_VERSION_MAX_ALLOWED=GLIB_VERSION_2_56
src_editor_model_libdedit_model_la_LIBADD = $(GLIB_LIBS) -lm
src_editor_model_libdedit_model_la_SOURCES = \
	src/editor/model/dedit-error.h src/editor/model/dedit-private.h \
	src/editor/model/dedit-geom.c src/editor/model/dedit-geom.h \
	src/editor/model/dedit-loop.c src/editor/model/dedit-loop.h \
	src/editor/model/dedit-tree.c src/editor/model/dedit-tree.h \
	src/editor/model/dedit-history.c src/editor/model/dedit-history.h \
	src/editor/model/dedit-model.c src/editor/model/dedit-model.h
src_editor_model_libdedit_model_la_SOURCES += \
	src/editor/model/dedit-validate.c src/editor/model/dedit-validate.h \
	src/editor/model/dedit-snap.c src/editor/model/dedit-snap.h
src_editor_model_libdedit_model_la_SOURCES += \
	src/editor/model/dedit-file.c src/editor/model/dedit-file.h
