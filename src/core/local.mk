## src/core/local.mk - the core layer of libtrim (a convenience library).

noinst_LTLIBRARIES += src/core/libtrim-core.la
src_core_libtrim_core_la_CPPFLAGS = $(AM_CPPFLAGS) -DTRIM_BUILDING_LIBRARY
src_core_libtrim_core_la_CFLAGS = $(AM_CFLAGS) -fvisibility=hidden -pthread
src_core_libtrim_core_la_SOURCES = \
	src/core/error.c src/core/error.h \
	src/core/surface.c src/core/surface.h \
	src/core/nurbs-eval.h src/core/nurbs-basis.h src/core/grid.h \
	src/core/vec3.h

# File formats, validation, allocation, bbox (owner: io).
src_core_libtrim_core_la_SOURCES += \
	src/core/lexer.c src/core/lexer.h \
	src/core/c-locale.c src/core/c-locale.h \
	src/core/nurbs-alloc.c src/core/nurbs-alloc.h \
	src/core/validate.c src/core/validate.h \
	src/core/read.h src/core/read-db.c src/core/read-tree.c \
	src/core/read-mesh.c src/core/file-kind.c \
	src/core/write.c src/core/save.c src/core/save.h \
	src/core/bbox.c

# Trim sampling, the trimmed-domain triangulation and its checker
# (owner: tessellation).
src_core_libtrim_core_la_SOURCES += \
	src/core/predicates.c src/core/predicates.h src/core/search.h \
	src/core/tree.c src/core/tree.h \
	src/core/trim-sample.c src/core/trim-sample.h \
	src/core/triangulate.c src/core/triangulate.h \
	src/core/triangulate-ctx.h src/core/triangulate-refine.c \
	src/core/triangulate-cell.c src/core/triangulate-cut.h \
	src/core/triangulate-edges.c src/core/triangulate-mesh.c \
	src/core/tess.c \
	src/core/mesh-check.c src/core/mesh-check.h

# Evaluation, bounds, grids, mapping and output (owner: eval).
src_core_libtrim_core_la_SOURCES += \
	src/core/nurbs-eval.c \
	src/core/bounds.c src/core/bounds.h \
	src/core/grid.c \
	src/core/params.c \
	src/core/mapping.c \
	src/core/obj.c \
	src/core/surface-bbox.c
