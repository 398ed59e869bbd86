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
# every installed header compiles on its own
for h in "$prefix"/include/foilx/*.h; do
    printf '#include <foilx/%s>\nint foilx_header_check;\n' "$(basename "$h")" > "$prefix/hc.c"
    cc -std=c11 -pedantic -Wall -Wextra $extra -fsyntax-only $(pkg-config --cflags foilx) "$prefix/hc.c" \
        || { echo "installed header $(basename "$h") does not compile on its own as C11"; exit 1; }
    cp "$prefix/hc.c" "$prefix/hc.cc"
    c++ -std=c++11 -Wall -Wextra $extra -fsyntax-only $(pkg-config --cflags foilx) "$prefix/hc.cc" \
        || { echo "installed header $(basename "$h") does not compile on its own as C++"; exit 1; }
done
echo "installed_pkgconfig: PASS"
