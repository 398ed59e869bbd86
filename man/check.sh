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
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
commands=$("$foilx" --help | sed -n '/^Commands:/,/^$/p' | grep -E '^  [a-z]' | awk '{print $1}')
[ "$(echo "$commands" | wc -l)" -ge 10 ] || err "too few commands in foilx --help: $commands"
page=$dir/man1/foilx.1
[ -s "$page" ] || err "no page foilx.1"
for c in $commands; do
    grep -q "foilx\\\\-$c (1)" "$page" || err "foilx.1 does not list $c"
    p=$dir/man1/foilx-$c.1
    [ -s "$p" ] || { err "no page for $c"; continue; }
    # the options of the help, one a line, and each as the page must show it
    "$foilx" "$c" --help > "$tmp/$c.help"
    grep -oE '^  --[A-Za-z0-9-]+' "$tmp/$c.help" | sed 's/^  //' > "$tmp/$c.opts" || true
    # a help without an option table (merge): the options of its synopsis, for the completion
    if [ -s "$tmp/$c.opts" ]; then cp "$tmp/$c.opts" "$tmp/$c.copts"
    else sed -n '/^Usage:/,/^$/p' "$tmp/$c.help" | grep -oE -- '--[A-Za-z0-9-]+' | sort -u > "$tmp/$c.copts" || true; fi
    missing=$(awk -v list="$(cat "$tmp/$c.opts")" '
                   /^\.B / { o = $2; gsub(/\\-/, "-", o); have[o] = 1 }
                   END { n = split(list, want, "\n")
                         for (i = 1; i <= n; i++) if (!(want[i] in have)) printf "%s ", want[i] }' "$p")
    [ -z "$missing" ] || err "page of $c lacks $missing"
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

# bash completion, driven as bash would (one bash for every case)
comp=$dir/bash-completion/foilx
[ -s "$comp" ] || err "no completion file"
if command -v bash >/dev/null 2>&1 && [ -s "$comp" ]; then
    "$foilx" equilibria --help | grep -oE -- '--format [a-z|]+' | head -n 1 | sed 's/--format //' \
        | tr '|' '\n' | sort > "$tmp/format.want"
    printf '%s\n' $commands --help --version | sort > "$tmp/commands.want"
    bash -c '
        . "$1"; tmp=$2; shift 2
        complete_words() { COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); COMPREPLY=(); _foilx
                           printf "%s\n" "${COMPREPLY[@]}" | sed "/^\$/d" | sort; }
        complete_words foilx "" > "$tmp/commands.got"
        for c in "$@"; do complete_words foilx "$c" -- > "$tmp/$c.got"; done
        complete_words foilx equilibria --format "" > "$tmp/format.got"
        complete_words foilx equilibria --a "" > "$tmp/value.got"
        complete_words foilx equilibria --di > "$tmp/prefix.got"
        complete_words foilx equilibria --format = j > "$tmp/eq.got"
    ' sh "$comp" "$tmp" $commands
    cmp -s "$tmp/commands.want" "$tmp/commands.got" || err "completion of the command: $(cat "$tmp/commands.got" | tr '\n' ' ')"
    for c in $commands; do
        sort "$tmp/$c.copts" > "$tmp/$c.want"
        cmp -s "$tmp/$c.want" "$tmp/$c.got" || err "completion of $c options differs from its --help: $(tr '\n' ' ' < "$tmp/$c.got")"
    done
    [ -s "$tmp/format.want" ] && cmp -s "$tmp/format.want" "$tmp/format.got" \
        || err "completion of equilibria --format: $(tr '\n' ' ' < "$tmp/format.got")"
    [ ! -s "$tmp/value.got" ] || err "completion after --a (a number) offers $(cat "$tmp/value.got")"
    [ "$(cat "$tmp/prefix.got")" = "--digits" ] || err "completion of --di: $(cat "$tmp/prefix.got")"
    [ "$(cat "$tmp/eq.got")" = "json" ] || err "completion of --format=j: $(cat "$tmp/eq.got")"
fi
[ $fail = 0 ] && echo "man_pages: PASS ($(echo $commands | wc -w) commands)"
exit $fail
