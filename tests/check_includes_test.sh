#!/bin/sh
# The include rule holds on the tree, and the check does fail on a copy with a
# broken include (the model including the command line).
set -u
src=$1
here=$(dirname "$0")
sh "$here/check_includes.sh" "$src" || { echo "FAIL: include rule broken in the tree"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r "$src/src" "$src/poly" "$src/continuation" "$src/bench" "$src/notes" "$tmp/"
mkdir -p "$tmp/tests" && cp -r "$src/tests/"* "$tmp/tests/"
printf '#include "cli.h"\n' >> "$tmp/src/model/params.c"
if sh "$here/check_includes.sh" "$tmp" > "$tmp/out.txt"; then
    echo "FAIL: the check passed a tree where the model includes the command line"; exit 1
fi
grep -q "params.c: module 'model' includes \"cli.h\" of module 'cli'" "$tmp/out.txt" \
    || { echo "FAIL: the violation was not named"; cat "$tmp/out.txt"; exit 1; }
echo "include_rule: PASS"
