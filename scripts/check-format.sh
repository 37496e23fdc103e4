#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every tracked C++ file as clang-format-14 (.clang-format) writes it; a
# difference fails, naming the file and line. Installs clang-format-14 when
# it is missing. Fix with: git ls-files '*.cpp' '*.h' | xargs clang-format-14 -i
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
SC_PACKAGES=(clang-format-14 git)
sc_install_dependencies
cd "$SC_ROOT"
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format-14 --dry-run --Werror
echo "format: $(git ls-files '*.cpp' '*.h' | wc -l) files as clang-format-14 writes them"
