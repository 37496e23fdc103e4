// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <vector>

namespace sc {

/// One problem found in an input file, printed as `FILE:LINE:COLUMN: error: TEXT`.
struct Diagnostic
{
    enum class Severity
    {
        Error,
        Warning
    };

    QString file;
    qint64 line = 0;   ///< 1-based; 0 when unknown
    qint64 column = 0; ///< 1-based; 0 when unknown
    QString message;
    Severity severity = Severity::Error;

    QString toString() const;
    bool operator==(const Diagnostic &) const = default;
};

using Diagnostics = std::vector<Diagnostic>;

bool hasErrors(const Diagnostics &diagnostics);

} // namespace sc
