#!/bin/sh
# Dynamics commands on good input: the outcome and drift of a known orbit,
# every figure command writes its image and the CSV beside it, and an
# interrupted long job (SIGINT) leaves no output at all.
set -u
foilx=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { d=$1; shift; if "$@"; then :; else echo "FAIL: $d" >&2; fail=1; fi; }
png() { [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ]; }

# A rest start between the sources of (2.1) falls onto the strong left source.
"$foilx" orbit --x0 0 --y0 1/2 --out "$tmp/o.svg" > "$tmp/o.txt"; check "orbit exit" [ $? = 0 ]
check "orbit outcome" grep -q "^outcome: falls-left" "$tmp/o.txt"
d=$(sed -n 's/^relative energy drift: //p' "$tmp/o.txt")
check "orbit drift $d < 1e-9" awk -v d="$d" 'BEGIN { exit !(d + 0 < 1e-9) }'
t=$(sed -n 's/^event time: //p' "$tmp/o.txt")
check "orbit event time $t near 3.2417" awk -v t="$t" 'BEGIN { exit !(t > 3.24 && t < 3.243) }'
check "orbit svg" grep -q "<svg" "$tmp/o.svg"
check "orbit csv beside" grep -q "^t,x,y,px,py,H" "$tmp/o.csv"
"$foilx" orbit --x0 1 --y0 -30 --py0 4 --csv - > "$tmp/c.csv" 2> "$tmp/s.txt"
check "orbit escapes" grep -q "^outcome: escapes" "$tmp/s.txt"
check "orbit csv on stdout" grep -q "^t,x,y" "$tmp/c.csv"

"$foilx" basins --n 40 --out "$tmp/b.png" --grid "$tmp/b.bin" > "$tmp/b.txt"; check "basins exit" [ $? = 0 ]
check "basins png" png "$tmp/b.png"
check "basins csv" grep -q "^i,j,x,y,label,t,integrated" "$tmp/b.csv"
check "basins csv rows" [ "$(grep -c '^[0-9]' "$tmp/b.csv")" = 1600 ]
check "basins binary header" [ "$(head -1 "$tmp/b.bin")" = "FOILX-BASINS 1" ]
check "basins no escape at p = 0" grep -q "escapes 0," "$tmp/b.txt"

"$foilx" scatter --n 41 --E 1,2 --out "$tmp/s.png" --out-b1 "$tmp/s1.pdf" > "$tmp/s.txt"; check "scatter exit" [ $? = 0 ]
check "scatter png" png "$tmp/s.png"
check "scatter pdf" [ "$(head -c 4 "$tmp/s1.pdf")" = "%PDF" ]
check "scatter csv" [ "$(grep -c '^[12],' "$tmp/s.csv")" = 82 ]
check "scatter fall ranges" grep -q "b0 ranges that fall: \[" "$tmp/s.txt"

"$foilx" portrait --line --n 100 --out "$tmp/p.png" > "$tmp/p.txt"; check "portrait exit" [ $? = 0 ]
check "portrait fixed point" grep -q "x\* = 0.79648596367" "$tmp/p.txt"
check "portrait csv" [ -s "$tmp/p.csv" ]
"$foilx" portrait --dipole --n 80 --out "$tmp/d.png" > "$tmp/d.txt"; check "dipole exit" [ $? = 0 ]
check "dipole k = 0 none" grep -q "k = 0: certified: no fixed point" "$tmp/d.txt"
check "dipole k = 1 one" grep -q "k = 1: certified: exactly one fixed point" "$tmp/d.txt"
"$foilx" hill --n 60 --out "$tmp/h.png" > "$tmp/h.txt"; check "hill exit" [ $? = 0 ]
check "hill energies" [ "$(grep -c '^E[0-9]' "$tmp/h.txt")" -ge 3 ]
check "hill csv" [ -s "$tmp/h.csv" ]
"$foilx" surface --n 30 --out "$tmp/u.png" > /dev/null; check "surface exit" [ $? = 0 ]
check "surface csv" [ -s "$tmp/u.csv" ]
"$foilx" streamlines --q1 1 --q2 1 --xc 0 --yc 0 --out "$tmp/f.png" > "$tmp/f.txt"; check "streamlines exit" [ $? = 0 ]
v=$(sed -n 's/^boundary is a streamline: max |u.n| \/ max |u| on |z - zc| = R: //p' "$tmp/f.txt")
check "boundary normal velocity $v < 1e-12" awk -v v="$v" 'BEGIN { exit !(v + 0 < 1e-12) }'

# Interrupt a long job: nothing may be left behind.
mkdir "$tmp/int"
"$foilx" basins --n 3000 --stride 1 --out "$tmp/int/big.png" --grid "$tmp/int/big.bin" > /dev/null 2>&1 &
pid=$!
sleep 1
kill -INT $pid
wait $pid; st=$?
check "interrupted exit 130 (got $st)" [ $st = 130 ]
check "interrupted: no file left ($(ls "$tmp/int"))" [ -z "$(ls "$tmp/int")" ]

if [ $fail = 0 ]; then echo "cli_dyn_outputs: PASS"; else echo "cli_dyn_outputs: FAIL"; fi
exit $fail
