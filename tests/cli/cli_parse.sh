#!/bin/sh
# Numbers and messages (issue 9): every numeric option goes through the exact
# rational parser with one rule (no cut comma-list items, no hexadecimal or
# blanks, doubles refused only outside the normal range), values are echoed
# escaped and shortened, "too long" is told from "not a rational", and
# reports carry the parameters uncut.
set -u
foilx=$1
case $foilx in /*) ;; *) foilx=$(pwd)/$foilx ;; esac
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { _d=$1; shift; if "$@"; then :; else echo "FAIL: $_d" >&2; fail=1; fi; }
lines() { wc -l < "$1" | tr -d ' '; }
# runs in $tmp; status in $st, stderr in $tmp/err
run() { (cd "$tmp" && "$foilx" "$@" > "$tmp/out" 2> "$tmp/err"); st=$?; }
bad() {
    d=$1; word=$2; shift 2
    run "$@"
    check "$d: exit 2 (got $st)" [ $st = 2 ]
    check "$d: one line ($(lines "$tmp/err"))" [ "$(lines "$tmp/err")" = 1 ]
    check "$d: says '$word'" grep -q -- "$word" "$tmp/err"
    check "$d: short line" [ "$(wc -c < "$tmp/err")" -lt 300 ]
}
ones130=$(printf '1%.0s' $(seq 1 130))
zeros70=$(printf '0%.0s' $(seq 1 70))

# comma-list items are parsed whole
bad "scatter --E 130 digits/0" "is not a rational" scatter --E "$ones130/0" --n 5 --out s.png
bad "scatter --E 2,130 digits/0" "is not a rational" scatter --E "2,$ones130/0" --n 5 --out s.png
bad "hill --E 130 digits/0" "is not a rational" hill --E "-1,$ones130/0" --out h.png
bad "portrait --k 130 digits/0" "is not a rational" portrait --dipole --k "1,$ones130/0" --out p.png
bad "surface --a-list empty item" "is not a rational" surface --a-list "2,,3" --out s.png
run surface --n 8 --out s.svg --a-list "2.${zeros70}1"
check "surface --a-list 2.<70 zeros>1: exit 0 (got $st)" [ $st = 0 ]
check "surface --a-list: a kept whole" grep -q "a = 2.${zeros70}1:" "$tmp/out"
rm -f "$tmp/s.svg" "$tmp/s.csv"

# one exact parser, one rule
bad "--digits 0x10" "is not a rational" equilibria --digits 0x10
bad "--digits ' 2'" "is not a rational" equilibria --digits " 2"
bad "--digits 2.5" "not an integer" equilibria --digits 2.5
bad "--n 1e400 (integer out of range)" "out of range" surface --n 1e400 --out s.png
bad "--tmax 0x10" "is not a rational" orbit --x0 0 --y0 1 --tmax 0x10
bad "--x0 ' 1'" "is not a rational" orbit --x0 " 1" --y0 1
bad "--clip 1e-400" "too small" surface --clip 1e-400 --out s.png
bad "--tmax 1e400" "too large" orbit --x0 0 --y0 1 --tmax 1e400
bad "--x 1e-400:1" "too small" basins --x 1e-400:1 --out b.png
run equilibria --digits 2e1 --format json
check "--digits 2e1 is the integer 20" grep -q '"digits": 20' "$tmp/out"
run orbit --x0 0 --y0 1 --tmax 1/2 --epsabs 0
check "--epsabs 0 (exact zero) accepted: exit 0 or 1 (got $st)" [ $st -le 1 ]
run orbit --x0 0 --y0 1 --tmax 1/1000
check "undecided orbit (tmax reached): exit 1 (got $st)" [ $st = 1 ]
check "undecided orbit: says undecided" grep -q "outcome: undecided" "$tmp/out"

# values echoed escaped and shortened; too long told apart
bad "--q2 newline" '2\\n' equilibria --q2 "$(printf '2\nx')"
bad "--q2 control byte" '\\x01' equilibria --q2 "$(printf '2\001')"
bad "--q2 non-UTF-8" '\\xFF' equilibria --q2 "$(printf '2\377')"
bad "unknown option with newline" "unknown option" equilibria "$(printf -- '--bo\ngus')"
long=$(printf '7%.0s' $(seq 1 5000))
bad "--a 5000 digits" "too long" equilibria --a "$long"
check "--a 5000 digits: length shown" grep -q "(5000 characters)" "$tmp/err"
bad "--a 300 characters, not a number" "is not a rational" equilibria --a "$(printf 'x%.0s' $(seq 1 300))"
check "--a 300 characters: shortened" grep -q "(300 characters)" "$tmp/err"

# reports and JSON keep the parameters whole
a="2.${zeros70}1"
run equilibria --a "$a" --format json
check "equilibria JSON parameters uncut" grep -q "\"a\": \"$a\"" "$tmp/out"
run system --a "$a" --format json
check "system JSON parameters uncut" grep -q "\"a\": \"$a\"" "$tmp/out"
run eval --a "$a" --x 0 --y 1
check "eval report parameters uncut" grep -q "a=$a " "$tmp/out"

if [ $fail = 0 ]; then echo "cli_parse: PASS"; else echo "cli_parse: FAIL"; fi
exit $fail
