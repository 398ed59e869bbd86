#!/bin/sh
# foilx system: help, degrees for (2.1), the q1 = q2 quintic of Section 2.1 at a = 2,
# JSON shape, bad input (exit 2, one line, no stdout).
FOILX="$1"
fail=0
check() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; fi; }
out=$("$FOILX" system --help) || { echo "FAIL: --help"; exit 1; }
check 'echo "$out" | grep -q "Usage: foilx system"' "help text"
out=$("$FOILX" system)
check 'echo "$out" | grep -q "^px (numerator of dU/dx; degree 9"' "px degree 9"
check 'echo "$out" | grep -q "^g (py / y; degree 8"' "g degree 8"
check 'echo "$out" | grep -q "^line (invariant-line polynomial; degree 5"' "line degree 5"
check '[ $(echo "$out" | grep -c "^  (.*)^1   \[degree") -eq 5 ]' "five simple denominator factors"
# q1 = q2 = 1, a = 2: line = 8 x (x^4 - 2x^2 - 23), i.e. x(x^4 - 2R^2x^2 + R^4 - 2R^2a^2 - a^4)
out=$("$FOILX" system --q1 1 --q2 1 --format json)
check 'echo "$out" | grep -q "\"line\": {\"degree\": 5, \"terms\": 3, \"poly\": \"8\*x^5 - 16\*x^3 - 184\*x\"}"' "q1 = q2 quintic"
command -v python3 >/dev/null && check 'echo "$out" | python3 -c "import json,sys; d=json.load(sys.stdin); assert d[\"px\"][\"degree\"]==9 and len(d[\"den_factors\"])==5"' "json parses"
err=$("$FOILX" system --R -1 2>&1 >/dev/null); st=$?
check '[ $st -eq 2 ] && [ $(echo "$err" | wc -l) -eq 1 ]' "bad R: exit 2 with one line (got $st: $err)"
so=$("$FOILX" system --q1 abc 2>/dev/null); st=$?
check '[ $st -eq 2 ] && [ -z "$so" ]' "malformed q1: exit 2, no stdout"
exit $fail
