#!/bin/sh
# Benchmark of foilx equilibria --batch: N random rational parameter sets (fixed
# seed) solved on 1 and 2 OpenMP threads, whole processes timed from outside
# (GNU time), median of RUNS runs after one warm-up; prints sets per second and
# the speed-up, and checks that both thread counts give the same bytes.
# Usage: sh bench/b_batch.sh BUILD_DIR [N [RUNS]]   (results: notes/performance.md)
set -eu
build=$1
n=${2:-20000}
runs=${3:-3}
foilx=$(cd "$build" && pwd)/foilx
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# a = n/d (n in 1..40, d in 1..9), q1, q2 = n/d (n in -10..10, d in 1..3; not both 0),
# R = rho = m = 1: random.seed(20261216) in Python 3, drawn in that order.
python3 - "$n" > "$tmp/sets.csv" <<'EOF'
import random, sys
random.seed(20261216)
print("a,q1,q2")
for i in range(int(sys.argv[1])):
    a = "%d/%d" % (random.randint(1, 40), random.randint(1, 9))
    while True:
        q1 = "%d/%d" % (random.randint(-10, 10), random.randint(1, 3))
        q2 = "%d/%d" % (random.randint(-10, 10), random.randint(1, 3))
        if not (q1.startswith("0/") and q2.startswith("0/")):
            break
    print("%s,%s,%s" % (a, q1, q2))
EOF
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "workload: foilx equilibria --batch sets.csv --out out.jsonl ($n sets, seed 20261216)"
for t in 1 2; do
    OMP_NUM_THREADS=$t "$foilx" equilibria --batch "$tmp/sets.csv" --out "$tmp/out$t.jsonl" || true   # warm-up
    : > "$tmp/times$t"
    i=0
    while [ $i -lt "$runs" ]; do
        OMP_NUM_THREADS=$t /usr/bin/time -a -o "$tmp/times$t" -f "%e %U %S" \
            "$foilx" equilibria --batch "$tmp/sets.csv" --out "$tmp/out$t.jsonl" || true
        i=$((i + 1))
    done
done
cmp -s "$tmp/out1.jsonl" "$tmp/out2.jsonl" && echo "outputs: 1 and 2 threads byte-identical" \
    || echo "outputs: 1 and 2 threads DIFFER"
echo "equilibria: $(python3 -c "
import json, sys
c = [json.loads(l) for l in open(sys.argv[1])]
print(sum(x['count'] for x in c), 'in', len(c), 'sets;', sum(x['status'] != 'certified' for x in c), 'undecided')" "$tmp/out1.jsonl")"
python3 - "$n" "$tmp/times1" "$tmp/times2" <<'EOF'
import statistics, sys
n = int(sys.argv[1])
med = []
for t, f in ((1, sys.argv[2]), (2, sys.argv[3])):
    rows = [list(map(float, l.split())) for l in open(f) if l.strip() and l[0].isdigit()]
    wall = statistics.median(r[0] for r in rows)
    cpu = statistics.median(r[1] + r[2] for r in rows)
    med.append(wall)
    print("%d thread%s: wall median %.3f s (min %.3f, max %.3f), cpu median %.3f s, %.0f sets/s"
          % (t, "s" if t > 1 else "", wall, min(r[0] for r in rows), max(r[0] for r in rows), cpu, n / wall))
print("speed-up 2 threads / 1 thread: %.2f (efficiency %.2f)" % (med[0] / med[1], med[0] / med[1] / 2))
EOF
