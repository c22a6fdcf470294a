#!/bin/sh
# autogen.sh - make the configure script from a git checkout.
set -e
srcdir=$(dirname "$0")
test -n "$srcdir" || srcdir=.
(cd "$srcdir" && autoreconf --force --install --verbose)
if test -z "$NOCONFIGURE"; then
	exec "$srcdir/configure" "$@"
fi
