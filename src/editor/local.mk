include src/editor/model/local.mk
## src/editor/local.mk - the Trim domain editor (GTK 3): trim-editor,
## its resources, settings schema, desktop file, metainfo, icons and man
## page.  Everything but main.c goes into libdedit.la so the tests can
## drive the same code.

APP_ID = io.github.trim.Editor

noinst_LTLIBRARIES += src/editor/libdedit.la
src_editor_libdedit_la_SOURCES = \
	src/editor/dedit-application.c src/editor/dedit-application.h \
	src/editor/dedit-dialogs.c src/editor/dedit-dialogs.h \
	src/editor/dedit-document.c src/editor/dedit-document.h \
	src/editor/dedit-domain-view.c src/editor/dedit-domain-view.h \
	src/editor/dedit-domain-raster.c src/editor/dedit-domain-raster.h \
	src/editor/dedit-input.h \
	src/editor/dedit-domain-edit.c src/editor/dedit-domain-private.h \
	src/editor/dedit-edit-window.c src/editor/dedit-window-private.h \
	src/editor/dedit-export.c src/editor/dedit-export.h \
	src/editor/dedit-headless.c src/editor/dedit-headless.h \
	src/editor/dedit-settings.h \
	src/editor/dedit-surface-view.c src/editor/dedit-surface-view.h \
	src/editor/dedit-window.c src/editor/dedit-window.h
nodist_src_editor_libdedit_la_SOURCES = \
	src/editor/dedit-resources.c src/editor/dedit-resources.h
DEDIT_CPPFLAGS = $(AM_CPPFLAGS) $(GTK_CFLAGS) $(X11_CFLAGS) \
	-I$(top_builddir)/src/editor \
	-DLOCALEDIR=\"$(localedir)\" \
	-DPKGDATADIR=\"$(pkgdatadir)\" \
	-DDEDIT_APP_ID=\"$(APP_ID)\" \
	-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_56 \
	-DGLIB_VERSION_MAX_ALLOWED=GLIB_VERSION_2_56
src_editor_libdedit_la_CPPFLAGS = $(DEDIT_CPPFLAGS)
src_editor_libdedit_la_LIBADD = src/editor/model/libdedit-model.la \
	src/libtrim.la $(GTK_LIBS) $(X11_LIBS) $(LIBM)
DEDIT_LIBS = src/editor/libdedit.la src/editor/model/libdedit-model.la \
	src/libtrim.la $(GTK_LIBS) \
	$(X11_LIBS) $(LIBM)

bin_PROGRAMS += src/editor/trim-editor
src_editor_trim_editor_SOURCES = src/editor/main.c
src_editor_trim_editor_CPPFLAGS = $(DEDIT_CPPFLAGS)
src_editor_trim_editor_LDADD = $(DEDIT_LIBS)

# ---- GResource: the .ui templates, compiled into the program -------
DEDIT_GRESOURCE = $(top_srcdir)/ui/trim-editor.gresource.xml
DEDIT_RESOURCE_DEPS = $(shell $(GLIB_COMPILE_RESOURCES) \
	--sourcedir=$(top_srcdir)/ui --generate-dependencies \
	$(DEDIT_GRESOURCE))
src/editor/dedit-resources.c: $(DEDIT_GRESOURCE) $(DEDIT_RESOURCE_DEPS)
	$(AM_V_GEN)$(MKDIR_P) src/editor && \
	$(GLIB_COMPILE_RESOURCES) --target=$@ --sourcedir=$(top_srcdir)/ui \
		--generate-source --c-name dedit $(DEDIT_GRESOURCE)
src/editor/dedit-resources.h: $(DEDIT_GRESOURCE) $(DEDIT_RESOURCE_DEPS)
	$(AM_V_GEN)$(MKDIR_P) src/editor && \
	$(GLIB_COMPILE_RESOURCES) --target=$@ --sourcedir=$(top_srcdir)/ui \
		--generate-header --c-name dedit $(DEDIT_GRESOURCE)
BUILT_SOURCES += src/editor/dedit-resources.c src/editor/dedit-resources.h
CLEANFILES += src/editor/dedit-resources.c src/editor/dedit-resources.h
EXTRA_DIST += $(DEDIT_GRESOURCE) $(DEDIT_RESOURCE_DEPS)

