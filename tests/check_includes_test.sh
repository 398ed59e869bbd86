#!/bin/sh
# The include rule holds on the tree, and the check does fail on a copy with
# broken includes (the model including the command line; two clients of the
# public API including internal headers), naming each.
set -u
src=$1
here=$(dirname "$0")
sh "$here/check_includes.sh" "$src" || { echo "FAIL: include rule broken in the tree"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp -r "$src/src" "$src/poly" "$src/continuation" "$src/bench" "$src/notes" "$src/python" "$tmp/"
mkdir -p "$tmp/tests" && cp -r "$src/tests/"* "$tmp/tests/"
printf '#include "cli.h"\n' >> "$tmp/src/model/params.c"
printf '#include "model.h"\n' >> "$tmp/src/cli/cmd_eval.c"
printf '#include <gsl/gsl_errno.h>\n' >> "$tmp/python/src/pyfx_glue.c"
printf '#include "dyn_basins.h"\n' >> "$tmp/src/cli/cmd_basins.c"
printf '#include <unistd.h>\n' >> "$tmp/python/src/_foilx.c"   # POSIX only in src/cli
if sh "$here/check_includes.sh" "$tmp" > "$tmp/out.txt"; then
    echo "FAIL: the check passed a tree where the model includes the command line"; exit 1
fi
grep -q "params.c: module 'model' includes \"cli.h\" of module 'cli'" "$tmp/out.txt" \
    || { echo "FAIL: the violation was not named"; cat "$tmp/out.txt"; exit 1; }
grep -q 'cmd_eval.c: a client of the public API includes "model.h"' "$tmp/out.txt" \
    && grep -q 'pyfx_glue.c: a client of the public API includes <gsl/gsl_errno.h>' "$tmp/out.txt" \
    && grep -q 'cmd_basins.c: a client of the public API includes "dyn_basins.h"' "$tmp/out.txt" \
    && grep -q '_foilx.c: a client of the public API includes <unistd.h>' "$tmp/out.txt" \
    || { echo "FAIL: a client's internal include was not named"; cat "$tmp/out.txt"; exit 1; }
echo "include_rule: PASS"
