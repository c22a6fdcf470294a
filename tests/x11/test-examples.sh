#!/bin/sh
# test-examples.sh - run the guide's xtreeview and xmview on bundled
# examples under a private Xvfb (-displayfd: parallel tests never share a
# display), look at what they draw, drive them with xdotool (w, p, Left,
# Escape) and check that they exit 0.  TAP output.
#
# Part of libtrim; see COPYING for the licence.

srcdir=${TRIM_SRCDIR:-$(cd "$(dirname "$0")/../.." && pwd)}
builddir=${TRIM_BUILDDIR:-.}
convert=/usr/bin/convert
n=0
failed=0

ok() { n=$((n + 1)); echo "ok $n - $*"; }
notok() { n=$((n + 1)); failed=1; echo "not ok $n - $*"; }
check() { desc=$1; shift; if "$@"; then ok "$desc"; else notok "$desc"; fi; }

if ! command -v Xvfb >/dev/null 2>&1; then
	echo "1..0 # SKIP Xvfb is not installed (.ci/setup installs it)"
	exit 0
fi
for tool in xdotool xwd; do
	if ! command -v $tool >/dev/null 2>&1; then
		echo "1..0 # SKIP $tool is not installed (.ci/setup installs it)"
		exit 0
	fi
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/trim-examples.XXXXXX")
xpid=
cleanup() {
	[ -n "$xpid" ] && kill "$xpid" 2>/dev/null && wait "$xpid" 2>/dev/null
	rm -rf "$tmp"
}
trap cleanup EXIT INT TERM

Xvfb -displayfd 3 -screen 0 800x700x24 -nolisten tcp 3>"$tmp/display" \
	2>"$tmp/xvfb.log" &
xpid=$!
i=0
while [ ! -s "$tmp/display" ] && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
if [ ! -s "$tmp/display" ]; then
	echo "1..1"
	echo "not ok 1 - Xvfb started"
	cat "$tmp/xvfb.log" | sed 's/^/# /'
	exit 1
fi
DISPLAY=:$(head -n 1 "$tmp/display")
export DISPLAY

# colours FILE.xwd: the number of distinct colours in a capture.
colours() {
	"$convert" "xwd:$1" -format %k info: 2>/dev/null || echo 0
}

# wait_exit PID: wait up to 20 s for PID; its exit status, 124 on time-out.
wait_exit() {
	i=0
	while kill -0 "$1" 2>/dev/null && [ $i -lt 200 ]; do
		sleep 0.1; i=$((i + 1))
	done
	if kill -0 "$1" 2>/dev/null; then
		kill "$1"; wait "$1" 2>/dev/null; return 124
	fi
	wait "$1"
}

# capture WID NAME: an xwd of the window, once it shows more than the
# background (the first frame may still be rendering).
capture() {
	i=0
	while [ $i -lt 50 ]; do
		xwd -silent -id "$1" >"$tmp/$2.xwd" 2>/dev/null
		[ "$(colours "$tmp/$2.xwd")" -gt 4 ] && break
		sleep 0.2; i=$((i + 1))
	done
	"$convert" "xwd:$tmp/$2.xwd" "$builddir/tests/x11/$2.png" 2>/dev/null
}

# run_example PROG TITLE INPUT NAME
run_example() {
	prog=$1 title=$2 input=$3 name=$4
	"$prog" "$input" >"$tmp/$name.out" 2>&1 &
	pid=$!
	wid=$(timeout 20 xdotool search --sync --onlyvisible --name "^$title\$" \
		2>/dev/null | head -n 1)
	if [ -z "$wid" ]; then
		notok "$name: window appears"
		wait_exit "$pid"
		sed 's/^/# /' "$tmp/$name.out"
		return
	fi
	ok "$name: window appears"
	# No window manager: the keyboard focus follows the pointer.
	xdotool mousemove --window "$wid" 100 100
	capture "$wid" "$name"
	check "$name: draws the surface ($(colours "$tmp/$name.xwd") colours)" \
		test "$(colours "$tmp/$name.xwd")" -gt 4
	for key in w p Left; do
		xdotool key "$key"
		sleep 0.3
	done
	xwd -silent -id "$wid" >"$tmp/$name-2.xwd" 2>/dev/null
	check "$name: still drawing after w, p, Left" \
		test "$(colours "$tmp/$name-2.xwd")" -gt 4
	xdotool key Escape
	wait_exit "$pid"
	rc=$?
	check "$name: Escape quits with status 0 (got $rc)" test "$rc" -eq 0
	[ "$rc" -eq 0 ] || sed 's/^/# /' "$tmp/$name.out"
}

run_example "$builddir/src/examples/xmview" xmview "$srcdir/data/cube.m" \
	xmview
run_example "$builddir/src/examples/xmview" xmview \
	"$srcdir/tests/x11/data/gaps.m" xmview-gaps
grep -q "Verteces: 10; Edges: 12; Faces: 8" "$tmp/xmview-gaps.out"
check "xmview reads a .m file with gaps, comments and attributes" \
	test $? -eq 0
# A face that names a vertex the file does not have ends xmview with a
# message (the guide's program would read pt[] out of its bounds).
printf 'Vertex 1 0 0 0\nVertex 2 1 0 0\nVertex 3 0 1 0\nFace 1 1 2 9\n' \
	>"$tmp/bad-face.m"
"$builddir/src/examples/xmview" "$tmp/bad-face.m" >"$tmp/bad-face.out" 2>&1
rc=$?
check "xmview refuses a face naming a missing vertex (status $rc)" \
	test "$rc" -eq 1
check "xmview says which record is wrong" \
	grep -q "names a vertex the file does not have" "$tmp/bad-face.out"
run_example "$builddir/src/examples/xtreeview" xtview \
	"$srcdir/data/islands.tree" xtreeview

echo "1..$n"
exit $failed
