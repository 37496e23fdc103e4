// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QIcon>
#include <QString>

namespace sc {

/// An icon drawn from one symbol character (the tools' glyphs), crisp at
/// 1x and 2x: the editor ships no bitmap icons.
QIcon symbolIcon(const QString &symbol, const QColor &color = QColor(40, 44, 52));

} // namespace sc
