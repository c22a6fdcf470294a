## tests/valgrind/local.mk - library unit tests and tools under valgrind
## (memcheck, full leak check): "the library is valgrind-clean".
##
## ASan and valgrind do not mix, so in a sanitizer build the script
## reports a single SKIP that says why.

if SANITIZERS
valgrind_sanitizers = yes
else
valgrind_sanitizers = no
endif

TESTS += tests/valgrind/test-valgrind.sh
dist_noinst_SCRIPTS += tests/valgrind/test-valgrind.sh
AM_TESTS_ENVIRONMENT += \
	TRIM_SANITIZERS='$(valgrind_sanitizers)'; export TRIM_SANITIZERS;
