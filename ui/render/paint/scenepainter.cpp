// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/render/paint/scenepainter.h"

#include "ui/render/gl/bundledfont.h"
#include "ui/render/gl/shapebatch.h"
#include "ui/render/paint/arrowpainter.h"
#include "ui/render/paint/boardpainter.h"
#include "ui/render/paint/overlaypainter.h"
#include "ui/render/scene/renderstyle.h"

#include <QStringList>

#include <algorithm>
#include <array>
#include <cmath>

namespace sc::scenepainter {

namespace {

QColor withAlpha(QColor c, double alpha)
{
    c.setAlphaF(float(std::clamp(alpha, 0.0, 1.0)));
    return c;
}

QRectF regionRect(const Field &f, const ViewTransform &view, int region)
{
    const Vec2 min = f.regionMin(region);
    const Vec2 max = f.regionMax(region);
    return QRectF(view.fieldToView(Vec2(min.x(), max.y())),
                  view.fieldToView(Vec2(max.x(), min.y())));
}

void paintHeatmap(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view)
{
    if (!scene.heatmap)
        return;
    const SceneHeatmap &heat = *scene.heatmap;
    const double span = heat.max - heat.min;
    for (int region = 1; region <= kRegionCount; ++region) {
        const double v = heat.values[std::size_t(region - 1)];
        if (std::isnan(v))
            continue; // no value: the field shows through
        const double t = span > 0 ? (v - heat.min) / span : 0.5;
        batch.fill(regionRect(scene.field, view, region), withAlpha(style::heatColor(t), 0.75));
    }
}

/// A region set as few rectangles: runs of regions in a row, and runs of
/// rows with the same columns. Fewer instances, and no seams between cells.
std::vector<QRectF> setRects(const Field &f, const ViewTransform &view, const RegionSet &set)
{
    struct Run
    {
        int row0, row1, col0, col1;
    };
    std::vector<Run> runs;
    for (int row = 0; row < kRows; ++row) {
        for (int col = 0; col < kColumns; ++col) {
            if (!set.contains(row * kColumns + col + 1))
                continue;
            int end = col;
            while (end + 1 < kColumns && set.contains(row * kColumns + end + 2))
                ++end;
            // Extend a run of the row above with the same columns.
            auto above = std::find_if(runs.begin(), runs.end(), [&](const Run &r) {
                return r.row1 == row - 1 && r.col0 == col && r.col1 == end;
            });
            if (above != runs.end())
                above->row1 = row;
            else
                runs.push_back({row, row, col, end});
            col = end;
        }
    }
    std::vector<QRectF> rects;
    for (const Run &r : runs) {
        const QRectF a = regionRect(f, view, r.row0 * kColumns + r.col0 + 1);
        const QRectF b = regionRect(f, view, r.row1 * kColumns + r.col1 + 1);
        rects.push_back(a.united(b));
    }
    return rects;
}

/// The outline of a region set: every cell edge whose neighbour is not in the set.
void paintSetOutline(ShapeBatch &batch, const Field &f, const ViewTransform &view,
                     const RegionSet &set, double width, const QColor &color, bool dashed)
{
    LineStyle ls;
    if (dashed) {
        ls.dash = width * 3 + 2;
        ls.gap = width * 2 + 2;
    }
    for (const int region : set.toList()) {
        const int row = regionRow(region);
        const int col = regionColumn(region);
        const QRectF r = regionRect(f, view, region);
        if (row == 0 || !set.contains(region - kColumns))
            batch.segment(r.topLeft(), r.topRight(), width, color, ls);
        if (row == kRows - 1 || !set.contains(region + kColumns))
            batch.segment(r.bottomLeft(), r.bottomRight(), width, color, ls);
        if (col == 0 || !set.contains(region - 1))
            batch.segment(r.topLeft(), r.bottomLeft(), width, color, ls);
        if (col == kColumns - 1 || !set.contains(region + 1))
            batch.segment(r.topRight(), r.bottomRight(), width, color, ls);
    }
}

void paintShades(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view,
                 const boardpainter::Metrics &m)
{
    batch.beginGroup(); // fills, then outlines, then labels
    for (const SceneRegionShade &shade : scene.regions) {
        const double fill = 0.2 + (shade.highlighted ? 0.14 : 0) + (shade.hovered ? 0.1 : 0);
        for (const QRectF &r : setRects(scene.field, view, shade.regions))
            batch.fill(r, withAlpha(shade.color, fill));
    }
    std::array<int, kRegionCount + 1> labelsIn{};
    for (const SceneRegionShade &shade : scene.regions) {
        const double width = m.lineWidth * (shade.highlighted ? 1.1 : 0.8);
        paintSetOutline(batch, scene.field, view, shade.regions, width,
                        withAlpha(shade.color, shade.highlighted ? 1.0 : 0.8), shade.dashedOutline);
        if (!shade.label.isEmpty() && !shade.regions.isEmpty()) {
            // Labels of sets that end in the same region stack upwards.
            const int last = shade.regions.toList().back();
            const int below = labelsIn[std::size_t(last)]++;
            const QRectF r = regionRect(scene.field, view, last);
            const double inset = std::max(2.0, m.numberSize * 0.4);
            const QPointF at = r.bottomRight() - QPointF(inset, inset + below * m.numberSize * 1.2);
            batch.text(at, shade.label, m.numberSize, withAlpha(shade.color, 0.95),
                       FontWeight::Bold, Qt::AlignRight | Qt::AlignBottom);
        }
    }
    batch.endGroup();
}

/// @p text in lines no wider than @p width, broken after hyphens and
/// spaces; what does not fit into @p maxLines is elided.
QStringList wrapText(const ShapeBatch &batch, const QString &text, double width, double size,
                     FontWeight weight, int maxLines)
{
    QStringList pieces; // each ends with its break character
    qsizetype start = 0;
    for (qsizetype i = 0; i < text.size(); ++i) {
        if (text[i] == u'-' || text[i] == u' ' || i + 1 == text.size()) {
            pieces << text.mid(start, i - start + 1);
            start = i + 1;
        }
    }
    QStringList lines;
    QString line;
    for (int i = 0; i < int(pieces.size()); ++i) {
        const QString next = line + pieces[i];
        if (line.isEmpty() || batch.textWidth(next.trimmed(), size, weight) <= width) {
            line = next;
            continue;
        }
        lines << line.trimmed();
        if (int(lines.size()) == maxLines - 1) {
            line = QStringList(pieces.mid(i)).join(QString());
            break;
        }
        line = pieces[i];
    }
    lines << batch.elided(line.trimmed(), width, size, weight);
    for (QString &l : lines)
        l = batch.elided(l, width, size, weight);
    return lines;
}

/// The heatmap's labels, over the board: chalk on dark cells, slate on
/// bright ones. A label's last line is a figure in regular type; the lines
/// before it, a name in bold, wrapped into at most two lines.
void paintHeatmapLabels(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view,
                        const boardpainter::Metrics &m)
{
    if (!scene.heatmap)
        return;
    const SceneHeatmap &heat = *scene.heatmap;
    const double span = heat.max - heat.min;
    const double size = m.numberSize * 0.95;
    const double lineHeight = size * 1.2;
    for (int region = 1; region <= kRegionCount; ++region) {
        const QString &label = heat.labels[std::size_t(region - 1)];
        if (label.isEmpty())
            continue;
        const double v = heat.values[std::size_t(region - 1)];
        const QColor cell = style::heatColor(span > 0 ? (v - heat.min) / span : 0.5);
        const QColor ink = cell.lightnessF() > 0.55 ? style::kSlate : style::kChalk;
        const QRectF r = regionRect(scene.field, view, region);
        const double width = r.width() - size * 0.6;
        QStringList given = label.split(u'\n');
        const QString figure = given.size() > 1 ? given.takeLast() : QString();
        QStringList lines = wrapText(batch, given.join(u' '), width, size, FontWeight::Bold, 2);
        const int bold = int(lines.size());
        if (!figure.isEmpty())
            lines << batch.elided(figure, width, size);
        // Centred a little below the middle, clear of the region number.
        const double top = r.center().y() + size * 0.45 - lineHeight * double(lines.size()) / 2;
        for (int i = 0; i < int(lines.size()); ++i)
            batch.text(QPointF(r.center().x(), top + lineHeight * (i + 0.5)), lines[i], size, ink,
                       i < bold ? FontWeight::Bold : FontWeight::Regular,
                       Qt::AlignHCenter | Qt::AlignVCenter);
    }
}

void paintHoverCell(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view,
                    const boardpainter::Metrics &m)
{
    if (scene.hoverCell < 1 || scene.hoverCell > kRegionCount)
        return;
    const QRectF r = regionRect(scene.field, view, scene.hoverCell);
    if (scene.hoverCellMark == SceneCellMark::Plain)
        return batch.rect(r, withAlpha(style::kChalk, 0.08), 0, m.lineWidth * 0.8,
                          withAlpha(style::kChalk, 0.7));
    // Add or remove: a tinted cell with a plus or minus in its corner.
    const bool add = scene.hoverCellMark == SceneCellMark::Add;
    const QColor tint = add ? style::kAddMark : style::kRemoveMark;
    batch.rect(r, withAlpha(tint, 0.18), 0, m.lineWidth * 1.2, withAlpha(tint, 0.9));
    const double size = m.numberSize * 1.6;
    batch.text(r.topLeft() + QPointF(size * 0.6, size * 0.6),
               add ? QStringLiteral("+") : QStringLiteral("\u2212"), size, tint, FontWeight::Bold,
               Qt::AlignHCenter | Qt::AlignVCenter);
}

void paintConstraints(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view,
                      const boardpainter::Metrics &m)
{
    for (const SceneCorridor &c : scene.corridors) {
        const QColor color = c.color.isValid() ? c.color : style::kChalk;
        const QPointF a = view.fieldToView(c.from);
        const QPointF b = view.fieldToView(c.to);
        batch.segment(a, b, 2 * view.toView(c.halfWidth), withAlpha(color, 0.1));
    }
    for (const SceneCircle &c : scene.circles) {
        const QColor color = c.color.isValid() ? c.color : style::kChalk;
        const QPointF center = view.fieldToView(c.center);
        const double r = view.toView(c.radius);
        batch.disc(center, r, withAlpha(color, 0.07));
        const double w = m.lineWidth * 0.8;
        batch.ring(center, r, w, withAlpha(color, 0.75), c.dashed ? w * 3 + 3 : 0,
                   c.dashed ? w * 2.5 + 2 : 0);
    }
}

QString abbreviated(const QString &text)
{
    // Initials of words or capitals ("LeftWing", "left wing" -> "LW"), else
    // the first two letters.
    QString initials;
    for (int i = 0; i < text.size(); ++i) {
        const bool wordStart = i == 0 || text[i - 1].isSpace() || text[i - 1] == u'-' ||
                               text[i - 1] == u'_' || (text[i].isUpper() && text[i - 1].isLower());
        if (wordStart && text[i].isLetterOrNumber())
            initials += text[i].toUpper();
    }
    if (initials.size() >= 2)
        return initials.left(3);
    return text.left(2);
}

void paintRobot(ShapeBatch &batch, const SceneRobot &robot, const ViewTransform &view, double r,
                double lineWidth)
{
    const QPointF c = view.fieldToView(robot.position);
    const bool own = robot.team == SceneTeam::Own;
    QColor fill = robot.color.isValid() ? robot.color : own ? style::kOwnTeam : style::kOpponent;
    const double textSize = std::clamp(r * 1.05, 7.0, 40.0);
    const QString mainText = !robot.role.isEmpty() ? robot.role
                             : robot.id >= 0       ? QString::number(robot.id)
                                                   : QString();

    if (robot.ghost) {
        batch.ring(c, r, std::max(1.2, lineWidth * 0.7), withAlpha(fill, 0.6), r * 0.5, r * 0.32);
        if (!mainText.isEmpty())
            batch.text(c, mainText, textSize * 0.85, withAlpha(fill, 0.6), FontWeight::Bold,
                       Qt::AlignHCenter | Qt::AlignVCenter);
        return;
    }
    if (robot.selected)
        batch.ring(c, r + lineWidth * 2.6 + 3, lineWidth * 1.2 + 0.5, style::kSelection);
    else if (robot.hovered)
        batch.ring(c, r + lineWidth * 2.6 + 3, lineWidth + 0.5, withAlpha(style::kSelection, 0.5));
    if (robot.ballCarrier)
        batch.ring(c, r + lineWidth * 1.4 + 1.5, lineWidth * 1.1 + 0.5,
                   withAlpha(style::kBall, 0.95));

    // Opponents are darker discs with a chalk rim; own robots are bright
    // chalk-coloured discs with dark writing.
    QColor rim = own ? fill.darker(230) : withAlpha(style::kChalk, 0.85);
    if (!own)
        fill = fill.darker(115);
    QColor ink = own ? style::kSlate : style::kChalk;
    if (robot.faded) {
        fill = withAlpha(fill, 0.3);
        rim = withAlpha(fill.lighter(130), 0.7);
        ink = withAlpha(style::kChalk, 0.7);
    }
    batch.disc(c, r, fill, std::max(1.0, lineWidth * 0.6), rim);
    if (!mainText.isEmpty()) {
        const scenepainter::DiscLabel label = scenepainter::fitDiscLabel(mainText, r, textSize);
        batch.text(c, label.text, label.size, ink, FontWeight::Bold,
                   Qt::AlignHCenter | Qt::AlignVCenter);
    }
    // A robot playing a role keeps its id in a small badge.
    if (!robot.role.isEmpty() && robot.id >= 0) {
        const double br = std::max(5.5, r * 0.52);
        const QPointF bc = c + QPointF(r * 0.78, r * 0.78);
        batch.disc(bc, br, style::kChalk, std::max(1.0, lineWidth * 0.5), style::kSlate);
        batch.text(bc, QString::number(robot.id), std::max(6.5, br * 1.25), style::kSlate,
                   FontWeight::Bold, Qt::AlignHCenter | Qt::AlignVCenter);
    }
}

void paintRubberBand(ShapeBatch &batch, const SceneRect &band, const ViewTransform &view,
                     double lineWidth)
{
    const QRectF r = QRectF(view.fieldToView(band.a), view.fieldToView(band.b)).normalized();
    batch.fill(r, withAlpha(style::kChalk, 0.08));
    LineStyle ls;
    ls.dash = 5;
    ls.gap = 4;
    const double w = std::max(1.0, lineWidth * 0.6);
    const QColor c = withAlpha(style::kChalk, 0.9);
    batch.segment(r.topLeft(), r.topRight(), w, c, ls);
    batch.segment(r.bottomLeft(), r.bottomRight(), w, c, ls);
    batch.segment(r.topLeft(), r.bottomLeft(), w, c, ls);
    batch.segment(r.topRight(), r.bottomRight(), w, c, ls);
}

} // namespace

void paintUnderlay(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view)
{
    paintHeatmap(batch, scene, view);
}

DiscLabel fitDiscLabel(const QString &text, double radius, double textSize)
{
    const BundledFont &font = BundledFont::get(FontWeight::Bold);
    const double room = radius * 1.7; // inside the rim
    const double smallest = std::max(6.0, textSize * 0.55);
    const auto fitted = [&](const QString &t) {
        const double width = font.textWidth(t, textSize);
        return width <= room ? textSize : textSize * room / width;
    };
    if (const double size = fitted(text); size >= smallest)
        return {text, size};
    const QString shortText = abbreviated(text);
    return {shortText, std::max(std::min(fitted(shortText), textSize), 1.0)};
}

double robotRadius(const FieldScene &scene, const ViewTransform &view)
{
    return std::max(view.toView(scene.robotRadius), 6.5);
}

void paintScene(ShapeBatch &batch, const FieldScene &scene, const ViewTransform &view,
                const SceneLayout &layout)
{
    const boardpainter::Metrics m = boardpainter::Metrics::of(scene.field, view);
    paintShades(batch, scene, view, m);
    paintHeatmapLabels(batch, scene, view, m);
    paintHoverCell(batch, scene, view, m);
    paintConstraints(batch, scene, view, m);

    const double r = robotRadius(scene, view);
    // Dimmed arrows first, so the step in focus is drawn over the others.
    batch.beginGroup();
    for (const bool dimmedPass : {true, false})
        for (const SceneArrow &arrow : scene.arrows)
            if (arrow.dimmed == dimmedPass)
                arrowpainter::paintArrow(batch, arrow, view, r, m.lineWidth);
    batch.endGroup();

    // Robots overlap rarely; their labels are drawn after all bodies.
    batch.beginGroup();
    for (const SceneRobot &robot : scene.robots)
        if (robot.ghost)
            paintRobot(batch, robot, view, r, m.lineWidth);
    for (const SceneTeam team : {SceneTeam::Opponent, SceneTeam::Own})
        for (const SceneRobot &robot : scene.robots)
            if (!robot.ghost && robot.team == team)
                paintRobot(batch, robot, view, r, m.lineWidth);
    if (scene.ball) {
        const double br = std::max(view.toView(scene.ballRadius), 3.5);
        batch.disc(view.fieldToView(*scene.ball), br, style::kBall, std::max(1.0, br * 0.28),
                   style::kBall.darker(190));
    }
    batch.endGroup();

    batch.beginGroup();
    for (const bool dimmedPass : {true, false})
        for (const SceneArrow &arrow : scene.arrows)
            if (arrow.dimmed == dimmedPass)
                arrowpainter::paintArrowLabel(batch, arrow, view, r, m.lineWidth);
    if (scene.rubberBand)
        paintRubberBand(batch, *scene.rubberBand, view, m.lineWidth);
    batch.endGroup();

    batch.beginGroup();
    overlaypainter::paintOverlays(batch, scene, layout, view);
    batch.endGroup();
}

} // namespace sc::scenepainter
