#!/bin/sh
# The command line as a whole: help, version, unknown commands, foilx eval.
set -u
foilx=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { d=$1; shift; if "$@"; then :; else echo "FAIL: $d" >&2; fail=1; fi; }

"$foilx" --help > "$tmp/h"; check "--help exit 0" [ $? = 0 ]
check "--help lists eval" grep -q "eval" "$tmp/h"
"$foilx" --version > "$tmp/v"; check "--version" grep -q "^foilx [0-9]" "$tmp/v"
"$foilx" nosuch 2> "$tmp/e"; check "unknown command exit 2" [ $? = 2 ]
check "unknown command named" grep -q "nosuch" "$tmp/e"
"$foilx" 2> /dev/null; check "no command exit 2" [ $? = 2 ]
for c in $(sed -n 's/^  \([a-z]*\) .*/\1/p' "$tmp/h"); do
    "$foilx" "$c" --help > "$tmp/ch"; check "$c --help exit 0" [ $? = 0 ]
    check "$c --help usage" grep -q "Usage: foilx $c" "$tmp/ch"
done

# eval: U(0, 0) for q1 = q2 = 1, a = 2 is ln(225/256)/(4 pi) = -0.01027162465888522...
"$foilx" eval --q1 1 --q2 1 --a 2 --x 0 --y 0 --digits 20 > "$tmp/o"
check "eval exit" [ $? = 0 ]
check "eval U(0,0)" grep -q "^U     = -0.01027162465888522" "$tmp/o"
check "eval certified" grep -q "status: certified" "$tmp/o"
"$foilx" eval --x -2 --y 1/2 2> "$tmp/e"; check "eval inside disc exit 2" [ $? = 2 ]
check "eval inside disc one line" [ "$(wc -l < "$tmp/e")" = 1 ]
"$foilx" eval --x 0 2> "$tmp/e"; check "eval missing --y exit 2" [ $? = 2 ]

if [ $fail = 0 ]; then echo "cli_main: PASS"; else echo "cli_main: FAIL"; fi
exit $fail
