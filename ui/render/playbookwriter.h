// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/render/scene/theme.h"

#include <QRectF>
#include <QString>

#include <optional>
#include <vector>

class QPainter;

namespace sc {

/// Lays out and paints the playbook's pages; writePlaybookPdf() drives it.
/// A title page with the index of the plans, then a page per plan: its
/// description, its variants and steps in words, and its boards as vector
/// drawing (vectorpainter.h), one per variant and, for plans of more than
/// one step, one per step. Text is painted by QPainter in the bundled font.
class PlaybookWriter
{
public:
    PlaybookWriter(const Planbase &planbase, Theme theme);

    /// Title and index pages, then one page per plan.
    int pageCount() const { return mIndexPages + int(mPlanbase.plans.size()); }
    /// The page (1-based) plan @p plan (0-based) is printed on.
    int pageOf(int plan) const { return mIndexPages + plan + 1; }

    /// Paints page @p page (1-based) into @p area (device units of the painter).
    void paintPage(QPainter &painter, const QRectF &area, int page);

    /// The boards of a plan's page: each variant's whole plan, then each
    /// step unless the plan has only one (its one board already shows it).
    struct Panel
    {
        int variant = 0;         ///< 0-based
        std::optional<int> step; ///< 1-based; none: the whole plan
    };
    static std::vector<Panel> panels(const Plan &plan);

private:
    void paintIndexPage(QPainter &painter, const QRectF &area, int page);
    void paintPlanPage(QPainter &painter, const QRectF &area, int plan);
    double paintHeader(QPainter &painter, const QRectF &page, const Plan &plan);
    void paintText(QPainter &painter, const QRectF &column, const Plan &plan);
    void paintPanels(QPainter &painter, const QRectF &area, int planIndex);
    void paintFooter(QPainter &painter, const QRectF &page, int number);

    const Planbase &mPlanbase;
    Theme mTheme;
    QString mFamily;
    int mIndexPages = 1;
    int mIndexRowsPerPage = 0;
};

} // namespace sc
