// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/readresult.h"
#include "engine/selection/memory.h"

#include <QByteArray>
#include <QString>

namespace sc {

/// A coach memory, or (with any error) none and the diagnostics that say why.
using MemoryReadResult = ReadResult<CoachMemory>;

/// Reads a `*.memory.xml` file (docs/formats.md, "4. Coach memory"). A file that does not
/// exist is an empty memory, not an error; one that exists but cannot be
/// read, or is corrupt, is an error. Diagnostics name @p path.
MemoryReadResult readMemoryFile(const QString &path);
/// Reads coach memory XML: `<coachmemory format="1">`, experts with unique
/// names, records with unique keys and whole counts >= 0; or format 2,
/// which also allows context keys (actioncontext.h) in the dribble, pass
/// and goalshot tables and fractional counts.
MemoryReadResult readMemory(const QByteArray &data, const QString &fileName);
/// 2 when @p memory holds a context record or a fractional count, else 1.
int memoryFormat(const CoachMemory &memory);
/// The memory as canonical XML, experts and records sorted by name and key.
/// Reentrant, like the readers. To update a file that other processes or
/// threads may update too, use updateMemoryFile() (engine/io/memorystore.h).
QByteArray writeMemory(const CoachMemory &memory);

} // namespace sc
