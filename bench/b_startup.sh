#!/bin/sh
# Start-up (issue 13): CPU time (perf stat's task-clock, in ms) of a whole
# `foilx equilibria` process for (2.1) against an empty C program linked
# against Debian's FLINT and Arb, run in turn (A B A B ...), with the median
# of each and the median of the pairwise ratios A/B (robust when the shared
# machine's speed drifts). Also `foilx --version` (start-up alone).
# Usage: sh bench/b_startup.sh PATH_TO_FOILX [RUNS]   (default 41 runs; needs perf)
set -eu
foilx=$1; runs=${2:-41}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
printf '#include <arb.h>\nint main(void) { arb_t x; arb_init(x); arb_clear(x); flint_cleanup(); return 0; }\n' > "$tmp/empty.c"
cc -O2 -o "$tmp/empty" "$tmp/empty.c" -lflint-arb -lflint -lmpfr -lgmp
command -v perf > /dev/null || { echo "b_startup.sh: needs perf (linux-perf)"; exit 2; }
cpu() { perf stat -x, -e task-clock -o "$tmp/t" "$@" > /dev/null 2>&1 || true; awk -F, '/task-clock/ { printf "%.4f\n", $1 / 1000 }' "$tmp/t"; }
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
for what in equilibria --version; do
    : > "$tmp/a"; : > "$tmp/b"; : > "$tmp/r"
    cpu "$foilx" $what > /dev/null; cpu "$tmp/empty" > /dev/null   # warm-up
    i=0
    while [ $i -lt "$runs" ]; do
        a=$(cpu "$foilx" $what); b=$(cpu "$tmp/empty")
        echo "$a" >> "$tmp/a"; echo "$b" >> "$tmp/b"
        awk -v a="$a" -v b="$b" 'BEGIN { if (b > 0) printf "%.4f\n", a / b }' >> "$tmp/r"
        i=$((i + 1))
    done
    printf 'foilx %-11s CPU median %.1f ms; empty FLINT/Arb program %.1f ms; ratio of medians %.2f; median of %d pairwise ratios %.2f\n' \
        "$what" "$(median < "$tmp/a" | awk '{ print 1000 * $1 }')" "$(median < "$tmp/b" | awk '{ print 1000 * $1 }')" \
        "$(awk -v a="$(median < "$tmp/a")" -v b="$(median < "$tmp/b")" 'BEGIN { print a / b }')" \
        "$(wc -l < "$tmp/r")" "$(median < "$tmp/r")"
done
