#!/bin/sh
# The certified dynamics on the command line: basins --certify (figure, CSV
# with the certified flag, JSON report, exit status, bad input) and orbit
# --certify with each --valid-method.
set -u
foilx=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { d=$1; shift; if "$@"; then :; else echo "FAIL: $d" >&2; fail=1; fi; }
png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ]; }

# Fig. 5 on 8 x 6: every pixel certified (exit 0), labels as in floating point.
"$foilx" basins --certify --n 8 --ny 6 --no-progress --out "$tmp/b.png" --json > "$tmp/b.json"
check "basins --certify exit" [ $? = 0 ]
check "png" png "$tmp/b.png"
check "csv header" grep -q "^i,j,x,y,label,certified,t_lo,t_hi,gap,r_esc,pass,steps,fp_label,reason" "$tmp/b.csv"
check "csv rows" [ "$(grep -c '^[0-9]' "$tmp/b.csv")" = 48 ]
check "json fraction" grep -q '"certified_fraction": 1.000000' "$tmp/b.json"
check "json no disagreement" grep -q '"disagree": 0' "$tmp/b.json"
# every certified fall: t_lo <= t_hi; the certified label equals the floating-point one
check "csv intervals" awk -F, '/^[0-9]/ && $6 == 1 { if ($7 + 0 > $8 + 0 || $5 != $13) bad = 1 } END { exit bad }' "$tmp/b.csv"
# a time limit too short to decide: undecided pixels, exit 1, still every output
"$foilx" basins --certify --n 4 --tmax 1 --no-progress --csv "$tmp/u.csv" > "$tmp/u.txt"
check "undecided exit 1" [ $? = 1 ]
check "undecided reason" grep -q "time limit reached" "$tmp/u.csv"
check "undecided counted" grep -q "^certified: [0-9]* of 16 pixels in the domain ([0-9.]*%); undecided [1-9]" "$tmp/u.txt"
check "time limit not retried" grep -q "^validated runs per pass: 8 (direct, 64 bits, order 20), 0 (lohner" "$tmp/u.txt"
# bad input: exit 2, no output
"$foilx" basins --certify --n 4 --passes 9 --csv "$tmp/x.csv" 2> "$tmp/e.txt"
check "bad passes exit 2" [ $? = 2 ]
check "bad passes no csv" [ ! -e "$tmp/x.csv" ]
"$foilx" basins --certify --n 4 --valid-method rk4 2> "$tmp/e.txt"
check "bad method exit 2" [ $? = 2 ]
"$foilx" basins --certify --n 1000 2> "$tmp/e.txt"
check "too large exit 2" [ $? = 2 ]
check "too large message" grep -q "too large" "$tmp/e.txt"

# orbit --certify, long run near the separating curve: direct alone is undecided,
# auto (and lohner) certify the fall onto the left source
"$foilx" orbit --x0 2.5 --y0 -3.8666666666666667 --certify --valid-method direct > "$tmp/o1.txt"
check "direct undecided exit 1" [ $? = 1 ]
"$foilx" orbit --x0 2.5 --y0 -3.8666666666666667 --certify > "$tmp/o2.txt"
check "auto exit 0" [ $? = 0 ]
check "auto falls-left" grep -q "^outcome: falls-left (certified)" "$tmp/o2.txt"
check "auto used lohner" grep -q "lohner method" "$tmp/o2.txt"
"$foilx" orbit --x0 1/2 --y0 1 --certify --valid-method lohner --json > "$tmp/o3.json"
check "lohner json" grep -q '"method": "lohner"' "$tmp/o3.json"
exit $fail
