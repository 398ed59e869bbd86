#!/bin/sh
# foilx bifurcation and foilx diagram: output and bad input.
F="$1"
T=$(mktemp -d /tmp/foilx_cli_bif_XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0
bad() {
    out="$1"; shift
    "$F" "$@" >"$T/out" 2>"$T/err"
    st=$?
    if [ $st -ne 2 ] || [ "$(wc -l <"$T/err")" -ne 1 ] || { [ -n "$out" ] && [ -e "$out" ]; }; then
        echo "FAIL: $* -> status $st, stderr:"; cat "$T/err"; fail=1
    fi
}
bad "$T/b.txt" bifurcation --a-range 3:1 --out "$T/b.txt"
bad "$T/b.txt" bifurcation --a-range 2:2 --out "$T/b.txt"
bad "$T/b.txt" bifurcation --a-range -1:2 --out "$T/b.txt"
bad "$T/b.txt" bifurcation --q1 0 --q2 0 --out "$T/b.txt"
bad "$T/b.txt" bifurcation --q1 one --out "$T/b.txt"
bad "$T/b.txt" bifurcation --format xml --out "$T/b.txt"
bad "$T/d.svg" diagram --a 3:1 --out "$T/d.svg"
bad "$T/d.svg" diagram --q1 0 --q2 0 --a 1:2 --out "$T/d.svg"
bad "$T/d.gif" diagram --a 1:2 --out "$T/d.gif"
bad "" diagram --a 1:2
"$F" bifurcation --q1 1 --q2 1 >"$T/t" || { echo "FAIL: bifurcation q1=q2"; fail=1; }
grep -q '= Sqrt(2)$' "$T/t" || { echo "FAIL: sqrt 2 not found"; cat "$T/t"; fail=1; }
grep -q '= Sqrt(Add(1, Sqrt(2)))$' "$T/t" || { echo "FAIL: sqrt(1+sqrt 2) not found"; fail=1; }
grep -q 'lie on the axes: PROVEN' "$T/t" || { echo "FAIL: claim"; fail=1; }
grep -q 'a = 3/2 *5 equilibria' "$T/t" || { echo "FAIL: 5 at 3/2"; fail=1; }
bad "$T/b.txt" bifurcation --a-range x:inf --out "$T/b.txt"
bad "$T/b.txt" bifurcation --a-range -1:inf --out "$T/b.txt"
bad "$T/b.txt" bifurcation --a-range 1:infty --out "$T/b.txt"
# the default range is (0, inf), proven to reach infinity; the default text lists only the values
# where the count or the types change (3 for q1 = q2), --all every critical value
grep -q '^# range of a: (0, infinity)$' "$T/t" || { echo "FAIL: default range"; fail=1; }
grep -q '^last cell (c[0-9]*, inf), witness a = [0-9/]*: 3 equilibria (certified); to a -> infinity: proven' "$T/t" \
    || { echo "FAIL: last cell to infinity"; fail=1; }
[ "$(grep -c '^  c[0-9]* = ' "$T/t")" -eq 3 ] || { echo "FAIL: changing values"; grep '^  c' "$T/t"; fail=1; }
grep -q ' 1 equilibrium (1 on y = 0' "$T/t" || { echo "FAIL: 1 equilibrium"; fail=1; }
! grep -q ' 1 equilibria\| 1 on-axis equilibria' "$T/t" || { echo "FAIL: 1 equilibria"; fail=1; }
"$F" bifurcation --q1 1 --q2 1 --all >"$T/ta" || { echo "FAIL: --all"; fail=1; }
nall=$(grep -c '^  c[0-9]* = ' "$T/ta")
npot=$(grep -c 'nothing changes (a potential value only)' "$T/ta")
[ "$nall" -gt 3 ] && [ $((nall - npot)) -eq 3 ] || { echo "FAIL: --all lists $nall values, $npot potential"; fail=1; }
# a range beyond the last critical value: one cell, to infinity, same count
"$F" bifurcation --q1 1 --q2 1 --a-range 2:inf >"$T/t2" || { echo "FAIL: 2:inf"; fail=1; }
grep -q '^  (2, inf)  a = [0-9/]* *3 equilibria' "$T/t2" || { echo "FAIL: 2:inf cell"; cat "$T/t2"; fail=1; }
"$F" bifurcation --q1 1 --q2 1 --a-range 0:5 >"$T/t5" || { echo "FAIL: 0:5"; fail=1; }
grep -q '^  (c[0-9]*, 5)  a = ' "$T/t5" && ! grep -q 'infinity' "$T/t5" || { echo "FAIL: finite range"; fail=1; }
"$F" bifurcation --q1 5 --q2 1 --format json >"$T/j" || { echo "FAIL: json (5,1)"; fail=1; }
grep -q '"to_infinity": {"proven": true, "root_bound": "' "$T/j" || { echo "FAIL: json to_infinity"; fail=1; }
grep -q '"to": "inf"' "$T/j" || { echo "FAIL: json last cell"; fail=1; }
grep -q '"status": "certified"' "$T/j" || { echo "FAIL: (5,1) not certified"; fail=1; }
"$F" bifurcation --q1 1 --q2 1 --a-range 1:2 --format latex | grep -q 'begin{tabular}' || { echo "FAIL: latex"; fail=1; }
"$F" diagram --q1 1 --q2 1 --a 1.01:3 --out "$T/f.svg" >/dev/null || { echo "FAIL: diagram"; fail=1; }
head -c 5 "$T/f.svg" | grep -q '<?xml' || { echo "FAIL: svg"; fail=1; }
"$F" diagram --q1 5 --q2 1 --a 1.01:3 --out "$T/f.pdf" >/dev/null && head -c 4 "$T/f.pdf" | grep -q '%PDF' || { echo "FAIL: pdf"; fail=1; }
[ $fail -eq 0 ] && echo "cli_cont_bifurcation: PASS"
exit $fail
