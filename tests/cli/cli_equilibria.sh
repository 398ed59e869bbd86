#!/bin/sh
# foilx equilibria from the command line: counts of section 2.1 (q1 = q2: 1, 5 or 3
# equilibria; none for a <= R), section 2.2, the JSON contract's fields, every
# output format, and bad input (exit 2, one line, no partial file).
set -u
foilx=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() { # description, condition command...
    d=$1; shift
    if "$@"; then :; else echo "FAIL: $d" >&2; fail=1; fi
}

count_of() { # json file -> value of "count"
    sed -n 's/^  "count": \([0-9]*\),$/\1/p' "$1"
}

# section 2.1, R = 1: a <= R none; R < a <= sqrt 2: 1; sqrt 2 < a < sqrt(1 + sqrt 2): 5; beyond: 3
for case in "0.9 0" "1 0" "1.2 1" "1.414 1" "1.4143 5" "1.4242 5" "1.5 5" "1.55 5" "1.554 3" "2 3" "7/2 3"; do
    set -- $case
    "$foilx" equilibria --q1 1 --q2 1 --a "$1" --format json > "$tmp/eq.json"
    st=$?
    check "q1=q2 a=$1 exit status $st" [ "$st" = 0 ]
    check "q1=q2 a=$1 count $(count_of "$tmp/eq.json") != $2" [ "$(count_of "$tmp/eq.json")" = "$2" ]
    check "q1=q2 a=$1 certified" grep -q '"status": "certified"' "$tmp/eq.json"
done

# section 2.2: q1 = -q2: only the origin, a saddle, for a > R
"$foilx" equilibria --q1 1 --q2 -1 --a 2 --format json > "$tmp/eq.json"
check "q1=-q2 count" [ "$(count_of "$tmp/eq.json")" = 1 ]
check "q1=-q2 saddle" grep -q '"potential_type": "saddle"' "$tmp/eq.json"
check "q1=-q2 at origin" grep -q '"x": "0", "y": "0"' "$tmp/eq.json"

# the JSON contract
"$foilx" equilibria --format json --all > "$tmp/eq.json"
for field in '"status"' '"count"' '"parameters": {"a": "2", "q1": "5", "q2": "1"' '"equilibria"' '"x"' '"y"' \
             '"x_radius"' '"y_radius"' '"U"' '"potential_type"' '"phase_type"' '"eigenvalues"' '"excluded"'; do
    check "json field $field" grep -q "$field" "$tmp/eq.json"
done
"$foilx" equilibria --a 1.43 --q1 1 --q2 1 --format json > "$tmp/eq.json"
check "decimal given as written" grep -q '"a": "1.43"' "$tmp/eq.json"
check "decimal read exactly" grep -q '"a": "143/100"' "$tmp/eq.json"

# the other formats
"$foilx" equilibria > "$tmp/eq.txt"
check "text status" grep -q '^# status: certified' "$tmp/eq.txt"
check "text says exact" grep -q 'exact rationals' "$tmp/eq.txt"
"$foilx" equilibria --format csv > "$tmp/eq.csv"
check "csv header" grep -q '^kind,x,y,x_radius,y_radius,U,potential_type,phase_type' "$tmp/eq.csv"
"$foilx" equilibria --format latex > "$tmp/eq.tex"
check "latex tabular" grep -q 'begin{tabular}' "$tmp/eq.tex"
"$foilx" equilibria --digits 30 --q1 1 --q2 1 --a 2 --format json > "$tmp/eq.json"
check "30 digits" grep -q '"y": "[-]*1.[0-9]\{29\}' "$tmp/eq.json"

# bad input: exit 2, one line on stderr naming the value, no output file
for bad in "--a 0" "--a -1" "--a 2x" "--R 0" "--rho -1" "--m -1" "--q1 0 --q2 0" "--digits 0" \
           "--format xml" "--a"; do
    rm -f "$tmp/out.json"
    "$foilx" equilibria $bad --out "$tmp/out.json" 2> "$tmp/err" > /dev/null
    st=$?
    check "bad input '$bad' exit $st" [ "$st" = 2 ]
    check "bad input '$bad' left a file" [ ! -e "$tmp/out.json" ]
    check "bad input '$bad' no message" [ -s "$tmp/err" ]
done
"$foilx" equilibria --a 2x 2> "$tmp/err"
check "one line naming the value" [ "$(wc -l < "$tmp/err")" = 1 ]
check "names the value" grep -q "2x" "$tmp/err"
"$foilx" equilibria --bogus 2> "$tmp/err"
check "unknown option exit 2" [ $? = 2 ]
check "unknown option: one line" [ "$(wc -l < "$tmp/err")" = 1 ]
check "unknown option: points at --help" grep -q "try 'foilx equilibria --help'" "$tmp/err"
check "no leftover temporary files" [ -z "$(ls -A "$tmp" | grep -e '\.tmp\.' -e '^\.foilx\.')" ]

if [ $fail = 0 ]; then echo "cli_equilibria: PASS"; else echo "cli_equilibria: FAIL"; fi
exit $fail
