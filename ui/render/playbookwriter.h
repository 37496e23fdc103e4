// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/planbase.h"

#include <QRectF>
#include <QString>

class QPainter;

namespace sc {

class OffscreenRenderer;

/// Lays out and paints the playbook's pages; writePlaybookPdf() drives it.
/// Text is painted by QPainter in the bundled font, field panels come from
/// the OSMesa renderer as images.
class PlaybookWriter
{
public:
    PlaybookWriter(const Planbase &planbase, OffscreenRenderer &renderer);

    /// Paints page @p plan (0-based) into @p page (device units of the painter).
    void paintPlanPage(QPainter &painter, const QRectF &page, int plan, int pageCount);

private:
    double paintHeader(QPainter &painter, const QRectF &page, const Plan &plan);
    void paintText(QPainter &painter, const QRectF &column, const Plan &plan);
    void paintPanels(QPainter &painter, const QRectF &area, int planIndex);

    const Planbase &mPlanbase;
    OffscreenRenderer &mRenderer;
    QString mFamily;
};

} // namespace sc
