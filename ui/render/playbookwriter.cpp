// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/playbookwriter.h"

#include "engine/io/savefile.h"
#include "ui/render/gl/bundledfont.h"
#include "ui/render/paint/vectorpainter.h"
#include "ui/render/renderjobs.h"
#include "ui/render/scene/planscene.h"
#include "ui/render/scene/planwording.h"

#include <QBuffer>
#include <QPageLayout>
#include <QPainter>
#include <QPdfWriter>
#include <QStringList>

#include <cmath>

namespace sc {

namespace {

const QColor kInk(0x1d, 0x29, 0x23);
const QColor kMuted(0x5a, 0x66, 0x60);
constexpr double kPanelScale = 1.4; // panels are drawn as on a screen this much larger

QFont font(const QString &family, const QPainter &painter, double points, bool bold = false)
{
    QFont f(family);
    // Sizes in points of the printed page, whatever the writer's resolution.
    f.setPixelSize(std::max(1, int(std::lround(points / 72.0 * painter.device()->logicalDpiY()))));
    f.setBold(bold);
    return f;
}

QString joined(const std::vector<Condition> &conditions)
{
    QStringList parts;
    for (const Condition &c : conditions)
        parts << planwording::condition(c);
    return parts.join(QStringLiteral("; "));
}

} // namespace

/// Index rows per column and columns per index page (A4 landscape, 10 pt).
constexpr int kIndexRowsPerColumn = 28;
constexpr int kIndexColumns = 2;

PlaybookWriter::PlaybookWriter(const Planbase &planbase, Theme theme)
    : mPlanbase(planbase), mTheme(theme), mFamily(BundledFont::familyName()),
      mIndexRowsPerPage(kIndexRowsPerColumn * kIndexColumns)
{
    const int plans = int(planbase.plans.size());
    mIndexPages = std::max(1, (plans + mIndexRowsPerPage - 1) / mIndexRowsPerPage);
}

std::vector<PlaybookWriter::Panel> PlaybookWriter::panels(const Plan &plan)
{
    std::vector<Panel> out;
    for (int v = 0; v < std::max(1, int(plan.variants.size())); ++v)
        out.push_back({v, std::nullopt});
    if (plan.steps.size() > 1)
        for (int s = 1; s <= int(plan.steps.size()); ++s)
            out.push_back({0, s});
    return out;
}

void PlaybookWriter::paintPage(QPainter &painter, const QRectF &area, int page)
{
    if (page <= mIndexPages)
        paintIndexPage(painter, area, page);
    else
        paintPlanPage(painter, area, page - mIndexPages - 1);
    paintFooter(painter, area, page);
}

void PlaybookWriter::paintFooter(QPainter &painter, const QRectF &page, int number)
{
    painter.setFont(font(mFamily, painter, 8));
    painter.setPen(kMuted);
    const double footer = painter.fontMetrics().height() * 1.5;
    painter.drawText(
        QRectF(page.left(), page.bottom() - footer, page.width(), footer),
        Qt::AlignRight | Qt::AlignBottom,
        QStringLiteral("%1 \u00b7 page %2 of %3").arg(mPlanbase.name).arg(number).arg(pageCount()));
}

void PlaybookWriter::paintIndexPage(QPainter &painter, const QRectF &area, int page)
{
    double y = area.top();
    if (page == 1) {
        painter.setPen(kMuted);
        painter.setFont(font(mFamily, painter, 11));
        painter.drawText(QRectF(area.left(), y, area.width(), painter.fontMetrics().height()),
                         Qt::AlignLeft | Qt::AlignVCenter, QStringLiteral("Playbook"));
        y += painter.fontMetrics().height();
        painter.setPen(kInk);
        painter.setFont(font(mFamily, painter, 28, true));
        const double title = painter.fontMetrics().height();
        painter.drawText(QRectF(area.left(), y, area.width(), title),
                         Qt::AlignLeft | Qt::AlignVCenter, mPlanbase.name);
        y += title;
        painter.setPen(kMuted);
        painter.setFont(font(mFamily, painter, 11));
        const int plans = int(mPlanbase.plans.size());
        painter.drawText(QRectF(area.left(), y, area.width(), painter.fontMetrics().height()),
                         Qt::AlignLeft | Qt::AlignVCenter,
                         plans == 1 ? QStringLiteral("1 plan")
                                    : QStringLiteral("%1 plans").arg(plans));
        y += painter.fontMetrics().height() * 2;
    }
    painter.setFont(font(mFamily, painter, 10));
    const double row = painter.fontMetrics().height() * 1.25;
    const double gap = area.width() * 0.06;
    const double columnWidth = (area.width() - gap * (kIndexColumns - 1)) / kIndexColumns;
    const int first = (page - 1) * mIndexRowsPerPage;
    const int last = std::min(int(mPlanbase.plans.size()), first + mIndexRowsPerPage);
    for (int i = first; i < last; ++i) {
        const int column = (i - first) / kIndexRowsPerColumn;
        const QRectF line(area.left() + column * (columnWidth + gap),
                          y + ((i - first) % kIndexRowsPerColumn) * row, columnWidth, row);
        const QString number = QString::number(pageOf(i));
        const double numberWidth = painter.fontMetrics().horizontalAdvance(QStringLiteral("0000"));
        painter.setPen(kInk);
        painter.drawText(line.adjusted(0, 0, -numberWidth, 0), Qt::AlignLeft | Qt::AlignVCenter,
                         painter.fontMetrics().elidedText(mPlanbase.plans[std::size_t(i)].name,
                                                          Qt::ElideRight,
                                                          int(line.width() - numberWidth * 1.2)));
        painter.setPen(kMuted);
        painter.drawText(line, Qt::AlignRight | Qt::AlignVCenter, number);
    }
}

double PlaybookWriter::paintHeader(QPainter &painter, const QRectF &page, const Plan &plan)
{
    painter.setPen(kMuted);
    painter.setFont(font(mFamily, painter, 9));
    const double small = painter.fontMetrics().height();
    painter.drawText(QRectF(page.left(), page.top(), page.width(), small),
                     Qt::AlignLeft | Qt::AlignVCenter, mPlanbase.name);
    painter.setPen(kInk);
    painter.setFont(font(mFamily, painter, 20, true));
    const double big = painter.fontMetrics().height();
    painter.drawText(QRectF(page.left(), page.top() + small, page.width(), big),
                     Qt::AlignLeft | Qt::AlignVCenter, plan.name);
    double y = page.top() + small + big;
    if (!plan.description.isEmpty()) {
        painter.setFont(font(mFamily, painter, 10));
        painter.setPen(kMuted);
        const QRectF box(page.left(), y, page.width(), page.height());
        const QRectF used = painter.boundingRect(box, Qt::TextWordWrap, plan.description);
        painter.drawText(box, Qt::TextWordWrap, plan.description);
        y += used.height();
    }
    return y + small * 0.8;
}

void PlaybookWriter::paintText(QPainter &painter, const QRectF &column, const Plan &plan)
{
    double y = column.top();
    auto paragraph = [&](const QString &text, double points, bool bold, const QColor &color) {
        painter.setFont(font(mFamily, painter, points, bold));
        painter.setPen(color);
        const QRectF box(column.left(), y, column.width(), column.bottom() - y);
        const QRectF used = painter.boundingRect(box, Qt::TextWordWrap, text);
        painter.drawText(box, Qt::TextWordWrap, text);
        y += used.height() + painter.fontMetrics().height() * 0.35;
    };
    paragraph(plan.variants.size() == 1 ? QStringLiteral("Variant") : QStringLiteral("Variants"),
              12, true, kInk);
    for (std::size_t v = 0; v < plan.variants.size(); ++v)
        paragraph(QStringLiteral("%1. %2").arg(v + 1).arg(joined(plan.variants[v].conditions)), 9.5,
                  false, kInk);
    y += painter.fontMetrics().height() * 0.4;
    paragraph(QStringLiteral("Steps"), 12, true, kInk);
    for (std::size_t s = 0; s < plan.steps.size(); ++s) {
        const Step &step = plan.steps[s];
        QString text = QStringLiteral("%1. ").arg(s + 1);
        if (!step.conditions.empty())
            text += QStringLiteral("When %1: ").arg(joined(step.conditions));
        text += planwording::actions(step.actions, QStringLiteral(", then ")) + QLatin1Char('.');
        paragraph(text, 9.5, false, kInk);
        // The coach's note, under the step it explains.
        if (!step.note.isEmpty())
            paragraph(QStringLiteral("Note: %1").arg(step.note.trimmed()), 9, false, kMuted);
    }
}

void PlaybookWriter::paintPanels(QPainter &painter, const QRectF &area, int planIndex)
{
    const Plan &plan = mPlanbase.plans[std::size_t(planIndex)];
    const std::vector<Panel> boards = panels(plan);
    const int count = int(boards.size());
    const double gap = area.width() * 0.02;
    // As many columns as make the panels (3:2) largest on the page.
    int columns = 1;
    double w = 0;
    for (int c = 1; c <= 4; ++c) {
        const int rows = (count + c - 1) / c;
        const double byWidth = (area.width() - gap * (c - 1)) / c;
        const double byHeight = (area.height() - gap * (rows - 1)) / rows * 1.5;
        if (std::min(byWidth, byHeight) > w) {
            w = std::min(byWidth, byHeight);
            columns = c;
        }
    }
    const double h = w / 1.5;
    const double dpi = painter.device()->logicalDpiX();
    const bool variants = plan.variants.size() > 1;
    for (int i = 0; i < count; ++i) {
        const Panel &panel = boards[std::size_t(i)];
        const int row = i / columns;
        const int column = i % columns;
        const QRectF target(area.left() + column * (w + gap), area.top() + row * (h + gap), w, h);
        // Laid out as on a screen kPanelScale times the printed size, so
        // that labels keep their proportions; drawn as vectors.
        const QSizeF logical(w / dpi * 96 * kPanelScale, h / dpi * 96 * kPanelScale);
        FieldScene scene =
            buildPlanScene(mPlanbase, planIndex, panel.step, nullptr, nullptr, panel.variant);
        scene.theme = mTheme;
        if (!panel.step) {
            scene.title = variants ? QStringLiteral("Variant %1").arg(panel.variant + 1)
                                   : QStringLiteral("The whole plan");
            if (plan.steps.size() == 1)
                scene.subtitle = planwording::actions(plan.steps.front().actions);
        } else {
            scene.title = QStringLiteral("Step %1").arg(*panel.step);
            scene.subtitle = planwording::actions(plan.steps[std::size_t(*panel.step - 1)].actions);
        }
        vectorpainter::paint(painter, target, scene, logical);
        painter.setPen(QPen(kMuted, 0));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(target);
    }
}

void PlaybookWriter::paintPlanPage(QPainter &painter, const QRectF &page, int plan)
{
    const Plan &p = mPlanbase.plans[std::size_t(plan)];
    const double top = paintHeader(painter, page, p);
    painter.setFont(font(mFamily, painter, 8));
    const double footer = painter.fontMetrics().height() * 1.5;
    const QRectF body(page.left(), top, page.width(), page.bottom() - footer - top);
    const double textWidth = body.width() * 0.25;
    paintText(painter, QRectF(body.left(), body.top(), textWidth, body.height()), p);
    const double gap = body.width() * 0.025;
    paintPanels(painter,
                QRectF(body.left() + textWidth + gap, body.top(), body.width() - textWidth - gap,
                       body.height()),
                plan);
}

bool writePlaybookPdf(const Planbase &planbase, const QString &path, QString *error, Theme theme,
                      int *pages, const PlaybookProgress &progress)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (planbase.plans.empty())
        return fail(QStringLiteral("the planbase has no plans"));
    // The PDF is built in memory and saved atomically: a full disk is
    // reported in words and never leaves half a playbook behind.
    QBuffer file;
    file.open(QIODevice::WriteOnly);
    {
        QPdfWriter writer(&file);
        writer.setTitle(planbase.name);
        writer.setCreator(QStringLiteral("Strategist & Coach"));
        writer.setResolution(300);
        writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Landscape,
                                         QMarginsF(12, 12, 12, 12), QPageLayout::Millimeter));
        QPainter painter;
        if (!painter.begin(&writer))
            return fail(QStringLiteral("cannot start a PDF in %1").arg(path));
        painter.setRenderHint(QPainter::Antialiasing);
        painter.setRenderHint(QPainter::SmoothPixmapTransform);
        PlaybookWriter playbook(planbase, theme);
        if (pages)
            *pages = playbook.pageCount();
        for (int page = 1; page <= playbook.pageCount(); ++page) {
            if (page > 1)
                writer.newPage();
            playbook.paintPage(
                painter, QRectF(QPointF(0, 0), QSizeF(writer.width(), writer.height())), page);
            if (progress && !progress(page, playbook.pageCount())) {
                painter.end();
                return fail(QStringLiteral("the playbook was cancelled"));
            }
        }
        painter.end();
    }
    return writeFileAtomically(path, file.data(), error);
}

} // namespace sc
