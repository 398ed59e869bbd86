#!/bin/sh
# foilx dipole: orbit, no fixed point at k = 0, r(k) figure and CSV, bad input.
F="$1"
T=$(mktemp -d /tmp/foilx_cli_dip_XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0
check_bad() {
    out="$1"; shift
    "$F" dipole "$@" >"$T/out" 2>"$T/err"
    st=$?
    if [ $st -ne 2 ] || [ "$(wc -l <"$T/err")" -ne 1 ] || { [ -n "$out" ] && [ -e "$out" ]; }; then
        echo "FAIL: dipole $* -> status $st, stderr:"; cat "$T/err"; fail=1
    fi
}
check_bad "$T/a.svg" --k -1:1 --out "$T/a.svg"
check_bad "$T/b.svg" --k 0:2 --out "$T/b.svg"
check_bad "$T/c.svg" --k 3:1 --out "$T/c.svg"
check_bad "" --M 0 --k 1
check_bad "" --M x --k 1
check_bad "" --k abc
check_bad "$T/d.txt" --k 1:2 --out "$T/d.txt"
"$F" dipole --M 1 --k 1 >"$T/o" || { echo "FAIL: k=1"; fail=1; }
grep -q '  r = 1.88499567210288' "$T/o" || { echo "FAIL: r(k=1)"; cat "$T/o"; fail=1; }
grep -q 'saddle (unstable)' "$T/o" || { echo "FAIL: type"; fail=1; }
"$F" dipole --M 1 --k 0 >"$T/o" || { echo "FAIL: k=0"; fail=1; }
grep -q 'no fixed point (proven)' "$T/o" || { echo "FAIL: k=0 text"; cat "$T/o"; fail=1; }
"$F" dipole --M 1 --k 0.1:10 --out "$T/rk.svg" >/dev/null || { echo "FAIL: figure"; fail=1; }
head -c 5 "$T/rk.svg" | grep -q '<?xml' || { echo "FAIL: svg"; fail=1; }
"$F" dipole --M 1 --k 1:2 --points 3 --out "$T/rk.csv" >/dev/null || { echo "FAIL: csv"; fail=1; }
[ "$(wc -l <"$T/rk.csv")" -eq 5 ] || { echo "FAIL: csv rows"; fail=1; }
"$F" dipole --k 1 --format json | grep -q '"status": "certified"' || { echo "FAIL: json"; fail=1; }
[ $fail -eq 0 ] && echo "cli_cont_dipole: PASS"
exit $fail
