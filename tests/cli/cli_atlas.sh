#!/bin/sh
# foilx atlas: the summary (text, JSON), --query (located counts against foilx equilibria), bad input.
F="$1"
T=$(mktemp -d /tmp/foilx_cli_atlas_XXXXXX)
trap 'rm -rf "$T"' EXIT
fail=0
bad() {
    out="$1"; shift
    "$F" "$@" >"$T/out" 2>"$T/err"
    st=$?
    if [ $st -ne 2 ] || [ "$(wc -l <"$T/err")" -ne 1 ] || { [ -n "$out" ] && [ -e "$out" ]; }; then
        echo "FAIL: $* -> status $st, stderr:"; cat "$T/err"; fail=1
    fi
}
"$F" atlas >"$T/s" || { echo "FAIL: atlas summary"; fail=1; }
grep -q '^# elimination with a and k symbolic: proven' "$T/s" || { echo "FAIL: not proven"; fail=1; }
grep -q '^  k = 1/5: from a = 0: 0; from a = 1.000000000: 1; from a = 1.772467429: 5; from a = 1.909466262: 3; to infinity$' "$T/s" \
    || { echo "FAIL: slice 1/5"; grep 'k = 1/5' "$T/s"; fail=1; }
grep -q '^  k = 1: from a = 0: 0; from a = 1.000000000: 1; from a = 1.414213562: 5; from a = 1.553773974: 3; to infinity$' "$T/s" \
    || { echo "FAIL: slice 1"; fail=1; }
"$F" atlas --format json >"$T/j" || { echo "FAIL: json"; fail=1; }
grep -q '"closed_form": {"Q": "' "$T/j" && grep -q '"name": "fold"' "$T/j" || { echo "FAIL: json content"; fail=1; }
if command -v python3 >/dev/null; then
    python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$T/j" || { echo "FAIL: json does not parse"; fail=1; }
fi
grep -q '^  all cells of the decomposition of the strip (2-cells, 1-cells, points; the edges included): [0-9]* certified, [0-9]* undecided$' "$T/s" \
    || { echo "FAIL: all cells line"; fail=1; }
# the fibres over the irrational critical k: the summary line, the JSON totals add up, and sampled open
# a-intervals' counts equal foilx equilibria at the segment's end (a_witness, k_below)
grep -q '^  fibres over the [0-9]* irrational critical k values (k_c a ball, .*: [0-9]* with their points isolated; [0-9]* open a-intervals (1-cells) certified by the segment argument .*, [0-9]* undecided; by count: .*; [0-9]* points (0-cells) certified, [0-9]* undecided; by count: .*; maximum [0-9]*; ' "$T/s" \
    || { echo "FAIL: irrational fibres line"; grep 'irrational critical' "$T/s"; fail=1; }
if command -v python3 >/dev/null; then
    python3 - "$T/j" >"$T/irr" <<'PY' || { echo "FAIL: irrational fibres JSON"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))["decomposition"]["irrational_fibres"]
F = d["fibres"]
assert d["total"] == len(F) > 0
cells = [c for f in F for c in f["cells"]]
pts = [p for f in F for p in f["points"]]
assert d["one_cells_certified"] == sum(c["certified"] for c in cells)
assert d["one_cells_certified"] + d["one_cells_undecided"] == len(cells)
assert d["points_certified"] == sum(p["certified"] for p in pts)
assert d["points_certified"] + d["points_undecided"] == len(pts)
for f in F:
    assert len(f["cells"]) == len(f["points"]) + 1
for c in cells[::37]:
    print(c["a_witness"], c["k_below"], c["count"])
PY
    while read -r a k n; do
        m=$("$F" equilibria --a "$a" --q1 1 --q2 "$k" --format json | sed -n 's/.*"count": \([0-9]*\).*/\1/p' | head -1)
        [ "$m" = "$n" ] || { echo "FAIL: irrational fibre cell a=$a k'=$k: atlas $n, core $m"; fail=1; }
    done <"$T/irr"
fi
# the critical values of the edge tables, counted at the point: on k = 1 all 9 (7 irrational) exactly,
# the neighbouring cells of the table of q1 = q2 on both sides within one fold / pitchfork of them
if command -v python3 >/dev/null; then
    "$F" bifurcation --q1 1 --q2 1 --format json >"$T/b11" || { echo "FAIL: bifurcation q1 = q2"; fail=1; }
    python3 - "$T/j" "$T/b11" <<'PY' || { echo "FAIL: table_points JSON"; fail=1; }
import json, sys
d = json.load(open(sys.argv[1]))["decomposition"]
P = [p for p in d["table_points"] if p["k"] == "1"]
assert len(P) == 9 and all(p["certified"] for p in P), P
assert sum(p["polynomial"].count("a^") > 0 for p in P) == 7
assert d["edges"]["cells_undecided"] == 0
assert sum(p["degenerate"] for p in P) == 3
# where each count occurs on the open 2-cells (the README's global facts): 0 and 3 for every k,
# 5 exactly for 0 < k < 1, 1 and 2 on either side of one critical k ~ -0.2521
K = [float(c["value"]) for c in d["critical_k"]]
occ = {}
for i, iv in enumerate(d["intervals"]):
    for c in iv["cells"]:
        occ.setdefault(c["count"], set()).add(i)
