#!/bin/sh
# test-no-display.sh - trim-editor where no window can be shown: with no
# display at all, and with one that is named but cannot be opened
# (GDK_BACKEND=wayland without a compositor, a dead X server).  Each time
# it says why, renders the PNG it promises and succeeds.  TAP output.
#
# Part of libtrim; see COPYING for the licence.
src=${TRIM_SRCDIR:-.}
build=${TRIM_BUILDDIR:-.}
editor=$build/src/editor/trim-editor
file=$src/tests/editor/data/wave-islands.tree
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# In the sanitizer build: fontconfig keeps its caches until exit by
# design (the GUI tests suppress the same in their own code).
echo "leak:libfontconfig.so" > "$dir/lsan.supp"
LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}suppressions=$dir/lsan.supp"
export LSAN_OPTIONS
n=0
fail=0

# case NAME WANT ENV...: run in $dir with ENV, check the message and PNG.
case_() {
	name=$1 want=$2
	shift 2
	rm -f "$dir/trim-editor-demo.png"
	out=$(cd "$dir" && env -u DISPLAY -u WAYLAND_DISPLAY -u GDK_BACKEND \
		GSETTINGS_BACKEND=memory NO_AT_BRIDGE=1 LANGUAGE= "$@" \
		"$editor" "$file" 2>&1)
	rc=$?
	echo "$out" | sed 's/^/# /'
	n=$((n + 1))
	sig=$(od -An -tx1 -N8 "$dir/trim-editor-demo.png" 2>/dev/null | tr -d ' ')
	if [ $rc -eq 0 ] && echo "$out" | grep -q "$want" \
	    && [ "$sig" = 89504e470d0a1a0a ]; then
		echo "ok $n - $name"
	else
		echo "not ok $n - $name (exit $rc, PNG signature '$sig')"
		fail=1
	fi
}

# cli NAME STATUS WANT ARG...: the editor with no display and ARGs
# exits with STATUS and prints WANT.
cli() {
	name=$1 status=$2 want=$3
	shift 3
	out=$(cd "$dir" && env -u DISPLAY -u WAYLAND_DISPLAY -u GDK_BACKEND \
		GSETTINGS_BACKEND=memory NO_AT_BRIDGE=1 LANGUAGE= \
		"$editor" "$@" 2>&1)
	rc=$?
	echo "$out" | sed 's/^/# /'
	n=$((n + 1))
	if [ $rc -eq "$status" ] && echo "$out" | grep -q -- "$want"; then
		echo "ok $n - $name"
	else
		echo "not ok $n - $name (exit $rc, want $status)"
		fail=1
	fi
}

echo "1..9"
case_ "no display: renders a PNG" "no display; rendered"
case_ "GDK_BACKEND=wayland without a compositor" "cannot open the display" \
	GDK_BACKEND=wayland WAYLAND_DISPLAY=trim-test-no-such-socket
case_ "an X display that is not there" "cannot open the display" \
	DISPLAY=:4095
cli "--help works with no display" 0 "--render-png=OUT" --help
cli "--version works with no display" 0 "^trim-editor [0-9]" --version
cli "an unknown option is a usage error" 2 "unknown option '--bogus'" \
	--bogus "$file"
cli "two files for one PNG are a usage error" 2 "one FILE" "$file" "$file"
rm -f "$dir/out.png"
cli "--render-png OUT (two words) renders OUT" 0 "rendered .* to out.png" \
	--render-png out.png "$file"
n=$((n + 1))
if [ -s "$dir/out.png" ]; then
	echo "ok $n - out.png written"
else
	echo "not ok $n - out.png written"
	fail=1
fi
exit $fail
