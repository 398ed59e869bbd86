#!/bin/sh
# foilx equilibria --batch (notes/cli.md, "Batch mode"): each output line is the
# --format json object of its set plus "line"; 1 and 2 OpenMP threads give the same
# bytes; standard input with -; a bad line is exit 2, one line naming the line and
# the value, nothing on standard output; an empty input is an empty output.
set -u
foilx=$1
case $foilx in /*) ;; *) foilx=$(pwd)/$foilx ;; esac
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { _d=$1; shift; if "$@"; then :; else echo "FAIL: $_d" >&2; fail=1; fi; }

# 1. every batch line equals the single-set --format json object (python3 runs both)
python3 - "$foilx" "$tmp" <<'EOF' || fail=1
import json, subprocess, sys
foilx, tmp = sys.argv[1], sys.argv[2]
names = ["a", "q1", "q2", "R", "rho", "m"]
# (line as written, the parameters as given); CSV and JSON lines
csv = [("2,5,1", ["2", "5", "1"]),                        # (2.1)
       ("2,1,1", ["2", "1", "1"]),                        # q1 = q2
       ("1.4242,1,1", ["1.4242", "1", "1"]),              # q1 = q2, 5 equilibria
       ("3/2,1,1", ["3/2", "1", "1"]),
       ("2,1,-1", ["2", "1", "-1"]),                      # q1 = -q2
       ("5/2,-3,3", ["5/2", "-3", "3"]),
       ("2,1,0", ["2", "1", "0"]),                        # q2 = 0
       ("3,0,2", ["3", "0", "2"]),                        # q1 = 0
       ("0.9,1,1", ["0.9", "1", "1"]),                    # a < R: none
       ("3/2, 3 ,-2,1/2", ["3/2", "3", "-2", "1/2"]),     # R != 1, spaces around fields
       ("2,5,1,2", ["2", "5", "1", "2"]),                 # a = R = 2: none
       ("7/3,9/2,-7/3,3/2,2,5", ["7/3", "9/2", "-7/3", "3/2", "2", "5"]),
       ("25,4.5,-7/3,1,1,0", ["25", "4.5", "-7/3", "1", "1", "0"]),   # m = 0
       ("2.5e0,1e1,-.5", ["2.5e0", "1e1", "-.5"])]
js = [('{"a": "2", "q1": 5, "q2": "1/5"}', ["2", "5", "1/5"]),
      ('{"q2": -1, "q1": 1, "a": 2}', ["2", "1", "-1"]),                   # q1 = -q2, any order
      ('{"a": 1.5, "q1": 2, "q2": 2, "R": "1/2"}', ["1.5", "2", "2", "1/2"]),
      ('{"a": "3", "q1": -4, "q2": 0, "rho": 2, "m": "1/3"}', ["3", "-4", "0", None, "2", "1/3"]),
      ('  { "a" : 2E0 , "q1":1e-1,"q2":-0.3 }  ', ["2E0", "1e-1", "-0.3"]),
      ('{}', []),                                                          # all defaults: (2.1)
      ('{"a": "19/6", "q1": "-3/5", "q2": "3/5", "R": "8/5", "rho": "1/1", "m": "2/1"}',
       ["19/6", "-3/5", "3/5", "8/5", "1/1", "2/1"])]
lines, expect = ["# parameter sets", "a,q1,q2,R", ""], {}
for i, (l, v) in enumerate(csv + js):
    if i == len(csv):
        lines += ["", "# JSON lines"]
    lines.append(l)
    expect[len(lines)] = v
open(tmp + "/sets.txt", "w").write("\n".join(lines) + "\n")
ok = True
def fail(msg):
    global ok
    ok = False
    print("FAIL: " + msg, file=sys.stderr)
for extra in ([], ["--all", "--digits", "25"]):
    r = subprocess.run([foilx, "equilibria", "--batch", tmp + "/sets.txt"] + extra, capture_output=True, text=True)
    if r.returncode != 0 or r.stderr:
        fail("batch %s: exit %d, stderr %r" % (extra, r.returncode, r.stderr))
    out = r.stdout.split("\n")
    if out[-1] != "":
        fail("batch output does not end in a newline")
    out = out[:-1]
    if len(out) != len(expect):
        fail("batch %s: %d lines for %d sets" % (extra, len(out), len(expect)))
    for got, (n, v) in zip(out, sorted(expect.items())):
        b = json.loads(got)
        if b.pop("line", None) != n:
            fail("line number of input line %d" % n)
        args = [foilx, "equilibria", "--format", "json"] + extra
        for k, t in zip(names, v):
            if t is not None:
                args += ["--" + k, t]
        s = subprocess.run(args, capture_output=True, text=True)
        if json.loads(s.stdout) != b:
            fail("line %d (%s) differs from %s" % (n, lines[n - 1], " ".join(args[2:])))
        if (b["status"] == "certified") != (s.returncode == 0):
            fail("line %d: status %s, single exit %d" % (n, b["status"], s.returncode))
counts = sorted(set(json.loads(l)["count"] for l in out))
if counts != [0, 1, 3, 5]:
    fail("the sets should cover 0, 1, 3 and 5 equilibria, got %s" % counts)
# batch defaults from the options: --R, --rho, --m
r = subprocess.run([foilx, "equilibria", "--batch", "-", "--R", "1/2", "--m", "3"], input="2,5,1\n3/2,1,1,1\n",
                   capture_output=True, text=True)
for got, v in zip(r.stdout.splitlines(), (["--R", "1/2", "--m", "3"], ["--a", "3/2", "--q1", "1", "--q2", "1", "--R", "1", "--m", "3"])):
    s = subprocess.run([foilx, "equilibria", "--format", "json"] + v, capture_output=True, text=True)
    b = json.loads(got)
    b.pop("line")
    if json.loads(s.stdout) != b:
        fail("batch defaults --R 1/2 --m 3: %s" % got[:80])
if len(r.stdout.splitlines()) != 2 or r.returncode != 0:
    fail("batch defaults: exit %d, %d lines" % (r.returncode, len(r.stdout.splitlines())))
sys.exit(0 if ok else 1)
EOF

# 2. 1 and 2 threads, stdin, --out, CRLF: the same bytes
OMP_NUM_THREADS=1 "$foilx" equilibria --batch "$tmp/sets.txt" > "$tmp/t1.jsonl"; st1=$?
OMP_NUM_THREADS=2 "$foilx" equilibria --batch "$tmp/sets.txt" > "$tmp/t2.jsonl"; st2=$?
check "1 thread exit $st1" [ $st1 = 0 ]
check "2 threads exit $st2" [ $st2 = 0 ]
check "1 and 2 threads byte-identical" cmp -s "$tmp/t1.jsonl" "$tmp/t2.jsonl"
check "21 output lines" [ "$(wc -l < "$tmp/t1.jsonl")" = 21 ]
"$foilx" equilibria --batch - < "$tmp/sets.txt" > "$tmp/stdin.jsonl"
check "stdin with - equals the file" cmp -s "$tmp/t1.jsonl" "$tmp/stdin.jsonl"
OMP_NUM_THREADS=2 "$foilx" equilibria --batch "$tmp/sets.txt" --out "$tmp/out.jsonl" > "$tmp/none"
check "--out equals standard output" cmp -s "$tmp/t1.jsonl" "$tmp/out.jsonl"
check "--out: nothing on standard output" [ ! -s "$tmp/none" ]
sed 's/$/\r/' "$tmp/sets.txt" > "$tmp/crlf.txt"
"$foilx" equilibria --batch "$tmp/crlf.txt" > "$tmp/crlf.jsonl"
check "CRLF lines read the same" cmp -s "$tmp/t1.jsonl" "$tmp/crlf.jsonl"
# more sets than a chunk? (a few hundred sets, cheap ones, both thread counts)
python3 -c "
import random
random.seed(13)
for i in range(300):
    print('%d/%d,%d,%d' % (random.randint(1, 9), random.randint(1, 3), random.randint(-5, 5), random.choice([-2, -1, 1, 2])))
" > "$tmp/many.csv"
OMP_NUM_THREADS=1 "$foilx" equilibria --batch "$tmp/many.csv" > "$tmp/m1.jsonl"; st1=$?
OMP_NUM_THREADS=2 "$foilx" equilibria --batch "$tmp/many.csv" > "$tmp/m2.jsonl"; st2=$?
check "300 sets: exit $st1 / $st2" [ "$st1$st2" = 00 ]
check "300 sets: 1 and 2 threads byte-identical" cmp -s "$tmp/m1.jsonl" "$tmp/m2.jsonl"
check "300 sets: line numbers in order" [ "$(sed 's/^{"line": \([0-9]*\),.*/\1/' "$tmp/m1.jsonl" | tr '\n' ' ')" = "$(seq 1 300 | tr '\n' ' ')" ]

