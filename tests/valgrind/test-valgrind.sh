#!/bin/sh
# test-valgrind.sh - run library unit tests and tools under valgrind
# (memcheck) and fail on any memory error or definite/indirect leak: one
# TAP result per program.  A program that is not built (yet) is a SKIP
# that names it.  In a sanitizer build the whole script is skipped.
#
# To add a program, add a line to the list below: a build-tree path,
# then its arguments (words; @SRC@ stands for the source tree).  Lines
# starting with # are comments.  The whole list takes about 70 s on two
# cores; keep it under two minutes.
#
# Part of libtrim; see COPYING for the licence.
src=${TRIM_SRCDIR:-$(cd "$(dirname "$0")/../.." && pwd)}
build=${TRIM_BUILDDIR:-.}
tmp=${TMPDIR:-/tmp}/trim-valgrind.$$

programs() {
	cat <<LIST
tests/lib/test-error
tests/io/test-read
tests/io/test-write
tests/io/test-mesh
tests/io/test-validate
tests/io/test-bad-files
tests/eval/test-nurbs-eval
# test-grid is left out: its certified-bound sweeps take ~2 minutes
# under valgrind; test-mapping and the tools reach the grid code.
tests/eval/test-mapping
tests/tess/test-tess
tests/render/test-render
tests/x11/test-x11
src/tools/trim-info @SRC@/data/islands.tree
src/tools/trim-info -q @SRC@/data/sphere.db @SRC@/data/cube.m
src/tools/trim-info @SRC@/tests/data/bad/empty.db
src/tools/trim-info @SRC@/tests/data/bad/bad-number.db
LIST
}

if [ "${TRIM_SANITIZERS:-no}" = yes ]; then
	echo "1..0 # SKIP sanitizer build (ASan and valgrind do not mix)"
	exit 0
fi
if ! command -v valgrind >/dev/null 2>&1; then
	echo "1..0 # SKIP valgrind is not installed (see .ci/setup)"
	exit 0
fi

mkdir -p "$tmp" || exit 1
trap 'rm -rf "$tmp"' EXIT
# Program errors and leaks make valgrind exit with this status.
vgstatus=97
n=0
failed=0
total=$(programs | grep -c '^[^#]')
echo "1..$total"

# run_one PROGRAM ARGS...: one TAP line for PROGRAM under valgrind.
run_one() {
	prog=$1
	shift
	n=$((n + 1))
	if [ ! -x "$build/$prog" ]; then
		echo "ok $n - $prog # SKIP $prog is not built"
		return
	fi
	# libtool wrappers: valgrind must see the real binary.
	"$build/libtool" --mode=execute valgrind -q --leak-check=full \
		--errors-for-leak-kinds=definite,indirect \
		--error-exitcode=$vgstatus --log-file="$tmp/vg.log" \
		"$build/$prog" "$@" >"$tmp/out" 2>&1
	st=$?
	# trim-info on a bad file exits 1 by design; only valgrind's own
	# status and a crash count as failures for the tools.
	case $prog in
	src/tools/*) [ $st -ne $vgstatus ] && [ $st -lt 128 ] && st=0 ;;
	esac
	if [ $st -eq 0 ] && [ ! -s "$tmp/vg.log" ]; then
		echo "ok $n - $prog $*"
		return
	fi
	echo "not ok $n - $prog $* (status $st)"
	failed=$((failed + 1))
	sed -n '1,60s/^/# /p' "$tmp/vg.log"
	[ $st -ne $vgstatus ] && tail -20 "$tmp/out" | sed 's/^/# /'
}

programs | sed "s|@SRC@|$src|g" | {
	while read -r line; do
		case $line in '' | '#'*) continue ;; esac
		# shellcheck disable=SC2086 # the words are the arguments
		run_one $line
	done
	[ $failed -eq 0 ]
}
