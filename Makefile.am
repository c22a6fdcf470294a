## Makefile.am - one non-recursive build for libtrim, its programs, the
## editor and the tests.  Each part keeps its rules in its own local.mk.
## po/ keeps its own Makefile, as gettext wants.

SUBDIRS = . po
ACLOCAL_AMFLAGS = -I m4 ${ACLOCAL_FLAGS}

# Filled in by the local.mk files.
lib_LTLIBRARIES =
noinst_LTLIBRARIES =
bin_PROGRAMS =
noinst_PROGRAMS =
check_PROGRAMS =
check_SCRIPTS =
check_DATA =
TESTS =
XFAIL_TESTS =
BUILT_SOURCES =
CLEANFILES =
DISTCLEANFILES =
EXTRA_DIST =
dist_man_MANS =
dist_noinst_DATA =
dist_noinst_SCRIPTS =
noinst_HEADERS =
EXTRA_PROGRAMS =
# Benchmarks: listed in EXTRA_PROGRAMS too, built only by `make bench`.
bench_programs =

# Flags every part compiles with.  Core and render see no X11 or GLib
# flags: their only dependencies are libc and libm.
AM_CPPFLAGS = \
	-I$(top_srcdir)/src -I$(top_builddir)/src \
	-DTRIM_SRCDIR=\"$(abs_top_srcdir)\" \
	-DTRIM_BUILDDIR=\"$(abs_top_builddir)\" \
	$(DEBUG_CFLAGS)
AM_CFLAGS = -std=gnu11 $(TRIM_WARN_CFLAGS) $(SANITIZER_FLAGS)
AM_LDFLAGS = $(SANITIZER_FLAGS)

# Tests speak TAP.
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) \
	$(top_srcdir)/build-aux/tap-driver.sh
AM_TESTS_ENVIRONMENT = \
	TRIM_SRCDIR='$(abs_top_srcdir)'; export TRIM_SRCDIR; \
	TRIM_BUILDDIR='$(abs_top_builddir)'; export TRIM_BUILDDIR; \
	ASAN_OPTIONS='detect_leaks=1:abort_on_error=1'; export ASAN_OPTIONS; \
	UBSAN_OPTIONS='print_stacktrace=1:halt_on_error=1'; export UBSAN_OPTIONS;

include src/local.mk
include tests/local.mk
include data/local.mk

# `make bench`: the side-by-side benchmarks against the baselines;
# `make bench-programs` only builds them (CI does, so they never rot).
bench-programs: $(bench_programs)

bench: $(bench_programs)
	@set -e; for b in $(bench_programs); do \
		echo "== $$b"; ./$$b; \
	done
.PHONY: bench bench-programs

pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = trim.pc

EXTRA_DIST += autogen.sh COPYING .ci/run .ci/setup .clang-format \
	tests/run-all.sh
DISTCHECK_CONFIGURE_FLAGS = --enable-werror

# `make demo`: the main job of the README.  It starts the Trim domain
# editor on a bundled example; with no display the editor renders what it
# would show into a PNG and prints where it is.
DEMO_EXAMPLE = $(srcdir)/data/islands.tree
if BUILD_EDITOR
demo: all
	src/tools/trim-info$(EXEEXT) $(DEMO_EXAMPLE)
	@if test -n "$$DISPLAY$$WAYLAND_DISPLAY"; then \
		echo "demo: starting the editor (trim-editor $(DEMO_EXAMPLE))"; \
		src/editor/trim-editor$(EXEEXT) $(DEMO_EXAMPLE); \
	else \
		echo "demo: no display: rendering what the editor shows"; \
		src/editor/trim-editor$(EXEEXT) \
			--render-png=$(abs_top_builddir)/trim-editor-demo.png \
			$(DEMO_EXAMPLE); \
	fi
else
demo: all
	src/tools/trim-info$(EXEEXT) $(DEMO_EXAMPLE)
endif
.PHONY: demo
CLEANFILES += trim-editor-demo.png
