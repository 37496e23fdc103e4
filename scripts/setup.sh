#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the build scripts: install the Debian packages the project needs
# (only the missing ones) and configure a build directory.
set -euo pipefail

SC_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SC_PACKAGES=(
    cmake g++ pkgconf ninja-build
    qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev qt6-charts-dev qt6-svg-dev
    libeigen3-dev libosmesa6-dev libgl-dev
    dpkg-dev file time shared-mime-info
    protobuf-compiler libprotobuf-dev zlib1g-dev
    libode-dev
    jq
)

sc_install_dependencies() {
    local missing=()
    for p in "${SC_PACKAGES[@]}"; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
    done
    [ ${#missing[@]} -eq 0 ] && return 0
    echo "Installing missing Debian packages: ${missing[*]}"
    local sudo=()
    if [ "$(id -u)" -ne 0 ]; then
        if command -v sudo >/dev/null 2>&1; then
            sudo=(sudo)
        else
            echo "error: not root and no sudo; install these packages first: ${missing[*]}" >&2
            exit 1
        fi
    fi
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# sc_configure BUILD_DIR [CMAKE_ARGS...]: a Release build unless the
# arguments say otherwise; ccache when it is installed; SC_CMAKE_ARGS (a
# string) adds arguments of your own.
sc_configure() {
    local dir="$1"
    shift
    local extra=()
    command -v ccache >/dev/null 2>&1 && extra+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    # shellcheck disable=SC2206 # word splitting is the point
    extra+=(${SC_CMAKE_ARGS:-})
    cmake -S "$SC_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" "${extra[@]}"
}
