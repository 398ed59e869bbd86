# Shared by the CLI test scripts: . "$2/tests/cli/lib.sh" after foilx=$1.
# check DESC CMD...: runs CMD, records a failure with DESC.
# bad DESC WORD ARGS...: foilx ARGS run in an empty folder ($tmp/bad) must exit 2 with
# one line on stderr naming WORD, nothing on stdout and no file left.
set -u
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { _cd=$1; shift; if "$@"; then :; else echo "FAIL: $_cd" >&2; fail=1; fi; }
bad() {
    _d=$1; _word=$2; shift 2
    rm -rf "$tmp/bad" && mkdir "$tmp/bad"
    (cd "$tmp/bad" && "$foilx" "$@" > ../bad.out 2> ../bad.err); _st=$?
    check "$_d: exit 2 (got $_st)" [ $_st = 2 ]
    check "$_d: one line on stderr" [ "$(wc -l < "$tmp/bad.err")" = 1 ]
    check "$_d: names '$_word' ($(head -c 200 "$tmp/bad.err"))" grep -q -- "$_word" "$tmp/bad.err"
    check "$_d: nothing on stdout" [ ! -s "$tmp/bad.out" ]
    _left=$(ls -A "$tmp/bad" | head -1)
    check "$_d: no file left ($_left)" [ -z "$_left" ]
    rm -rf "$tmp/bad" "$tmp/bad.out" "$tmp/bad.err"
}
