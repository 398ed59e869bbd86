#!/bin/sh
# Not a test (no t_/cli_ prefix): the byte-for-byte comparison of basins,
# basins --certify and scatter between two foilx binaries, run for the port
# of issue 13 (notes/api.md): sh record.sh OLD_FOILX old; sh record.sh NEW_FOILX new;
# diff -r old new. Timings in standard output and PDF dates are masked.
# REF_CK=FILE: also reuse a checkpoint FILE of basins --n 40 --stride 2.
# record.sh FOILX OUTDIR: the outputs of basins/scatter for the byte-for-byte comparison (issue 13 port)
set -u
foilx=$1; out=$2
rm -rf "$out"; mkdir -p "$out"; cd "$out" || exit 1
mpi="mpirun --allow-run-as-root --oversubscribe"
# run TAG ARGS...: stdout (timing lines filtered), stderr, exit code
filt() { sed -E -e 's/[0-9]+\.[0-9]+ s\b/X s/g' -e 's/\([0-9]+ trajectories\/s\)/(X trajectories\/s)/' -e 's/[0-9.]+ s CPU/X s CPU/' -e 's/\([0-9]+ trajectories\/s\)/(X)/' -e 's/, [0-9]+ trajectories\/s/, X trajectories\/s/' -e 's/"(seconds|cpu_seconds)": [0-9.]+/"\1": X/g' -e 's/^ranks .*/ranks X/' -e 's/[0-9]+ threads/N threads/'; }
run() { t=$1; shift; "$foilx" "$@" > "$t.stdout.raw" 2> "$t.stderr.raw"; echo $? > "$t.rc"; filt < "$t.stdout.raw" > "$t.stdout"; filt < "$t.stderr.raw" > "$t.stderr"; rm "$t.stdout.raw" "$t.stderr.raw"; }
mrun() { t=$1; np=$2; shift 2; $mpi -np $np "$foilx" "$@" > "$t.stdout.raw" 2> "$t.stderr.raw"; echo $? > "$t.rc"; filt < "$t.stdout.raw" > "$t.stdout"; rm "$t.stdout.raw" "$t.stderr.raw"; }
for th in 1 2; do
  export OMP_NUM_THREADS=$th
  run b_def$th basins --n 40 --no-progress --out b_def$th.png --grid b_def$th.bin
  run b_aim$th basins --a 3/2 --init aimed --V 3/2 --x -6:6 --y -6:6 --n 60 --stride 4 --no-progress --out b_aim$th.png --grid b_aim$th.bin
  run b_brute$th basins --nx 30 --ny 20 --stride 1 --halo 0 --no-symmetry --no-early --no-progress --csv b_brute$th.csv
  run b_sym$th basins --q1 1 --q2 1 --n 40 --x -4:4 --y -3:3 --no-progress --out b_sym$th.svg
  run b_stdout$th basins --n 16 --no-progress --csv -
  run b_cert$th basins --n 12 --certify --no-progress --out b_cert$th.png --grid b_cert$th.bin
  run b_certj$th basins --n 10 --a 3/2 --init aimed --V 3/2 --x -6:6 --y -6:6 --certify --json --passes 1 --no-progress --csv b_certj$th.csv
  run b_certl$th basins --nx 8 --ny 6 --certify --valid-method lohner --no-progress --csv -
  run s_def$th scatter --E 1,2 --b0 -6:6 --n 240 --no-progress --out s_def$th.png --out-b1 s_defb1$th.png
  run s_one$th scatter --E 0.5 --n 101 --no-early --no-progress --csv -
  run s_csv$th scatter --E 1/2,4 --b0 -3:3 --n 50 --y0 -20 --no-progress --csv s_csv$th.csv --out-b1 s_csvb1$th.pdf
