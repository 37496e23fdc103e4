// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>
#include <QString>

#include <optional>

namespace sc {

/// How a board looks. Every colour is chosen for the blackboard (renderstyle.h);
/// another theme maps those colours, so that no scene builder or painter has
/// to know which theme it draws for.
enum class Theme
{
    /// Chalk on slate, as on screen.
    Board,
    /// For paper: a white board, dark lines and text, the chalk colours made
    /// darker, little toner.
    Print
};

/// "board", "print".
QString themeName(Theme theme);
std::optional<Theme> parseTheme(QStringView text);

/// @p color as @p theme shows it; alpha is kept.
QColor themed(Theme theme, const QColor &color);

} // namespace sc
