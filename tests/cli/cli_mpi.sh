#!/bin/sh
# mpirun for basins, scatter, equilibria --batch and the two-parameter sweep:
# the files of mpirun -np 2 (and 3) are byte-identical to those of one process;
# a run killed (kill -9) and resumed gives the same files, also resumed under
# another number of ranks; shards of a two-parameter sweep merged give the same
# files. Skipped, with a message, when mpirun is absent or foilx is built
# without MPI (FOILX_MPI OFF).
# Usage: cli_mpi.sh FOILX SOURCE_DIR
foilx=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
. "$2/tests/cli/lib.sh"       # set -u, fail, tmp, check (before the cd: $2 may be relative)
. "$2/tests/cli/killrun.sh"   # units, killrun, same
cd "$tmp" || exit 1
mpi="mpirun --allow-run-as-root --oversubscribe"
# Open MPI's own allocations are not freed at MPI_Finalize: LeakSanitizer is
# off for the MPI runs of a sanitizer build.
ASAN_OPTIONS="${ASAN_OPTIONS:-}:detect_leaks=0"
export ASAN_OPTIONS
OMP_NUM_THREADS=1
export OMP_NUM_THREADS

# --resume of a file that is no checkpoint (any build): exit 2, one line, no output.
printf 'not a checkpoint\n' > bad.runs
"$foilx" basins --n 6 --no-progress --csv bad.csv --resume bad.runs > bad.out 2> bad.err
check "basins --resume of another file: exit 2" [ $? = 2 ]
check "basins --resume of another file: one line on stderr, no CSV" [ "$(wc -l < bad.err)" = 1 -a ! -e bad.csv ]
"$foilx" sweep --param a --range 1:2 --param2 a --range2 1:2 --csv bad.csv > bad.out 2> bad.err
check "sweep --param2 equal to --param: exit 2, one line, no CSV" [ $? = 2 -a "$(wc -l < bad.err)" = 1 -a ! -e bad.csv ]
"$foilx" sweep --param a --range 1:2 --param2 E --range2 1:2 --csv bad.csv > bad.out 2> bad.err
check "sweep --param2 E with rest starts: exit 2" [ $? = 2 -a ! -e bad.csv ]
"$foilx" sweep --param a --range 1:2 --range2 1:2 --csv bad.csv > bad.out 2> bad.err
check "sweep --range2 without --param2: exit 2" [ $? = 2 -a ! -e bad.csv ]

if ! command -v mpirun > /dev/null 2>&1; then
    echo "skip: mpirun is absent (apt-get install openmpi-bin libopenmpi-dev): no MPI test"
    exit 0
fi
$mpi -np 2 "$foilx" basins --n 6 --no-progress --csv probe.csv > probe.txt 2> probe.err
if ! grep -q '^ranks 2' probe.txt; then
    echo "skip: foilx is built without MPI (FOILX_MPI OFF): mpirun runs independent processes"
    exit 0
fi

# 1. basins: a small Fig. 6 grid (refinement levels are phases across the ranks).
B="basins --a 3/2 --init aimed --V 3/2 --x -6:6 --y -6:6 --n 60 --stride 4 --no-progress"
"$foilx" $B --out ref.png --grid ref.bin > ref.txt
check "basins: one process exit 0" [ $? = 0 ]
$mpi -np 2 "$foilx" $B --out b2.png --grid b2.bin > b2.txt
check "basins: mpirun -np 2 exit 0" [ $? = 0 ]
same "basins: mpirun -np 2 = one process (CSV, grid, figure)" ref b2.csv b2.bin b2.png
check "basins: the other rank computed trajectories" grep -q '^ranks 2: .* [1-9][0-9]* work items computed by the others' b2.txt
check "basins: the same labels printed" [ "$(grep '^labels' ref.txt)" = "$(grep '^labels' b2.txt)" ]
$mpi -np 3 "$foilx" $B --csv b3.csv > /dev/null 2>&1
same "basins: mpirun -np 3 = one process" ref b3.csv
# killed and resumed (under 2 ranks), then resumed once more under 1 process
B2="basins --n 80 --stride 2 --no-progress"
"$foilx" $B2 --csv ref.csv > /dev/null
killrun ck.runs c 30 kb.csv "$foilx" $B2 --csv kb.csv --resume ck.runs
check "basins: killed before the end (no CSV)" [ ! -e kb.csv ]
printf 'c 0123abcd 9' >> ck.runs   # a line cut by the kill
$mpi -np 2 "$foilx" $B2 --csv kb.csv --resume ck.runs > kb.txt 2> k.err
check "basins: resumed under 2 ranks exit 0" [ $? = 0 ]
check "basins: chunks taken from the checkpoint" grep -q '^checkpoint ck.runs: [1-9][0-9]* of [0-9]* chunks' kb.txt
same "basins: killed and resumed = uninterrupted" ref kb.csv
"$foilx" $B2 --csv k1.csv --resume ck.runs > k1.txt
check "basins: a complete checkpoint computes nothing" grep -q '^checkpoint ck.runs: \([0-9]*\) of \1 chunks' k1.txt
same "basins: resumed in one process = uninterrupted" ref k1.csv

