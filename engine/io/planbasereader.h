// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/readresult.h"
#include "engine/model/planbase.h"

#include <QByteArray>
#include <QString>

namespace sc {

/// A planbase, or why there is none (ReadResult). The diagnostics are
/// sorted by position; at most 100 plus a last "too many errors" line.
using PlanbaseReadResult = ReadResult<Planbase>;

/// Readers and writers of every document are reentrant: any number of
/// threads may read and write different documents at once.

/// What a plan that breaks a rule of validatePlanbase() does to a read.
enum class PlanbaseRules
{
    /// Fails the read (docs/formats.md, "2. Planbase"): what the Coach loads is valid.
    Enforce,
    /// Reads it, with each broken rule as a warning: the editor opens
    /// unfinished work (a plan with no ball carrier yet, saved or recovered
    /// after a crash) and its Problems panel lists what is left to do. The
    /// XML itself must still be well formed and use the format's elements.
    Report
};

/// Reads and validates a `*.planbase.xml` file; diagnostics name @p path.
PlanbaseReadResult readPlanbaseFile(const QString &path,
                                    PlanbaseRules rules = PlanbaseRules::Enforce);
/// Reads and validates planbase XML; @p fileName is used in diagnostics.
/// Checks everything the format says (docs/formats.md, "2. Planbase"): well-formed
/// UTF-8 or UTF-16 XML without a DTD, at most 32 MiB, only known elements
/// and attributes with good values, then every rule of validatePlanbase().
PlanbaseReadResult readPlanbase(const QByteArray &data, const QString &fileName,
                                PlanbaseRules rules = PlanbaseRules::Enforce);

} // namespace sc
