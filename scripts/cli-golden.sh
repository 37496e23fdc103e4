#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The coach command line as a user sees it, case by case: stdout, stderr and
# the exit status of `coach help`, every command's --help, representative
# runs on the bundled planbases and situations (with and without --json,
# --memory, the factors and the adaptive options) and usage and input
# errors. A refactoring of app/coach must leave all of it byte-identical:
#
#   scripts/cli-golden.sh BINDIR OUT     # runs BINDIR/coach, writes OUT/
#   scripts/cli-golden.sh OLD NEW        # the same for two builds, then diff
#   scripts/cli-golden.sh --check GOLDEN BINDIR   # against a stored golden file
#   scripts/cli-golden.sh --update GOLDEN BINDIR  # rewrites the golden file
#
# The stored golden, tests/cli/golden.txt, is what ctest's tst_cli_golden
# checks: every case's exit status, stdout and stderr, one line per line
# ("|" first), so that a change to what a user sees shows in review as a
# diff of that file. Update it with --update when the change is meant.
#
# BINDIR holds coach, coach-render, coach-ssl (and coach-sim), and sc-loggen beside them
# or in ../../tests (as build/test/app/coach does). Run it from the repository root:
# the cases name the bundled files by relative path, so the diagnostics do
# not depend on where the checkout is. Timings (bench) are masked.
set -euo pipefail

