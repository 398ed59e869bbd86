#!/bin/sh
# Benchmark of foilx sweep: 1 process x 1 and 2 OpenMP threads, mpirun -np 1
# and -np 2 (1 thread each), timed from outside by farm-bench (median of RUNS),
# with the trajectories per second, the parallel efficiency against 1 thread
# and the rank traffic (bytes per trajectory) printed by foilx itself.
# Usage: sh bench/b_sweep.sh BUILD_DIR [RUNS]   (results: notes/performance.md)
set -eu
build=$1
runs=${2:-3}
foilx=$(cd "$build" && pwd)/foilx
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
# Fig. 6 starts (speed 3/2 aimed at the origin) on an 80 x 80 grid, 6 values of a,
# 8 units per value, no bisection: 48 units, about 18 000 trajectories.
A="--param a --range 1:3 --values 6 --init aimed --x -6:6 --y -6:6 --n 80 --blocks 8 --bisect 0 --no-progress"
mpi="mpirun --allow-run-as-root --oversubscribe"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "workload: foilx sweep $A"
run() {
    name=$1; shift
    env "$@" > "$name.txt" 2> "$name.err"
    traj=$(sed -n 's/^[0-9]* points, \([0-9]*\) trajectories.*/\1/p' "$name.txt")
    fb=$(farm-bench -n "$runs" --warmup 1 --timeout 900 -- env "$@" 2>&1)
    wall=$(printf '%s\n' "$fb" | sed -n 's/^A wall s *\([0-9.]*\) *\([0-9.]*\).*/\2/p' | head -1)
    cpu=$(printf '%s\n' "$fb" | sed -n 's/^A cpu s *\([0-9.]*\) *\([0-9.]*\).*/\2/p' | head -1)
    echo "$name: wall median ${wall:-?} s, cpu median ${cpu:-?} s, $traj trajectories"
    grep '^ranks' "$name.txt" || true
    printf '%s\n' "$fb" > "$name.fb"
}
run t1 OMP_NUM_THREADS=1 "$foilx" sweep $A --csv t1.csv
run t2 OMP_NUM_THREADS=2 "$foilx" sweep $A --csv t2.csv
if command -v mpirun > /dev/null 2>&1; then
    run r1 OMP_NUM_THREADS=1 $mpi -np 1 "$foilx" sweep $A --csv r1.csv
    run r2 OMP_NUM_THREADS=1 $mpi -np 2 "$foilx" sweep $A --csv r2.csv
    cmp t1.csv r2.csv && echo "files: 2 ranks = 1 thread (byte-identical)"
fi
cmp t1.csv t2.csv && echo "files: 2 threads = 1 thread (byte-identical)"
echo "farm-bench reports:"
for f in *.fb; do echo "== $f"; cat "$f"; done
