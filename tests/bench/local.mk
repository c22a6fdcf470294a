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

# Trimmed tessellation vs GLU's NURBS tessellator, headless (owner:
# tessellation).  GLU is a benchmark dependency only.
if HAVE_GLU
bench_programs += tests/bench/bench-tess
EXTRA_PROGRAMS += tests/bench/bench-tess
tests_bench_bench_tess_SOURCES = tests/bench/bench-tess.c
tests_bench_bench_tess_CPPFLAGS = $(TESTS_CPPFLAGS) $(GLU_CFLAGS)
tests_bench_bench_tess_LDADD = $(TESTS_CORE_LIBS) $(GLU_LIBS)
endif

# Linear scaling of the trimmed tessellation: ns and peak bytes per
# triangle for growing sizes (owner: tessellation).  With FILE REL
# arguments it runs one case, for profiling.
bench_programs += tests/bench/bench-tess-scale
EXTRA_PROGRAMS += tests/bench/bench-tess-scale
tests_bench_bench_tess_scale_SOURCES = tests/bench/bench-tess-scale.c
tests_bench_bench_tess_scale_CPPFLAGS = $(TESTS_CPPFLAGS)
tests_bench_bench_tess_scale_LDADD = $(TESTS_CORE_LIBS)
