#!/bin/sh
# Start-up (issue 13): commands that draw nothing do not load PLplot; a
# figure loads it on first use and is drawn whole.
# Usage: cli_lazy_plplot.sh FOILX SRCDIR
set -u
foilx=$1
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
if ldd "$foilx" | grep -q plplot; then
    echo "SKIP: this build links PLplot at load time (FOILX_LAZY_PLPLOT off)"; exit 0
fi
LD_DEBUG=libs "$foilx" equilibria > "$tmp/eq.txt" 2> "$tmp/eq.libs" || { echo "FAIL: foilx equilibria"; fail=1; }
grep -q "count: 3" "$tmp/eq.txt" || { echo "FAIL: foilx equilibria output"; fail=1; }
if grep -q "libplplot" "$tmp/eq.libs"; then echo "FAIL: foilx equilibria loaded PLplot"; fail=1; fi
LD_DEBUG=libs "$foilx" hill --n 60 --out "$tmp/h.png" > /dev/null 2> "$tmp/hill.libs" || { echo "FAIL: foilx hill"; fail=1; }
grep -q "libplplot" "$tmp/hill.libs" || { echo "FAIL: foilx hill did not load PLplot"; fail=1; }
# a whole PNG: the signature and the IEND chunk at the end
[ "$(head -c 8 "$tmp/h.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || { echo "FAIL: not a PNG"; fail=1; }
tail -c 8 "$tmp/h.png" | od -An -c | grep -q "I   E   N   D" || { echo "FAIL: PNG not complete"; fail=1; }
[ -f "$tmp/h.csv" ] || { echo "FAIL: no CSV beside the figure"; fail=1; }
[ $fail = 0 ] && echo "cli_lazy_plplot: PASS"
exit $fail
