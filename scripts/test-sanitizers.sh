#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The sanitizer and Debug leg: the whole suite built with clang 14 as a
# Debug build (Qt's and our assertions on) with AddressSanitizer, leak
# detection and UndefinedBehaviorSanitizer, float-cast-overflow and the
# integer checks included, then run through ctest. Any finding fails the
# run; tests/sanitizers/*.supp list the findings in system libraries we
# cannot fix (each with its reason).
#   scripts/test-sanitizers.sh [CTEST_ARGS...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SC_PACKAGES+=(clang-14 libclang-rt-14-dev)
sc_install_dependencies
build="$SC_ROOT/build/sanitizers"
supp="$SC_ROOT/tests/sanitizers"
# Warnings are errors here too (clang 14, Debug).
CXX=clang++-14 CC=clang-14 sc_configure "$build" -DCMAKE_BUILD_TYPE=Debug -DBUILD_TESTING=ON \
    -DCMAKE_COMPILE_WARNING_AS_ERROR=ON -DSC_SANITIZE="address,undefined,float-divide-by-zero,integer" \
    -DSC_SANITIZE_RECOVER="integer"
cmake --build "$build" --target sc-tests
export QT_QPA_PLATFORM=offscreen
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
# The soak's ten million cycles would take an hour here; a tenth of a
# million still runs every path with leak detection on.
export SC_SOAK_CYCLES="${SC_SOAK_CYCLES:-100000}"
# The package tests install and package the build; a sanitized build is no
# package (its static engine needs the sanitizer runtime), so they run in
# the Release leg only.
# The CLI goldens (label golden) are the Release build's outputs; here the
# command line is tst_cli's.
# As many at a time as there are cores: every test has a home of its own
# (sc_test_home in tests/CMakeLists.txt), so none shares files or settings.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -LE 'package|widgets|golden' "$@"
# The Strategist's widget tests with ASan and UBSan but no leak detection:
# LeakSanitizer cannot unwind through Debian's Qt (built without frame
# pointers), and what it reports there are Qt's own objects (text
# documents, brushes, graphics items) with no frame of ours to tell a leak
# from Qt's caches kept until exit. Our allocations are leak-checked by
# every other suite, the engine's and the CLI's above all.
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    ctest --test-dir "$build" --output-on-failure -j "$(nproc)" -L widgets "$@"
