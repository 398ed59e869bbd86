#!/bin/sh
# foilx continue: outputs and bad input (one line on stderr, exit 2, no files).
F="$1"
T=$(mktemp -d /tmp/foilx_cli_cont_XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0
check_bad() {
    "$F" continue "$@" --out "$T/bad" >"$T/out" 2>"$T/err"
    st=$?
    if [ $st -ne 2 ] || [ "$(wc -l <"$T/err")" -ne 1 ] || [ -e "$T/bad.csv" ] || [ -e "$T/bad.json" ]; then
        echo "FAIL: continue $* -> status $st, stderr:"; cat "$T/err"; fail=1
    fi
}
check_bad --a 3:1
check_bad --a 2:2
check_bad --a x:3
check_bad --a 1
check_bad --a 0:2
check_bad --q1 0 --q2 0 --a 1:2
check_bad --param q1 --q1 -1:1 --q2 0
check_bad --param b
check_bad --q1 abc
"$F" continue --q1 1 --q2 1 --a 1.01:3 --out "$T/c" >"$T/out" 2>"$T/err" || { echo "FAIL: run"; cat "$T/err"; fail=1; }
[ -s "$T/c.csv" ] && [ -s "$T/c.json" ] || { echo "FAIL: missing outputs"; fail=1; }
head -1 "$T/c.csv" | grep -q '^branch,index,a,x,y,U' || { echo "FAIL: csv header"; fail=1; }
grep -q '"kind": "pitchfork-y"' "$T/c.json" || { echo "FAIL: no pitchfork in json"; fail=1; }
grep -q 'fold *a = 1.41421356237309' "$T/out" || { echo "FAIL: fold at sqrt 2 not printed"; cat "$T/out"; fail=1; }
"$F" continue --help >/dev/null || { echo "FAIL: --help"; fail=1; }
"$F" continue --param q1 --q1 1:6 --q2 1 --a 2 --format csv >"$T/q.csv" || { echo "FAIL: q1 run"; fail=1; }
head -1 "$T/q.csv" | grep -q '^branch,index,q1,' || { echo "FAIL: q1 header"; fail=1; }
# issue 9: ranges of a crossing a = R end every branch with a named reason well
# under the step limit (4000 per branch), with one contact event at a = R
# (the circles touch at the origin; certified value of the bifurcation table)
for c in "1 1 1" "1 -1 1" "5 1 1" "1 5 1" "-3 1 1" "2 -1 1" "5 1 3/2"; do
    set -- $c
    "$F" continue --q1 "$1" --q2 "$2" --R "$3" --a 1/5:4 --out "$T/e" >"$T/out" 2>"$T/err" \
        || { echo "FAIL: q1=$1 q2=$2 R=$3 run"; cat "$T/err"; fail=1; continue; }
    bad=$(grep -E '^  branch' "$T/out" | grep -vE 'ends: (range-end|contact|escape|pitchfork-y|pitchfork-x)$')
    [ -z "$bad" ] || { echo "FAIL: q1=$1 q2=$2 R=$3 unnamed end: $bad"; fail=1; }
    big=$(grep -E '^  branch' "$T/out" | awk '$3 + 0 >= 1000')
    [ -z "$big" ] || { echo "FAIL: q1=$1 q2=$2 R=$3 long branch: $big"; fail=1; }
    n=$(grep -c '"kind": "contact"' "$T/e.json")
    [ "$n" -eq 1 ] || { echo "FAIL: q1=$1 q2=$2 R=$3: $n contact events"; fail=1; }
    grep '"kind": "contact"' "$T/e.json" | awk -v R="$3" '
        { R2 = R; if (R ~ /\//) { split(R, f, "/"); R2 = f[1] / f[2] }
          match($0, /"a": [^,]*/); a = substr($0, RSTART + 5, RLENGTH - 5) + 0
          match($0, /"a_end": [^,]*/); e = substr($0, RSTART + 9, RLENGTH - 9) + 0
          d = a - R2; if (d < 0) d = -d; de = e - R2; if (de < 0) de = -de
          if ($0 !~ /"circle": "both"/ || d > 1e-7 * R2 || de > 1e-8 * R2) { print "FAIL: contact " $0; exit 1 } }' \
        || fail=1
done
# escape: the far equilibria run to infinity as q2 -> -q1 (four events, no stall,
# no branch of 1000 points: before the fix they took 1115-3139)
"$F" continue --param q2 --q1 2 --q2=-3:-1 --a 2 >"$T/out" 2>"$T/err" || { echo "FAIL: escape run"; cat "$T/err"; fail=1; }
[ "$(grep -c '^  escape ' "$T/out")" -eq 4 ] && ! grep -q 'stalled' "$T/out" \
    || { echo "FAIL: escape events"; cat "$T/out"; fail=1; }
big=$(grep -E '^  branch' "$T/out" | awk '$3 + 0 >= 1000')
[ -z "$big" ] || { echo "FAIL: escape run, long branch: $big"; fail=1; }
[ $fail -eq 0 ] && echo "cli_cont_continue: PASS"
exit $fail
