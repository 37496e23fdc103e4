// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace sc {

/// @p text in single quotes for a diagnostic, shortened in the middle when it
/// is long so that a hostile 10 MB value never ends up in a message.
QString quoted(QStringView text);

} // namespace sc
