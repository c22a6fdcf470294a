## tests/bench/local.mk - benchmarks, built and run by `make bench`.

# Evaluation speed, plain vs prepared (owner: eval).
bench_programs += tests/bench/bench-eval
EXTRA_PROGRAMS += tests/bench/bench-eval
tests_bench_bench_eval_SOURCES = tests/bench/bench-eval.c
tests_bench_bench_eval_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_bench_bench_eval_LDADD = $(TESTS_CORE_LIBS)

# bench-render: the renderer against Mesa's llvmpipe (OSMesa).
bench_programs += tests/bench/bench-render
EXTRA_PROGRAMS += tests/bench/bench-render
tests_bench_bench_render_SOURCES = tests/bench/bench-render.c \
	tests/render/meshes.h
tests_bench_bench_render_CPPFLAGS = $(TESTS_CPPFLAGS) -I$(top_srcdir)/tests
tests_bench_bench_render_CFLAGS = $(AM_CFLAGS) -O2
tests_bench_bench_render_LDADD = src/render/libtrim-render.la \
	$(TESTS_CORE_LIBS) -lpthread
if HAVE_OSMESA
tests_bench_bench_render_CPPFLAGS += -DHAVE_OSMESA_BENCH $(OSMESA_CFLAGS)
tests_bench_bench_render_LDADD += $(OSMESA_LIBS)
endif

# The measuring code the tessellation benchmarks share.
bench_tess_common = tests/bench/bench-common.c tests/bench/bench-common.h \
	tests/bench/deviation.c tests/bench/deviation.h

# Trimmed tessellation vs GLU's NURBS tessellator, headless (owner:
# benchdev).  GLU is a benchmark dependency only.
if HAVE_GLU
bench_programs += tests/bench/bench-tess
EXTRA_PROGRAMS += tests/bench/bench-tess
tests_bench_bench_tess_SOURCES = tests/bench/bench-tess.c $(bench_tess_common)
tests_bench_bench_tess_CPPFLAGS = $(TESTS_CPPFLAGS) $(GLU_CFLAGS)
tests_bench_bench_tess_LDADD = $(TESTS_CORE_LIBS) $(GLU_LIBS)
endif

# The benchmarks' deviation measures, checked on hand-made cases (a test,
# unlike the benchmarks: `make check` runs it).
check_PROGRAMS += tests/bench/test-deviation
tests_bench_test_deviation_SOURCES = tests/bench/test-deviation.c \
	tests/bench/deviation.c tests/bench/deviation.h
tests_bench_test_deviation_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_bench_test_deviation_LDADD = $(TESTS_CORE_LIBS)
TESTS += tests/bench/test-deviation

# Trimmed tessellation vs OpenCASCADE's BRepMesh (owner: benchdev).  The
# only C++ of the project; OCCT is a benchmark dependency only.  Without
# it `make bench` runs a stand-in that says so.
if HAVE_OCCT
bench_programs += tests/bench/bench-occt
EXTRA_PROGRAMS += tests/bench/bench-occt
tests_bench_bench_occt_SOURCES = tests/bench/bench-occt.cc $(bench_tess_common)
tests_bench_bench_occt_CPPFLAGS = $(TESTS_CPPFLAGS) $(OCCT_CFLAGS)
tests_bench_bench_occt_CXXFLAGS = -std=c++17 -Wall -Wextra -Wshadow \
	-Wno-unused-parameter $(filter -Werror,$(TRIM_WARN_CFLAGS)) \
	$(SANITIZER_FLAGS)
tests_bench_bench_occt_LDADD = $(TESTS_CORE_LIBS) $(OCCT_LIBS)
else
bench_programs += tests/bench/bench-occt-missing
CLEANFILES += tests/bench/bench-occt-missing
tests/bench/bench-occt-missing:
	$(AM_V_GEN)$(MKDIR_P) tests/bench && \
	{ echo '#!/bin/sh'; \
	  echo 'echo "bench-occt: OpenCASCADE was not found by configure:' \
	       'install libocct-foundation-dev libocct-modeling-data-dev' \
	       'libocct-modeling-algorithms-dev libocct-visualization-dev' \
	       'and configure again (skipped)"'; } > $@ && chmod +x $@
endif

# Linear scaling of the trimmed tessellation: ns and peak bytes per
# triangle for growing sizes (owner: tessellation).  With FILE REL
# arguments it runs one case, for profiling.
bench_programs += tests/bench/bench-tess-scale
EXTRA_PROGRAMS += tests/bench/bench-tess-scale
tests_bench_bench_tess_scale_SOURCES = tests/bench/bench-tess-scale.c \
	$(bench_tess_common)
tests_bench_bench_tess_scale_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_bench_bench_tess_scale_LDADD = $(TESTS_CORE_LIBS)
