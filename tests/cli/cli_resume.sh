#!/bin/sh
# --resume in one process (no mpirun; src/cli/par_runs.c computes several
# chunks at once, one per OpenMP thread, and appends each to the checkpoint
# as it finishes): on 1 and 2 threads the files equal those of a run without
# --resume; a run killed (kill -9) and resumed gives the same files and reuses
# every complete line the killed run left; a checkpoint written on one thread
# serves two and the reverse; every line of a finished checkpoint is whole.
# Usage: cli_resume.sh FOILX SOURCE_DIR
foilx=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
. "$2/tests/cli/lib.sh"       # set -u, fail, tmp, check (before the cd: $2 may be relative)
. "$2/tests/cli/killrun.sh"   # units, killrun, same
cd "$tmp" || exit 1
# the complete chunk lines of a checkpoint (a kill may cut the last one)
whole() { n=$(grep -c '^c [0-9a-f]\{16\} [0-9a-f]\{16\} [0-9]* [0-9a-f]* end$' "$1" 2> /dev/null); echo "${n:-0}"; }
taken() { sed -n "s/^checkpoint $2: \([0-9]*\) of \([0-9]*\) chunks.*/\1 \2/p" "$1"; }
B="basins --n 80 --stride 2 --no-progress"
S="scatter --E 1,2 --b0 -6:6 --n 240 --no-progress"
for t in 1 2; do
    export OMP_NUM_THREADS=$t
    "$foilx" $B --csv ref.csv --grid ref.bin > /dev/null
    rm -f ck.runs
    "$foilx" $B --csv r.csv --grid r.bin --resume ck.runs > r.txt
    check "basins, $t thread(s): --resume exit 0" [ $? = 0 ]
    same "basins, $t thread(s): --resume = without (CSV, grid)" ref r.csv r.bin
    set -- $(taken r.txt ck.runs)
    check "basins, $t thread(s): every chunk computed, one whole line each" [ "${1:-x}" = 0 -a "$(whole ck.runs)" = "${2:-y}" -a "$(wc -l < ck.runs)" = $((${2:-0} + 1)) ]
    killrun ck.runs c 20 k.csv "$foilx" $B --csv k.csv --resume ck.runs
    check "basins, $t thread(s): killed before the end (no CSV)" [ ! -e k.csv ]
    w=$(whole ck.runs)
    "$foilx" $B --csv k.csv --grid k.bin --resume ck.runs > k.txt
    check "basins, $t thread(s): resumed exit 0" [ $? = 0 ]
    same "basins, $t thread(s): killed and resumed = uninterrupted" ref k.csv k.bin
    set -- $(taken k.txt ck.runs)
    check "basins, $t thread(s): the $w whole lines left by the kill all reused ($*)" [ "${1:-x}" = "$w" -a "$w" -gt 0 ]

    "$foilx" $S --csv ref.csv > /dev/null
    killrun cs.runs c 3 ks.csv "$foilx" $S --csv ks.csv --resume cs.runs
    check "scatter, $t thread(s): killed before the end (no CSV)" [ ! -e ks.csv ]
    w=$(whole cs.runs)
    "$foilx" $S --csv ks.csv --resume cs.runs > ks.txt
    same "scatter, $t thread(s): killed and resumed = uninterrupted" ref ks.csv
    set -- $(taken ks.txt cs.runs)
    check "scatter, $t thread(s): the $w whole lines all reused ($*)" [ "${1:-x}" = "$w" ]
    cp ref.csv ref$t.csv
    rm -f cs.runs
done
same "scatter: 1 thread = 2 threads" ref1 ref2.csv

# a checkpoint of one thread serves two, and the reverse: nothing recomputed
for a in 1 2; do
    b=$((3 - a))
    rm -f x.runs
    OMP_NUM_THREADS=$a "$foilx" $B --csv x.csv --resume x.runs > /dev/null
    OMP_NUM_THREADS=$b "$foilx" $B --csv y.csv --resume x.runs > y.txt
    set -- $(taken y.txt x.runs)
    check "basins: a checkpoint of $a thread(s) read on $b: all $2 chunks taken" [ "${1:-x}" = "${2:-y}" ]
    cmp -s x.csv y.csv
    check "basins: $a and $b thread(s) from one checkpoint, same CSV" [ $? = 0 ]
done
exit $fail
