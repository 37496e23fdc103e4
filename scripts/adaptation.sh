#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The adaptation benchmark (docs/adaptation.md): how fast each selection
# policy finds what works against a simulated opponent, and how it copes
# when the opponent changes. Plays ssl-offense in four situations against
# every bundled opponent, SEEDS seeds x EPISODES episodes per policy, and
# writes the tables and the curves into build/adaptation/ (a copy of
# docs/adaptation.md with the new tables, adaptation-curves.png); the
# tracked docs/adaptation.md and its picture only with --update-docs.
#   scripts/adaptation.sh            # 20 seeds, 500 episodes, 2 jobs
#   scripts/adaptation.sh --update-docs
#   SEEDS=5 JOBS=4 scripts/adaptation.sh
#   SEEDS=400 POLICIES="adaptive oracle" DOC=- PLOT=- scripts/adaptation.sh
#                                    # some policies only, tables printed only
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

updateDocs=0
for arg in "$@"; do
    case "$arg" in
    --update-docs) updateDocs=1 ;;
    *) echo "usage: $0 [--update-docs]" >&2; exit 2 ;;
    esac
done

build="$SC_ROOT/build/test"
coach="${COACH:-$build/app/coach/coach}"
plot="$build/tests/sc-adaptationplot"
if [[ ! -x "$coach" || ! -x "$plot" ]]; then
    sc_configure "$build" -DBUILD_TESTING=ON
    cmake --build "$build" --target coach sc-adaptationplot
fi
command -v jq >/dev/null || { echo "adaptation.sh needs jq (apt-get install jq)" >&2; exit 1; }
seeds="${SEEDS:-20}"
episodes="${EPISODES:-500}"
jobs="${JOBS:-2}"
out="$SC_ROOT/build/adaptation"
if ((updateDocs)); then
    doc="${DOC:-$SC_ROOT/docs/adaptation.md}"
    plotFile="${PLOT:-$SC_ROOT/docs/images/adaptation-curves.png}"
else
    mkdir -p "$out"
    # The tracked page is the template: its text around the new tables.
    [[ -n "${DOC:-}" ]] || cp "$SC_ROOT/docs/adaptation.md" "$out/adaptation.md"
    doc="${DOC:-$out/adaptation.md}"
    plotFile="${PLOT:-$out/adaptation-curves.png}"
fi
pb="$SC_ROOT/planbases/ssl-offense.planbase.xml"
sit="$SC_ROOT/planbases/situations"
opp="$SC_ROOT/planbases/opponents"
situations=(left-wing-attack counter-attack edge-of-box central-buildup)
opponents=(weak-keeper tight-marking high-press near-post-keeper zonal-wings)
# name|flags: the policies compared. "paper" is `coach simulate` as
# docs/formats.md, "5. Assessment and learning" has it; the others add the adaptive options ("...+factors2" is
# the preset before it sharpened). "adaptive+commit"
# is a reference, not a policy a game can use: the preset told the horizon,
# greedy in the last 100 episodes, the ones the table rates.
policies=(
    "paper|--policy coach"
    "greedy-mode|--selection greedy-mode"
    "thompson|--selection thompson"
    "context|--context"
    "thompson+context|--selection thompson --context"
    "thompson+discount0.95|--selection thompson --discount 0.95"
    "thompson+context+discount0.98|--selection thompson --context --discount 0.98"
    "thompson+context+discount0.95|--selection thompson --context --discount 0.95"
    "thompson+context+detect|--selection thompson --context --detect-change"
    "thompson+context+detect+factors2|--selection thompson --context --detect-change --success-factor 2 --failure-factor 2"
    "adaptive|--adaptive"
    "adaptive+commit|--adaptive --policy commit"
    "weights|--policy weights"
    "uniform|--policy uniform"
    "oracle|--policy oracle"
)
# Switches: FROM>TO, the opponent changing half-way.
switches=(weak-keeper\>tight-marking tight-marking\>high-press high-press\>near-post-keeper
          near-post-keeper\>weak-keeper)
switchPolicies=(paper thompson thompson+context thompson+discount0.95
                thompson+context+discount0.98 thompson+context+discount0.95
                thompson+context+detect thompson+context+detect+factors2 adaptive adaptive+commit
                weights oracle)
