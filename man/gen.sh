#!/bin/sh
# Generates the man pages (OUT/man1/foilx.1, OUT/man1/foilx-CMD.1) and the
# bash completion (OUT/bash-completion/foilx) from the --help texts of the
# built foilx: the command list of 'foilx --help' and, per command, its
# usage, description and option table. One source, so neither can drift.
#   sh man/gen.sh FOILX OUT
set -eu
foilx=$1; out=$2
rm -rf "$out/man1"   # no page of a command that is gone
mkdir -p "$out/man1" "$out/bash-completion"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# an instrumented build (FOILX_SANITIZE) must not fail the build on exit
export ASAN_OPTIONS=detect_leaks=0
version=$("$foilx" --version | awk '{print $2; exit}')
"$foilx" --help > "$tmp/top"
commands=$(awk '/^Commands:/ {f = 1; next} f && /^  [a-z]/ {print $1} f && /^$/ {f = 0}' "$tmp/top")
[ -n "$commands" ] || { echo "gen.sh: no commands in 'foilx --help'" >&2; exit 1; }

# roff escapes for a line of text: backslash, leading . and ', hyphens of options
esc_awk='
function esc(s) {
    gsub(/\\/, "\\e", s)
    gsub(/-/, "\\-", s)
    if (s ~ /^[.'"'"']/) s = "\\&" s
    return s
}
# an option line of cli_print_help: "  " then "--name[ META]" padded to 22, a space, the help
function parse_opt(line,   left, w, n) {
    if (length(line) >= 25 && substr(line, 25, 1) == " " && substr(line, 24, 1) != " ") {
        left = substr(line, 3, 22); HELP = substr(line, 26)
    } else {
        # longer than the column: "--name META help" with META in capitals
        n = split(substr(line, 3), w, " ")
        left = w[1]; HELP = substr(line, 3 + length(w[1]) + 1)
        if (n > 1 && w[2] ~ /^[A-Z][^a-z]*$/) { left = left " " w[2]; HELP = substr(HELP, length(w[2]) + 2) }
    }
    sub(/ +$/, "", left); sub(/^ +/, "", HELP)
    n = index(left, " ")
    if (n) { OPT = substr(left, 1, n - 1); META = substr(left, n + 1) } else { OPT = left; META = "" }
}'

# foilx.1
{
    printf '.TH FOILX 1 "" "foilx %s" "foilx manual"\n' "$version"
    awk "$esc_awk"'
        NR == 1 { next }
        /^Commands:/ { exit }
        /^$/ { if (started) para = 1; next }
        { if (!started) { printf ".SH NAME\nfoilx \\- %s\n.SH SYNOPSIS\n.B foilx\n.I COMMAND\n[\n.I OPTIONS\n]\n.SH DESCRIPTION\n", "certified equilibria, bifurcations and dynamics of a foil between two point sources"; started = 1 }
          else if (para) { print ".PP"; para = 0 }
          sub(/^foilx: /, "")
          print esc($0) }' "$tmp/top"
    echo '.SH COMMANDS'
    awk "$esc_awk"'
        /^Commands:/ { f = 1; next }
        f && /^$/ { exit }
        f { name = $1; sub(/^ +[^ ]+ +/, ""); printf ".TP\n.BR foilx\\-%s (1)\n%s\n", name, esc($0) }' "$tmp/top"
    echo '.SH OPTIONS'
    printf '.TP\n.B \\-\\-help\nthe list of commands\n.TP\n.B \\-\\-version\nthe version of foilx and of FLINT and Arb\n'
    echo '.SH EXIT STATUS'
    echo '0 done; 1 undecided or could not finish; 2 bad input; 128 + n killed by signal n.'
    echo '.SH SEE ALSO'
    first=1
    for c in $commands; do
        [ $first = 1 ] || printf ',\n'
        printf '.BR foilx\\-%s (1)' "$c"; first=0
    done
    printf '\n'
} > "$tmp/foilx.1"
mv "$tmp/foilx.1" "$out/man1/foilx.1"

# one page per command, and the completion's table
: > "$tmp/table"
for c in $commands; do
    "$foilx" "$c" --help > "$tmp/help" || { echo "gen.sh: 'foilx $c --help' failed" >&2; exit 1; }
    summary=$(awk -v c="$c" '/^Commands:/ {f = 1; next} f && $1 == c {sub(/^ +[^ ]+ +/, ""); print; exit}' "$tmp/top")
    awk -v cmd="$c" -v ver="$version" -v summary="$summary" "$esc_awk"'
        BEGIN { printf ".TH FOILX\\-%s 1 \"\" \"foilx %s\" \"foilx manual\"\n", toupper(cmd), ver
                printf ".SH NAME\nfoilx\\-%s \\- %s\n", cmd, esc(summary)
                state = "usage" }
        # the synopsis without "Usage: ", its continuation lines shifted as much
        state == "usage" && /^Usage: / { sub(/^Usage: /, ""); print ".SH SYNOPSIS\n.nf"; print esc($0); next }
        state == "usage" && /^$/ { print ".fi\n.SH DESCRIPTION"; state = "desc"; next }
        state == "usage" { sub(/^       /, ""); print esc($0); next }
        state == "desc" && /^Options:$/ { print ".SH OPTIONS"; state = "opts"; next }
        state == "desc" && /^$/ { para = 1; next }
        state == "desc" { if (para) { print ".PP"; para = 0 } print esc($0); next }
        state == "opts" && /^  --/ {
            parse_opt($0)
            printf ".TP\n.B %s%s\n%s\n", esc(OPT), META == "" ? "" : " \\fI" esc(META) "\\fR", esc(HELP)
            next }
        state == "opts" && /^$/ { state = "notes"; next }
        state == "opts" { print esc($0); next }
        state == "notes" && !/^$/ { if (!notes) { print ".SH NOTES"; notes = 1 } print esc($0) }
        END { printf ".SH SEE ALSO\n.BR foilx (1)\n" }' "$tmp/help" > "$tmp/page"
    mv "$tmp/page" "$out/man1/foilx-$c.1"
    # the completion table: CMD|every option|options taking a value|completions of values
    awk -v cmd="$c" "$esc_awk"'
        /^Usage: / { u = 1 }
        u && /^$/ { u = 0 }
        u { n = split($0, t, /[][ ]+/)
            for (i = 1; i <= n; i++) if (t[i] ~ /^--[A-Za-z0-9-]+$/) {
                # options of the synopsis, for a command whose help has no option table
                if (!(t[i] in uopt)) { uopt[t[i]] = i < n && t[i + 1] ~ /^[A-Z]/ && t[i + 1] !~ /\.\.\.$/ ? t[i + 1] : ""; uorder = uorder " " t[i] }
                if (i < n && t[i + 1] ~ /\|/ && t[i + 1] !~ /^--/) {
                    ch = t[i + 1]; gsub(/\|+$/, "", ch); gsub(/\|/, " ", ch); choice[t[i]] = ch } } }
        /^Options:$/ { o = 1; next }
        o && /^$/ { o = 0 }
        o && /^  --/ { parse_opt($0)
            all = all " " OPT
            if (META != "") { val = val " " OPT; meta[OPT] = META } }
        END { if (all == "") {
                  m = split(uorder, w, " ")
                  for (i = 1; i <= m; i++) {
                      all = all " " w[i]
                      if (uopt[w[i]] != "") { val = val " " w[i]; meta[w[i]] = uopt[w[i]] } } }
              printf "%s|%s|%s|", cmd, all, val
              for (k in meta) {
                  # "--batch FILE|-" is a metavariable with alternatives, not a choice
                  if (k in choice && (" " choice[k] " ") ~ (" " meta[k] " ")) delete choice[k]
                  if (k in choice) printf "%s=%s;", k, choice[k]
                                else if (meta[k] ~ /FILE|FIG|DIR|PREFIX/) printf "%s=@file;", k }
              printf "\n" }' "$tmp/help" >> "$tmp/table"
done

# bash completion
{
    cat <<'EOF'
# bash completion for foilx (generated from the --help texts by man/gen.sh)
_foilx()
{
    local cur prev cmd opts values
    cur=${COMP_WORDS[COMP_CWORD]}
    prev=${COMP_WORDS[COMP_CWORD-1]}
    # --name=value: bash splits the word at '='
    if [ "$prev" = "=" ] && [ "$COMP_CWORD" -ge 2 ]; then
        prev=${COMP_WORDS[COMP_CWORD-2]}
    elif [ "$cur" = "=" ]; then
        prev=${COMP_WORDS[COMP_CWORD-1]}; cur=""
    fi
    COMPREPLY=()
    if [ "$COMP_CWORD" -eq 1 ]; then
EOF
    printf '        COMPREPLY=($(compgen -W "%s --help --version" -- "$cur"))\n' "$(echo $commands)"
    cat <<'EOF'
        return 0
    fi
    cmd=${COMP_WORDS[1]}
    case "$cmd" in
EOF
    while IFS="|" read -r c all val choices; do
        printf '        %s)\n' "$c"
        printf '            opts="%s"\n' "$(echo $all)"
        printf '            values="%s"\n' "$(echo $val)"
        printf '            case "$prev" in\n'
        echo "$choices" | tr ';' '\n' | while IFS='=' read -r o w; do
            [ -n "$o" ] || continue
            if [ "$w" = "@file" ]; then
                printf '                %s) COMPREPLY=($(compgen -f -- "$cur")); return 0 ;;\n' "$o"
            else
                printf '                %s) COMPREPLY=($(compgen -W "%s" -- "$cur")); return 0 ;;\n' "$o" "$w"
            fi
        done
        printf '            esac\n            ;;\n'
    done < "$tmp/table"
    cat <<'EOF'
        *) return 0 ;;
    esac
    # after an option that takes a value: no word to offer (a number, a range)
    local v
    for v in $values; do
        [ "$prev" = "$v" ] && return 0
    done
    COMPREPLY=($(compgen -W "$opts" -- "$cur"))
    return 0
}
complete -F _foilx foilx
EOF
} > "$tmp/completion"
mv "$tmp/completion" "$out/bash-completion/foilx"
