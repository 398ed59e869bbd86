#!/bin/sh
# The orbits of Fig. 5's separating curve, certified line by line, against the
# independent tracer foilx boundary (notes/validated.md, "Results"):
#   sh bench/b_valid_periodic_fig5.sh build/foilx [LINES]
# LINES (default the 27 lines -3.9 ... 3.9, step 0.3) as a space-separated list.
# Per line: kind, certified x0 ball, period ball, whether foilx boundary's
# bracket [x_lo, x_hi] (--tol 1e-11) contains the x0 ball, the distance, CPU s.
set -u
foilx=$1
lines=${2:-"-3.9 -3.6 -3.3 -3.0 -2.7 -2.4 -2.1 -1.8 -1.5 -1.2 -0.9 -0.6 -0.3 0 0.3 0.6 0.9 1.2 1.5 1.8 2.1 2.4 2.7 3.0 3.3 3.6 3.9"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-5s %-7s %-36s %-36s %-8s %-9s %s\n' y0 kind x0 period inside distance cpu_s
np=0; nin=0; n=0
for y in $lines; do
    n=$((n + 1))
    /usr/bin/time -f %U -o "$tmp/t" "$foilx" periodic --certify --y0 "$y" --json > "$tmp/p.json" 2> /dev/null
    rc=$?
    "$foilx" boundary --y "$y" --tol 1e-11 --format csv > "$tmp/b.csv" 2> /dev/null
    get() { sed -n "s/.*\"$1\": \"\\([^\"]*\\)\".*/\\1/p" "$tmp/p.json" | head -1; }
    if [ $rc = 0 ]; then
        np=$((np + 1))
        kind=$(get kind); x0=$(get x0); xr=$(get x0_radius); T=$(get period); Tr=$(get period_radius)
        res=$(awk -F, -v m="$x0" -v r="$xr" '/^0,/ { d = $4 - m; if (d < 0) d = -d;
              printf "%s %.2e", ($6 <= m + r && m - r <= $8) ? "yes" : "no", d; f = 1 } END { if (!f) print "- -" }' "$tmp/b.csv")
        case $res in yes*) nin=$((nin + 1));; esac
        printf '%-5s %-7s %-36s %-36s %-8s %-9s %s\n' "$y" "$kind" "$x0 +/- $xr" "$T +/- $Tr" ${res% *} ${res#* } "$(cat "$tmp/t")"
    else
        printf '%-5s not proven: %s\n' "$y" "$(sed -n 's/.*"reason": "\([^"]*\)".*/\1/p' "$tmp/p.json")"
    fi
done
echo "proven: $np of $n lines; x0 inside the foilx boundary bracket: $nin of $np"