# ---- GSettings: installed, and compiled in the build tree so the
# editor runs uninstalled (main.c points GSETTINGS_SCHEMA_DIR here).
gsettings_SCHEMAS = data/$(APP_ID).gschema.xml
EXTRA_DIST += $(gsettings_SCHEMAS)
@GSETTINGS_RULES@
src/editor/gschemas.compiled: $(top_srcdir)/data/$(APP_ID).gschema.xml
	$(AM_V_GEN)$(MKDIR_P) src/editor/schemas && \
	cp $(top_srcdir)/data/$(APP_ID).gschema.xml src/editor/schemas/ && \
	$(GLIB_COMPILE_SCHEMAS) --strict --targetdir=src/editor \
		src/editor/schemas
noinst_DATA = src/editor/gschemas.compiled
CLEANFILES += src/editor/gschemas.compiled \
	src/editor/schemas/$(APP_ID).gschema.xml

# ---- Desktop file and AppStream metainfo, translated from po/ -----
desktopdir = $(datadir)/applications
desktop_DATA = src/editor/$(APP_ID).desktop
src/editor/$(APP_ID).desktop: $(top_srcdir)/data/$(APP_ID).desktop.in \
		$(wildcard $(top_srcdir)/po/*.po)
	$(AM_V_GEN)$(MKDIR_P) src/editor && \
	$(MSGFMT) --desktop --template $< -d $(top_srcdir)/po -o $@
metainfodir = $(datadir)/metainfo
metainfo_DATA = src/editor/$(APP_ID).metainfo.xml
src/editor/$(APP_ID).metainfo.xml: \
		$(top_srcdir)/data/$(APP_ID).metainfo.xml.in \
		$(wildcard $(top_srcdir)/po/*.po)
	$(AM_V_GEN)$(MKDIR_P) src/editor && \
	$(MSGFMT) --xml --template $< -d $(top_srcdir)/po -o $@
EXTRA_DIST += data/$(APP_ID).desktop.in data/$(APP_ID).metainfo.xml.in \
	data/screenshots/editor-main.png data/screenshots/editor-error.png \
	data/screenshots/editor-fine-srt.png data/screenshots/editor-phong.png \
	data/screenshots/editor-it.png data/screenshots/editor-editing.png \
	tests/editor/screenshots.sh
CLEANFILES += $(desktop_DATA) $(metainfo_DATA)

# ---- Icons ---------------------------------------------------------
iconscalabledir = $(datadir)/icons/hicolor/scalable/apps
dist_iconscalable_DATA = icons/hicolor/scalable/apps/$(APP_ID).svg
icon16dir = $(datadir)/icons/hicolor/16x16/apps
dist_icon16_DATA = icons/hicolor/16x16/apps/$(APP_ID).png
icon24dir = $(datadir)/icons/hicolor/24x24/apps
dist_icon24_DATA = icons/hicolor/24x24/apps/$(APP_ID).png
icon32dir = $(datadir)/icons/hicolor/32x32/apps
dist_icon32_DATA = icons/hicolor/32x32/apps/$(APP_ID).png
icon48dir = $(datadir)/icons/hicolor/48x48/apps
dist_icon48_DATA = icons/hicolor/48x48/apps/$(APP_ID).png
icon64dir = $(datadir)/icons/hicolor/64x64/apps
dist_icon64_DATA = icons/hicolor/64x64/apps/$(APP_ID).png
icon128dir = $(datadir)/icons/hicolor/128x128/apps
dist_icon128_DATA = icons/hicolor/128x128/apps/$(APP_ID).png
icon256dir = $(datadir)/icons/hicolor/256x256/apps
dist_icon256_DATA = icons/hicolor/256x256/apps/$(APP_ID).png
# Regenerate the PNG sizes after editing the SVG (not part of the build).
editor-icons:
	for s in 16 24 32 48 64 128 256; do \
		/usr/bin/convert -background none -density 384 \
			$(top_srcdir)/$(dist_iconscalable_DATA) -resize $${s}x$${s} \
			$(top_srcdir)/icons/hicolor/$${s}x$${s}/apps/$(APP_ID).png; \
	done

# ---- Man page -------------------------------------------------------
dist_man_MANS += src/editor/trim-editor.1

# ---- Translations for uninstalled runs: main.c binds the text domain
# here when the program runs from the build tree.
src/editor/locale/it/LC_MESSAGES/$(GETTEXT_PACKAGE).mo: $(top_srcdir)/po/it.po
	$(AM_V_GEN)$(MKDIR_P) src/editor/locale/it/LC_MESSAGES && \
	$(MSGFMT) -c -o $@ $(top_srcdir)/po/it.po
noinst_DATA += src/editor/locale/it/LC_MESSAGES/$(GETTEXT_PACKAGE).mo
CLEANFILES += src/editor/locale/it/LC_MESSAGES/$(GETTEXT_PACKAGE).mo
