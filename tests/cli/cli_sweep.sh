#!/bin/sh
# foilx sweep: the same files whatever the OpenMP threads, the MPI ranks
# (mpirun -np 2 against one process), a run killed (kill -9) and resumed
# against an uninterrupted one, shards merged against the single run; bad
# inputs exit 2 with one line on stderr.
# Usage: cli_sweep.sh FOILX SOURCE_DIR
foilx=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
. "$2/tests/cli/lib.sh"       # set -u, fail, tmp, check (before the cd: $2 may be relative)
. "$2/tests/cli/killrun.sh"   # units, killrun, same
cd "$tmp" || exit 1

# A small sweep: Fig. 6 starts (aimed, V = 3/2) across a, where escapes appear.
A="--param a --range 1:3 --values 5 --init aimed --x -6:6 --y -6:6 --n 16 --blocks 4 --bisect 3 --no-progress"

OMP_NUM_THREADS=1 "$foilx" sweep $A --csv ref.csv --json ref.json > ref.txt 2> err.txt
check "reference run" [ $? = 0 ]
check "reference CSV has the grid and bisection rows" [ "$(grep -c ',grid,' ref.csv)" = 5 -a "$(grep -c ',bisection,' ref.csv)" -ge 1 ]
check "a transition is reported" grep -q '"event": "appears"' ref.json
python3 -c "import json,sys; json.load(open('ref.json'))" 2>/dev/null
check "JSON parses" [ $? = 0 ]
# The four fractions of every row sum to 1.
awk -F, '/^[0-9]/ { s = $12 + $15 + $18 + $21; if (s < 0.999999 || s > 1.000001) bad = 1 } END { exit bad }' ref.csv
check "fractions sum to 1" [ $? = 0 ]

OMP_NUM_THREADS=2 "$foilx" sweep $A --csv t2.csv --json t2.json > /dev/null
same "2 OpenMP threads = 1 thread" ref t2.csv t2.json

# The stacked-fractions figure; no progress line on a short run whose stderr is no terminal.
# (under the sanitizers, LeakSanitizer's summary of suppressions is not foilx's output)
LSAN_OPTIONS="${LSAN_OPTIONS:-}:print_suppressions=0" \
    "$foilx" sweep --param a --range 1:3 --values 3 --init aimed --x -6:6 --y -6:6 --n 8 --bisect 0 --out fig.png > /dev/null 2> fig.err
check "figure written" [ -s fig.png ]
check "short run: nothing on stderr" [ ! -s fig.err ]

# MPI: 2 ranks against 1 process. (Open MPI's own allocations are not freed at
# MPI_Finalize: LeakSanitizer is off for the MPI runs of a sanitizer build.)
if command -v mpirun > /dev/null 2>&1; then
    ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
    export ASAN_OPTIONS
    mpirun --allow-run-as-root --oversubscribe -np 2 "$foilx" sweep $A --csv m2.csv --json m2.json > m2.txt 2> m2.err
    check "mpirun -np 2 exit 0" [ $? = 0 ]
    same "mpirun -np 2 = one process" ref m2.csv m2.json
    if grep -q '^ranks 2' m2.txt; then echo "ok: the 2 ranks shared the units"; else
        echo "note: foilx is built without MPI (FOILX_MPI OFF): mpirun ran two independent processes"; fi
    OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np 3 "$foilx" sweep $A --csv m3.csv --json m3.json > /dev/null 2>&1
    same "mpirun -np 3 = one process" ref m3.csv m3.json
    ASAN_OPTIONS=${ASAN_OPTIONS%:detect_leaks=0}
else
    echo "skip: mpirun is absent (apt-get install openmpi-bin libopenmpi-dev): no MPI comparison"
fi

# Killed and resumed: a longer run (more units), kill -9 after some units.
B="--param a --range 1:3 --values 9 --init aimed --x -6:6 --y -6:6 --n 20 --blocks 6 --bisect 2 --no-progress"
OMP_NUM_THREADS=1 "$foilx" sweep ${B%--no-progress} --csv ref.csv --json ref.json > /dev/null 2> prog.err
# Progress lines appear only after 2 s (stderr is a file here): if any, they have the format.
if [ -s prog.err ]; then
    check "progress lines: units, rate, time left" grep -q '^foilx sweep: .* units, [0-9]* trajectories/s, about [0-9]* s left$' prog.err
    check "progress lines and nothing else" [ "$(grep -vc '^foilx sweep: ' prog.err)" = 0 ]
