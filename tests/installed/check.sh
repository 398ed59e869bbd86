#!/bin/sh
# Installs the build tree into a scratch prefix and builds the users'
# programs of issue 13 against the installed headers and libraries through
# pkg-config alone, as C11 and as C++, runs them and checks their results;
# under valgrind too when it is present (and no sanitizer is in use).
# Usage: check.sh BUILD_DIR THIS_DIR [EXTRA_CFLAGS]
set -eu
build=$1; here=$2; extra=${3:-}
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
pcdir=$(dirname "$(find "$prefix" -name foilx.pc | head -n 1)")
export PKG_CONFIG_PATH="$pcdir"
libdir=$(dirname "$(find "$prefix" -name 'libfoilx.so*' | head -n 1)")
export LD_LIBRARY_PATH="$libdir"
fail() { echo "installed_pkgconfig: FAIL: $*"; exit 1; }

# the include path is PREFIX/include, never include/foilx; PLplot is not required by foilx
case " $(pkg-config --cflags foilx) " in
    *"/include/foilx "*) fail "pkg-config --cflags puts include/foilx on the path" ;;
esac
pkg-config --print-requires --print-requires-private foilx | grep -q plplot && fail "foilx.pc requires PLplot"
pkg-config --print-requires-private foilx-figures | grep -q plplot || fail "foilx-figures.pc does not require PLplot"
[ -z "$(ls "$prefix"/include/*.h 2>/dev/null)" ] || fail "headers installed outside include/foilx"

cc -std=c17 -Wall -Wextra $extra -o "$prefix/consumer" "$here/consumer.c" $(pkg-config --cflags --libs foilx)
"$prefix/consumer"
test -x "$prefix/bin/foilx"
"$prefix/bin/foilx" --version

# every installed header compiles on its own, as C11 and as C++
for h in "$prefix"/include/foilx/*.h; do
    printf '#include <foilx/%s>\nint foilx_header_check;\n' "$(basename "$h")" > "$prefix/hc.c"
    cc -std=c11 -pedantic -Wall -Wextra $extra -fsyntax-only $(pkg-config --cflags foilx) "$prefix/hc.c" \
        || fail "installed header $(basename "$h") does not compile on its own as C11"
    cp "$prefix/hc.c" "$prefix/hc.cc"
    c++ -std=c++11 -Wall -Wextra $extra -fsyntax-only $(pkg-config --cflags foilx) "$prefix/hc.cc" \
        || fail "installed header $(basename "$h") does not compile on its own as C++"
done

# the three programs, as C and as C++, the same output
for u in user_equilibria user_countmap user_orbit; do
    cc -std=c11 -Wall -Wextra -Werror $extra -o "$prefix/$u" "$here/$u.c" $(pkg-config --cflags --libs foilx) -lpthread -lm
    c++ -x c++ -std=c++11 -Wall -Wextra -Werror $extra -o "$prefix/${u}_cxx" "$here/$u.c" \
        $(pkg-config --cflags --libs foilx) -lpthread -lm
done
"$prefix/user_equilibria" > "$prefix/eq.txt" || { cat "$prefix/eq.txt"; fail "user_equilibria"; }
"$prefix/user_equilibria_cxx" | cmp -s - "$prefix/eq.txt" || fail "user_equilibria: C++ differs from C"
cat "$prefix/eq.txt"
grep -q "^status: done; 3 equilibria, the list proven complete" "$prefix/eq.txt" || fail "user_equilibria: not 3 certified"
grep -q "^(0.796485963671 +/- .*, 0.000000000000 +/- 0.0e+00) .* maximum / saddle-saddle" "$prefix/eq.txt" \
    || fail "user_equilibria: the on-axis maximum"
[ "$(grep -c "saddle / saddle-center" "$prefix/eq.txt")" = 2 ] || fail "user_equilibria: the two saddles"
"$prefix/user_countmap" 16 1 > "$prefix/map1.txt" || { cat "$prefix/map1.txt"; fail "user_countmap 16 1"; }
"$prefix/user_countmap" 16 2 > "$prefix/map2.txt" || fail "user_countmap 16 2"
"$prefix/user_countmap_cxx" 16 3 > "$prefix/map3.txt" || fail "user_countmap (C++) 16 3"
cmp -s "$prefix/map1.txt" "$prefix/map2.txt" && cmp -s "$prefix/map1.txt" "$prefix/map3.txt" \
    || fail "user_countmap: the map depends on the number of threads"
cat "$prefix/map1.txt"
"$prefix/user_orbit" > "$prefix/orbit.txt" || { cat "$prefix/orbit.txt"; fail "user_orbit"; }
"$prefix/user_orbit_cxx" | cmp -s - "$prefix/orbit.txt" || fail "user_orbit: C++ differs from C"
cat "$prefix/orbit.txt"

# the figures library, through its own pkg-config module
cc -std=c11 -Wall -Wextra -Werror $extra -o "$prefix/user_figure" "$here/user_figure.c" \
    $(pkg-config --cflags --libs foilx-figures foilx)
mkdir "$prefix/fig"
"$prefix/user_figure" "$prefix/fig" || fail "user_figure"
grep -q "</svg>" "$prefix/fig/potential.svg" || fail "potential.svg incomplete"
tail -c 8 "$prefix/fig/map.png" | od -An -c | grep -q "I   E   N   D" || fail "map.png incomplete"
[ ! -e "$prefix/fig/bad.gif" ] || fail "a .gif was written"
if [ -n "${FOILX_KEEP_FIGURES:-}" ]; then cp "$prefix/fig/potential.svg" "$prefix/fig/map.png" "$FOILX_KEEP_FIGURES/"; fi

# under valgrind (not with a sanitizer): no error, no definite leak
if [ -z "$extra" ] && command -v valgrind > /dev/null; then
    vg="valgrind -q --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite"
    $vg "$prefix/user_equilibria" > /dev/null || fail "user_equilibria under valgrind"
    $vg "$prefix/user_countmap_cxx" 5 2 > /dev/null || fail "user_countmap under valgrind"
    $vg "$prefix/user_orbit" > /dev/null || fail "user_orbit under valgrind"
    echo "valgrind: clean"
fi
echo "installed_pkgconfig: PASS"
