// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace sc {

/// The release, project(VERSION) in CMakeLists.txt: "0.1.0".
QString versionString();

/// The git commit the build was configured from, as `git describe --always
/// --dirty` gives it ("2559836", "v0.1.0-3-g2559836-dirty"), or "unknown"
/// when it was built from a tarball.
QString gitCommit();

/// "0.1.0 (2559836)": what the Strategist's About box and `coach
/// --version` show.
QString versionWithCommit();

} // namespace sc
