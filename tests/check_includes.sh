#!/bin/sh
# The include rule of notes/architecture.md: every '#include "..."' of a module's
# file names a header of the same module or of a module it may include.
# Usage: check_includes.sh ROOT   (exit 0: rule kept; 1: a line per violation)
set -u
root=${1:-.}
rules=$(sed -n '/^```rules$/,/^```$/p' "$root/notes/architecture.md" | sed '1d;$d')
[ -n "$rules" ] || { echo "check_includes: no rules block in notes/architecture.md"; exit 1; }

module_of() {
    case $1 in
        src/api/foilx/*) echo public ;;
        src/*/*) echo "$1" | cut -d/ -f2 ;;
        poly/*) echo poly ;;
        continuation/*) echo continuation ;;
        bench/*) echo bench ;;
        tests/harness*) echo harness ;;
        tests/*/*) echo "$1" | cut -d/ -f2 ;;
        *) echo unknown ;;
    esac
}

cd "$root" || exit 1
bad=0
# every header of foilx, once (the search per include was the slow part)
headers=$(ls src/api/foilx/*.h src/*/*.h poly/*.h continuation/*.h tests/*.h tests/*/*.h 2>/dev/null)
for f in src/api/foilx/*.h src/*/*.[ch] poly/*.[ch] continuation/*.[ch] bench/*.c tests/*/*.c; do
    [ -f "$f" ] || continue
    case $f in tests/installed/*) continue ;; esac   # a consumer: installed headers only
    m=$(module_of "$f")
    allowed=$(printf '%s\n' "$rules" | sed -n "s/^$m:\(.*\)$/\1/p")
    if ! printf '%s\n' "$rules" | grep -q "^$m:"; then
        echo "$f: module '$m' is not in the rules"; bad=1; continue
    fi
    for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
        hit=$(printf '%s\n' "$headers" | grep -m 1 -e "/$h\$" -e "^$h\$")
        if [ -z "$hit" ]; then echo "$f: includes \"$h\", which is no header of foilx"; bad=1; continue; fi
        hm=$(module_of "$hit")
        [ "$hm" = "$m" ] && continue
        [ "$hm" = harness ] && case $f in tests/*) continue ;; esac
        case " $allowed " in *" $hm "*) continue ;; esac
        echo "$f: module '$m' includes \"$h\" of module '$hm', which the rule does not allow"
        bad=1
    done
done

# The clients of the public API (the "clients" block): quoted includes only of
# other clients, angle-bracket ones only of public, FLINT, Arb and C headers.
clients=$(sed -n '/^```clients$/,/^```$/p' notes/architecture.md | sed '1d;$d')
[ -n "$clients" ] || { echo "check_includes: no clients block in notes/architecture.md"; exit 1; }
std=" assert.h ctype.h errno.h float.h inttypes.h limits.h math.h stdarg.h stdbool.h stddef.h stdint.h stdio.h stdlib.h string.h time.h "
for f in $clients; do
    [ -f "$f" ] || { echo "$f: listed as a client of the public API but missing"; bad=1; continue; }
    for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
        printf '%s\n' "$clients" | grep -q -e "/$h\$" || {
            echo "$f: a client of the public API includes \"$h\", which is not a client header"; bad=1; }
    done
    for h in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*<\([^>]*\)>.*/\1/p' "$f"); do
        case $h in
            foilx/*|flint/*|arb.h|acb.h|arf.h|mag.h|arb_*.h|acb_*.h) continue ;;
            Python.h) case $f in python/*) continue ;; esac ;;
            unistd.h) case $f in src/cli/*) continue ;; esac ;;   # POSIX files (checkpoints)
        esac
        case $std in *" $h "*) continue ;; esac
        echo "$f: a client of the public API includes <$h>, which is not a public header"; bad=1
    done
done
[ $bad = 0 ] && echo "include rule: kept"
exit $bad
