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
[ $fail -eq 0 ] && echo "cli_cont_continue: PASS"
exit $fail
