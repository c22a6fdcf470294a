## tests/local.mk - the test suite (`make check`), TAP throughout.
##
## Unit tests link the library's convenience layers directly, so they can
## reach internal functions (src/core/*.h) as well as the public API.

TESTS_CPPFLAGS = $(AM_CPPFLAGS) -I$(top_srcdir)/tests
TESTS_CORE_LIBS = src/core/libtrim-core.la $(LIBM)

include tests/api/local.mk
include tests/lib/local.mk
include tests/eval/local.mk
include tests/io/local.mk
include tests/tess/local.mk
include tests/bench/local.mk
if BUILD_EDITOR
include tests/editor-model/local.mk
include tests/editor/local.mk
endif
include tests/render/local.mk
include tests/x11/local.mk
include tests/valgrind/local.mk