# 3. empty input: empty output, exit 0 (also comments, blank lines, a header only)
for content in "" "# nothing\n\n   \na,q1,q2,R,rho,m\n"; do
    printf "$content" > "$tmp/empty.txt"
    "$foilx" equilibria --batch "$tmp/empty.txt" > "$tmp/empty.out" 2> "$tmp/err"; st=$?
    check "empty input '$content': exit $st" [ $st = 0 ]
    check "empty input '$content': empty output" [ ! -s "$tmp/empty.out" ]
    check "empty input '$content': no message" [ ! -s "$tmp/err" ]
    rm -f "$tmp/empty.jsonl"
    "$foilx" equilibria --batch - --out "$tmp/empty.jsonl" < "$tmp/empty.txt"
    check "empty input '$content': --out is a file" [ -f "$tmp/empty.jsonl" ]
    check "empty input '$content': --out is empty" [ ! -s "$tmp/empty.jsonl" ]
done

# 4. bad lines: exit 2, one line naming the line number and the value, nothing written
good='2,5,1\n{"a": 2, "q1": 1, "q2": 1}\n'
mkdir "$tmp/w"
bad() { # description, content (printf format, after two good lines), line number, text the message holds
    printf "$good$2" > "$tmp/bad.txt"
    (cd "$tmp/w" && "$foilx" equilibria --batch "$tmp/bad.txt" > "$tmp/out" 2> "$tmp/err"); st=$?
    check "$1: exit 2 (got $st)" [ $st = 2 ]
    check "$1: one line on stderr (got $(wc -l < "$tmp/err"))" [ "$(wc -l < "$tmp/err")" = 1 ]
    check "$1: nothing on stdout" [ ! -s "$tmp/out" ]
    check "$1: names line $3 ($(cat "$tmp/err"))" grep -q "line $3[: ]" "$tmp/err"
    check "$1: names '$4' ($(cat "$tmp/err"))" grep -qF -- "$4" "$tmp/err"
    (cd "$tmp/w" && "$foilx" equilibria --batch - --out "$tmp/w/r.jsonl" < "$tmp/bad.txt" 2> /dev/null)
    check "$1: --out: no file" [ -z "$(ls -A "$tmp/w")" ]
    rm -rf "$tmp/w" && mkdir "$tmp/w"
}
bad "not a rational (CSV)" '2,5,x\n' 3 "'x' is not a rational"
bad "not a rational (JSON)" '{"a": "2x", "q1": 1, "q2": 1}\n' 3 "'2x'"
bad "a = 0" '# c\n0,1,1\n' 4 "a '0'"
bad "a < 0" '-3/2,1,1\n' 3 "'-3/2'"
bad "R = 0" '2,1,1,0\n' 3 "R '0'"
bad "m < 0" '{"a": 2, "q1": 1, "q2": 1, "m": -1}\n' 3 "m '-1'"
bad "q1 = q2 = 0" '2,0,0\n' 3 "q1 = q2 = 0"
bad "unknown key" '{"a": 2, "b": 1}\n' 3 "'b'"
bad "key twice" '{"a": 2, "a": 3}\n' 3 "a given twice"
bad "a JSON true" '{"a": true}\n' 3 "'true'"
bad "not JSON" '{"a": 2\n' 3 "expected"
bad "trailing junk" '{"a": 2} x\n' 3 "after the closing"
bad "too few fields" '2,5\n' 3 "2 fields"
bad "too many fields" '2,5,1,1,1,1,1\n' 3 "more than 6"
bad "empty field" '2,,1\n' 3 "field 2 (q1) is empty"
bad "a bad header" 'a,q2,q1\n' 3 "'q2'"
bad "a control byte, escaped" '2,5,1\001\n' 3 '\x01'
bad "whitespace in a JSON string" '{"a": " 2"}\n' 3 "' 2'"
bad "after many good lines" "$(printf '2,1,1\\n%.0s' $(seq 30))7,7,seven\n" 33 "'seven'"
bad "a number too long" "2,$(head -c 4001 /dev/zero | tr '\0' 1),1\n" 3 "too long"
bad "a number too large" "2,1,1/1$(head -c 300 /dev/zero | tr '\0' 0)\n" 3 "too large"
bad "a line too long" "2,5,1$(head -c 70000 /dev/zero | tr '\0' ' ')\n" 3 "too long"
bad "a NUL byte" '2,5\0001\n' 3 "NUL"
# options
for args in "--format csv" "--format text" "--R 0" "--batch /nonexistent-foilx/sets.csv"; do
    "$foilx" equilibria --batch "$tmp/sets.txt" $args > "$tmp/out" 2> "$tmp/err"; st=$?
    check "--batch $args: exit 2 (got $st)" [ $st = 2 ]
    check "--batch $args: one line" [ "$(wc -l < "$tmp/err")" = 1 ]
    check "--batch $args: nothing on stdout" [ ! -s "$tmp/out" ]
done
"$foilx" equilibria --batch "$tmp/sets.txt" --format json > /dev/null
check "--batch --format json is allowed" [ $? = 0 ]

if [ $fail = 0 ]; then echo "cli_batch: PASS"; else echo "cli_batch: FAIL"; fi
exit $fail
