# Shared by the CLI test scripts: . "$2/tests/cli/lib.sh" after foilx=$1.
# check DESC CMD...: runs CMD, records a failure with DESC.
# bad DESC WORD ARGS...: foilx ARGS run in an empty folder must exit 2 with
# one line on stderr naming WORD, nothing on stdout and no file left.
set -u
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { _d=$1; shift; if "$@"; then :; else echo "FAIL: $_d" >&2; fail=1; fi; }
bad() {
    _d=$1; _word=$2; shift 2
    (cd "$tmp" && "$foilx" "$@" > out.txt 2> err.txt); _st=$?
    check "$_d: exit 2 (got $_st)" [ $_st = 2 ]
    check "$_d: one line on stderr" [ "$(wc -l < "$tmp/err.txt")" = 1 ]
    check "$_d: names '$_word' ($(head -c 200 "$tmp/err.txt"))" grep -q -- "$_word" "$tmp/err.txt"
    check "$_d: nothing on stdout" [ ! -s "$tmp/out.txt" ]
    _left=$(ls "$tmp" | grep -v -e '^out.txt$' -e '^err.txt$' | head -1)
    check "$_d: no file left ($_left)" [ -z "$_left" ]
    rm -f "$tmp/out.txt" "$tmp/err.txt"
}
