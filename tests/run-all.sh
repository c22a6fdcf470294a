#!/usr/bin/env bash
# tests/run-all.sh - the whole test suite, as CI runs it: a strict build
# (warnings are errors) and a build under AddressSanitizer and
# UndefinedBehaviorSanitizer, each with `make check`, then `make distcheck`
# in the strict build with one quick test (the full suite already ran;
# this checks that the tarball is complete and builds out of a read-only
# tree), counted as one result.  Prints one closing line "N passed, N
# failed" over all runs.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
cd "$top"
jobs=$(nproc 2>/dev/null || echo 2)

[ -x configure ] || NOCONFIGURE=1 ./autogen.sh >/dev/null 2>&1 ||
	{ echo "autogen.sh failed" >&2; echo "0 passed, 1 failed"; exit 1; }

# The README's first command configures and builds in the source tree,
# and the out-of-tree builds below refuse a tree configured in place:
# that build is cleaned away first (`make` there builds it again).
if [ -f config.status ]; then
	echo "=== the source tree is configured in place: make distclean"
	make -s distclean >/dev/null 2>&1 ||
		{ echo "make distclean failed" >&2
		  echo "0 passed, 1 failed"; exit 1; }
fi

passed=0
failed=0
skipped=0
status=0

# run_flavour NAME CONFIGURE-ARGS...: configure in _build-NAME, build,
# check, and add the counts of its test-suite.log to the totals.
run_flavour() {
	local name=$1; shift
	local dir="$top/_build-$name"
	rm -rf "$dir"; mkdir -p "$dir"
	echo "=== $name build: configure $*"
	if ! (cd "$dir" && "$top/configure" -q "$@" >configure.out 2>&1); then
		cat "$dir/configure.out" "$dir/config.log" 2>/dev/null | tail -40
		failed=$((failed + 1)); status=1; return
	fi
	if ! make -C "$dir" -j"$jobs" -s >"$dir/build.out" 2>&1; then
		tail -60 "$dir/build.out"
		failed=$((failed + 1)); status=1; return
	fi
	make -C "$dir" -j"$jobs" -s check >"$dir/check.out" 2>&1 || status=1
	grep -E '^(# |PASS|FAIL|ERROR|XPASS|SKIP)' "$dir/check.out" | grep -v '^PASS' || true
	local log="$dir/test-suite.log"
	if [ -f "$log" ]; then
		# Print the logs of failing tests so CI shows why.
		grep -E '^(FAIL|ERROR|XPASS)' "$dir/check.out" >/dev/null &&
			sed -n '1,400p' "$log"
	else
		tail -40 "$dir/check.out"; failed=$((failed + 1)); status=1
	fi
	# Count individual TAP results (each "ok"/"not ok" line) of every test.
	local p f s results
	results=$(find "$dir/tests" -name '*.trs' -exec cat {} + 2>/dev/null)
	p=$(grep -c '^:test-result: \(PASS\|XFAIL\)' <<<"$results" || true)
	f=$(grep -c '^:test-result: \(FAIL\|XPASS\|ERROR\)' <<<"$results" || true)
	s=$(grep -c '^:test-result: SKIP' <<<"$results" || true)
	echo "=== $name: $p passed, $f failed, $s skipped"
	passed=$((passed + p)); failed=$((failed + f)); skipped=$((skipped + s))
}

# run_distcheck: `make distcheck` in the strict build, one result.
run_distcheck() {
	local dir="$top/_build-strict"
	echo "=== distcheck (TESTS=tests/api/test-api)"
	[ -f "$dir/Makefile" ] || { failed=$((failed + 1)); status=1; return; }
	if make -C "$dir" -j"$jobs" distcheck TESTS=tests/api/test-api \
		>"$dir/distcheck.out" 2>&1; then
		echo "=== distcheck: passed"
		passed=$((passed + 1))
	else
		grep -E '^(ERROR|FAIL|make.*Error)|No rule|not found' \
			"$dir/distcheck.out" | head -20
		tail -30 "$dir/distcheck.out"
		echo "=== distcheck: FAILED (log: $dir/distcheck.out)"
		failed=$((failed + 1)); status=1
	fi
}

# run_bench_build: the benchmarks (never run by CI, timings decide no
# test) still build, warnings as errors, in the strict build; one result.
run_bench_build() {
	local dir="$top/_build-strict"
	if make -C "$dir" -j"$jobs" -s bench-programs >"$dir/bench.out" 2>&1
	then
		echo "=== benchmarks build: passed"
		passed=$((passed + 1))
	else
		tail -40 "$dir/bench.out"
		echo "=== benchmarks build: FAILED"
		failed=$((failed + 1)); status=1
	fi
}

run_flavour strict --enable-werror --enable-debug=yes
run_bench_build
run_flavour sanitize --enable-werror --enable-sanitizers --enable-debug=yes
run_distcheck

echo "$passed passed, $failed failed, $skipped skipped"
[ "$failed" -eq 0 ] && exit $status
exit 1
