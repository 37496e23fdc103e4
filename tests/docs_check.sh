#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A clone is complete: every repository path and every `coach COMMAND` that
# README.md and docs/*.md name exist, every relative link of theirs leads to
# a file, and no file cites a document that is not in the tree.
#
# usage: docs_check.sh SOURCE_DIR COACH_BINARY
# Prints FILE:LINE:COLUMN: error: TEXT per problem; exit 1 if any.
set -uo pipefail

src=${1:?source directory}
coach=${2:?coach binary}
cd "$src" || exit 2
docs=(README.md docs/*.md)
failed=0

problem() { # FILE LINE COLUMN TEXT
    echo "$1:$2:$3: error: $4" >&2
    failed=1
}

# The top-level folders a path in the docs can name. build/ is generated,
# not checked; a path with an upper-case segment (`tests/data/fuzz/TARGET/`)
# has a placeholder there: the folder before it must exist.
roots='app|cmake|debian|docs|engine|examples|planbases|resources|scripts|sim|ssl|tests|ui|\.ci'
path_re="(^|[^A-Za-z0-9_./-])(($roots)/[A-Za-z0-9_./*+-]*)"

exists() { # PATH: a file or folder, or a glob that matches one
    local p=$1
    p=$(sed -E 's#(^|/)[A-Z][A-Z_]*(/.*)?$#\1#' <<<"$p") # up to a placeholder
    if [[ $p == *'*'* ]]; then
        compgen -G "$p" >/dev/null
    else
        [ -e "$p" ]
    fi
}

for doc in "${docs[@]}"; do
    lineno=0
    while IFS= read -r line; do
        lineno=$((lineno + 1))
        rest=$line
        offset=0
        while [[ $rest =~ $path_re ]]; do
            path=${BASH_REMATCH[2]}
            before=${rest%%"${BASH_REMATCH[0]}"*}
            column=$((offset + ${#before} + ${#BASH_REMATCH[1]} + 1))
            offset=$((offset + ${#before} + ${#BASH_REMATCH[0]}))
            rest=${rest:$((${#before} + ${#BASH_REMATCH[0]}))}
            path=${path%.} # a sentence's full stop
            path=${path%,}
            exists "$path" || problem "$doc" "$lineno" "$column" "'$path' is not in the tree"
        done
        # Relative Markdown links: ](formats.md), ](images/x.png#anchor).
        rest=$line
        offset=0
        while [[ $rest =~ \]\(([^\)#[:space:]]+)[^\)]*\) ]]; do
            target=${BASH_REMATCH[1]}
            before=${rest%%"${BASH_REMATCH[0]}"*}
            column=$((offset + ${#before} + 3))
            offset=$((offset + ${#before} + ${#BASH_REMATCH[0]}))
            rest=${rest:$((${#before} + ${#BASH_REMATCH[0]}))}
            [[ $target == *:* ]] && continue # http:, mailto:
            [ -e "$(dirname "$doc")/$target" ] ||
                problem "$doc" "$lineno" "$column" "the link '$target' leads to no file"
        done
    done <"$doc"
done

# Every `coach COMMAND` in a code span or a code block is one `coach --help`
# lists. (In prose "the coach" is a person.)
help=$("$coach" --help) || {
    echo "docs_check.sh: error: '$coach --help' failed" >&2
    exit 1
}
commands=$(sed -nE 's/^  ([a-z][a-z-]*) +[A-Z].*/\1/p' <<<"$help")
if [ -z "$commands" ]; then
    echo "docs_check.sh: error: '$coach --help' lists no commands" >&2
    exit 1
fi
for doc in "${docs[@]}"; do
    # Code spans (`coach map ...`), and in a fenced block a line that
    # starts with coach (`$ coach`, `build/test/app/coach/coach`).
    while IFS=$'\t' read -r lineno text; do
        while [[ $text =~ (^|[\ /$\(])coach\ ([a-z][a-z-]*) ]]; do
            name=${BASH_REMATCH[2]}
            text=${text#*"${BASH_REMATCH[0]}"}
            grep -qxF "$name" <<<"$commands" ||
                problem "$doc" "$lineno" 1 "'coach $name' is not a command that coach --help lists"
        done
    done < <(awk '/^[[:space:]]*```/ { fenced = !fenced; next }
                  fenced { if (match($0, /^[[:space:]]*(\$ )?[^[:space:]]*coach [a-z][a-z-]*/))
                               print FNR "\t" substr($0, RSTART, RLENGTH); next }
                  { n = split($0, parts, "`"); for (i = 2; i <= n; i += 2) print FNR "\t" parts[i] }' "$doc")
done

# No citation of a document outside the tree. The patterns are split with
# [ ] so that this file does not match itself.
cited='[Cc]ontract[ ](§|section [0-9])|contract[.]md|protocol[-]facts|[Ii]ssues?[ ]#?[0-9]'
files=$(git ls-files 2>/dev/null) ||
    files=$(find . -path ./build -prune -o -path ./.git -prune -o -type f -print | sed 's#^\./##')
while IFS= read -r hit; do
    [ -n "$hit" ] || continue
    problem "${hit%%:*}" "$(cut -d: -f2 <<<"$hit")" 1 \
        "cites a document that is not in the tree: $(cut -d: -f3- <<<"$hit" | sed -E 's/^[[:space:]]+//')"
done < <(xargs -d '\n' grep -nIE "$cited" -- <<<"$files" 2>/dev/null)

exit $failed
