#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The Debian packages as Debian judges them: build (Release, the tree of
# scripts/test.sh, reused when it is there), make the .debs with cpack into
# build/packages/ and run lintian on each; any error or warning fails.
# Then the desktop entry and the AppStream metainfo the packages install,
# as desktop-file-validate and appstreamcli judge them: anything but an
# info (a hint, a warning, an error) fails.
# Overrides, where a tag is justified, live in tests/package/lintian/ with
# the reason beside each.
#   scripts/test-packages.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"

SC_PACKAGES+=(lintian desktop-file-utils appstream)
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

# What the packages install, unpacked.
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
for deb in "${debs[@]}"; do
    dpkg-deb -x "$deb" "$root"
done
desktops=("$root"/usr/share/applications/*.desktop)
metainfos=("$root"/usr/share/metainfo/*.metainfo.xml)
if ((${#desktops[@]} != 1 || ${#metainfos[@]} != 1)); then
    echo "test-packages: expected one desktop entry and one metainfo file in the packages" >&2
    exit 1
fi
echo "desktop-file-validate $(basename "${desktops[0]}")"
# It exits 0 on hints; they count here too.
said=$(desktop-file-validate "${desktops[0]}" 2>&1) || status=1
[ -z "$said" ] || { echo "$said"; status=1; }
echo "appstreamcli validate $(basename "${metainfos[0]}")"
# The one info it gives, cid-maybe-not-rdns, is the ID's reserved
# .invalid domain (resources/CMakeLists.txt says why); infos pass.
appstreamcli validate --no-net --explain "${metainfos[0]}" || status=1
exit $status
