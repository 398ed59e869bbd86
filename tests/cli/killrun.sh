# Shared by the CLI tests that kill a run and resume it (cli_mpi, cli_resume,
# cli_sweep): . "$2/tests/cli/killrun.sh".
# units FILE TAG: the number of lines of FILE starting with "TAG ".
# killrun FILE TAG MIN "OUT..." CMD...: runs CMD in the background and kills it
# (kill -9) once FILE has MIN lines starting with TAG (or after KILLRUN_POLLS
# polls of 0.01 s, default 1000). A loaded or fast machine can let the run
# finish between the poll and the kill (one of the files OUT then exists): it
# is retried up to twice with a fresh FILE, killed at the first line.
# same DESC REF OUT...: each OUT equal to REF.ext (byte for byte), else fail=1.
# (lib.sh, sourced first, gives set -u, fail, tmp and check.)
same() { _s=$1; _r=$2; shift 2; for f in "$@"; do cmp -s "$_r.${f##*.}" "$f" || { echo "FAIL: $_s ($f differs from $_r.${f##*.})" >&2; fail=1; return; }; done; echo "ok: $_s"; }
units() { n=$(grep -c "^$2 " "$1" 2> /dev/null); echo "${n:-0}"; }   # grep -c prints 0 and fails on no match
killrun() {
    _f=$1; _t=$2; _m=$3; _o=$4; shift 4
    for _try in 1 2 3; do
        rm -f "$_f" $_o
        "$@" > /dev/null 2>&1 &
        _p=$!
        _i=0
        while [ "$(units "$_f" "$_t")" -lt "$_m" ] && [ $_i -lt "${KILLRUN_POLLS:-1000}" ]; do sleep 0.01; _i=$((_i + 1)); done
        kill -9 $_p 2> /dev/null
        wait $_p 2> /dev/null
        _done=0
        for _x in $_o; do [ -e "$_x" ] && _done=1; done
        [ $_done = 0 ] && return 0
        echo "note: run $_try finished before the kill; again" >&2
        _m=1
    done
}
