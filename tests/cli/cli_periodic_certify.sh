#!/bin/sh
# foilx periodic --certify: the Lyapunov orbit through y = 1.8 and the
# mirror-symmetric orbit through y = 3 proven (exit 0) with their least periods, their turning points
# inside the brackets traced independently by foilx boundary, the tube CSV,
# JSON, a refused proof (exit 1, no CSV) and bad input (exit 2, no output).
foilx=$1
. "$2/tests/cli/lib.sh"

"$foilx" periodic --certify --y0 1.8 --csv "$tmp/t.csv" > "$tmp/a.txt"
check "y = 1.8 exit 0" [ $? = 0 ]
check "y = 1.8 proven" grep -q "^proven: a unique brake orbit" "$tmp/a.txt"
check "y = 1.8 least period" grep -q "^least period: proven (p != 0 on (0, tau): " "$tmp/a.txt"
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
check "y = 3 least period" grep -q '"least_period": true, "least_reason": null' "$tmp/m.json"
check "y = 3 axis crossing" grep -q '"axis_crossing": {"x": "0.822' "$tmp/m.json"
check "y = 3 boundary" grep -q '"contains_turning_point": true' "$tmp/m.json"

# the Lyapunov orbit is not mirror-symmetric: refused, exit 1, no CSV
"$foilx" periodic --certify --y0 1.8 --x0 1.4421984615525 --kind mirror --csv "$tmp/n.csv" > "$tmp/n.txt"
check "wrong kind exit 1" [ $? = 1 ]
check "wrong kind reason" grep -q "^NOT PROVEN: " "$tmp/n.txt"
check "no csv when not proven" [ ! -e "$tmp/n.csv" ]

# bad input: exit 2, one line naming the value, no output, no file
bad "certify y0 not rational" "'abc'" periodic --certify --y0 abc --csv e.csv
bad "certify prec out of range" "--prec 32" periodic --certify --y0 1.8 --prec 32 --csv e.csv
bad "certify unknown kind" "'loop'" periodic --certify --y0 1.8 --kind loop --csv e.csv
bad "certify with a figure" "--out" periodic --certify --y0 1.8 --out o.png --csv e.csv
bad "certify without y0" "--y0" periodic --certify --x0 1 --csv e.csv
exit $fail
