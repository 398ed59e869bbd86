#!/bin/sh
# The error contract of every command listed by 'foilx --help' (notes/cli.md):
# bad input is one line on stderr (no help dump; usage errors point at
# 'foilx CMD --help'), exit status 2, nothing on standard output and no file
# written, not even a temporary one.
set -u
foilx=$1
case $foilx in /*) ;; *) foilx=$(pwd)/$foilx ;; esac
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { _d=$1; shift; if "$@"; then :; else echo "FAIL: $_d" >&2; fail=1; fi; }
mkdir "$tmp/w"
bad() {
    d=$1; shift
    (cd "$tmp/w" && "$foilx" "$@" > "$tmp/out" 2> "$tmp/err"); st=$?
    check "$d: exit 2 (got $st)" [ $st = 2 ]
    check "$d: one line on stderr (got $(wc -l < "$tmp/err"))" [ "$(wc -l < "$tmp/err")" = 1 ]
    check "$d: nothing on stdout" [ ! -s "$tmp/out" ]
    left=$(ls -A "$tmp/w" | head -1)
    check "$d: no file left ($left)" [ -z "$left" ]
    rm -rf "$tmp/w" && mkdir "$tmp/w"
}
# the extension an output of each command needs
out_for() {
    case $1 in
        diagram|orbit|portrait|hill|surface|streamlines|basins|scatter) echo /nonexistent-foilx/f.png ;;
        *) echo /nonexistent-foilx/f.txt ;;
    esac
}

"$foilx" --help > "$tmp/help"
cmds=$(sed -n 's/^  \([a-z]*\) .*/\1/p' "$tmp/help")
check "commands listed" [ -n "$cmds" ]
for c in $cmds; do
    "$foilx" "$c" --help > "$tmp/chelp"
    first=$(grep -o '^  --[a-z0-9-]* [A-Z]' "$tmp/chelp" | head -1 | sed 's/^  --\([a-z0-9-]*\) .*/\1/')
    bad "$c --bogus" "$c" --bogus
    (cd "$tmp/w" && "$foilx" "$c" --bogus 2>&1 >/dev/null | grep -q "try 'foilx $c --help'")
    check "$c --bogus: says try 'foilx $c --help'" [ $? = 0 ]
    bad "$c stray" "$c" stray
    bad "$c --$first (no value)" "$c" "--$first"
    bad "$c --$first given twice" "$c" "--$first" 1 "--$first" 1
    if grep -q '^  --q2 ' "$tmp/chelp"; then
        bad "$c --q2 newline" "$c" --q2 "$(printf '2\nx')"
        bad "$c --q2 0x10" "$c" --q2 0x10
        bad "$c --q2 ' 2'" "$c" --q2 " 2"
        bad "$c --q2 too long" "$c" --q2 "$(printf '1%.0s' $(seq 1 4100))"
        bad "$c --q2 1/0" "$c" --q2 1/0
    fi
    if grep -q '^  --out ' "$tmp/chelp"; then
        o=$(out_for "$c")
        case $c in
            dipole) bad "$c --out uncreatable" "$c" --k 1:2 --out /nonexistent-foilx/r.csv ;;
            reproduce) bad "$c --out uncreatable" "$c" --out /proc/foilx-cannot-be/out ;;
            *) bad "$c --out uncreatable" "$c" --out "$o" ;;
        esac
        bad "$c --out ''" "$c" --out ""
    fi
done
bad "audit --format nope" audit --format nope
bad "reproduce --only nope" reproduce --only nope
bad "dipole --k 0x1" dipole --k 0x1
bad "orbit --tmax 1e400" orbit --x0 0 --y0 1 --tmax 1e400
bad "equilibria --digits 2.5" equilibria --digits 2.5
bad "equilibria --digits 1e400" equilibria --digits 1e400
"$foilx" nosuch > "$tmp/out" 2> "$tmp/err"; st=$?
check "unknown command: exit 2" [ $st = 2 ]
check "unknown command: one line" [ "$(wc -l < "$tmp/err")" = 1 ]
"$foilx" > "$tmp/out" 2> "$tmp/err"; st=$?
check "no command: exit 2" [ $st = 2 ]
check "no command: one line" [ "$(wc -l < "$tmp/err")" = 1 ]

if [ $fail = 0 ]; then echo "cli_contract: PASS"; else echo "cli_contract: FAIL"; fi
exit $fail
