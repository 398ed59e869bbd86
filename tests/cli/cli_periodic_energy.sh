#!/bin/sh
# foilx periodic --certify --E: the proof at a given energy. At an energy
# inside the energy ball of the line proof through y = 1.8 it finds the same
# orbit (x0 balls overlap, the y0 ball contains 1.8, the periods overlap);
# the mirror orbit through y = 3 from a guess; a small-amplitude orbit near
# the saddle x centre energy has period near 2 pi/omega; an energy beyond the
# computed family is refused (exit 1, reason, no CSV); bad input (exit 2).
foilx=$1
. "$2/tests/cli/lib.sh"

# field NAME FILE: the JSON string value of "NAME"
field() { sed -n "s/.*\"$1\": \"\([^\"]*\)\".*/\1/p" "$2" | head -1; }
# overlap M1 R1 M2 R2: the balls meet
overlap() { [ -n "$1" ] && [ -n "$2" ] && [ -n "$3" ] && [ -n "$4" ] || return 1; awk -v a="$1" -v r="$2" -v b="$3" -v s="$4" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= r + s) }'; }

"$foilx" periodic --certify --y0 1.8 --json > "$tmp/l.json"
check "line exit 0" [ $? = 0 ]
E=$(field energy "$tmp/l.json")
"$foilx" periodic --certify --E "$E" --json --csv "$tmp/t.csv" > "$tmp/e.json"
check "E = $E exit 0" [ $? = 0 ]
check "E mode certified" grep -q '"certified": true, "kind": "brake"' "$tmp/e.json"
check "E mode, energy given exactly" grep -q "\"mode\": \"energy\", \"E\": \"$E\"" "$tmp/e.json"
check "E mode, guess named heuristic" grep -q '"guess": {"heuristic": true, "source": "Lyapunov family' "$tmp/e.json"
check "x0 balls overlap" overlap "$(field x0 "$tmp/e.json")" "$(field x0_radius "$tmp/e.json")" \
    "$(field x0 "$tmp/l.json")" "$(field x0_radius "$tmp/l.json")"
check "y0 ball contains 1.8" overlap "$(field y0_ball "$tmp/e.json")" "$(field y0_ball_radius "$tmp/e.json")" 1.8 0
check "periods overlap" overlap "$(field period "$tmp/e.json")" "$(field period_radius "$tmp/e.json")" \
    "$(field period "$tmp/l.json")" "$(field period_radius "$tmp/l.json")"
check "tube CSV" grep -q "^step,t0,t1,x,x_rad,y,y_rad,px,px_rad,py,py_rad$" "$tmp/t.csv"

# an exact rational energy at 64 and 128 bits: the balls overlap, 128 bits much narrower
"$foilx" periodic --certify --E -7/40 --json > "$tmp/q64.json"
check "E = -7/40, 64 bits exit 0" [ $? = 0 ]
"$foilx" periodic --certify --E -7/40 --prec 128 --json > "$tmp/q128.json"
check "E = -7/40, 128 bits exit 0" [ $? = 0 ]
for f in x0 y0_ball period; do
    check "-7/40: $f at 64 and 128 bits overlap" overlap "$(field $f "$tmp/q64.json")" "$(field ${f}_radius "$tmp/q64.json")" \
        "$(field $f "$tmp/q128.json")" "$(field ${f}_radius "$tmp/q128.json")"
done
check "-7/40: 128-bit period radius below 1e-18" awk -v r="$(field period_radius "$tmp/q128.json")" 'BEGIN { exit !(r != "" && r + 0 < 1e-18) }'

# the mirror-symmetric orbit through y = 3, at its energy, from a rough guess
"$foilx" periodic --certify --y0 3 --json > "$tmp/l3.json"
E3=$(field energy "$tmp/l3.json")
"$foilx" periodic --certify --E "$E3" --x0 2.2726 --y0 3 --json > "$tmp/e3.json"
check "mirror at E = $E3 exit 0" [ $? = 0 ]
check "mirror at E certified" grep -q '"certified": true, "kind": "mirror"' "$tmp/e3.json"
check "mirror: periods overlap" overlap "$(field period "$tmp/e3.json")" "$(field period_radius "$tmp/e3.json")" \
    "$(field period "$tmp/l3.json")" "$(field period_radius "$tmp/l3.json")"

# small amplitude: E a little above the equilibrium's U, period near 2 pi/omega (T0 of the family)
"$foilx" periodic --members 1 --json > "$tmp/f.json"
T0=$(sed -n 's/.*"T0": \([^}]*\)}.*/\1/p' "$tmp/f.json")
U0=$(sed -n 's/.*"U": \([^,]*\),.*/\1/p' "$tmp/f.json")
Es=$(awk -v u="$U0" 'BEGIN { printf "%.12f", u + 2e-8 }')
"$foilx" periodic --certify --E "$Es" > "$tmp/s.txt"
check "small amplitude E = $Es exit 0" [ $? = 0 ]
Ts=$(sed -n 's/^  period = \([^ ]*\) .*/\1/p' "$tmp/s.txt")
check "small amplitude: period $Ts near 2 pi/omega = $T0" \
    awk -v t="$Ts" -v t0="$T0" 'BEGIN { d = t - t0; if (d < 0) d = -d; exit !(t0 > 0 && d < 1e-5 * t0) }'

# beyond the computed members: not proven, the reason, no CSV
"$foilx" periodic --certify --E -0.15 --members 20 --csv "$tmp/n.csv" > "$tmp/n.txt"
check "beyond the family exit 1" [ $? = 1 ]
check "beyond the family reason" grep -q "^NOT PROVEN: --E is above the energies" "$tmp/n.txt"
check "no csv when not proven" [ ! -e "$tmp/n.csv" ]

bad "E not rational" "'abc'" periodic --certify --E abc --csv e.csv
bad "E below the equilibrium" "--E -1" periodic --certify --E -1 --csv e.csv
bad "E with half a guess" "--y0" periodic --certify --E -0.17 --y0 1.8 --csv e.csv
bad "E mirror without a guess" "--kind mirror" periodic --certify --E -0.17 --kind mirror --csv e.csv
bad "E bad --eq" "--eq 1" periodic --certify --E -0.17 --eq 1 --csv e.csv
bad "neither y0 nor E" "--E" periodic --certify --csv e.csv
exit $fail
