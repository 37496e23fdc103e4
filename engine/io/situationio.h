// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/readresult.h"
#include "engine/model/situation.h"

#include <QByteArray>
#include <QString>

namespace sc {

/// A situation, or (with any error) none and the diagnostics that say why.
using SituationReadResult = ReadResult<Situation>;

/// Reads a `*.situation.xml` file (docs/formats.md, "3. Situation"); diagnostics name
/// @p path. Reentrant, as every reader and writer of the engine is.
SituationReadResult readSituationFile(const QString &path);
/// Reads situation XML; @p fileName is used in diagnostics. Robot ids are
/// whole numbers >= 0, unique within a team; a robot stands at x/y or in a
/// region (placed at its centre on the situation's field); an explicit
/// ballcarrier must be one of the own robots.
SituationReadResult readSituation(const QByteArray &data, const QString &fileName);
/// The situation as canonical XML; robots placed by region are written with
/// `region=`, the others with x/y.
QByteArray writeSituation(const Situation &situation);

} // namespace sc
