// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace sc {

/// The file name (no directory) of the memory kept for the opponent team
/// @p team, the one mapping `coach live --memory-dir` and the Strategist's
/// Memory panel share (docs/formats.md, "One memory per opponent"):
///
/// - A name made only of kept characters (ASCII letters and digits, `-`,
///   `_`, and any other character from U+00A1 on but for spaces, invisible
///   format characters and controls) and at most kMaxStemBytes bytes of
///   UTF-8 is the file name as it is: `ER-Force.memory.xml`.
/// - Any other name (empty, with a space, `.`, `/`, `~` or a control, or too
///   long) has those characters made `_`, is cut to fit (never inside a
///   character), and ends in `~` and the first 12 hex digits of the SHA-256
///   of its UTF-8: `TIGERs_Mannheim~1f0e3c5a9b2d.memory.xml`; an empty name
///   is `unnamed~…`.
///
/// So a file name is at most kMaxStemBytes + 11 bytes (well under the 255
/// of NAME_MAX, leaving room for the `.lock` and the temporary file of an
/// atomic save), two different names never share a file (a kept name has no
/// `~`; a changed one carries its hash), and the mapping depends on code
/// points only, not on a Unicode table that changes with versions.
QString memoryFileNameForTeam(const QString &team);

/// Bytes of UTF-8 in a file name's stem (before `.memory.xml`).
inline constexpr int kMaxStemBytes = 100;

} // namespace sc
