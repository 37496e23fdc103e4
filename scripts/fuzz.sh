#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz the readers with libFuzzer (clang 14, ASan + UBSan), each for a
# bounded time, seeded from planbases/ and tests/data/, all targets at
# once (SC_FUZZ_JOBS=N: N at a time). Inputs that crash are written to
# build/fuzz/crashes/; keep them as regression files in
# tests/data/fuzz/TARGET/ (they are replayed first on every run).
#   scripts/fuzz.sh [SECONDS_PER_TARGET]      # default 60
#   SC_FUZZ_JOBS=2 scripts/fuzz.sh 3600       # a longer campaign, 2 at a time
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
seconds="${1:-60}"

SC_PACKAGES+=(clang-14 libclang-rt-14-dev)
sc_install_dependencies
build="$SC_ROOT/build/fuzz"
CXX=clang++-14 CC=clang-14 sc_configure "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBUILD_TESTING=OFF -DSC_BUILD_GUI=OFF -DSC_BUILD_FUZZERS=ON >/dev/null
targets=(planbase situation memory opponent ssllog) # tests/fuzz/fuzz_TARGET.cpp
cmake --build "$build" --target "${targets[@]/#/fuzz_}"
mkdir -p "$build/crashes" "$build/logs"

# fuzz_one TARGET: seed its corpus, replay its regressions, fuzz.
fuzz_one() {
    local t="$1" corpus="$build/corpus/$1" pattern
    mkdir -p "$corpus"
    case "$t" in
        ssllog) pattern='*.log*' ;;
        *) pattern="*.$t.xml" ;;
    esac
    find "$SC_ROOT/planbases" "$SC_ROOT/tests/data" -name "$pattern" -type f \
        -exec cp -f {} "$corpus/" \;
    local dirs=("$corpus")
    [ -d "$SC_ROOT/tests/data/fuzz/$t" ] && dirs+=("$SC_ROOT/tests/data/fuzz/$t")
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
        "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 \
        -artifact_prefix="$build/crashes/$t-" "${dirs[@]}" >"$build/logs/$t.log" 2>&1
}

# All targets at once, whatever the number of cores: each runs for its
# wall-clock minute (a fixed CI time), sharing the cores; on 2 cores each
# gets about 2/5 of one. SC_FUZZ_JOBS=N runs N at a time instead, for a
# longer campaign with a core per target.
jobs="${SC_FUZZ_JOBS:-${#targets[@]}}"
for t in "${targets[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    echo "== fuzz_$t for ${seconds}s"
    rm -f "$build/logs/$t.status"
    (set +e; fuzz_one "$t"; echo $? >"$build/logs/$t.status") &
done
wait
status=0
for t in "${targets[@]}"; do
    if [ "$(cat "$build/logs/$t.status" 2>/dev/null)" = 0 ]; then
        tail -n 1 "$build/logs/$t.log" | sed "s/^/fuzz_$t: /"
    else
        status=1
        echo "fuzz_$t FAILED; its log:" >&2
        tail -n 60 "$build/logs/$t.log" >&2
    fi
done
exit $status
