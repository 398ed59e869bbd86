#!/bin/sh
# foilx periodic and foilx manifold: bad input (exit 2, one line naming the
# value, no file left), a short family as text, JSON and CSV with the first
# period against 2 pi/omega printed by the command, and one line of the
# Fig. 5 comparison with the boundary and the brake point within 1e-9.
foilx=$1
. "$2/tests/cli/lib.sh"
bad "periodic members 0" "members" periodic --members 0 --csv p.csv
bad "periodic members too many" "members" periodic --members 100000 --csv p.csv
bad "periodic maximum has no centre" "saddle-saddle" periodic --eq 1 --csv p.csv
bad "periodic eq out of range" "--eq 9" periodic --eq 9 --csv p.csv
bad "periodic bad figure" "p.bmp" periodic --out p.bmp
bad "periodic bad period figure" "q.gif" periodic --out-period q.gif --csv p.csv
bad "periodic amplitude" "amplitude" periodic --amplitude 2 --csv p.csv
bad "periodic bad number" "1.2.3" periodic --ds 1.2.3 --csv p.csv
bad "manifold bracket" "bracket" manifold --bracket 1 --csv m.csv
bad "manifold too much work" "10^6" manifold --lines 2000 --scan 100000 --csv m.csv
bad "manifold reversed window" "reversed" manifold --y 2:1 --csv m.csv

# a short family: text, CSV, JSON
(cd "$tmp" && "$foilx" periodic --members 4 --csv fam.csv > fam.txt 2> err.txt); st=$?
check "periodic exit 0 (got $st)" [ $st = 0 ]
check "periodic says numerical" grep -q "NUMERICAL" "$tmp/fam.txt"
check "periodic CSV has 4 members" [ "$(grep -c '^[0-9]' "$tmp/fam.csv")" = 4 ]
T0=$(sed -n 's/.*T0 = 2 pi\/omega = \([0-9.e+-]*\).*/\1/p' "$tmp/fam.txt" | head -1)
T1=$(grep '^0,' "$tmp/fam.csv" | cut -d, -f3)
check "periodic first period $T1 vs 2 pi/omega $T0" awk -v a="$T1" -v b="$T0" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(b > 0 && d < 1e-5 * b) }'
(cd "$tmp" && "$foilx" periodic --members 3 --json > fam.json 2> err.txt); st=$?
check "periodic --json exit 0 (got $st)" [ $st = 0 ]
if command -v python3 > /dev/null; then
    check "periodic JSON parses, 3 members, closure <= 1e-10" python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
m = d["members"]
assert d["numerical"] and not d["certified"] and len(m) == 3
assert all(x["closure"] <= 1e-10 and abs(x["det"] - 1) < 1e-6 for x in m)
' "$tmp/fam.json"
fi

# one line of the Fig. 5 comparison
(cd "$tmp" && "$foilx" manifold --lines 1 --y 1.4:1.6 --x -1:4 --scan 50 --csv m.csv > m.txt 2> err.txt); st=$?
check "manifold exit 0 (got $st)" [ $st = 0 ]
d=$(grep -v '^#' "$tmp/m.csv" | sed -n 2p | cut -d, -f7)
k=$(grep -v '^#' "$tmp/m.csv" | sed -n 2p | cut -d, -f5)
check "manifold kind half-period ($k)" [ "$k" = half-period ]
check "manifold distance $d <= 1e-9" awk -v d="$d" 'BEGIN { exit !(d != "" && d + 0 <= 1e-9) }'
exit $fail
