#!/bin/sh
# Installs the build tree into a scratch prefix and compiles a consumer of the
# installed library through pkg-config alone.
set -eu
build=$1; here=$2; extra=${3:-}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
pcdir=$(dirname "$(find "$prefix" -name foilx.pc | head -n 1)")
export PKG_CONFIG_PATH="$pcdir"
cc -std=c17 -Wall -Wextra $extra -o "$prefix/consumer" "$here/consumer.c" $(pkg-config --cflags --libs foilx)
LD_LIBRARY_PATH="$(dirname "$(find "$prefix" -name 'libfoilx.so*' | head -n 1)")" "$prefix/consumer"
test -x "$prefix/bin/foilx"
"$prefix/bin/foilx" --version
