#!/bin/bash
# screenshots.sh - a typical session of the editor under a private Xvfb,
# driven by xdotool, with a screenshot at each stage (a maintainer's tool:
# the pictures are looked at by a person; the best go to
# data/screenshots/).  Usage: screenshots.sh BUILDDIR OUTDIR [FILE]
#
# Part of libtrim; see COPYING for the licence.
set -eu
build=$(cd "$1" && pwd)
out=$2
src=$(cd "$(dirname "$0")/../.." && pwd)
file=${3:-$src/data/islands.tree}
mkdir -p "$out"

exec 3> >(:)
dpyfile=$(mktemp)
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$dpyfile" \
	>/dev/null 2>&1 &
xpid=$!
trap 'kill $epid $xpid 2>/dev/null; rm -f "$dpyfile"' EXIT
for _ in $(seq 100); do [ -s "$dpyfile" ] && break; sleep 0.1; done
export DISPLAY=:$(head -1 "$dpyfile")
export GDK_BACKEND=x11 NO_AT_BRIDGE=1 GSETTINGS_BACKEND=memory
export GSETTINGS_SCHEMA_DIR=$build/src/editor

"$build/src/editor/trim-editor" "$file" >/dev/null 2>&1 &
epid=$!
sleep 4
wid=$(xdotool search --onlyvisible --name "Trim" | head -1)
xdotool windowmove "$wid" 0 0
sleep 1

# A root capture shows dialogs black without a compositor: paste each
# other visible window of the editor over it from its own capture.
shot() {
	sleep "${2:-1.5}"
	xwd -root -silent | /usr/bin/convert xwd:- "$out/$1.png"
	for w in $(xdotool search --onlyvisible --class trim-editor); do
		[ "$w" = "$wid" ] && continue
		eval "$(xdotool getwindowgeometry --shell "$w")"
		[ "$WIDTH" -gt 50 ] || continue
		import -window "$w" /tmp/dedit-win.png
		/usr/bin/convert "$out/$1.png" /tmp/dedit-win.png \
			-geometry "+$X+$Y" -composite "$out/$1.png"
	done
	/usr/bin/convert "$out/$1.png" -crop 1210x780+0+0 +repage "$out/$1.png"
	echo "$out/$1.png"
}

shot 1-opened
# Hover the domain: (u, v), region, and the mark on the surface.
xdotool mousemove 560 300
shot 2-hover
# The 3D pane: Phong, then turn the object with the arrow keys.
xdotool mousemove 950 400 click 1
xdotool key p
shot 3-phong
xdotool key Left Left Left Up
shot 4-orbit
xdotool key w
shot 5-wireframe
xdotool key g
# Drag the SRT slider to the left: a finer mesh, redrawn live.
xdotool mousemove 118 258 mousedown 1 mousemove 60 258 mouseup 1
shot 6-fine-srt 3
# Zoom the domain about a point.
xdotool mousemove 420 420 click 4 click 4 click 4 click 4
shot 7-domain-zoom
# Open a malformed file: the dialog, and the old document stays.
baddir=$(mktemp -d /tmp/zq-dedit.XXXXXX)
cat > "$baddir/malformed.tree" <<'TREE'
FILENAME : malformed.tree
DEGREE_U_V
1 1
N.C.P._U_V
2 oops
TREE
xdotool key ctrl+o
sleep 2
xdotool type --delay 250 "$baddir/malformed.tree"
xdotool key Return
shot 8-bad-file 3
rm -rf "$baddir"

# Editing (islands.tree at the default size: the square spans x 241..691,
# y 177..627): drag a vertex of the outer boundary across the round hole
# (invalid: shown in red), undo, drag it a little, draw a triangle.
xdotool key Escape
# Back to the whole square (Home in the domain pane; the failed open
# kept the zoom, as it keeps the document).
xdotool mousemove 236 740 click 1 key Home
sleep 1
xdotool mousemove 682 400 mousedown 1
for x in 675 665 655 645 640; do
	xdotool mousemove $x $((400 - (682 - x) * 2)); sleep 0.1
done
xdotool mouseup 1
shot 9-edit-invalid
xdotool key ctrl+z
xdotool mousemove 619 248 mousedown 1
for i in 1 2 3 4 5; do
	xdotool mousemove $((619 + i * 8)) $((248 - i * 6)); sleep 0.1
done
xdotool mouseup 1
xdotool key ctrl+d
xdotool mousemove 340 540 click 1 mousemove 430 540 click 1 \
	mousemove 390 515 click 1 mousemove 345 538
shot 10-edit-drawing
xdotool click 1 key Escape
shot 11-edit-drawn 2
