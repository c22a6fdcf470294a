#!/bin/sh
# test-data-files.sh - the editor's application files pass their
# validators: desktop file, AppStream metainfo, GSettings schema, the
# Italian translation, and the icon sizes.  TAP output.
#
# Part of libtrim; see COPYING for the licence.
src=${TRIM_SRCDIR:-.}
build=${TRIM_BUILDDIR:-.}
id=io.github.trim.Editor
n=0
fail=0

ok() {
	n=$((n + 1))
	if [ "$1" -eq 0 ]; then
		echo "ok $n - $2"
	else
		echo "not ok $n - $2"
		fail=1
	fi
}

echo "1..9"
out=$(desktop-file-validate "$build/src/editor/$id.desktop" 2>&1)
rc=$?
[ -n "$out" ] && { echo "$out" | sed 's/^/# /'; rc=1; }
ok $rc "desktop-file-validate $id.desktop"

appstream-util validate-relax --nonet "$build/src/editor/$id.metainfo.xml" \
	2>&1 | sed 's/^/# /'
ok $? "appstream-util validate-relax $id.metainfo.xml"

glib-compile-schemas --strict --dry-run "$src/data" 2>&1 | sed 's/^/# /'
ok $? "glib-compile-schemas --strict $id.gschema.xml"

msgfmt -c -o /dev/null "$src/po/it.po" 2>&1 | sed 's/^/# /'
ok $? "msgfmt -c po/it.po"

# Every message of it.po is translated (no empty msgstr, no fuzzy).
stats=$(LC_ALL=C msgfmt --statistics -o /dev/null "$src/po/it.po" 2>&1)
echo "# $stats"
case $stats in
*untranslated* | *fuzzy*) rc=1 ;;
*) rc=0 ;;
esac
ok $rc "po/it.po translates every message"

# ... including the messages of today's sources: the build does not merge
# it.po with a new template (PO_DEPENDS_ON_POT = no keeps the tree clean),
# so extract one here and merge it in a scratch copy.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
opts=$(sed -n 's/^XGETTEXT_OPTIONS = //p' "$src/po/Makevars")
(cd "$src" && grep -v '^#' po/POTFILES.in | xargs xgettext $opts \
	-o "$tmp/trim.pot") 2>&1 | sed 's/^/# /'
msgmerge -q --no-fuzzy-matching "$src/po/it.po" "$tmp/trim.pot" \
	-o "$tmp/it.po" 2>&1 | sed 's/^/# /'
stats=$(LC_ALL=C msgfmt --statistics -o /dev/null "$tmp/it.po" 2>&1)
echo "# merged with the sources: $stats"
case $stats in
*untranslated* | *fuzzy* | "") rc=1 ;;
*) rc=0 ;;
esac
ok $rc "po/it.po translates every message of the current sources"

# Every source with translatable strings is listed in POTFILES.in.
rc=0
for f in $(cd "$src" && grep -l -E '\<N?_\("' src/editor/*.c \
	src/editor/model/*.c); do
	grep -qx "$f" "$src/po/POTFILES.in" ||
		{ echo "# $f has _() strings but is not in POTFILES.in"; rc=1; }
done
ok $rc "POTFILES.in lists every source with translatable strings"

# The translated desktop file carries the Italian name.
grep -q '^Name\[it\]=' "$build/src/editor/$id.desktop"
ok $? "desktop file has Name[it]"

rc=0
for s in 16 24 32 48 64 128 256; do
	f="$src/icons/hicolor/${s}x${s}/apps/$id.png"
	# width and height: big-endian words at bytes 16 and 20 of the PNG
	got=$(od -An -tu1 -j16 -N8 "$f" 2>/dev/null |
		awk '{ printf "%dx%d", $1*16777216 + $2*65536 + $3*256 + $4,
		       $5*16777216 + $6*65536 + $7*256 + $8 }')
	[ "$got" = "${s}x${s}" ] || { echo "# $f: '$got'"; rc=1; }
done
ok $rc "icon PNG sizes 16..256"
exit $fail