# 2. scatter: two energies (two phases).
S="scatter --E 1,2 --b0 -6:6 --n 240 --no-progress"
"$foilx" $S --out ref.png --out-b1 refb1.png > /dev/null
$mpi -np 2 "$foilx" $S --out s2.png --out-b1 s2b1.png > s2.txt
check "scatter: mpirun -np 2 exit 0" [ $? = 0 ]
same "scatter: mpirun -np 2 = one process (CSV, figure)" ref s2.csv s2.png
cmp -s refb1.png s2b1.png
check "scatter: mpirun -np 2 = one process (b1 figure)" [ $? = 0 ]
rm -f ck.runs
"$foilx" $S --csv ref.csv > /dev/null
killrun ck.runs c 3 ks.csv "$foilx" $S --csv ks.csv --resume ck.runs
check "scatter: killed before the end (no CSV)" [ ! -e ks.csv ]
$mpi -np 2 "$foilx" $S --csv ks.csv --resume ck.runs > ks.txt
same "scatter: killed and resumed = uninterrupted" ref ks.csv

# 3. equilibria --batch: sets of very different cost, from a file and from standard input.
printf '2,5,1\n2,1,1\n1.4242,1,1\n3/2,1,1\n2,1,-1\n5/2,-3,3\n0.9,1,1\n{"a": "2", "q1": 5, "q2": "1/5"}\n7/3,9/2,-7/3,3/2,2,5\n3,0,2\n' > sets.txt
"$foilx" equilibria --batch sets.txt --out ref.jsonl
check "batch: one process exit 0" [ $? = 0 ]
check "batch: one line per set" [ "$(wc -l < ref.jsonl)" = 10 ]
$mpi -np 2 "$foilx" equilibria --batch sets.txt --out e2.jsonl
check "batch: mpirun -np 2 exit 0" [ $? = 0 ]
same "batch: mpirun -np 2 = one process" ref e2.jsonl
$mpi -np 3 "$foilx" equilibria --batch - < sets.txt > e3.jsonl
same "batch: mpirun -np 3 from standard input = one process" ref e3.jsonl
printf '2,5,1\n2,x,1\n' > badsets.txt
$mpi -np 2 "$foilx" equilibria --batch badsets.txt --out bad.jsonl > /dev/null 2> bad.err
check "batch: a bad line under mpirun is refused, no file" [ ! -e bad.jsonl ]
check "batch: the message names the line" grep -q 'line 2' bad.err

# 4. two-parameter sweep: MPI, shards, kill and resume.
W="sweep --param a --range 1:3 --values 4 --param2 V --range2 1/2:2 --values2 3 --init aimed --x -6:6 --y -6:6 --n 12 --blocks 2 --bisect 2 --no-progress"
"$foilx" $W --csv ref.csv --json ref.json --out ref.png > ref.txt
check "sweep2: one process exit 0" [ $? = 0 ]
check "sweep2: 12 grid points" [ "$(grep -c ',grid,' ref.csv)" = 12 ]
check "sweep2: a transition along each parameter" grep -q '"along": "a"' ref.json
$mpi -np 2 "$foilx" $W --csv w2.csv --json w2.json --out w2.png > w2.txt
same "sweep2: mpirun -np 2 = one process (CSV, JSON, figure)" ref w2.csv w2.json w2.png
for s in 0 1 2; do "$foilx" $W --shard $s/3 --part p$s.units > /dev/null || fail=1; done
$mpi -np 2 "$foilx" merge --csv m.csv --json m.json p1.units p0.units p2.units > /dev/null
same "sweep2: shards merged (under 2 ranks) = single run" ref m.csv m.json
# a longer one to kill: 12 points x 6 blocks of a 30 x 30 grid
W2="sweep --param a --range 1:3 --values 4 --param2 V --range2 1/2:2 --values2 3 --init aimed --x -6:6 --y -6:6 --n 30 --blocks 6 --bisect 1 --no-progress"
"$foilx" $W2 --csv ref.csv --json ref.json > /dev/null
killrun ck.units u 8 kw.csv "$foilx" $W2 --csv kw.csv --json kw.json --resume ck.units
check "sweep2: killed before the end" [ ! -e kw.csv ]
$mpi -np 2 "$foilx" $W2 --csv kw.csv --json kw.json --resume ck.units > kw.txt
check "sweep2: resumed run took units from the checkpoint" grep -q '[1-9][0-9]* taken from files' kw.txt
same "sweep2: killed and resumed under 2 ranks = uninterrupted" ref kw.csv kw.json

exit $fail
