// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/playbookwriter.h"

#include "engine/savefile.h"
#include "ui/render/bundledfont.h"
#include "ui/render/offscreenrenderer.h"
#include "ui/render/planscene.h"
#include "ui/render/planwording.h"
#include "ui/render/renderjobs.h"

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
constexpr double kPanelDpi = 170;   // enough for the panels' chalk lines and numbers in print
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

PlaybookWriter::PlaybookWriter(const Planbase &planbase, OffscreenRenderer &renderer)
    : mPlanbase(planbase), mRenderer(renderer), mFamily(BundledFont::familyName())
{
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
    }
}

void PlaybookWriter::paintPanels(QPainter &painter, const QRectF &area, int planIndex)
{
    const Plan &plan = mPlanbase.plans[std::size_t(planIndex)];
    const int panels = int(plan.steps.size()) + 1; // the whole plan, then each step
    const double gap = area.width() * 0.02;
    // As many columns as make the panels (3:2) largest on the page.
    int columns = 1;
    double w = 0;
    for (int c = 1; c <= 4; ++c) {
        const int rows = (panels + c - 1) / c;
        const double byWidth = (area.width() - gap * (c - 1)) / c;
        const double byHeight = (area.height() - gap * (rows - 1)) / rows * 1.5;
        if (std::min(byWidth, byHeight) > w) {
            w = std::min(byWidth, byHeight);
            columns = c;
        }
    }
    const double h = w / 1.5;
    const double dpi = painter.device()->logicalDpiX();
    for (int i = 0; i < panels; ++i) {
        const QRectF target(area.left() + (i % columns) * (w + gap),
                            area.top() + (i / columns) * (h + gap), w, h);
        // Drawn as if on a screen kPanelScale times the printed size, so that
        // labels keep their proportions, and with pixels for kPanelDpi.
        const QSize logical(int(w / dpi * 96 * kPanelScale), int(h / dpi * 96 * kPanelScale));
        const std::optional<int> step = i == 0 ? std::nullopt : std::optional<int>(i);
        FieldScene scene = buildPlanScene(mPlanbase, planIndex, step);
        if (i == 0) {
            scene.title = QStringLiteral("The whole plan");
        } else {
            scene.title = QStringLiteral("Step %1").arg(i);
            scene.subtitle = planwording::actions(plan.steps[std::size_t(i - 1)].actions);
        }
        const QImage image = mRenderer.render(scene, logical, kPanelDpi / 96 / kPanelScale);
        if (!image.isNull())
            painter.drawImage(target, image);
        painter.setPen(QPen(kMuted, 0));
        painter.drawRect(target);
    }
}

void PlaybookWriter::paintPlanPage(QPainter &painter, const QRectF &page, int plan, int pageCount)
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
    painter.setFont(font(mFamily, painter, 8));
    painter.setPen(kMuted);
    painter.drawText(
        QRectF(page.left(), page.bottom() - footer, page.width(), footer),
        Qt::AlignRight | Qt::AlignBottom,
        QStringLiteral("%1 \u00b7 page %2 of %3").arg(mPlanbase.name).arg(plan + 1).arg(pageCount));
}

bool writePlaybookPdf(const Planbase &planbase, const QString &path, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (planbase.plans.empty())
        return fail(QStringLiteral("the planbase has no plans"));
    OffscreenRenderer renderer;
    if (!renderer.isValid())
        return fail(renderer.errorString());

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
        PlaybookWriter playbook(planbase, renderer);
        const int pages = int(planbase.plans.size());
        for (int i = 0; i < pages; ++i) {
            if (i > 0)
                writer.newPage();
            const QRectF page(QPointF(0, 0), QSizeF(writer.width(), writer.height()));
            playbook.paintPlanPage(painter, page, i, pages);
        }
        painter.end();
    }
    return writeFileAtomically(path, file.data(), error);
}

} // namespace sc
