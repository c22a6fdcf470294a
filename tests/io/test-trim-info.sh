#!/bin/sh
# test-trim-info.sh - trim-info on the bundled examples and on bad files:
# exit status, what it prints, and file:line:column in its errors (TAP).
#
# Part of libtrim; see COPYING for the licence.
src=${TRIM_SRCDIR:-$(cd "$(dirname "$0")/../.." && pwd)}
bin=${TRIM_BUILDDIR:-.}/src/tools/trim-info
out=${TMPDIR:-/tmp}/trim-info-test.$$
n=0
failed=0
trap 'rm -f "$out" "$out.err"' EXIT

# check DESCRIPTION COMMAND...: the command must succeed.
check() {
	n=$((n + 1))
	desc=$1
	shift
	if "$@"; then
		echo "ok $n - $desc"
	else
		echo "not ok $n - $desc"
		failed=$((failed + 1))
	fi
}

run() { # run EXPECTED-STATUS ARGS...: trim-info's status is as expected
	want=$1
	shift
	"$bin" "$@" >"$out" 2>"$out.err"
	test $? -eq "$want"
}

check "examples are all valid" run 0 -q "$src"/data/*.db "$src"/data/*.tree \
	"$src"/data/*.m
check "quiet prints nothing" test ! -s "$out"
check "islands.tree is described" run 0 "$src/data/islands.tree"
check "  with its four levels" grep -q "level 4: 1 loop, holes in islands" "$out"
check "  and its loop totals" grep -q "total: 7 polylines and 0 NURBS loops" "$out"
check "sphere.db is rational" run 0 "$src/data/sphere.db"
check "  weights reported" grep -q "rational, in \[0.5, 1\]" "$out"
check "  bounding box" grep -q "bounding box: x \[0, 1\], y \[0, 1\], z \[0, 1\]" "$out"
check "cube-quads.m is a mesh" run 0 "$src/data/cube-quads.m"
check "  with 8 vertices, 12 edges, 6 quads" \
	grep -q "8 vertices, 12 edges, 6 faces (0 triangles, 6 quads)" "$out"
cp "$src/data/plane.db" "$out.noext" 2>/dev/null
check "kind found from content" run 0 "$out.noext"
check "  as a .db" grep -q "NURBS surface (.db)" "$out"
rm -f "$out.noext"
check "a bad file fails with status 1" run 1 "$src/tests/data/bad/zero-weight.db"
check "  naming file:line:column" \
	grep -q "zero-weight.db:14:7: control point (2, 3) has weight 0" "$out.err"
check "one bad file among good ones fails" \
	run 1 -q "$src/data/plane.db" "$src/tests/data/bad/nan.m"
check "a missing file fails" run 1 /nonexistent/file.tree
check "  with the reason" grep -q "cannot open" "$out.err"
check "--help succeeds" run 0 --help
check "  and explains usage" grep -q "Usage: trim-info" "$out"
check "no file is a usage error" run 2
check "an unknown option is a usage error" run 2 --frobnicate x.db

echo "1..$n"
test $failed -eq 0
