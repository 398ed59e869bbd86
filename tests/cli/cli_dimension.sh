#!/bin/sh
# foilx dimension: bad input (one line on stderr naming the bad value, exit
# 2, nothing on stdout); a small Fig. 5 run in JSON: the box-counting
# dimension of the smooth boundary is 1 and the alpha interval contains 1.
foilx=$1
. "$2/tests/cli/lib.sh"
bad "no fig" "--fig" dimension
bad "fig 8" "fig" dimension --fig 8
bad "one line" "lines" dimension --fig 5 --lines 1
bad "kmax too small" "level" dimension --fig 5 --kmax 7
bad "V for fig 5" "--V" dimension --fig 5 --V 1
bad "E for fig 5" "--E" dimension --fig 5 --E 1
bad "y for fig 7" "--y" dimension --fig 7 --y -1:1
bad "E below U" "--E" dimension --fig 7 --E -1
bad "bad format" "xml" dimension --fig 5 --format xml
out=$("$foilx" dimension --fig 5 --lines 4 --kmax 16 --nboot 100 --format json)
check "fig 5 exit 0" [ $? = 0 ]
check "fig 5: dimension 1, alpha interval contains 1" python3 -c '
import json, sys
d = json.loads(sys.argv[1])
b, a = d["box_dimension"], d["uncertainty_exponent"]
assert float(b["value"]) == 1 and float(a["lo"]) <= 1 <= float(a["hi"]), (b, a)
assert len(d["line_y"]) == 4 and d["level_reached"] == 16
' "$out"
if [ $fail = 0 ]; then echo "cli_dimension: PASS"; else echo "cli_dimension: FAIL"; fi
exit $fail
