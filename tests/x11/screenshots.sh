#!/bin/sh
# screenshots.sh - capture xtreeview and xmview under a private Xvfb for
# the README (not a test).  Run from the build tree:
#   ../tests/x11/screenshots.sh OUTDIR
# writes OUTDIR/xmview.png and OUTDIR/xtreeview.png.
#
# Part of libtrim; see COPYING for the licence.
set -eu
srcdir=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-.}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/trim-shots.XXXXXX")
Xvfb -displayfd 3 -screen 0 1024x800x24 -nolisten tcp 3>"$tmp/display" \
	2>/dev/null &
xpid=$!
trap 'kill $xpid 2>/dev/null; rm -rf "$tmp"' EXIT
while [ ! -s "$tmp/display" ]; do sleep 0.1; done
DISPLAY=:$(head -n 1 "$tmp/display")
export DISPLAY

# shoot PROG TITLE INPUT NAME KEYS...: run, press KEYS, capture.
shoot() {
	prog=$1 title=$2 input=$3 name=$4
	shift 4
	"$prog" "$input" >/dev/null &
	pid=$!
	wid=$(timeout 20 xdotool search --sync --onlyvisible --name "^$title\$" |
		head -n 1)
	xdotool mousemove --window "$wid" 100 100
	sleep 1
	for key in "$@"; do
		xdotool key "$key"
		sleep 0.2
	done
	sleep 1
	xwd -silent -nobdrs -id "$wid" >"$tmp/$name.xwd"
	/usr/bin/convert "xwd:$tmp/$name.xwd" "$out/$name.png"
	xdotool key Escape
	wait "$pid"
}

# Zoom out (KP-) until the whole object shows, turn it a little.
zoom="KP_Subtract KP_Subtract KP_Subtract KP_Subtract KP_Subtract
KP_Subtract KP_Subtract KP_Subtract KP_Subtract KP_Subtract KP_Subtract
KP_Subtract KP_Subtract KP_Subtract"
# shellcheck disable=SC2086
shoot src/examples/xmview xmview "$srcdir/data/cube.m" xmview \
	$zoom Left Left Up
if [ -n "${XTREEVIEW_INPUT:-}" ] || [ -f "$srcdir/data/islands.tree" ]; then
	# shellcheck disable=SC2086
	shoot src/examples/xtreeview xtview \
		"${XTREEVIEW_INPUT:-$srcdir/data/islands.tree}" xtreeview \
		KP_Subtract KP_Subtract KP_Subtract KP_Subtract Up Up Up Up g
fi
