#!/bin/sh
# foilx periodic --certify: the Lyapunov orbit through y = 1.8 and the
# mirror-symmetric orbit through y = 3 proven (exit 0), their turning points
# inside the brackets traced independently by foilx boundary, the tube CSV,
# JSON, a refused proof (exit 1, no CSV) and bad input (exit 2, no output).
set -u
foilx=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { d=$1; shift; if "$@"; then :; else echo "FAIL: $d" >&2; fail=1; fi; }

"$foilx" periodic --certify --y0 1.8 --csv "$tmp/t.csv" > "$tmp/a.txt"
check "y = 1.8 exit 0" [ $? = 0 ]
check "y = 1.8 proven" grep -q "^proven: a unique brake orbit" "$tmp/a.txt"
check "y = 1.8 own bracket" grep -q "the bracket contains the certified x0" "$tmp/a.txt"
check "tube header" grep -q "^step,t0,t1,x,x_rad,y,y_rad,px,px_rad,py,py_rad$" "$tmp/t.csv"
n=$(grep -c '^[0-9]' "$tmp/t.csv")
check "tube rows ($n)" grep -q "tube: $n step enclosures" "$tmp/a.txt"
# the steps are contiguous: t0 of each row is t1 of the previous one
check "tube contiguous" awk -F, '/^[0-9]/ { if (NR > 0 && seen && $2 != last) bad = 1; last = $3; seen = 1 } END { exit bad }' "$tmp/t.csv"
# x0 = m +/- r against foilx boundary's bracket [x_lo, x_hi] on the same line
m=$(sed -n 's/^  x0 = \([^ ]*\) +\/- \(.*\)$/\1/p' "$tmp/a.txt")
r=$(sed -n 's/^  x0 = \([^ ]*\) +\/- \(.*\)$/\2/p' "$tmp/a.txt")
"$foilx" boundary --y 1.8 --tol 1e-11 --format csv > "$tmp/b.csv"
check "boundary bracket contains the certified x0 ($m +/- $r)" awk -F, -v m="$m" -v r="$r" \
    '/^0,/ { ok = ($6 <= m + r && m - r <= $8) } END { exit !ok }' "$tmp/b.csv"
# the other turning point (x, y) against foilx boundary on the line through its y
x2=$(sed -n 's/^  x = \([^ ]*\) +\/- \(.*\)$/\1/p' "$tmp/a.txt")
y2=$(sed -n 's/^  y = \([^ ]*\) +\/- \(.*\)$/\1/p' "$tmp/a.txt")
"$foilx" boundary --y "$y2" --tol 1e-11 --format csv > "$tmp/b2.csv"
check "second turning point ($x2, $y2) within 1e-9 of the boundary" awk -F, -v m="$x2" \
    '/^0,/ { d = $4 - m; if (d < 0) d = -d; ok = d < 1e-9 } END { exit !ok }' "$tmp/b2.csv"

"$foilx" periodic --certify --y0 3 --json > "$tmp/m.json"
check "y = 3 exit 0" [ $? = 0 ]
check "y = 3 mirror certified" grep -q '"certified": true, "kind": "mirror"' "$tmp/m.json"
check "y = 3 axis crossing" grep -q '"axis_crossing": {"x": "0.822' "$tmp/m.json"
check "y = 3 boundary" grep -q '"contains_turning_point": true' "$tmp/m.json"

# the Lyapunov orbit is not mirror-symmetric: refused, exit 1, no CSV
"$foilx" periodic --certify --y0 1.8 --x0 1.4421984615525 --kind mirror --csv "$tmp/n.csv" > "$tmp/n.txt"
check "wrong kind exit 1" [ $? = 1 ]
check "wrong kind reason" grep -q "^NOT PROVEN: " "$tmp/n.txt"
check "no csv when not proven" [ ! -e "$tmp/n.csv" ]

# bad input: exit 2, one line, no output
for args in "--y0 abc" "--y0 1.8 --prec 32" "--y0 1.8 --kind loop" "--y0 1.8 --out $tmp/o.png" "--x0 1"; do
    "$foilx" periodic --certify $args --csv "$tmp/e.csv" > "$tmp/e.txt" 2> "$tmp/e.err"
    check "bad input ($args) exit 2" [ $? = 2 ]
    check "bad input ($args) one line" [ "$(wc -l < "$tmp/e.err")" = 1 ]
    check "bad input ($args) no output" [ ! -s "$tmp/e.txt" ]
    check "bad input ($args) no csv" [ ! -e "$tmp/e.csv" ]
done
exit $fail
