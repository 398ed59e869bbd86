#!/bin/sh
# foilx audit: the committed notes/paper-audit.md is what `foilx audit --format markdown`
# generates now (fails when stale); text and JSON outputs; bad input.
F="$1"
SRC="$2"
T=$(mktemp -d /tmp/foilx_cli_audit_XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0
"$F" audit --format markdown >"$T/audit.md" 2>"$T/err" || { echo "FAIL: markdown run"; cat "$T/err"; fail=1; }
if ! cmp -s "$T/audit.md" "$SRC/notes/paper-audit.md"; then
    echo "FAIL: notes/paper-audit.md is stale; regenerate with: foilx audit --format markdown --out notes/paper-audit.md"
    diff "$SRC/notes/paper-audit.md" "$T/audit.md" | head -20
    fail=1
fi
"$F" audit >"$T/audit.txt" || { echo "FAIL: text run"; fail=1; }
grep -q '^\[disagrees\] 2-line-quintic' "$T/audit.txt" || { echo "FAIL: the quintic misprint is not reported"; fail=1; }
grep -q '^\[agrees after correcting an extraction loss\] 2.1-y-roots' "$T/audit.txt" || { echo "FAIL: extraction loss not reported"; fail=1; }
"$F" audit --format json --out "$T/audit.json" >"$T/out" || { echo "FAIL: json run"; fail=1; }
[ -s "$T/audit.json" ] && [ ! -s "$T/out" ] || { echo "FAIL: --out"; fail=1; }
if command -v python3 >/dev/null 2>&1; then
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['items']) > 30" "$T/audit.json" \
        || { echo "FAIL: JSON does not parse"; fail=1; }
fi
"$F" audit --help >/dev/null || { echo "FAIL: --help"; fail=1; }
"$F" audit --format pdf >"$T/out" 2>"$T/err"
st=$?
if [ $st -ne 2 ] || [ "$(wc -l <"$T/err")" -ne 1 ] || [ -s "$T/out" ]; then
    echo "FAIL: bad --format -> status $st"; cat "$T/err"; fail=1
fi
"$F" audit --bogus >"$T/out" 2>"$T/err"
[ $? -eq 2 ] || { echo "FAIL: unknown option accepted"; fail=1; }
exit $fail
