// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/io/diagnostic.h"

#include <algorithm>

namespace sc {

QString Diagnostic::toString() const
{
    const QString kind =
        severity == Severity::Error ? QStringLiteral("error") : QStringLiteral("warning");
    // One multi-argument arg(): a file name holding "%2" must not be expanded.
    return QStringLiteral("%1:%2:%3: %4: %5")
        .arg(file, QString::number(line), QString::number(column), kind, message);
}

bool hasErrors(const Diagnostics &diagnostics)
{
    return std::any_of(diagnostics.begin(), diagnostics.end(), [](const Diagnostic &d) {
        return d.severity == Diagnostic::Severity::Error;
    });
}

} // namespace sc
