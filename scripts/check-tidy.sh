#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# clang-tidy-14 over the project's own code with .clang-tidy's checks; any
# finding fails, naming file, line and check. A clang 14 build tree without
# precompiled headers (build/tidy): each file is checked with exactly the
# includes it names, so a missing include fails here too. Only the code
# generators run (moc, protoc); nothing is compiled twice.
#   scripts/check-tidy.sh [REGEX]   # default: every file of engine, ssl, sim, ui, app
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
SC_PACKAGES+=(clang-14 clang-tidy-14)
sc_install_dependencies
build="$SC_ROOT/build/tidy"
CXX=clang++-14 CC=clang-14 sc_configure "$build" -DBUILD_TESTING=OFF \
    -DSC_PRECOMPILE_HEADERS=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
    -DCMAKE_AUTOGEN_ORIGIN_DEPENDS=OFF >/dev/null
# What the sources include but the tree does not hold: moc output, the
# protobuf headers, buildinfo.h.
generated=$(ninja -C "$build" -t targets all | awk -F: '{print $1}' | grep -E '^[a-z_-]+_autogen$|^sc_ssl_proto$')
# shellcheck disable=SC2086 # one target per word
ninja -C "$build" $generated >/dev/null
files=${1:-"^$SC_ROOT/(engine|ssl|sim|ui|app)/"}
log="$build/tidy.log"
status=0
run-clang-tidy-14 -p "$build" -quiet -j "$(nproc)" "$files" >"$log" 2>&1 || status=$?
grep -E '(warning|error): ' "$log" | sort -u || true
if [[ $status -ne 0 ]]; then
    echo "tidy: findings above (the whole output: $log)" >&2
    exit 1
fi
echo "tidy: $(grep -c '"file"' "$build/compile_commands.json") files, no finding"
