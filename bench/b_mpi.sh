#!/bin/sh
# Benchmark of the MPI work queue (src/cli/par_run.c) on basins, scatter and
# equilibria --batch: 1 process x 1 and 2 OpenMP threads, mpirun -np 1 and -np 2
# (1 thread each), timed from outside by farm-bench (median of RUNS; wall and CPU
# seconds, whole processes with mpirun's start-up), with the work per second, the
# parallel efficiency and the rank traffic printed by foilx itself (messages,
# bytes between rank 0 and the others, bytes per trajectory). Checks that the
# files are byte-identical.
# Usage: sh bench/b_mpi.sh BUILD_DIR [RUNS]   (results: notes/performance.md)
set -eu
build=$1
runs=${2:-3}
foilx=$(cd "$build" && pwd)/foilx
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
mpi="mpirun --allow-run-as-root --oversubscribe"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%H:%M) UTC"
python3 - <<'PY'
import random
random.seed(20261216)
with open("sets.csv", "w") as f:
    for _ in range(1500):
        q1 = q2 = 0
        while q1 == 0 and q2 == 0:
            q1 = random.randint(-10, 10) / random.randint(1, 3)
            q2 = random.randint(-10, 10) / random.randint(1, 3)
        f.write("%d/%d,%s,%s\n" % (random.randint(1, 40), random.randint(1, 9), q1, q2))
PY
# name WORK-LABEL COMMAND... : timing line; the run's own report is kept.
run() {
    name=$1; shift
    env "$@" > "$name.txt" 2> "$name.err" || true
    fb=$(farm-bench -n "$runs" --warmup 1 --timeout 1800 -- env "$@" 2>&1)
    wall=$(printf '%s\n' "$fb" | sed -n 's/^A wall s *\([0-9.]*\) *\([0-9.]*\).*/\2/p' | head -1)
    cpu=$(printf '%s\n' "$fb" | sed -n 's/^A cpu s *\([0-9.]*\) *\([0-9.]*\).*/\2/p' | head -1)
    echo "$name: wall median ${wall:-?} s, cpu median ${cpu:-?} s, load $(cut -d' ' -f1 /proc/loadavg)"
    grep -h '^ranks\|^trajectories integrated\|trajectories in' "$name.txt" || true
}
B="basins --a 3/2 --init aimed --V 3/2 --x -6:6 --y -6:6 --n 240 --stride 2 --no-progress"
S="scatter --E 1,2 --n 2400 --no-progress"
for cfg in basins scatter batch; do
    case $cfg in
        basins) cmd="$B"; out="--csv"; ext=csv ;;
        scatter) cmd="$S"; out="--csv"; ext=csv ;;
        batch) cmd="equilibria --batch sets.csv"; out="--out"; ext=jsonl ;;
    esac
    echo "== $cfg: foilx $cmd"
    run "$cfg-t1" OMP_NUM_THREADS=1 "$foilx" $cmd $out "$cfg-t1.$ext"
    run "$cfg-t2" OMP_NUM_THREADS=2 "$foilx" $cmd $out "$cfg-t2.$ext"
    run "$cfg-r1" OMP_NUM_THREADS=1 $mpi -np 1 "$foilx" $cmd $out "$cfg-r1.$ext"
    run "$cfg-r2" OMP_NUM_THREADS=1 $mpi -np 2 "$foilx" $cmd $out "$cfg-r2.$ext"
    for c in t2 r1 r2; do
        cmp "$cfg-t1.$ext" "$cfg-$c.$ext" && echo "files: $c = t1 (byte-identical)"
    done
done
