#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Build the Strategist (Release) and start it on a planbase:
#   scripts/strategist.sh [PLANBASE...]      (default: planbases/ssl-offense.planbase.xml)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

sc_install_dependencies
build="$SC_ROOT/build/release"
sc_configure "$build" -DBUILD_TESTING=OFF
cmake --build "$build" --target strategist coach
[ $# -gt 0 ] || set -- "$SC_ROOT/planbases/ssl-offense.planbase.xml"
exec "$build/app/strategist/strategist" "$@"
