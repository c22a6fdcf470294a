#!/bin/sh
# test-trim-tess.sh - the trim-tess tool: options, outputs, errors (TAP).
#
# Part of libtrim; see COPYING for the licence.
top=${TRIM_SRCDIR:-..}
bin=${TRIM_BUILDDIR:-.}/src/tools/trim-tess
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
n=0
failed=0
ok() {
	n=$((n + 1))
	if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else
		echo "not ok $n - $2"; failed=1; fi
}

"$bin" --help >"$tmp/help" 2>&1
ok $? "--help exits 0"
grep -q -- "--uniform=NU,NV" "$tmp/help"
ok $? "--help shows the options"
# The kind of INPUT comes from its content: a .tree under another name
# keeps its trims (and a misleading .db says so).
"$bin" --stats "$top/data/wave-holes.tree" >"$tmp/stats-tree"
cp "$top/data/wave-holes.tree" "$tmp/wave-holes.txt"
"$bin" --stats "$tmp/wave-holes.txt" >"$tmp/stats-txt"
[ $? -eq 0 ] && [ "$(sed 's/ ms=[^ ]*//' "$tmp/stats-txt")" = \
	"$(sed 's/ ms=[^ ]*//' "$tmp/stats-tree")" ]
ok $? "a .tree named .txt is read as a .tree"
cp "$top/data/wave-holes.tree" "$tmp/wave-holes.db"
"$bin" --stats "$tmp/wave-holes.db" >"$tmp/stats-db" 2>"$tmp/err"
[ $? -eq 0 ] && grep -q "holds a trimming tree; read as a .tree" "$tmp/err" &&
	[ "$(sed 's/ ms=[^ ]*//' "$tmp/stats-db")" = \
	"$(sed 's/ ms=[^ ]*//' "$tmp/stats-tree")" ]
ok $? "a .tree named .db is read as a .tree, with a note"
"$bin" "$top/data/cube.m" >/dev/null 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "a mesh (.m) has no surface" "$tmp/err"
ok $? "a mesh is refused as INPUT, saying why"

"$bin" --version >"$tmp/version" 2>&1
ok $? "--version exits 0"
grep -q "^trim-tess (trim) [0-9]" "$tmp/version"
ok $? "--version names the tool and the version"
"$bin" -o "" "$top/data/baseline.tree" >/dev/null 2>"$tmp/err"
[ $? -eq 2 ] && grep -q -- "-o needs a file name" "$tmp/err"
ok $? "-o with an empty name is a usage error"
"$bin" --uniform=1000,5 --stats "$top/data/baseline.db" >"$tmp/stats" \
	2>"$tmp/err"
[ $? -eq 0 ] && grep -q "at most 300 iso-lines" "$tmp/err" &&
	grep -q " iso_u=300 " "$tmp/stats"
ok $? "--uniform above 300 lines warns and uses 300"

"$bin" --stats "$top/data/baseline.tree" >"$tmp/stats"
ok $? "default run succeeds"
for k in points segments polygons iso_u iso_v ms bound; do
	grep -q "\(^\| \)$k=[0-9.e+-]*" "$tmp/stats"
	ok $? "--stats prints $k"
done
[ "$(wc -l <"$tmp/stats")" -eq 1 ]
ok $? "--stats prints one line"

# sample_crt: the CRT asked for, or a quarter of it where a NURBS
# circle sampled at it crosses a square hole 0.004 inside it
# (tests/data/hole-near-circle.tree).
"$bin" --crt=0.01 --stats "$top/data/baseline.tree" >"$tmp/stats"
grep -q " sample_crt=0.01$" "$tmp/stats"
ok $? "--stats sample_crt is --crt ($(cat "$tmp/stats"))"
HOLES 0 CURVES 1
  NURBS 2 9 12
    0.9 0.5 1
    0.9 0.9 0.7071067811865476
    0.5 0.9 1
    0.1 0.9 0.7071067811865476
    0.1 0.5 1
    0.1 0.1 0.7071067811865476
    0.5 0.1 1
    0.9 0.1 0.7071067811865476
    0.9 0.5 1
    0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1
  HOLES 1 CURVES 1
    POLYLINE 4
      0.89409315176218995 0.53881478757050605
      0.46118521242949395 0.89409315176218995
      0.10590684823780999 0.46118521242949401
      0.53881478757050583 0.10590684823780999
    HOLES 0 CURVES 0
TREE
"$bin" --srt=0.05 --crt=0.5 --stats "$top/tests/data/hole-near-circle.tree" \
	>"$tmp/stats"
ok $? "a hole close to a NURBS circle tessellates"
grep -q " sample_crt=0.125$" "$tmp/stats"
ok $? "  at a quarter of the CRT ($(cat "$tmp/stats"))"

"$bin" --srt=0.001 --crt=0.01 -o "$tmp/s.obj" --domain="$tmp/d.obj" \
	"$top/data/islands.tree"
