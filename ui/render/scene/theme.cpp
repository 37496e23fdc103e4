// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/scene/theme.h"

#include "ui/render/scene/renderstyle.h"

namespace sc {

namespace {

bool sameRgb(const QColor &a, const QColor &b)
{
    return a.red() == b.red() && a.green() == b.green() && a.blue() == b.blue();
}

/// The print theme: the slates become paper, the lines and texts ink, and
/// every light (chalk) colour is mirrored in lightness, so that it keeps its
/// hue and stays as distinct from the others as on the board.
QColor printed(const QColor &color)
{
    const QColor paper(0xff, 0xff, 0xff);
    const QColor field(0xf5, 0xf7, 0xf4); // a trace of the playing surface, little toner
    const QColor ink(0x1d, 0x29, 0x23);
    QColor out;
    if (sameRgb(color, style::kSlate))
        out = paper;
    else if (sameRgb(color, style::kSlateField))
        out = field;
    else if (sameRgb(color, style::kChalk) || sameRgb(color, style::kSelection))
        out = ink;
    else {
        float h = 0, s = 0, l = 0, a = 0;
        color.getHslF(&h, &s, &l, &a);
        out = l > 0.45f ? QColor::fromHslF(h, std::min(1.0f, s * 1.1f), std::max(0.22f, 1.0f - l))
                        : color;
    }
    out.setAlpha(color.alpha());
    return out;
}

} // namespace

QString themeName(Theme theme)
{
    return theme == Theme::Print ? QStringLiteral("print") : QStringLiteral("board");
}

std::optional<Theme> parseTheme(QStringView text)
{
    if (text == u"board")
        return Theme::Board;
    if (text == u"print")
        return Theme::Print;
    return std::nullopt;
}

QColor themed(Theme theme, const QColor &color)
{
    if (theme == Theme::Board || !color.isValid())
        return color;
    return printed(color);
}

} // namespace sc
