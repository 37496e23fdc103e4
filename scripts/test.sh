#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Build everything with tests (Release) and run the whole suite through
# ctest under the offscreen platform, a suite per core (each test has a home
# of its own, tests/CMakeLists.txt):  scripts/test.sh [CTEST_ARGS...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

sc_install_dependencies
build="$SC_ROOT/build/test"
# Warnings are errors for everything built here (GCC 12).
sc_configure "$build" -DBUILD_TESTING=ON -DCMAKE_COMPILE_WARNING_AS_ERROR=ON
cmake --build "$build"
export QT_QPA_PLATFORM=offscreen
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" "$@"