mode=record
if [[ ${1:-} == --check || ${1:-} == --update ]]; then
    mode=${1#--}
    shift
fi
if [[ $# -ne 2 ]]; then
    echo "usage: $0 BINDIR OUT  |  $0 OLD_BINDIR NEW_BINDIR  (compares)" >&2
    echo "       $0 --check|--update GOLDEN BINDIR" >&2
    exit 2
fi

# A directory of this run's own: two runs at once never share one. The
# scratch and data directories' names are written as SCRATCH and DATA in
# what is recorded, so that runs at other times compare.
work=$(mktemp -d "${TMPDIR:-/tmp}/sc-cli-golden.XXXXXX")
trap 'rm -rf "$work"' EXIT
scratch=$work/scratch
data=$work/data

# record BINDIR OUT: every case into OUT/NNN-name.{out,err,rc}.
record() {
    local bin=$1 out=$2 n=0
    rm -rf "$out" "$scratch"
    mkdir -p "$out" "$scratch" "$data"
    export SC_COACH_RENDER="$bin/coach-render" SC_COACH_SSL="$bin/coach-ssl"
    [[ -x $bin/coach-sim ]] && export SC_COACH_SIM="$bin/coach-sim"
    export QT_QPA_PLATFORM=offscreen
    # The logs are made once, by whichever build comes first: both replay the same.
    local loggen=$bin/sc-loggen
    [[ -x $loggen ]] || loggen=$bin/../../tests/sc-loggen # a build tree's app/coach
    [[ -f $data/game.log ]] || "$loggen" --seconds 13 "$data/game.log" >/dev/null
    [[ -f $data/short.log.gz ]] || "$loggen" --seconds 4 "$data/short.log.gz" >/dev/null
    local mask=cat
    run() { # run NAME ARGS...: one case
        local name=$1
        shift
        n=$((n + 1))
        local base
        base=$(printf '%s/%03d-%s' "$out" "$n" "$name")
        set +e
        "$bin/coach" "$@" >"$base.out" 2>"$base.err" </dev/null
        echo $? >"$base.rc"
        set -e
        if [[ $mask != cat ]]; then
            $mask <"$base.out" >"$base.out.masked" && mv "$base.out.masked" "$base.out"
        fi
        sed -i "s|$scratch|SCRATCH|g; s|$data|DATA|g" "$base.out" "$base.err"
    }
    # Timings and the peak resident size vary from run to run.
    masktimes() { sed -E 's/[0-9]+\.[0-9]+(e[-+]?[0-9]+)?/T/g'; }

    local P=planbases
    local fig=$P/paper-fig6.planbase.xml off=$P/ssl-offense.planbase.xml
    local set=$P/ssl-setplays.planbase.xml
    local figs=$P/situations/paper-fig6.situation.xml
    local counter=$P/situations/counter-attack.situation.xml
    local wing=$P/situations/left-wing-attack.situation.xml
    local box=$P/situations/edge-of-box.situation.xml
    local corner=$P/situations/setplays/corner-left.situation.xml
    local tight=$P/opponents/tight-marking.opponent.xml
    local keeper=$P/opponents/weak-keeper.opponent.xml
    local inv=tests/data/invalid
    local mem=$scratch/learned.memory.xml

    # The overview and every command's help.
    run none
    run help help
    run help-long --help
    run help-short -h
    run unknown frobnicate
    local c
    for c in validate applicable assess pick learn bench simulate render map replay live; do
        run "help-$c" "$c" --help
        run "help-$c-h" "$c" -h
        run "badopt-$c" "$c" --no-such-option
    done

    # validate
    run validate-all validate $P/*.planbase.xml
    run validate-json validate --json $fig $off
    run validate-invalid validate $fig $inv/bad-count.planbase.xml
    run validate-invalid-json validate --json $inv/bad-field.planbase.xml
    run validate-none validate
    run validate-missing validate $scratch/missing.planbase.xml

    # applicable
    for s in "$figs" "$counter" "$wing" "$box"; do
        run applicable "applicable" $off "$s"
        run applicable-json applicable --json $off "$s"
        run applicable-explain applicable --explain $off "$s"
        run applicable-explain-json applicable --explain --json $off "$s"
    done
    run applicable-fig applicable $fig $figs
    run applicable-setplay applicable $set $corner
    run applicable-one applicable $fig
    run applicable-three applicable $fig $figs $figs
    run applicable-missing-pb applicable $scratch/missing.planbase.xml $figs
    run applicable-missing-sit applicable $fig $scratch/missing.situation.xml
    run applicable-bad-sit applicable $fig $inv/duplicate-robot-id.situation.xml
    run applicable-bad-both applicable $inv/bad-count.planbase.xml $inv/duplicate-robot-id.situation.xml

    # learn, into a memory the other commands then read
    run learn-success learn $mem --planbase $fig --plan A --outcome success
    run learn-failed learn $mem --planbase $fig --plan B --outcome failed --step 1 --action 1
    run learn-aborted-json learn $mem --planbase $fig --plan A --outcome aborted --step 1 --json
    run learn-goal learn $mem --planbase $fig --plan B --outcome goal-opportunity
    run learn-off learn $scratch/off.memory.xml --planbase $off \
        --plan "$(grep -o 'plan name="[^"]*"' $off | head -1 | cut -d'"' -f2)" --outcome success
    run learn-no-plan learn $mem --planbase $fig --outcome success
    run learn-no-planbase learn $mem --plan A --outcome success
    run learn-no-outcome learn $mem --planbase $fig --plan A
    run learn-bad-outcome learn $mem --planbase $fig --plan A --outcome win
    run learn-failed-nostep learn $mem --planbase $fig --plan A --outcome failed
    run learn-action-wrong learn $mem --planbase $fig --plan A --outcome success --action 1
    run learn-bad-step learn $mem --planbase $fig --plan A --outcome failed --step 0
    run learn-bad-action learn $mem --planbase $fig --plan A --outcome failed --step 1 --action x
    run learn-bad-lock learn $mem --planbase $fig --plan A --outcome success --lock-timeout -1
    run learn-unknown-plan learn $mem --planbase $fig --plan Z --outcome success
    run learn-step-range learn $mem --planbase $fig --plan A --outcome failed --step 99
    run learn-missing-pb learn $mem --planbase $scratch/missing.planbase.xml --plan A --outcome success
    run learn-no-memory learn --planbase $fig --plan A --outcome success
    run learn-two-memories learn $mem $mem --planbase $fig --plan A --outcome success
    run learn-context learn $inv/context-key.memory.xml --planbase $fig --plan A --outcome success
    run learn-bad-memory learn $inv/bad-record.memory.xml --planbase $fig --plan A --outcome success

    # assess, pick and map: the shared memory, factor and adaptive options
    local cmd
    for cmd in assess map; do
        run "$cmd" $cmd $fig $figs
        run "$cmd-json" $cmd --json $fig $figs
        run "$cmd-off" $cmd $off $counter
        run "$cmd-off-json" $cmd $off $counter --json
        run "$cmd-memory" $cmd $fig $figs --memory $mem
        run "$cmd-memory-json" $cmd $fig $figs --memory $mem --json
        run "$cmd-memory-missing" $cmd $fig $figs --memory $scratch/none.memory.xml
        run "$cmd-memory-bad" $cmd $fig $figs --memory $inv/bad-record.memory.xml
        run "$cmd-memory-format" $cmd $fig $figs --memory $inv/format-version.memory.xml
        run "$cmd-factors" $cmd $fig $figs --memory $mem --success-factor 2 --failure-factor 0.5
        run "$cmd-factors-json" $cmd $fig $figs --memory $mem --success-factor=3 --failure-factor 0 --json
        run "$cmd-bad-success" $cmd $fig $figs --success-factor -1
        run "$cmd-bad-failure" $cmd $fig $figs --failure-factor abc
        run "$cmd-bad-inf" $cmd $fig $figs --success-factor inf
        run "$cmd-adaptive" $cmd $fig $figs --memory $mem --adaptive
        run "$cmd-adaptive-json" $cmd $fig $figs --memory $mem --adaptive --json
        run "$cmd-adaptive-override" $cmd $fig $figs --adaptive --selection greedy-mode --discount 1
        run "$cmd-thompson" $cmd $off $counter --selection thompson --samples 50 --json
        run "$cmd-greedy" $cmd $off $counter --selection greedy-mode
        run "$cmd-context" $cmd $fig $figs --context --discount 0.5 --memory $mem
        run "$cmd-bad-selection" $cmd $fig $figs --selection best
        run "$cmd-bad-discount" $cmd $fig $figs --discount 0
        run "$cmd-bad-discount2" $cmd $fig $figs --discount 1.5
        run "$cmd-bad-samples" $cmd $fig $figs --samples 0
        run "$cmd-big-samples" $cmd $fig $figs --samples 10000001
        run "$cmd-bad-samples-word" $cmd $fig $figs --samples many
        run "$cmd-one" $cmd $fig
        run "$cmd-none" $cmd
        run "$cmd-three" $cmd $fig $figs $figs
        run "$cmd-missing" $cmd $scratch/missing.planbase.xml $figs
        run "$cmd-missing-sit" $cmd $fig $scratch/missing.situation.xml --json
        run "$cmd-missing-all" $cmd $scratch/missing.planbase.xml $scratch/missing.situation.xml \
            --memory $inv/bad-record.memory.xml
        run "$cmd-bad-option-and-missing" $cmd $scratch/missing.planbase.xml $figs --discount 9
        run "$cmd-no-value" $cmd $fig $figs --memory
        run "$cmd-setplay" $cmd $set $corner
        run "$cmd-empty" $cmd $fig $wing
        run "$cmd-empty-json" $cmd $fig $wing --json
    done
    run assess-budget assess $off $counter --node-budget 5
    run assess-budget-json assess $off $counter --node-budget 5 --json
    run assess-budget-none assess $off $counter --node-budget 0
    run assess-bad-budget assess $off $counter --node-budget -3
    run assess-bad-budget-and-factor assess $off $counter --node-budget -3 --success-factor x
    run map-output-not-png map $fig $figs --output $scratch/map.jpg
    run map-size-no-output map $fig $figs --size 100x100
    run map-output map $fig $figs --output $scratch/map.png --size 320x200
    run map-output-json map $off $counter --output $scratch/map2.png --json --adaptive
    run map-output-bad-size map $fig $figs --output $scratch/map3.png --size 0x9
    run map-no-carrier map $fig $P/situations/setplays/kickoff.situation.xml

    for s in "$figs" "$counter" "$wing"; do
        run pick pick $off "$s" --seed 7
        run pick-json pick $off "$s" --seed 7 --json
        run pick-memory pick $fig $figs --seed 3 --memory $mem
        run pick-adaptive pick $off "$s" --seed 11 --adaptive --json
        run pick-thompson pick $off "$s" --seed 11 --selection thompson --samples 20
    done
    run pick-big-seed pick $fig $figs --seed 18446744073709551615 --json
    run pick-big-seed-text pick $fig $figs --seed 18446744073709551615
    run pick-bad-seed pick $fig $figs --seed -1
    run pick-bad-seed-word pick $fig $figs --seed x --selection y
    run pick-bad-selection pick $fig $figs --seed 1 --selection y
    run pick-factor pick $fig $figs --seed 1 --success-factor 2 --json
    run pick-bad-factor pick $fig $figs --seed 1 --failure-factor -2
    run pick-missing pick $scratch/missing.planbase.xml $figs --seed 1
    run pick-bad-memory pick $fig $figs --seed 1 --memory $inv/bad-record.memory.xml
    run pick-one pick $fig --seed 1

    # bench (timings masked)
    mask=masktimes
    run bench bench $fig $figs --iterations 50
    run bench-json bench $off $counter --iterations 20 --json
    run bench-memory bench $fig $figs --iterations 5 --memory $mem --json
    run bench-plain bench $off $counter --iterations 5 --plain --json
    run bench-plain-budget bench $off $counter --iterations 5 --plain --node-budget 7
    run bench-budget bench $off $counter --iterations 5 --node-budget 3
    run bench-budget-json bench $off $counter --iterations 5 --node-budget 3 --json
    run bench-no-carrier bench $fig $P/situations/setplays/kickoff.situation.xml --iterations 3 --json
    mask=cat
    run bench-bad-iterations bench $fig $figs --iterations 0
    run bench-bad-budget bench $fig $figs --iterations 2 --node-budget x
    run bench-factor bench $fig $figs --success-factor 2
    run bench-missing bench $scratch/missing.planbase.xml $figs --iterations 2
    run bench-bad-memory bench $fig $figs --iterations 2 --memory $inv/bad-record.memory.xml
    run bench-one bench $fig

    # simulate
    run simulate simulate $fig $figs --opponent $tight
    run simulate-json simulate $fig $figs --opponent $tight --json --episodes 200 --seed 5
    run simulate-off simulate $off $counter --opponent $keeper --episodes 300 --stats
    run simulate-memory simulate $fig $figs --opponent $tight --memory $mem --episodes 100
    run simulate-factors simulate $fig $figs --opponent $tight --success-factor 2 --failure-factor 0.5 \
        --episodes 100 --json
    run simulate-adaptive simulate $off $counter --opponent $tight --adaptive --episodes 200 --stats --json
    run simulate-thompson simulate $off $counter --opponent $tight --selection thompson --samples 30 \
        --episodes 50
    run simulate-context simulate $off $counter --opponent $tight --context --discount 0.9 --episodes 50
    for p in uniform weights oracle; do
        run "simulate-$p" simulate $off $counter --opponent $tight --policy $p --episodes 100
        run "simulate-$p-json" simulate $off $counter --opponent $tight --policy $p --episodes 100 --json
    done
    run simulate-switch simulate $off $counter --opponent $tight --switch-to $keeper --episodes 200 --stats
    run simulate-switch-at simulate $off $counter --opponent $tight --switch-to $keeper \
        --switch-at 50 --episodes 200 --stats --json
    run simulate-switch-at-big simulate $fig $figs --opponent $tight --switch-to $keeper \
        --switch-at 5000 --episodes 100
    run simulate-runs simulate $fig $figs --opponent $tight --runs 3 --episodes 40
    run simulate-runs-json simulate $fig $figs --opponent $tight --runs 2 --episodes 40 --json --stats
    run simulate-empty simulate $fig $wing --opponent $tight
    run simulate-empty-json simulate $fig $wing --opponent $tight --json
    run simulate-empty-runs simulate $fig $wing --opponent $tight --runs 3
    run simulate-no-opponent simulate $fig $figs
    run simulate-switch-at-alone simulate $fig $figs --opponent $tight --switch-at 3
    run simulate-bad-episodes simulate $fig $figs --opponent $tight --episodes 0
    run simulate-big-episodes simulate $fig $figs --opponent $tight --episodes 100000001
    run simulate-bad-seed simulate $fig $figs --opponent $tight --seed -4
    run simulate-bad-policy simulate $fig $figs --opponent $tight --policy best
    run simulate-bad-runs simulate $fig $figs --opponent $tight --runs 0
    run simulate-big-runs simulate $fig $figs --opponent $tight --runs 10001
    run simulate-bad-factor simulate $fig $figs --opponent $tight --success-factor -1
    run simulate-bad-selection simulate $fig $figs --opponent $tight --selection z
    run simulate-bad-switch-at simulate $fig $figs --opponent $tight --switch-to $keeper --switch-at -1
    run simulate-two-bad simulate $fig $figs --opponent $tight --episodes 0 --seed x
    run simulate-missing-opponent simulate $fig $figs --opponent $scratch/missing.opponent.xml
    run simulate-bad-opponent simulate $fig $figs --opponent $inv/bad-rule.opponent.xml \
        --switch-to $scratch/missing.opponent.xml
    run simulate-missing-all simulate $scratch/missing.planbase.xml $figs \
        --opponent $inv/bad-rule.opponent.xml --memory $inv/bad-record.memory.xml
    run simulate-one simulate $fig --opponent $tight
    # What tst_editor_coachpanel compares the Strategist's panel with.
    run simulate-panel simulate $fig $figs --opponent $keeper --episodes 400 --seed 9 \
        --policy coach --json
    run simulate-panel-adaptive simulate $fig $figs --opponent $keeper --episodes 300 --seed 5 \
        --selection thompson --context --discount 0.95 --json

    # render (in coach-render)
    run render render $fig --plan A --output $scratch/a.png
    run render-step render $fig --plan B --step 2 --situation $figs --output $scratch/b.png --size 400x300
    run render-theme render $off --plan "$(grep -o 'plan name="[^"]*"' $off | head -1 | cut -d'"' -f2)" \
        --situation $counter --output $scratch/c.png --size 320x200 --theme print
    run render-no-binding render $fig --plan A --situation $wing --output $scratch/d.png --size 200x100
    run render-animate render $fig --plan A --animate $scratch/anim --fps 2 --size 160x100
    run render-playbook render $fig --playbook $scratch/book.pdf
    run render-playbook-step render $fig --playbook $scratch/book.pdf --step 1
    run render-animate-output render $fig --plan A --animate $scratch/anim --output $scratch/x.png
    run render-animate-no-plan render $fig --animate $scratch/anim
    run render-fps-alone render $fig --plan A --output $scratch/x.png --fps 3
    run render-no-plan render $fig --output $scratch/x.png
    run render-no-output render $fig --plan A
    run render-not-png render $fig --plan A --output $scratch/x.jpg
    run render-bad-theme render $fig --plan A --output $scratch/x.png --theme neon
    run render-bad-step render $fig --plan A --output $scratch/x.png --step two
    run render-step-range render $fig --plan A --output $scratch/x.png --step 9
    run render-bad-fps render $fig --plan A --animate $scratch/anim --fps 500
    run render-bad-size render $fig --plan A --output $scratch/x.png --size big
    run render-unknown-plan render $fig --plan Z --output $scratch/x.png
    run render-missing render $scratch/missing.planbase.xml --plan A --output $scratch/x.png
    run render-missing-sit render $fig --plan A --output $scratch/x.png --situation $scratch/none.xml
    run render-none render --plan A --output $scratch/x.png
    run render-two render $fig $fig --plan A --output $scratch/x.png

    # replay and live (in coach-ssl)
    local rp=tests/data/ssl/replay.planbase.xml
    run replay replay $data/game.log --team blue --planbase $rp
    run replay-json replay $data/game.log --team yellow --planbase $rp --json
    run replay-window replay $data/game.log --team blue --planbase $rp --from 2 --to 6 --every-frame
    run replay-gz replay $data/short.log.gz --team blue --planbase $rp --memory $mem --seed 4 --json
    run replay-options replay $data/game.log --team blue --planbase $rp --step-timeout 1 \
        --violation-timeout 0.5 --play-on-after-free-kick
    run replay-situation replay $data/game.log --team blue --planbase $rp --situation-at 3
    run replay-situation-file replay $data/game.log --team blue --planbase $rp --situation-at 3 \
        --output $scratch/at3.situation.xml
    run replay-situation-late replay $data/game.log --team blue --planbase $rp --situation-at 999
    run replay-no-team replay $data/game.log --planbase $rp
    run replay-bad-team replay $data/game.log --team red --planbase $rp
    run replay-no-planbase replay $data/game.log --team blue
    run replay-bad-from replay $data/game.log --team blue --planbase $rp --from -1
    run replay-bad-seed replay $data/game.log --team blue --planbase $rp --seed z
    run replay-bad-timeout replay $data/game.log --team blue --planbase $rp --step-timeout x
    run replay-missing-log replay $scratch/none.log --team blue --planbase $rp
    run replay-missing-pb replay $data/game.log --team blue --planbase $scratch/missing.planbase.xml
    run replay-bad-memory replay $data/game.log --team blue --planbase $rp \
        --memory $inv/bad-record.memory.xml
    run replay-no-log replay --team blue --planbase $rp
    run live-no-team live --planbase $rp
    run live-no-planbase live --team blue
    run live-both-memories live --team blue --planbase $rp --memory $mem --memory-dir $scratch
    run live-bad-vision live --team blue --planbase $rp --vision nowhere
    run live-bad-referee live --team blue --planbase $rp --referee 1.2.3.4:x
    run live-bad-decisions live --team blue --planbase $rp --decisions ftp:1.2.3.4:5
    run live-bad-duration live --team blue --planbase $rp --duration 0
    run live-bad-seed live --team blue --planbase $rp --seed -1
    run live-positional live extra --team blue --planbase $rp
    run live-missing-pb live --team blue --planbase $scratch/missing.planbase.xml --duration 1
    run live-run live --team blue --planbase $rp --vision 127.0.0.1:41906 \
        --referee 127.0.0.1:41903 --duration 0.3

    # play and simulate --physics (in coach-sim): the wall time masked
    maskwall() { sed -E 's/("wall_seconds": |game time in )[0-9.]+/\1T/'; }
    run help-play play --help
    run badopt-play play --no-such-option
    mask=maskwall
    run play play $fig $figs --episodes 3
    run play-json play $fig $figs --episodes 4 --seed 7 --json
    run play-plan play $off $wing --plan left-wing-cross --episodes 2 --opponent $tight --json
    run play-learn play $fig $figs --episodes 3 --memory $scratch/played.memory.xml --learn \
        --adaptive --json
    run play-record play $fig $figs --episodes 2 --record $scratch/played.log --step-timeout 5
    mask=cat
    run play-not-applicable play $off $wing --plan central-buildup-through-pivot
    run play-unknown-plan play $fig $figs --plan Z
    run play-none-applicable play $fig $box
    run play-bad-policy play $fig $figs --policy oracle
    run play-learn-no-memory play $fig $figs --learn
    run play-bad-timeout play $fig $figs --step-timeout 0
    run simulate-physics simulate $fig $figs --opponent $keeper --episodes 5 --physics --json
    run simulate-physics-text simulate $fig $figs --opponent $keeper --episodes 5 --physics
    run simulate-physics-stats simulate $fig $figs --opponent $keeper --physics --stats

    # What the runs wrote: memories, situations, pictures.
    # A PDF holds its creation time: only that it was written counts.
    (cd "$scratch" && find . -type f ! -name '*.pdf' | sort | xargs md5sum &&
        find . -name '*.pdf' | sort) >"$out/files.md5"
}

# serialise DIR: the cases of one record as one text file. Pictures are
# named, not hashed: their pixels are the render snapshot tests' business
# (with their tolerance), not the command line's.
serialise() {
    local dir=$1 f
    for f in $(cd "$dir" && ls | sort); do
        echo "=== $f"
        if [[ $f == files.md5 ]]; then
            sed -E 's/^[0-9a-f]{32}  (.*\.png)$/picture  \1/; s/^/|/' "$dir/$f"
        else
            sed 's/^/|/' "$dir/$f"
        fi
        if [[ -s $dir/$f && $(tail -c 1 "$dir/$f" | od -An -c | tr -d ' ') != '\n' ]]; then
            echo '\ no newline at end of file'
        fi
    done
}

if [[ $mode != record ]]; then
    golden=$1
    record "$2" "$work/now"
    serialise "$work/now" >"$work/now.txt"
    if [[ $mode == update ]]; then
        cp "$work/now.txt" "$golden"
        echo "cli-golden: $(grep -c '^=== .*\.rc$' "$golden") cases written to $golden"
    elif diff -u "$golden" "$work/now.txt" >"$work/diff.txt"; then
        echo "cli-golden: $(grep -c '^=== .*\.rc$' "$golden") cases as in $golden"
    else
        head -n 400 "$work/diff.txt"
        echo "cli-golden: the command line's output changed (above, first 400 lines)." >&2
        echo "If the change is meant: scripts/cli-golden.sh --update $golden $2" >&2
        exit 1
    fi
elif [[ -x $1/coach && -x $2/coach ]]; then
    record "$1" "$work/old"
    record "$2" "$work/new"
    if diff -r "$work/old" "$work/new"; then
        echo "cli-golden: $(ls "$work/new" | grep -c '\.rc$') cases identical"
    else
        echo "cli-golden: differences above" >&2
        exit 1
    fi
else
    record "$1" "$2"
    echo "cli-golden: $(ls "$2" | grep -c '\.rc$') cases recorded in $2"
fi