done
export OMP_NUM_THREADS=1
# bad input
run bad1 basins --n -1 --csv bad1.csv
run bad2 basins --stride 3 --csv bad2.csv
run bad3 basins --halo 2 --csv bad3.csv
run bad4 basins --x 5:-5 --csv bad4.csv
run bad5 basins --n 1000 --certify --csv bad5.csv
run bad6 scatter --E 0 --csv bad6.csv
run bad7 scatter --E -1,2 --csv bad7.csv
run bad8 scatter --y0 -1 --b0 -3:3 --csv bad8.csv
run bad9 basins --n 6 --resume /etc/hostname --csv bad9.csv
run bad10 basins --init aimed --V nan --csv bad10.csv
run bad11 basins --passes 5 --certify --n 4 --csv bad11.csv
run bad12 scatter --n 0 --csv bad12.csv
run bad13 basins --nx 100000 --ny 2000 --csv bad13.csv
run bad14 scatter --E 1 --b0 2:1 --csv bad14.csv
run bad15 basins --n 8 --out bad15.gif
run bad16 scatter --n 10 --out bad16.gif
run bad17 basins --n 8 --certify --valid-method foo --csv bad17.csv
run b_certns basins --n 10 --q1 1 --q2 1 --x -4:4 --certify --no-symmetry --no-progress --csv b_certns.csv
# a checkpoint written by the reference binary, complete, reused
[ -n "${REF_CK:-}" ] && { "$foilx" basins --n 40 --stride 2 --no-progress --csv ck_old.csv --resume "$REF_CK" | filt > ck_old.stdout; }
# mpirun
B="basins --a 3/2 --init aimed --V 3/2 --x -6:6 --y -6:6 --n 60 --stride 4 --no-progress"
mrun m_b2 2 $B --out m_b2.png --grid m_b2.bin
mrun m_b3 3 $B --csv m_b3.csv
mrun m_bc2 2 basins --n 12 --certify --no-progress --out m_bc2.png
mrun m_bc3 3 basins --n 12 --certify --json --no-progress --csv m_bc3.csv
S="scatter --E 1,2 --b0 -6:6 --n 240 --no-progress"
mrun m_s2 2 $S --out m_s2.png --out-b1 m_s2b1.png
mrun m_s3 3 $S --csv m_s3.csv
# resume after a kill (as cli_mpi.sh), then resumed under 2 ranks and again in one process
units() { n=$(grep -c "^$2 " "$1" 2> /dev/null); echo "${n:-0}"; }
killrun() { _f=$1; _t=$2; _m=$3; _o=$4; shift 4
  for _try in 1 2 3; do rm -f "$_f" "$_o"; "$@" > /dev/null 2>&1 & _p=$!; _i=0
    while [ "$(units "$_f" "$_t")" -lt "$_m" ] && [ $_i -lt 1000 ]; do sleep 0.01; _i=$((_i + 1)); done
    kill -9 $_p 2> /dev/null; wait $_p 2> /dev/null; [ -e "$_o" ] || return 0; _m=1; done; }
B2="basins --n 80 --stride 2 --no-progress"
killrun ck.runs c 30 r_kb.csv "$foilx" $B2 --csv r_kb.csv --resume ck.runs
echo "killed: $(test -e r_kb.csv && echo finished || echo killed)" > r_kill.note
printf 'c 0123abcd 9' >> ck.runs
$mpi -np 2 "$foilx" $B2 --csv r_kb.csv --resume ck.runs > r_kb.txt 2>/dev/null; echo $? > r_kb.rc
"$foilx" $B2 --csv r_k1.csv --resume ck.runs | filt > r_k1.stdout
rm -f ck.runs
killrun ck2.runs c 3 r_ks.csv "$foilx" $S --csv r_ks.csv --resume ck2.runs
$mpi -np 2 "$foilx" $S --csv r_ks.csv --resume ck2.runs > r_ks.txt 2>/dev/null; echo $? > r_ks.rc
"$foilx" $S --csv r_ks1.csv --resume ck2.runs | filt > r_ks1.stdout
rm -f ck.runs ck2.runs r_kb.txt r_ks.txt
for f in *.pdf; do sed -i -e 's/CreationDate (D:[0-9]*Z)/CreationDate (X)/' "$f"; done
