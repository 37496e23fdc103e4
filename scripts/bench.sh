#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reproduce docs/performance.md: build (Release), generate the synthetic
# planbases and time the Coach's selection cycle on each.
#   scripts/bench.sh [ITERATIONS]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

sc_install_dependencies
build="$SC_ROOT/build/test"
sc_configure "$build" -DBUILD_TESTING=ON
cmake --build "$build" --target coach sc-planbasegen
coach="$build/app/coach/coach"
gen="$build/tests/sc-planbasegen"
out="$build/bench"
mkdir -p "$out"
iterations="${1:-20000}"

"$gen" --plans 100 --seed 1 --output "$out/synthetic-100.planbase.xml" --situation "$out/synthetic.situation.xml"
"$gen" --plans 10000 --seed 1 --output "$out/synthetic-10000.planbase.xml"
"$gen" --worst-case --output "$out/worst-case.planbase.xml" --situation "$out/worst-case.situation.xml"
for k in 8 10 12; do
    "$gen" --adversarial "$k" --output "$out/adversarial-$k.planbase.xml" --situation "$out/adversarial-$k.situation.xml"
done
"$gen" --adversarial 8 --plans 100 --output "$out/adversarial-8x100.planbase.xml"
"$gen" --adversarial 8 --plans 10000 --output "$out/adversarial-8x10000.planbase.xml"

run() {
    echo "== $1"
    shift
    "$coach" bench "$@"
    echo
}
run "ssl-offense (47 plans), central build-up" \
    "$SC_ROOT/planbases/ssl-offense.planbase.xml" "$SC_ROOT/planbases/situations/central-buildup.situation.xml" \
    --iterations "$iterations"
run "synthetic, 100 plans" "$out/synthetic-100.planbase.xml" "$out/synthetic.situation.xml" --iterations "$iterations"
run "synthetic, 10000 plans" "$out/synthetic-10000.planbase.xml" "$out/synthetic.situation.xml" \
    --iterations $((iterations / 10))
run "worst case: 8 roles, 11 robots, all regions, a pass line that never clears" \
    "$out/worst-case.planbase.xml" "$out/worst-case.situation.xml" --iterations "$iterations"
for k in 8 10 12; do
    run "adversarial: $k roles, $((2 * k - 5)) robots, pass lines blocked only inside pairs of robots" \
        "$out/adversarial-$k.planbase.xml" "$out/adversarial-$k.situation.xml" --iterations "$iterations"
done
run "adversarial: 100 plans of the 8-role kind" \
    "$out/adversarial-8x100.planbase.xml" "$out/adversarial-8.situation.xml" --iterations $((iterations / 10))
run "adversarial: 10000 plans of the 8-role kind" \
    "$out/adversarial-8x10000.planbase.xml" "$out/adversarial-8.situation.xml" --iterations 20
run "adversarial, 8 roles, --plain (the paper's backtracking, no budget)" \
    "$out/adversarial-8.planbase.xml" "$out/adversarial-8.situation.xml" --iterations 20 --plain
run "adversarial, 100 plans of the 8-role kind, --plain with the default budget: every plan gives up" \
    "$out/adversarial-8x100.planbase.xml" "$out/adversarial-8.situation.xml" --iterations 50 --plain --node-budget 2000

# Explaining every plan that is not applicable, and the Coach map of 80
# regions, on ssl-offense with each bundled situation (the last two lines of
# each bench: medians and p99 over a tenth as many runs as the cycle).
echo "== ssl-offense: explain and coach map, every bundled situation"
for situation in "$SC_ROOT"/planbases/situations/*.situation.xml; do
    echo "-- $(basename "$situation")"
    "$coach" bench "$SC_ROOT/planbases/ssl-offense.planbase.xml" "$situation" \
        --iterations "$iterations" | tail -n 2
done
echo
echo "== coach map --output as a whole process, wall time of 10 runs (ms)"
for run in $(seq 10); do
    start=$(date +%s%N)
    "$coach" map "$SC_ROOT/planbases/ssl-offense.planbase.xml" \
        "$SC_ROOT/planbases/situations/counter-attack.situation.xml" --output "$out/map.png" >/dev/null
    echo -n " $(( ($(date +%s%N) - start) / 1000000 ))"
done
echo
echo
echo "== coach validate as a whole process: wall time, CPU and peak RSS of 20 runs"
for run in $(seq 20); do
    /usr/bin/time -f "%e s wall, %U+%S s CPU, %M KiB peak RSS" \
        "$coach" validate "$SC_ROOT/planbases/ssl-offense.planbase.xml" 2>&1 >/dev/null
done
