#!/bin/sh
# Output files (issue 9): never replace what is not a regular file (devices,
# FIFOs, symlinks), no silent success when a write fails (/dev/full, a full
# file system), a figure and its CSV land together or not at all, no
# temporary file left behind (SIGHUP included), one line on every failure.
set -u
foilx=$1
case $foilx in /*) ;; *) foilx=$(pwd)/$foilx ;; esac
fail=0
tmp=$(mktemp -d)
mnt=""
trap 'if [ -n "$mnt" ]; then umount "$mnt" 2>/dev/null; fi; rm -rf "$tmp"' EXIT
check() { d=$1; shift; if "$@"; then :; else echo "FAIL: $d" >&2; fail=1; fi; }
# No temporary file (old name.tmp.PID or .foilx.XXXXXX) under a directory.
notmp() { [ -z "$(find "$1" -name '.foilx.*' -o -name '*.tmp.*' | head -1)" ]; }
lines() { wc -l < "$1" | tr -d ' '; }

# A device that fails every write: a private node like /dev/full (given to
# --out: a broken build would replace it, so never the system's), and for
# standard output /dev/full itself when there is no private one.
full=""
fullout=""
if mknod "$tmp/full" c 1 7 2>/dev/null && [ -c "$tmp/full" ]; then full=$tmp/full; fullout=$full
elif [ -c /dev/full ]; then full=/dev/full
fi
# A device that swallows every write (a private /dev/null), so that a broken
# build replaces a scratch node, never the system's.
null=""
if mknod "$tmp/null" c 1 3 2>/dev/null && [ -c "$tmp/null" ]; then null=$tmp/null; fi

# --- devices and FIFOs are written in place, never replaced
if [ -n "$null" ]; then
    "$foilx" equilibria --out "$null" > /dev/null 2> "$tmp/err"; st=$?
    check "--out onto a device: exit 0 (got $st)" [ $st = 0 ]
    check "--out onto a device: still a device" [ -c "$null" ]
    ln -s "$null" "$tmp/null.svg"
    "$foilx" surface --n 8 --out "$tmp/null.svg" > /dev/null 2> "$tmp/err"; st=$?
    check "figure onto a symlink to a device: exit 0 (got $st)" [ $st = 0 ]
    check "figure onto a symlink to a device: still a symlink" [ -L "$tmp/null.svg" ]
    check "figure onto a symlink to a device: device intact" [ -c "$null" ]
    rm -f "$tmp/null.svg" "$tmp/null.csv" "$tmp/null.svg.csv"
else
    echo "cli_outputs: mknod not allowed, device case skipped (FIFO case runs)"
fi
mkfifo "$tmp/fifo"
cat "$tmp/fifo" > "$tmp/fifo.out" &
reader=$!
"$foilx" equilibria --out "$tmp/fifo" > /dev/null 2> "$tmp/err"; st=$?
# the reader waits forever if the FIFO was never opened for writing
( sleep 5; kill $reader 2>/dev/null ) &
wait $reader
check "--out onto a FIFO: exit 0 (got $st)" [ $st = 0 ]
check "--out onto a FIFO: still a FIFO" [ -p "$tmp/fifo" ]
check "--out onto a FIFO: the reader got the table" grep -q "^# count: " "$tmp/fifo.out"
rm -f "$tmp/fifo" "$tmp/fifo.out"

# --- a symlink: its target is written, the link stays
mkdir "$tmp/d"
echo old > "$tmp/d/target.txt"
ln -s d/target.txt "$tmp/link.txt"
"$foilx" equilibria --out "$tmp/link.txt" > /dev/null 2> "$tmp/err"; st=$?
check "symlink: exit 0 (got $st)" [ $st = 0 ]
check "symlink: still a symlink" [ -L "$tmp/link.txt" ]
check "symlink: target written" grep -q "^# count: " "$tmp/d/target.txt"
check "symlink: no temporary file" notmp "$tmp"
ln -s nowhere/x.txt "$tmp/dangling.txt"
"$foilx" equilibria --out "$tmp/dangling.txt" > "$tmp/out" 2> "$tmp/err"; st=$?
check "dangling symlink: refused, exit 2 (got $st)" [ $st = 2 ]
check "dangling symlink: one line" [ "$(lines "$tmp/err")" = 1 ]
check "dangling symlink: still a symlink" [ -L "$tmp/dangling.txt" ]
rm -rf "$tmp/d" "$tmp/link.txt" "$tmp/dangling.txt"

# --- write errors: standard output and files on a device that is full
if [ -n "$full" ]; then
    for cmd in "equilibria" "system" "eval --x 0 --y 1" "bifurcation --q1 1 --q2 1 --a-range 1:2" \
               "dipole" "continue --a 1.5:2 --seeds 2" "audit" "--help" "equilibria --help" \
               "orbit --x0 0 --y0 1 --tmax 1"; do
        # shellcheck disable=SC2086
        "$foilx" $cmd > "$full" 2> "$tmp/err"; st=$?
        check "'$cmd' > full: exit 1 (got $st)" [ $st = 1 ]
        check "'$cmd' > full: one line ($(lines "$tmp/err"))" [ "$(lines "$tmp/err")" = 1 ]
        check "'$cmd' > full: says the write failed" grep -q "write failed" "$tmp/err"
    done
fi
if [ -n "$fullout" ]; then
    full=$fullout
    "$foilx" equilibria --out "$full" 2> "$tmp/err"; st=$?
    check "--out full: exit 1 (got $st)" [ $st = 1 ]
    check "--out full: one line" [ "$(lines "$tmp/err")" = 1 ]
    check "--out full: still a device" [ -c "$full" ]
    # the CSV fails: the figure must not land either
    (cd "$tmp" && "$foilx" orbit --x0 0 --y0 1 --tmax 2 --csv "$full" --out o.png > /dev/null 2> err); st=$?
    check "CSV fails: exit 1 (got $st)" [ $st = 1 ]
    check "CSV fails: no figure" [ ! -e "$tmp/o.png" ]
    check "CSV fails: no temporary file" notmp "$tmp"
    (cd "$tmp" && "$foilx" basins --n 8 --stride 1 --no-progress --out b.png --grid "$full" > /dev/null 2> err); st=$?
    check "basins grid fails: exit 1 (got $st)" [ $st = 1 ]
    check "basins grid fails: no figure" [ ! -e "$tmp/b.png" ]
    check "basins grid fails: no CSV" [ ! -e "$tmp/b.csv" ]
    rm -f "$tmp/err"
else
    echo "cli_outputs: mknod not allowed: --out onto a full device skipped"
fi
if [ -z "$full" ]; then
    echo "FAIL: no device that is full (/dev/full missing and mknod refused)" >&2
    fail=1
fi

# --- a full file system: figures must not be left truncated
if mkdir "$tmp/small" && mount -t tmpfs -o size=64k tmpfs "$tmp/small" 2>/dev/null; then
    mnt=$tmp/small
    (cd "$mnt" && "$foilx" diagram --out d.svg > "$tmp/out" 2> "$tmp/err"); st=$?
    check "full fs diagram: exit 1 (got $st)" [ $st = 1 ]
    check "full fs diagram: one line" [ "$(lines "$tmp/err")" = 1 ]
    check "full fs diagram: no file" [ -z "$(ls -A "$mnt")" ]
    check "full fs diagram: nothing on stdout" [ ! -s "$tmp/out" ]
    for job in "orbit --x0 0 --y0 1 --px0 0.3 --tmax 50 --out o.png" "hill --n 200 --out h.png" \
               "surface --n 60 --out s.pdf" "streamlines --xc 0 --yc 2 --out f.png" \
               "portrait --line --out p.png" "scatter --n 400 --no-progress --out s.png" \
               "basins --n 120 --no-progress --out b.png"; do
        # shellcheck disable=SC2086
        (cd "$mnt" && "$foilx" $job > /dev/null 2> "$tmp/err"); st=$?
        check "full fs '$job': exit 1 (got $st)" [ $st = 1 ]
        check "full fs '$job': no file left ($(ls -A "$mnt" | head -3))" [ -z "$(ls -A "$mnt")" ]
        rm -rf "${mnt:?}"/* "$mnt"/.foilx.* 2>/dev/null
    done
    head -c 40000 /dev/zero > "$mnt/fill"   # leave less room than a figure needs
    "$foilx" reproduce --out "$mnt/r" --only fig10 > /dev/null 2> "$tmp/err"; st=$?
    check "full fs reproduce: exit 1 (got $st)" [ $st = 1 ]
    check "full fs reproduce: no index claiming success" sh -c '[ ! -e "$1" ] || grep -q FAILED "$1"' _ "$mnt/r/index.md"
    check "full fs reproduce: no truncated figure" [ ! -e "$mnt/r/fig10_bifurcation_q1_eq_q2.png" ]
    umount "$mnt"
    mnt=""
else
    echo "cli_outputs: mounting a small tmpfs is not allowed here: full-file-system case skipped"
fi

# --- outputs that cannot be created: one line, exit 2, nothing written
mkdir "$tmp/dir"
for args in "bifurcation --out $tmp/dir" "bifurcation --out ''" "equilibria --out ''" \
            "equilibria --out $tmp/nodir/x.txt" "continue --out ''" "continue --out $tmp/dir/" \
            "diagram --out $tmp/nodir/d.svg" "orbit --x0 0 --y0 1 --csv $tmp/dir" \
            "audit --out $tmp/dir" "dipole --k 1:2 --out $tmp/nodir/r.csv"; do
    eval "set -- $args"
    (cd "$tmp" && "$foilx" "$@" > "$tmp/out" 2> "$tmp/err"); st=$?
    check "'$args': exit 2 (got $st)" [ $st = 2 ]
    check "'$args': one line ($(lines "$tmp/err"))" [ "$(lines "$tmp/err")" = 1 ]
    check "'$args': nothing on stdout" [ ! -s "$tmp/out" ]
done
check "no hidden .csv from --out ''" [ ! -e "$tmp/.csv" ]
check "no hidden .json from --out ''" [ ! -e "$tmp/.json" ]
mkdir "$tmp/p.csv"
(cd "$tmp" && "$foilx" continue --a 1.5:2 --seeds 2 --out p > out 2> err); st=$?
check "continue p.csv a directory: exit 2 (got $st)" [ $st = 2 ]
check "continue p.csv a directory: no p.json left" [ ! -e "$tmp/p.json" ]
rm -rf "$tmp/p.csv" "$tmp/dir"

# --- two outputs on one path: refused before any work
(cd "$tmp" && "$foilx" basins --n 8 --out s.png --grid s.png > out 2> err); st=$?
check "basins --out s.png --grid s.png: exit 2 (got $st)" [ $st = 2 ]
check "same path: named" grep -q "same file" "$tmp/err"
check "same path: nothing written" [ ! -e "$tmp/s.png" ]
(cd "$tmp" && "$foilx" orbit --x0 0 --y0 1 --out o.png --csv ./o.png > out 2> err); st=$?
check "orbit --out o.png --csv ./o.png: exit 2 (got $st)" [ $st = 2 ]
(cd "$tmp" && "$foilx" scatter --n 5 --out s.png --out-b1 ../$(basename "$tmp")/s.png > out 2> err); st=$?
check "scatter --out s.png --out-b1 (same via ..): exit 2 (got $st)" [ $st = 2 ]
rm -f "$tmp/out" "$tmp/err"

# --- a legal long file name (250 characters)
long=$(printf 'a%.0s' $(seq 1 246)).txt
"$foilx" equilibria --out "$tmp/$long" 2> "$tmp/err"; st=$?
check "250-character name: exit 0 (got $st)" [ $st = 0 ]
check "250-character name: written" [ -s "$tmp/$long" ]
rm -f "$tmp/$long" "$tmp/err"

# --- PLplot errors: one line, exit 1, no file
(cd "$tmp" && "$foilx" surface --n 20 --out s.svg --a 1e30 > out 2> err); st=$?
check "PLplot error: exit 1 (got $st)" [ $st = 1 ]
check "PLplot error: one line ($(lines "$tmp/err"))" [ "$(lines "$tmp/err")" = 1 ]
check "PLplot error: no figure" [ ! -e "$tmp/s.svg" ]
check "PLplot error: no CSV" [ ! -e "$tmp/s.csv" ]
check "PLplot error: nothing on stdout" [ ! -s "$tmp/out" ]
rm -f "$tmp/out" "$tmp/err"

# --- signals: temporary files removed, exit 128 + n
for sig in HUP TERM INT; do
    "$foilx" reproduce --out "$tmp/sig" --only dyn-basins > /dev/null 2>&1 &
    pid=$!
    n=0
    while [ $n -lt 100 ] && [ -z "$(find "$tmp/sig" -name '.foilx.*' 2>/dev/null | head -1)" ]; do
        sleep 0.1; n=$((n + 1))
    done
    kill -$sig $pid
    wait $pid; st=$?
    case $sig in HUP) want=129;; TERM) want=143;; INT) want=130;; esac
    check "SIG$sig: exit $want (got $st)" [ $st = $want ]
    check "SIG$sig: no temporary file" notmp "$tmp/sig"
    rm -rf "$tmp/sig"
done

check "no temporary file anywhere" notmp "$tmp"
if [ $fail = 0 ]; then echo "cli_outputs: PASS"; else echo "cli_outputs: FAIL"; fi
exit $fail
