#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz the four readers with libFuzzer (clang 14, ASan + UBSan), each for a
# bounded time, seeded from planbases/ and tests/data/. Inputs that crash
# are written to build/fuzz/crashes/; keep them as regression files in
# tests/data/fuzz/TARGET/ (they are replayed first on every run).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]      # default 60
#   scripts/fuzz.sh 3600                      # a longer campaign
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="$root/build/fuzz"
CXX="${CXX:-clang++-14}" CC="${CC:-clang-14}" cmake -S "$root" -B "$build" -G Ninja \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=OFF -DSC_BUILD_GUI=OFF \
    -DSC_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
targets=(planbase situation memory opponent ssllog)
cmake --build "$build" --target "${targets[@]/#/fuzz_}"
mkdir -p "$build/crashes"
status=0
for t in "${targets[@]}"; do
    corpus="$build/corpus/$t"
    mkdir -p "$corpus"
    case "$t" in
        planbase) seeds=$(find "$root/planbases" "$root/tests/data" -name '*.planbase.xml') ;;
        situation) seeds=$(find "$root/planbases" "$root/tests/data" -name '*.situation.xml') ;;
        memory) seeds=$(find "$root/planbases" "$root/tests/data" -name '*.memory.xml') ;;
        opponent) seeds=$(find "$root/planbases" "$root/tests/data" -name '*.opponent.xml') ;;
    esac
    for s in $seeds; do cp -f "$s" "$corpus/"; done
    regressions="$root/tests/data/fuzz/$t"
    dirs=("$corpus")
    [ -d "$regressions" ] && dirs+=("$regressions")
    echo "== fuzz_$t for ${seconds}s"
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 \
        -artifact_prefix="$build/crashes/$t-" "${dirs[@]}" || status=1
done
exit $status
