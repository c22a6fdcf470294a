#!/bin/sh
# test-trim-render.sh - trim-render on the bundled meshes and on bad
# input: exit status, the PNG it writes, its messages (TAP).
#
# Part of libtrim; see COPYING for the licence.
src=${TRIM_SRCDIR:-$(cd "$(dirname "$0")/../.." && pwd)}
bin=${TRIM_BUILDDIR:-.}/src/tools/trim-render
dir=${TMPDIR:-/tmp}/trim-render-test.$$
n=0
failed=0
mkdir -p "$dir" || exit 1
trap 'rm -rf "$dir"' EXIT

check() { # check DESCRIPTION COMMAND...: the command must succeed.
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

run() { # run EXPECTED-STATUS ARGS...
	want=$1
	shift
	"$bin" "$@" >"$dir/out" 2>"$dir/err"
	test $? -eq "$want"
}

# png_size FILE: "W H" from the IHDR chunk; fails unless FILE is a PNG.
png_size() {
	magic=$(od -An -tx1 -N8 "$1" | tr -d ' \n')
	test "$magic" = 89504e470d0a1a0a || return 1
	set -- $(od -An -tu1 -j16 -N8 "$1")
	echo $(($1 * 16777216 + $2 * 65536 + $3 * 256 + $4)) \
		$(($5 * 16777216 + $6 * 65536 + $7 * 256 + $8))
}

size_is() { test "$(png_size "$1")" = "$2"; }

# A 160x120 picture of one flat colour compresses to about 100 bytes;
# one with the cube in it, even in wire frame, to several hundred.
not_blank() { test "$(wc -c <"$1")" -gt 500; }

check "help exits 0" run 0 --help
check "  and shows the modes" grep -q "hiddenline" "$dir/out"
check "version exits 0" run 0 --version
for mode in wireframe depthcueing hiddenline flat gouraud phong; do
	check "cube.m in $mode" run 0 --mode=$mode --size=160x120 \
		-o "$dir/cube-$mode.png" "$src/data/cube.m"
	check "  is a 160x120 PNG" size_is "$dir/cube-$mode.png" "160 120"
	check "  with a picture in it" not_blank "$dir/cube-$mode.png"
done
check "quads mesh, default size" run 0 -o "$dir/q.png" "$src/data/cube-quads.m"
check "  is 800x600" size_is "$dir/q.png" "800 600"
check "default output name" sh -c "cd '$dir' && '$(cd "$(dirname "$bin")" && pwd)/trim-render' --size=32x24 '$src/data/tetra.m'"
check "  is tetra.png here" size_is "$dir/tetra.png" "32 24"
check "no temporary file left" sh -c "! ls '$dir' | grep -q XXXX\\|png\\."
for f in wave.db sphere.db wave-holes.tree islands.tree nurbs-trim.tree; do
	check "$f in phong" run 0 --mode=phong --size=160x120 \
		-o "$dir/$f.png" "$src/data/$f"
	check "  is a 160x120 PNG" size_is "$dir/$f.png" "160 120"
	check "  with a picture in it" not_blank "$dir/$f.png"
done
# What a file holds decides how it is read, not its name: a .tree
# renamed keeps its holes (the same picture, byte for byte).
cp "$src/data/wave-holes.tree" "$dir/wh.txt"
cp "$src/data/wave-holes.tree" "$dir/wh.db"
cp "$src/data/cube.m" "$dir/cube.mesh"
check "a .tree named .txt" run 0 --mode=phong --size=160x120 \
	-o "$dir/wh-txt.png" "$dir/wh.txt"
check "  draws the trimmed surface" cmp -s "$dir/wh-txt.png" \
	"$dir/wave-holes.tree.png"
check "a .tree named .db" run 0 --mode=phong --size=160x120 \
	-o "$dir/wh-db.png" "$dir/wh.db"
check "  draws the trimmed surface" cmp -s "$dir/wh-db.png" \
	"$dir/wave-holes.tree.png"
check "  and says how it read it" grep -q "read as a .tree" "$dir/err"
check "a mesh named .mesh" run 0 --size=160x120 -o "$dir/cm.png" \
	"$dir/cube.mesh"
check "  is drawn" not_blank "$dir/cm.png"
check "hidden line of a trimmed surface" run 0 --mode=hiddenline \
	--size=160x120 --srt=0.01 --crt=0.01 -o "$dir/h.png" \
	"$src/data/wave-holes.tree"
check "too fine a grid fails" run 1 --srt=1e-9 -o "$dir/x.png" "$src/data/wave.db"
check "  naming SRT" grep -q "SRT" "$dir/err"
check "bad .db fails" run 1 -o "$dir/x.png" "$src/tests/data/bad/bad-number.db"
check "  with file:line:column" grep -q "bad-number.db:[0-9]*:[0-9]*:" "$dir/err"
check "bad .tree fails" run 1 -o "$dir/x.png" "$src/tests/data/bad/bad-flag.tree"
check "  and writes nothing" test ! -e "$dir/x.png"
check "options take their value as the next word too" run 0 --size 40x30 \
	-o"$dir/two.png" "$src/data/cube.m"
check "  and the picture has that size" size_is "$dir/two.png" "40 30"
check "an empty -o is a usage error" run 2 -o "" "$src/data/cube.m"
check "any azimuth is a direction (1e308)" run 0 --view=1e308,10 \
	--size=40x30 -o "$dir/az.png" "$src/data/cube.m"
# /dev/full: every write fails with ENOSPC, as on a full disk.  The
# picture must be larger than the stream's buffer, so that libpng sees
# the failed write (and not only the close).
check "a full disk says so" run 1 --size=400x300 -o /dev/full \
	"$src/data/cube.m"
check "  in plain words" grep -q "No space left on device" "$dir/err"
check "unknown mode is a usage error" run 2 --mode=shiny "$src/data/cube.m"
check "  named in the message" grep -q "shiny" "$dir/err"
check "bad size is a usage error" run 2 --size=0x10 "$src/data/cube.m"
check "  quoted whole in the message" grep -q "bad size '0x10'" "$dir/err"
check "bad tolerance is a usage error" run 2 --srt=-1 "$src/data/cube.m"
check "elevation over 90 is a usage error" run 2 --view=0,91 "$src/data/cube.m"
check "  quoted in the message" grep -q "bad view '0,91'" "$dir/err"
check "a view without EL is a usage error" run 2 --view=30 "$src/data/cube.m"

# --view turns the centre of projection round the scene: from above,
# the picture is another one than the guide's, and of the asked size.
check "--view=0,90 renders" run 0 --mode=flat --size=64x48 --view=0,90 \
	-o "$dir/top.png" "$src/data/wave-holes.tree"
check "  a 64x48 PNG" test "$(png_size "$dir/top.png")" = "64 48"
check "the guide's view renders" run 0 --mode=flat --size=64x48 \
	-o "$dir/guide.png" "$src/data/wave-holes.tree"
check "  and the two differ" sh -c "! cmp -s '$dir/top.png' '$dir/guide.png'"
check "unknown option is a usage error" run 2 --frobnicate "$src/data/cube.m"
check "no input is a usage error" run 2
check "two inputs are a usage error" run 2 a.m b.m
check "missing file fails" run 1 -o "$dir/x.png" "$dir/none.m"
check "  and says so" grep -q "none.m" "$dir/err"
check "  and writes nothing" test ! -e "$dir/x.png"
printf 'Vertex 1 0 0 0\nFace 1 1 2 3\n' >"$dir/bad.m"
check "bad mesh fails" run 1 -o "$dir/x.png" "$dir/bad.m"
check "  with file:line" grep -q "bad.m:2" "$dir/err"
check "unwritable output fails" run 1 -o "$dir/no/such/dir/x.png" "$src/data/cube.m"

# A FIFO (like a device) is written in place, not renamed over.
fifo_png() {
	mkfifo "$dir/out.fifo" || return 1
	timeout 20 cat "$dir/out.fifo" >"$dir/fifo.png" &
	reader=$!
	timeout 20 "$bin" -o "$dir/out.fifo" "$src/data/cube.m" 2>"$dir/err"
	st=$?
	wait $reader
	test $st -eq 0 && test -p "$dir/out.fifo" &&
		png_size "$dir/fifo.png" >/dev/null
}
check "-o to a FIFO writes a PNG through it, leaves it a FIFO" fifo_png

echo "1..$n"
test "$failed" -eq 0
