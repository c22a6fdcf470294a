## data/local.mk - example surfaces and application data.

# Example surfaces and meshes, made by src/tools/trim-mkexamples (the
# output is committed; `make regen-examples` rewrites it).  See
# data/README.md for what each file holds.
examplesdir = $(pkgdatadir)/examples
dist_examples_DATA = \
	data/README.md \
	data/plane.db data/wave.db data/sphere.db data/cylinder.db \
	data/vase.db data/baseline.db \
	data/wave-holes.tree data/islands.tree data/nurbs-trim.tree \
	data/baseline.tree \
	data/cube.m data/tetra.m data/cube-quads.m

regen-examples: src/tools/trim-mkexamples$(EXEEXT)
	src/tools/trim-mkexamples$(EXEEXT) $(srcdir)/data
.PHONY: regen-examples

# The formats as the readers implement them (limits, decisions),
# installed beside the README (trim-info(1) points there).
dist_doc_DATA = doc/formats.md README.md

# Screenshots of xtreeview and xmview (tests/x11/screenshots.sh makes them).
EXTRA_DIST += data/screenshots/xmview.png data/screenshots/xtreeview.png