# POLICIES="a b": only the policies named.
if [[ -n "${POLICIES:-}" ]]; then
    known=" ${policies[*]%%|*} "
    for p in $POLICIES; do
        [[ "$known" == *" $p "* ]] || { echo "POLICIES: no policy '$p'; known:$known" >&2; exit 2; }
    done
    keep() { local p; for p in $POLICIES; do [[ "$p" == "$1" ]] && return 0; done; return 1; }
    kept=(); for p in "${policies[@]}"; do keep "${p%%|*}" && kept+=("$p"); done; policies=("${kept[@]}")
    kept=(); for p in "${switchPolicies[@]}"; do keep "$p" && kept+=("$p"); done; switchPolicies=("${kept[@]}")
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# One job per line: KIND NAME SITUATION OPPONENT SWITCH FLAGS...; each job
# plays every seed (--runs).
{
    for p in "${policies[@]}"; do
        for s in "${situations[@]}"; do
            for o in "${opponents[@]}"; do
                echo "plain ${p%%|*} $s $o - ${p#*|}"
            done
        done
    done
    for name in "${switchPolicies[@]}"; do
        for p in "${policies[@]}"; do [[ "${p%%|*}" == "$name" ]] && flags="${p#*|}"; done
        for s in "${situations[@]}"; do
            for sw in "${switches[@]}"; do
                echo "switch $name $s ${sw%%>*} ${sw#*>} $flags"
            done
        done
    done
} | nl -ba -w1 -s" " >"$work/jobs"

# Each job writes a file of its own: thousands of lines from two jobs on
# one pipe would interleave mid-line.
runJob() {
    read -r id kind name s o to flags <<<"$1"
    local extra=()
    [[ "$kind" == switch ]] && extra=(--switch-to "$opp/$to.opponent.xml" --switch-at $((episodes / 2)))
    # shellcheck disable=SC2086
    "$coach" simulate "$pb" "$sit/$s.situation.xml" --opponent "$opp/$o.opponent.xml" \
        --episodes "$episodes" --seed 1 --runs "$seeds" --stats --json "${extra[@]}" $flags |
        jq -r --arg k "$kind" --arg n "$name" --arg s "$s" --arg o "$o" --arg t "$to" \
            '(.runs // [.])[] | [$k, $n, $s, $o, $t, .oracle_rate, (.oracle_rate_after // 0),
              .learning.last100_rate, .learning.episodes_to_90, (.learning.recovery // 0),
              .learning.last100_expected] | @tsv' >"$work/result.$id"
}
export -f runJob
export coach pb sit opp episodes seeds work
start=$SECONDS
xargs -P "$jobs" -I{} bash -c 'runJob "$@"' _ {} <"$work/jobs"
njobs=$(wc -l <"$work/jobs")
for id in $(seq "$njobs"); do cat "$work/result.$id"; done >"$work/results.tsv"
runs=$(wc -l <"$work/results.tsv")
echo "$runs runs in $((SECONDS - start)) s" >&2
if ((runs != njobs * seeds)); then
    echo "adaptation.sh: $runs runs, not $njobs jobs x $seeds seeds" >&2
    exit 1
fi

# Aggregate: per case the mean over seeds; "never" (-1) counts as EPISODES.
tables="$(awk -F'\t' -v E="$episodes" -v seeds="$seeds" -v order="$(printf '%s ' "${policies[@]%%|*}")" \
    -v sorder="$(printf '%s ' "${switchPolicies[@]}")" '