ok $? "-o and --domain succeed"
nv=$(grep -c '^v ' "$tmp/s.obj")
nt=$(grep -c '^vt ' "$tmp/s.obj")
nn=$(grep -c '^vn ' "$tmp/s.obj")
[ "$nv" -gt 0 ] && [ "$nv" -eq "$nt" ] && [ "$nv" -eq "$nn" ]
ok $? "one vt and one vn per vertex ($nv $nt $nn)"
awk '$1 == "v" && $4 != 0 { bad = 1 } END { exit bad }' "$tmp/d.obj"
ok $? "--domain writes v u v 0"
awk '$1 == "v" { if (length($2) > 12) long = 1 } END { exit !long }' \
	"$tmp/d.obj"
ok $? "17 digits by default"
"$bin" --uniform=10,10 --precision=4 --domain="$tmp/p.obj" \
	"$top/data/wave.db"
ok $? "--uniform and --precision on a .db"
awk '$1 == "v" { if (length($2) > 8) long = 1 } END { exit long }' \
	"$tmp/p.obj"
ok $? "--precision=4 shortens the numbers"
[ "$(grep -c '^f ' "$tmp/p.obj")" -eq 162 ]
ok $? "10 x 10 iso-lines give 162 triangles"

"$bin" --bogus "$top/data/wave.db" 2>/dev/null
[ $? -eq 2 ]
ok $? "unknown option: exit 2"
"$bin" --uniform=3,3 --srt=0.1 "$top/data/wave.db" 2>/dev/null
[ $? -eq 2 ]
ok $? "--uniform with --srt: exit 2"
"$bin" --srt=-1 "$top/data/wave.db" 2>/dev/null
[ $? -eq 2 ]
ok $? "negative SRT: exit 2"
"$bin" "$tmp/missing.tree" 2>"$tmp/err"
[ $? -eq 1 ] && [ -s "$tmp/err" ]
ok $? "missing file: exit 1 with a message"
"$bin" --crt=1e-12 "$top/data/baseline.tree" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "CRT" "$tmp/err"
ok $? "CRT too small: exit 1, says CRT"
"$bin" --srt=1e-14 "$top/data/baseline.tree" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "SRT" "$tmp/err"
ok $? "SRT too small: exit 1, says SRT"

# A surface collapsed to one point has no bounding box to take the
# default tolerances from: the tool says so (not "SRT 0"), and runs
# when they are given.
cat >"$tmp/point.db" <<'DB'
FILENAME : point
DEGREE_U_V
1 1
N.C.P._U_V
2 2
KNOTS_U_V
4 4
COORD.C.P.(X,Y,Z,W)
1 1 1 1
1 1 1 1
1 1 1 1
1 1 1 1
KNOTS_U
0
0
1
1
KNOTS_V
0
0
1
1
DB
"$bin" "$tmp/point.db" 2>"$tmp/err"
[ $? -eq 1 ] && grep -q "point.db: the bounding box .* diagonal 0, which gives no default tolerance; give --srt$" "$tmp/err"
ok $? "no default SRT from a point: exit 1, says why ($(cat "$tmp/err"))"
"$bin" --srt=0.1 -o "$tmp/point.obj" "$tmp/point.db"
ok $? "  and --srt makes it run"

# A tree with no active region is no error, but an empty mesh is worth
# a word.
sed '/^TRIMMING_TREE/,$d' "$top/data/islands.tree" >"$tmp/none.tree"
printf 'TRIMMING_TREE\nHOLES 0 CURVES 0\n' >>"$tmp/none.tree"
"$bin" --stats "$tmp/none.tree" >"$tmp/stats" 2>"$tmp/err"
[ $? -eq 0 ] && grep -q "polygons=0 " "$tmp/stats" &&
	grep -q "none.tree: warning: .* no active region" "$tmp/err"
ok $? "no active region: exit 0, an empty mesh and a warning"
"$bin" -o /nonexistent-dir/x.obj "$top/data/wave.db" 2>/dev/null
[ $? -eq 1 ]
ok $? "unwritable output: exit 1"

# A FIFO (like a device, /dev/stdout say) is written in place: the
# atomic save's rename would put a plain file where the node was (and
# the reader would wait forever; timeout ends it).
"$bin" -o "$tmp/plain.obj" "$top/data/islands.tree"
mkfifo "$tmp/out.fifo"
timeout 20 cat "$tmp/out.fifo" >"$tmp/fifo.obj" &
reader=$!
timeout 20 "$bin" -o "$tmp/out.fifo" "$top/data/islands.tree"
st=$?
wait $reader
[ $st -eq 0 ] && [ -p "$tmp/out.fifo" ] &&
	cmp -s "$tmp/fifo.obj" "$tmp/plain.obj"
ok $? "-o to a FIFO writes through it and leaves it a FIFO"

# A descriptor's name (/dev/fd/3, like /dev/stdout) is appended to, even
# when it leads to a regular file: what is there stays.
echo first >"$tmp/log"
"$bin" -o /dev/fd/3 "$top/data/islands.tree" 3>>"$tmp/log"
st=$?
[ $st -eq 0 ] && [ "$(head -1 "$tmp/log")" = first ] &&
	tail -n +2 "$tmp/log" | cmp -s - "$tmp/plain.obj"
ok $? "-o /dev/fd/3 appends to the file behind it"

echo "1..$n"
exit $failed
