#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The ThreadSanitizer leg: the engine and the test that uses its const
# parts from several threads at once (tests/engine/tst_threads.cpp), built with
# clang 14 and -fsanitize=thread. A data race fails the run.
#   scripts/test-tsan.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SC_PACKAGES+=(clang-14 libclang-rt-14-dev)
sc_install_dependencies
build="$SC_ROOT/build/tsan"
CXX=clang++-14 CC=clang-14 sc_configure "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBUILD_TESTING=ON -DSC_BUILD_GUI=OFF -DSC_SANITIZE=thread
cmake --build "$build" --target tst_threads
export QT_QPA_PLATFORM=offscreen
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$SC_ROOT/tests/sanitizers/tsan.supp"
ctest --test-dir "$build" --output-on-failure -R '^tst_threads$'