function never(x) { return x < 0 ? E : x }
# The standard error of the mean of a case over the seeds, from the mean of
# the ratios and of their squares.
function standardError(m, m2) { return seeds > 1 && m2 > m * m ? sqrt((m2 - m * m) / (seeds - 1)) : 0 }
$1 == "plain" {
    c = $2 SUBSEP $3 SUBSEP $4
    r = $6 > 0 ? $11 / $6 : 0
    ratio[c] += r / seeds; ratio2[c] += r * r / seeds; real[c] += ($6 > 0 ? $8 / $6 : 0) / seeds
    # The seeds in sets of 20, in order: each set is a 20-seed table of its own.
    b = int(seen[c] / 20); ++seen[c]
    set[c SUBSEP b] += r / 20
    reach[c] += never($9) / seeds
    if ($9 < 0 || $9 > 150) late[c] = 1
    cases[$3 SUBSEP $4] = 1
}
$1 == "switch" {
    c = $2 SUBSEP $3 SUBSEP $4 ">" $5
    r = $7 > 0 ? $11 / $7 : 0
    sratio[c] += r / seeds; sratio2[c] += r * r / seeds; rec[c] += never($10) / seeds
    if ($10 < 0 || $10 > 100) slow[c] = 1
    scases[$3 SUBSEP $4 ">" $5] = 1
}
END {
    n = split(order, pol, " ")
    print "| policy | last 100 / oracle: mean | worst case (± its standard error) | cases >= 0.95 | realised successes / oracle | mean episodes to 0.9 x oracle | cases reaching it within 150: on average | in every seed |"
    print "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
    for (i = 1; i <= n; ++i) {
        p = pol[i]; sum = 0; worst = 9; good = 0; k = 0; rs = 0; fast = 0; rl = 0; meanFast = 0
        for (cs in cases) {
            c = p SUBSEP cs; ++k; sum += ratio[c]; rs += reach[c]; rl += real[c]
            if (ratio[c] < worst) { worst = ratio[c]; worstSe = standardError(ratio[c], ratio2[c]) }
            if (ratio[c] >= 0.95) ++good
            if (reach[c] <= 150) ++meanFast
            if (!(c in late)) ++fast
        }
        printf "| %s | %.3f | %.3f ± %.3f | %d/%d | %.3f | %.0f | %d/%d | %d/%d |\n", p, sum / k, worst, worstSe, good, k, rl / k, rs / k, meanFast, k, fast, k
    }
    if (seeds >= 40) {
        sets = int(seeds / 20)
        print ""
        printf "In %d disjoint sets of 20 seeds (seeds 1-20, 21-40, ...), each a 20-seed table of its own:\n\n", sets
        print "| policy | sets with every case >= 0.95 | cases >= 0.95 in a set: mean | fewest |"
        print "| --- | ---: | ---: | ---: |"
        for (i = 1; i <= n; ++i) {
            p = pol[i]; all = 0; sum = 0; fewest = 99
            for (b = 0; b < sets; ++b) {
                good = 0; k = 0
                for (cs in cases) { ++k; if (set[p SUBSEP cs SUBSEP b] >= 0.95) ++good }
                if (good == k) ++all
                sum += good; if (good < fewest) fewest = good
            }
            printf "| %s | %d/%d | %.1f | %d |\n", p, all, sets, sum / sets, fewest
        }
    }
    print ""
    print "Against a switching opponent (the opponent changes after half the episodes; rates against the new opponent):"
    print ""
    print "| policy | last 100 / new oracle: mean | worst case (± its standard error) | mean episodes to recover 0.9 x new oracle | worst case | cases recovering within 100: on average | in every seed |"
    print "| --- | ---: | ---: | ---: | ---: | ---: | ---: |"
    n = split(sorder, spol, " ")
    for (i = 1; i <= n; ++i) {
        p = spol[i]; sum = 0; worst = 9; k = 0; rs = 0; fast = 0; meanFast = 0; slowest = 0
        for (cs in scases) {
            c = p SUBSEP cs; ++k; sum += sratio[c]; rs += rec[c]
            if (sratio[c] < worst) { worst = sratio[c]; worstSe = standardError(sratio[c], sratio2[c]) }
            if (rec[c] > slowest) slowest = rec[c]
            if (rec[c] <= 100) ++meanFast
            if (!(c in slow)) ++fast
        }
        printf "| %s | %.3f | %.3f ± %.3f | %.0f | %.0f | %d/%d | %d/%d |\n", p, sum / k, worst, worstSe, rs / k, slowest, meanFast, k, fast, k
    }
    print ""
    print "Per case, last 100 / oracle (mean over seeds):"
    print ""
    printf "| situation | opponent |"
    m = split(order, pol, " ")
    for (i = 1; i <= m; ++i) printf " %s |", pol[i]
    print ""
    printf "| --- | --- |"
    for (i = 1; i <= m; ++i) printf " ---: |"
    print ""
    for (cs in cases) {
        split(cs, parts, SUBSEP)
        line = "| " parts[1] " | " parts[2] " |"
        for (i = 1; i <= m; ++i) line = line sprintf(" %.2f |", ratio[pol[i] SUBSEP cs])
        print line | "sort"
    }
    close("sort")
}' "$work/results.tsv")"

header="Measured by \`scripts/adaptation.sh\` ($(date -u +%Y-%m-%d), $seeds seeds x $episodes episodes, $(nproc) cores):"
printf '%s\n\n%s\n' "$header" "$tables"
if [[ -f "$doc" ]] && grep -q '<!-- table:begin -->' "$doc"; then
    {
        sed -n '1,/<!-- table:begin -->/p' "$doc"
        printf '%s\n\n%s\n' "$header" "$tables"
        sed -n '/<!-- table:end -->/,$p' "$doc"
    } >"$work/doc.md"
    cp "$work/doc.md" "$doc"
    echo "wrote $doc" >&2
fi

[[ "${PLOT:-}" == - ]] && exit 0
# The learning curves, averaged over every case and seed (the switching
# panel: each opponent switching to the next in the list).
join() { local IFS=,; echo "$*"; }
QT_QPA_PLATFORM="${QT_QPA_PLATFORM:-offscreen}" "$plot" "$pb" \
    --situations "$(join "${situations[@]/#/$sit/}" | sed 's/,/.situation.xml,/g').situation.xml" \
    --opponents "$(join "${opponents[@]/#/$opp/}" | sed 's/,/.opponent.xml,/g').opponent.xml" \
    --seeds "$seeds" --episodes "$episodes" --output "$plotFile"
echo "wrote $plotFile" >&2
