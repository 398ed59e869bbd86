#!/bin/sh
# 'cmake --install' puts a man page for foilx and for every command in
# share/man/man1 and the completion in share/bash-completion/completions.
#   sh man/installed_check.sh BUILD FOILX
set -eu
build=$1; foilx=$2
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
export ASAN_OPTIONS=detect_leaks=0
for c in $("$foilx" --help | sed -n '/^Commands:/,/^$/p' | grep -E '^  [a-z]' | awk '{print $1}'); do
    [ -s "$prefix/share/man/man1/foilx-$c.1" ] || { echo "installed_man: no page foilx-$c.1"; exit 1; }
done
[ -s "$prefix/share/man/man1/foilx.1" ] || { echo "installed_man: no page foilx.1"; exit 1; }
[ -s "$prefix/share/bash-completion/completions/foilx" ] || { echo "installed_man: no completion"; exit 1; }
if command -v man >/dev/null 2>&1; then
    MANPATH="$prefix/share/man" man -P cat foilx-equilibria 2>/dev/null | grep -q -- '--digits' \
        || { echo "installed_man: man foilx-equilibria does not show --digits"; exit 1; }
fi
echo "installed_man: PASS"
