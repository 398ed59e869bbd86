#!/bin/sh
# The man pages and the bash completion match the current --help texts:
# every command has a page naming each of its options, no page is left of a
# command that is gone, and the completion offers exactly the commands and
# each command's options (and the words of choices such as --format).
#   sh man/check.sh FOILX DIR   (DIR: the build's man/ with man1/ and bash-completion/)
set -eu
foilx=$1; dir=$2
fail=0
err() { echo "man_pages: $*"; fail=1; }
export ASAN_OPTIONS=detect_leaks=0
commands=$("$foilx" --help | sed -n '/^Commands:/,/^$/p' | grep -E '^  [a-z]' | awk '{print $1}')
[ "$(echo "$commands" | wc -l)" -ge 10 ] || err "too few commands in foilx --help: $commands"
page=$dir/man1/foilx.1
[ -s "$page" ] || err "no page foilx.1"
for c in $commands; do
    grep -q "foilx\\\\-$c (1)" "$page" || err "foilx.1 does not list $c"
    p=$dir/man1/foilx-$c.1
    [ -s "$p" ] || { err "no page for $c"; continue; }
    for o in $("$foilx" "$c" --help | grep -oE '^  --[A-Za-z0-9-]+' | sed 's/^  --//'); do
        esc=$(printf '%s' "$o" | sed 's/-/\\\\-/g')
        grep -q "^\\.B \\\\-\\\\-$esc\\( \\|\$\\)" "$p" || err "page of $c lacks --$o"
    done
done
for p in "$dir"/man1/foilx-*.1; do
    c=$(basename "$p" .1); c=${c#foilx-}
    echo "$commands" | grep -qx "$c" || err "stale page $p (no command $c)"
done
if command -v groff >/dev/null 2>&1; then
    for p in "$dir"/man1/*.1; do
        w=$(groff -man -Tutf8 -ww -z "$p" 2>&1) || err "groff failed on $p"
        [ -z "$w" ] || err "groff warns on $p: $w"
    done
fi

# bash completion, driven as bash would
comp=$dir/bash-completion/foilx
[ -s "$comp" ] || err "no completion file"
if command -v bash >/dev/null 2>&1 && [ -s "$comp" ]; then
    complete_words() {   # words... ; prints COMPREPLY sorted, one a line
        bash -c '. "$0"; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _foilx; printf "%s\n" "${COMPREPLY[@]}"' "$comp" "$@" | sort
    }
    got=$(complete_words foilx "")
    want=$(printf '%s\n' $commands --help --version | sort)
    [ "$got" = "$want" ] || err "completion of the command: got '$got'"
    for c in $commands; do
        got=$(complete_words foilx "$c" --)
        want=$("$foilx" "$c" --help | grep -oE '^  --[A-Za-z0-9-]+' | sed 's/^  //' | sort)
        [ "$got" = "$want" ] || err "completion of $c options differs from its --help: $(echo "$got" | tr '\n' ' ')"
    done
    got=$(complete_words foilx equilibria --format "" | tr '\n' ' ')
    want=$("$foilx" equilibria --help | grep -oE -- '--format [a-z|]+' | head -n 1 | sed 's/--format //' | tr '|' '\n' | sort | tr '\n' ' ')
    [ -n "$want" ] && [ "$got" = "$want" ] || err "completion of equilibria --format: got '$got', want '$want'"
    got=$(complete_words foilx equilibria --a "")
    [ -z "$got" ] || err "completion after --a (a number) offers '$got'"
    got=$(complete_words foilx equilibria --di)
    [ "$got" = "--digits" ] || err "completion of --di: got '$got'"
fi
[ $fail = 0 ] && echo "man_pages: PASS ($(echo $commands | wc -w) commands)"
exit $fail
