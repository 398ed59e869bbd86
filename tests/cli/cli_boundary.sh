#!/bin/sh
# foilx boundary: bad input (one line on stderr naming the bad value, exit 2,
# no file left); a line crossing in text, JSON and CSV agree; the CSV has the
# documented columns; the traced Fig. 5 curve with --out writes the figure
# and its CSV together, and every point's end labels differ.
foilx=$1
. "$2/tests/cli/lib.sh"
bad "negative tol" "tolerance" boundary --tol -1 --csv b.csv
bad "bad line" "1.2.3" boundary --y 1.2.3 --csv b.csv
bad "reversed window" "reversed" boundary --y 2:1 --csv b.csv
bad "nscan 1" "nscan" boundary --y 1 --nscan 1 --csv b.csv
bad "unknown format" "xml" boundary --y 1 --format xml
bad "figure format" "b.bmp" boundary --out b.bmp
bad "seed with a line" "seed-y" boundary --y 1 --seed-y 0 --csv b.csv
bad "bad seed list" "seed-y" boundary --seed-y 0,,1 --csv b.csv
bad "max-turn 2" "turn" boundary --max-turn 2 --csv b.csv
bad "unknown init" "init" boundary --init fast --csv b.csv
bad "negative V" "speed V" boundary --init aimed --V -1 --csv b.csv
bad "csv and json on stdout" "standard output" boundary --y 1 --csv - --format json
bad "missing directory" "nodir" boundary --y 1 --csv nodir/b.csv

# One crossing of y = 1 in three formats.
t=$("$foilx" boundary --y 1 --x 0:4 --nscan 40)
check "text exit 0" [ $? = 0 ]
xt=$(printf '%s\n' "$t" | awk '$1 == "0" { print $2 }')
j=$("$foilx" boundary --y 1 --x 0:4 --nscan 40 --format json)
xj=$(printf '%s\n' "$j" | python3 -c 'import json,sys; d=json.load(sys.stdin); p=d["points"]; assert len(p)==1 and p[0]["label_lo"]!=p[0]["label_hi"] and float(p[0]["width"])<=1e-9; print(p[0]["x"])')
check "json parses, one point" [ -n "$xj" ]
"$foilx" boundary --y 1 --x 0:4 --nscan 40 --format csv > "$tmp/l.csv"
hdr=$(grep -v '^#' "$tmp/l.csv" | head -1)
check "csv columns ($hdr)" [ "$hdr" = "index,curve,branch,x,y,x_lo,y_lo,x_hi,y_hi,width,label_lo,label_hi,trusted,status,t_lo,t_hi,nevals,label_third" ]
xc=$(grep -v '^#' "$tmp/l.csv" | awk -F, 'NR == 2 { print $4 }')
check "text, json and csv agree ($xt $xj $xc)" [ "$xt" = "$xj" ] && [ "$xj" = "$xc" ]

# The traced curve with the overlay.
(cd "$tmp" && "$foilx" boundary --hmax 0.2 --nscan 60 --n 60 --out f5.png > f5.txt); st=$?
check "trace exit 0 (got $st)" [ $st = 0 ]
check "figure written" [ -s "$tmp/f5.png" ]
check "csv beside it" [ -s "$tmp/f5.csv" ]
check "all points differ" awk -F, '!/^#/ && $1 != "index" { n++; if ($11 == $12 || $13 != 1) bad++ } END { exit !(n > 20 && bad == 0) }' "$tmp/f5.csv"
check "three equilibria on the boundary" [ "$(grep -c 'on the boundary; crossing' "$tmp/f5.txt")" = 3 ]
if [ $fail = 0 ]; then echo "cli_boundary: PASS"; else echo "cli_boundary: FAIL"; fi
exit $fail