assert sorted(occ) == [0, 1, 2, 3, 5], sorted(occ)
every = set(range(len(K) + 1))
assert occ[0] == every and occ[3] == every
z = K.index(0.0)
assert occ[5] == set(range(z + 1, len(K) + 1))
s = min(occ[1])
assert occ[1] == set(range(s, len(K) + 1)) and occ[2] == set(range(0, s)) and abs(K[s - 1] + 0.2521232) < 1e-6
C = json.load(open(sys.argv[2]))["cells"]
assert len(C) == len(P) + 1
P.sort(key=lambda p: float(p["a_approx"]))
for i, p in enumerate(P):
    assert p["saddle"] + p["maximum"] + p["minimum"] + p["degenerate"] == p["count"]
    assert p["degenerate"] == 0 or p["degenerate_type"]
    lo, hi = sorted((C[i]["count"], C[i + 1]["count"]))
    assert lo <= p["count"] <= hi, (p, C[i], C[i + 1])
    # nondegenerate equilibria persist to both sides
    assert p["count"] - p["degenerate"] <= lo, (p, lo)
PY
fi
grep -q '^    k = 1, a = 1.41421356237310 (root of a^2-2; exact on the axes): 3 equilibria (1 on y = 0, 2 off it; 1 saddle, 0 maximum, 0 minimum, 2 degenerate, 0 type undecided) certified; degenerate: 2 on x = 0' "$T/s" \
    || { echo "FAIL: k = 1, a = sqrt 2 point"; grep '^    k = 1' "$T/s"; fail=1; }
# queries: the located count equals foilx equilibria at the point (q1 = 1, q2 = k, R = 1)
cat >"$T/q" <<'Q'
# a k
2 1/5
3/2 1/5
11/6 1/5
1 1/5
3/2 1
2 -1
7/4 -1/3
3/5 7/10
5/4 0
Q
"$F" atlas --query "$T/q" >"$T/a"; st=$?
[ $st -le 1 ] || { echo "FAIL: query status $st"; fail=1; }
[ "$(wc -l <"$T/a")" -eq 9 ] || { echo "FAIL: 9 answers expected"; cat "$T/a"; fail=1; }
grep -q '^a = 1, k = 1/5: 1-cell .*(contact-axis).*certified' "$T/a" || { echo "FAIL: a = 1 is on a contact-axis section (a certified 1-cell)"; fail=1; }
while read -r a k; do
    case "$a" in '#'*|'') continue;; esac
    n=$("$F" equilibria --a "$a" --q1 1 --q2 "$k" --format json | sed -n 's/.*"count": \([0-9]*\).*/\1/p' | head -1)
    grep "^a = $a, k = $k: " "$T/a" | grep -q ": $n equilibri" || { echo "FAIL: a=$a k=$k: core $n"; grep "^a = $a, k = $k:" "$T/a"; fail=1; }
done <"$T/q"
"$F" atlas --query "$T/q" --format json >"$T/aj"
grep -c '"certified": true' "$T/aj" | grep -q '^9$' || { echo "FAIL: json answers"; cat "$T/aj"; fail=1; }
printf '2 3/2\n' >"$T/b1"; bad "$T/o" atlas --query "$T/b1" --out "$T/o"
printf '0 1/2\n' >"$T/b2"; bad "$T/o" atlas --query "$T/b2" --out "$T/o"
printf '2\n' >"$T/b3"; bad "$T/o" atlas --query "$T/b3" --out "$T/o"
printf '2 x\n' >"$T/b4"; bad "$T/o" atlas --query "$T/b4" --out "$T/o"
bad "$T/o" atlas --query "$T/none" --out "$T/o"
bad "$T/o" atlas --format xml --out "$T/o"
# --figure: every certified pixel's count is the core's count at its exact centre (sampled)
"$F" atlas --figure "$T/at.png" --rows 20 --out "$T/fs" || { echo "FAIL: atlas --figure"; fail=1; }
[ -s "$T/at.png" ] && [ -s "$T/at_curves.csv" ] || { echo "FAIL: figure or curves CSV missing"; fail=1; }
[ "$(grep -c '^[0-9]' "$T/at.csv")" -eq 800 ] || { echo "FAIL: 20 x 40 pixels expected"; fail=1; }
grep '^[0-9]' "$T/at.csv" | awk -F, 'NR % 61 == 7' >"$T/sample"
[ "$(wc -l <"$T/sample")" -ge 12 ] || { echo "FAIL: sample"; fail=1; }
while IFS=, read -r j i k a cell n cert; do
    [ "$cert" = 1 ] || { echo "FAIL: pixel $j,$i not certified"; fail=1; continue; }
    ae="$((2 * i + 1))/20"; ke="$((2 * j - 19))/20"
    m=$("$F" equilibria --a "$ae" --q1 1 --q2 "$ke" --format json | sed -n 's/.*"count": \([0-9]*\).*/\1/p' | head -1)
    [ "$m" = "$n" ] || { echo "FAIL: pixel a=$ae k=$ke: figure $n, core $m"; fail=1; }
done <"$T/sample"
bad "$T/b.png" atlas --figure "$T/b.png" --rows 7
bad "$T/b.png" atlas --figure "$T/b.png" --a-max 0
bad "$T/b.png" atlas --figure "$T/b.png" --a-max 21
bad "$T/b.txt" atlas --figure "$T/b.txt"
[ ! -e "$T/b.csv" ] || { echo "FAIL: a refused figure left its CSV"; fail=1; }
[ $fail -eq 0 ] && echo "cli_atlas: PASS"
exit $fail
