#!/bin/sh
# Comparison of two foilx binaries on `equilibria --batch --all` (the record for
# notes/poly.md, section 8: the closed path against the resultant core): N random
# rational sets (fixed seed; a, q1, q2 as in b_batch.sh, R, rho, m random), then per
# line: status, count, types, on-axis flags and excluded reasons equal, and every
# printed x, y and U ball (mid +/- radius, read exactly) of one output overlapping
# the other's. Prints the counts; exit 1 if a line differs.
# Usage: sh bench/b_equilibria_compare.sh OLD_FOILX NEW_FOILX [N]
set -eu
old=$1; new=$2; n=${3:-3000}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
python3 - "$n" > "$tmp/sets.csv" <<'PY'
import random, sys
random.seed(20261216)
print("a,q1,q2,R,rho,m")
for i in range(int(sys.argv[1])):
    a = "%d/%d" % (random.randint(1, 40), random.randint(1, 9))
    while True:
        q1 = "%d/%d" % (random.randint(-10, 10), random.randint(1, 3))
        q2 = "%d/%d" % (random.randint(-10, 10), random.randint(1, 3))
        if not (q1.startswith("0/") and q2.startswith("0/")):
            break
    print("%s,%s,%s,%d/%d,%d/%d,%d" % (a, q1, q2, random.randint(1, 9), random.randint(1, 9),
                                       random.randint(1, 5), random.randint(1, 3), random.randint(0, 4)))
PY
"$old" equilibria --batch "$tmp/sets.csv" --all --out "$tmp/old.jsonl" || true
"$new" equilibria --batch "$tmp/sets.csv" --all --out "$tmp/new.jsonl" || true
python3 - "$tmp/old.jsonl" "$tmp/new.jsonl" <<'PY'
import json, sys
from fractions import Fraction as F
old = [json.loads(l) for l in open(sys.argv[1])]
new = [json.loads(l) for l in open(sys.argv[2])]
def ov(m1, r1, m2, r2):
    return abs(F(m1) - F(m2)) <= F(r1) + F(r2)
same = neq = nex = bad = 0
for o, n in zip(old, new):
    same += json.dumps(o) == json.dumps(n)
    ok = (o['status'], o['count'], len(o['excluded'])) == (n['status'], n['count'], len(n['excluded']))
    for a, b in zip(o['equilibria'], n['equilibria']):
        neq += 1
        ok &= (a['potential_type'], a['phase_type'], a['on_axis']) == (b['potential_type'], b['phase_type'], b['on_axis'])
        ok &= ov(a['x'], a['x_radius'], b['x'], b['x_radius']) and ov(a['y'], a['y_radius'], b['y'], b['y_radius'])
        ok &= ov(a['U'], a['U_radius'], b['U'], b['U_radius'])
    for a, b in zip(o['excluded'], n['excluded']):
        nex += 1
        ok &= a['reason'] == b['reason']
    if not ok:
        bad += 1
        print("DIFFERS: line", o['line'], o['parameters'])
bad += len(old) != len(new)
print("%d sets, %d equilibria, %d excluded roots compared: %d lines differ; %d lines byte-identical"
      % (len(old), neq, nex, bad, same))
sys.exit(1 if bad else 0)
PY
