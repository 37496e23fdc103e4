#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian packages as Debian judges them: build (Release, the tree of
# scripts/test.sh, reused when it is there), make the .debs with cpack into
# build/packages/ and run lintian on each; any error or warning fails.
# Overrides, where a tag is justified, live in tests/package/lintian/ with
# the reason beside each.
#   scripts/test-packages.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SC_PACKAGES+=(lintian)
sc_install_dependencies
build="$SC_ROOT/build/test"
out="$SC_ROOT/build/packages"
sc_configure "$build" -DBUILD_TESTING=ON >/dev/null
cmake --build "$build"
rm -rf "$out"
(cd "$build" && cpack -G DEB -B "$out" >/dev/null)
shopt -s nullglob
debs=("$out"/*.deb)
if ((${#debs[@]} != 2)); then
    echo "test-packages: expected 2 packages in $out, found ${#debs[@]}" >&2
    exit 1
fi
status=0
for deb in "${debs[@]}"; do
    echo "lintian $(basename "$deb")"
    # --fail-on error,warning: any tag of those severities fails; info and
    # pedantic ones are shown (-i explains them) but pass.
    lintian --fail-on error,warning --no-tag-display-limit \
        --suppress-tags-from-file "$SC_ROOT/tests/package/lintian/overrides" \
        "$deb" || status=1
done
exit $status
