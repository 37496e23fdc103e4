// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/shell/symbolicon.h"

#include <QPainter>
#include <QPixmap>

namespace sc {

QIcon symbolIcon(const QString &symbol, const QColor &color)
{
    QIcon icon;
    for (int size : {16, 24, 32, 48}) {
        QPixmap pixmap(size, size);
        pixmap.fill(Qt::transparent);
        QPainter painter(&pixmap);
        painter.setRenderHint(QPainter::TextAntialiasing);
        QFont font = painter.font();
        font.setPixelSize(int(size * 0.8));
        font.setBold(true);
        painter.setFont(font);
        painter.setPen(color);
        painter.drawText(pixmap.rect(), Qt::AlignCenter, symbol);
        painter.end();
        icon.addPixmap(pixmap);
    }
    return icon;
}

} // namespace sc
