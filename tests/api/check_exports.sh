#!/bin/sh
# libfoilx.so and libfoilx-figures.so export exactly the public names: every
# defined dynamic symbol is a foilx_ name, and every FOILX_API function of
# the installed headers is exported; neither libfoilx.so nor the command
# line needs PLplot at load time (the figures library does).
# Usage: check_exports.sh LIBFOILX LIBFOILX_FIGURES SRCDIR FOILX_CLI LAZY(0|1)
set -u
lib=$1; figlib=$2; src=$3; cli=$4; lazy=$5
fail=0

# names exported by a library that are not foilx_ names (the rule)
foreign() { nm -D --defined-only "$1" | awk '{ print $NF }' | grep -v '^foilx_' ; }
# FOILX_API functions declared in headers
declared() { sed -n 's/.*FOILX_API[^(]*[ *]\(foilx_[a-z0-9_]*\)(.*/\1/p' "$@" | sort -u; }

# the rule itself fails on a library with other names (GSL's)
gsl=$(ldd "$lib" | awk '/libgsl\.so/ { print $3 }')
if [ -n "$gsl" ] && [ -z "$(foreign "$gsl")" ]; then
    echo "FAIL: the check finds no foreign name in $gsl"; fail=1
fi

for l in "$lib" "$figlib"; do
    bad=$(foreign "$l")
    if [ -n "$bad" ]; then
        echo "FAIL: $(basename "$l") exports names without the foilx_ prefix:"; echo "$bad" | head -20; fail=1
    fi
done
core_h=$(ls "$src"/src/api/foilx/*.h | grep -v foilx_figures.h)
for n in $(declared $core_h); do
    nm -D --defined-only "$lib" | awk '{ print $NF }' | grep -qx "$n" \
        || { echo "FAIL: $n is declared FOILX_API but libfoilx does not export it"; fail=1; }
done
for n in $(declared "$src/src/api/foilx/foilx_figures.h"); do
    nm -D --defined-only "$figlib" | awk '{ print $NF }' | grep -qx "$n" \
        || { echo "FAIL: $n is declared FOILX_API but libfoilx-figures does not export it"; fail=1; }
done
# every FOILX_API line was read as a declaration (the parse above misses none)
nd=$(declared $core_h | wc -l); nl=$(cat $core_h | grep -c "^FOILX_API")
[ "$nd" = "$nl" ] || { echo "FAIL: $nl FOILX_API lines but $nd declarations read"; fail=1; }

needs() { readelf -d "$1" | grep NEEDED | grep -c plplot; }
[ "$(needs "$lib")" = 0 ] || { echo "FAIL: libfoilx needs PLplot"; fail=1; }
[ "$(needs "$figlib")" = 1 ] || { echo "FAIL: libfoilx-figures does not need PLplot"; fail=1; }
if [ "$lazy" = 1 ]; then
    [ "$(needs "$cli")" = 0 ] || { echo "FAIL: the command line needs PLplot at load time"; fail=1; }
fi
[ $fail = 0 ] && echo "api_exports: PASS ($(nm -D --defined-only "$lib" | wc -l) names in libfoilx, $(nm -D --defined-only "$figlib" | wc -l) in libfoilx-figures)"
exit $fail