fi
KILLRUN_POLLS=4000 killrun ck.units u 4 "k.csv k.json" env OMP_NUM_THREADS=1 "$foilx" sweep $B --csv k.csv --json k.json --resume ck.units
check "killed before the end (no output file yet)" [ ! -e k.csv -a ! -e k.json ]
# A unit line cut in the middle by the kill is dropped on resume.
printf 'u 3/2 1 12 4' >> ck.units
"$foilx" sweep $B --csv k.csv --json k.json --resume ck.units > k.txt 2> k.err
check "resumed run exit 0" [ $? = 0 ]
check "resumed run took units from the checkpoint" grep -q '[1-9][0-9]* taken from files' k.txt
same "killed and resumed = uninterrupted" ref k.csv k.json
"$foilx" sweep $B --csv k2.csv --json k2.json --resume ck.units > k2.txt
check "a complete checkpoint computes nothing" grep -q '(0 units computed now' k2.txt

# Shards merged against the single run (ref of B).
for s in 0 1 2; do "$foilx" sweep $B --shard $s/3 --part part$s.units > /dev/null || fail=1; done
"$foilx" merge --csv sh.csv --json sh.json part2.units part0.units part1.units > /dev/null
check "merge exit 0" [ $? = 0 ]
same "shards merged = single run" ref sh.csv sh.json

# Monte Carlo with Wilson intervals: deterministic too.
C="--param V --range 1/2:2 --values 3 --init aimed --a 3/2 --samples 120 --seed 5 --bisect 1 --no-progress"
OMP_NUM_THREADS=1 "$foilx" sweep $C --csv ref.csv > /dev/null
OMP_NUM_THREADS=2 "$foilx" sweep $C --csv mc2.csv > /dev/null
same "Monte Carlo: 2 threads = 1 thread" ref mc2.csv
check "Monte Carlo rows have intervals" grep -q '^0,grid,1/2,0.5,[0-9]*,[0-9]*,[0-9]*,[0-9]*,[0-9]*,[0-9]*,[0-9]*,[0-9.e-]*,[0-9.e-]*,[0-9.e-]*,' ref.csv

# Bad inputs: exit 2, one line on stderr, no file.
mkdir bad
# (not lib.sh's bad: this one runs in ./bad, which may hold a checkpoint, and names no word)
bad_here() {
    d=$1; shift
    (cd bad && "$foilx" "$@" > out.txt 2> err.txt); st=$?
    check "$d: exit 2 (got $st)" [ $st = 2 ]
    check "$d: one line on stderr" [ "$(wc -l < bad/err.txt)" = 1 ]
    left=$(ls bad | grep -v -e '^out.txt$' -e '^err.txt$' -e '^ck.units$' | head -1)
    check "$d: no file left ($left)" [ -z "$left" ]
    rm -f bad/out.txt bad/err.txt
}
bad_here "no --param" sweep --range 1:2 --csv s.csv
bad_here "E with rest starts" sweep --param E --range 1:2 --csv s.csv
bad_here "V with rest starts" sweep --param V --range 1:2 --csv s.csv
bad_here "reversed range" sweep --param a --range 2:1 --csv s.csv
bad_here "a <= 0 in the range" sweep --param a --range -1:1 --csv s.csv
bad_here "bad rational" sweep --param a --range 1:2.x --csv s.csv
bad_here "shard out of range" sweep --param a --range 1:2 --shard 3/3 --part p.units
bad_here "shard without part" sweep --param a --range 1:2 --shard 0/2
bad_here "zero samples" sweep --param a --range 1:2 --samples 0 --csv s.csv
bad_here "scatter start in a disc" sweep --param E --init scatter --range 1:2 --b0 1:3 --y0 0 --csv s.csv
bad_here "merge without parts" merge --csv s.csv
bad_here "merge missing file" merge --csv s.csv nothere.units
bad_here "merge with a missing shard" merge --csv s.csv "$tmp/part0.units" "$tmp/part1.units"
cp ck.units bad/ck.units
bad_here "resume with other arguments" sweep $B --values 4 --csv s.csv --resume ck.units

exit $fail
