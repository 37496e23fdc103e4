// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/render/scene/theme.h"

#include "engine/model/field.h"
#include "engine/model/regionset.h"

#include <QColor>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace sc {

/// Regions shaded in one colour, e.g. the regions a condition names for a role.
struct SceneRegionShade
{
    RegionSet regions;
    QColor color;
    QString label; ///< short text drawn in the set's last region; may be empty
    QString role;  ///< the role the shade belongs to, empty for none
    bool highlighted = false;
    bool hovered = false;
    bool dashedOutline = false; ///< for head-count conditions (opponents, teammates)
};

enum class SceneTeam
{
    Own,
    Opponent
};

/// A robot on the board: a real one from a situation, or a role of a plan.
struct SceneRobot
{
    SceneTeam team = SceneTeam::Own;
    Vec2 position = Vec2::Zero(); ///< mm
    int id = -1;                  ///< robot id, -1 when none is shown
    QString role;                 ///< role name drawn on the robot, empty for none
    QColor color;                 ///< fill; invalid = the team's colour
    bool ballCarrier = false;
    bool selected = false;
    bool hovered = false;
    bool ghost = false; ///< a faint outline where the robot stood before
    /// A role the shown step does not name (it only stands where the earlier
    /// steps left it): a pale disc, still a robot to point at.
    bool faded = false;
};

enum class ArrowKind
{
    Pass,
    Dribble,
    Move,
    Goalshot
};

/// One action drawn as an arrow: pass straight, dribble wavy, move dashed,
/// goalshot a bold arrow into the goal.
struct SceneArrow
{
    ArrowKind kind = ArrowKind::Pass;
    Vec2 from = Vec2::Zero(); ///< mm
    Vec2 to = Vec2::Zero();   ///< mm
    QString label;            ///< usually the step number
    QColor color;             ///< invalid = chalk white
    int step = 0;             ///< 1-based step of the action drawn, 0 for none
    int action = -1;          ///< 0-based index of the action within its step, -1 for none
    bool highlighted = false;
    bool dimmed = false;
    bool hovered = false;
};

/// A pass line that must stay free: a faint corridor of halfWidth mm.
struct SceneCorridor
{
    Vec2 from = Vec2::Zero();
    Vec2 to = Vec2::Zero();
    double halfWidth = 200;
    QColor color;
};

/// A circle on the field, e.g. the radius a `free` condition keeps clear.
struct SceneCircle
{
    Vec2 center = Vec2::Zero();
    double radius = 500;
    QColor color;
    bool dashed = true;
};

/// One value per region, drawn as a colour layer with a colour legend.
struct SceneHeatmap
{
    std::array<double, kRegionCount> values{}; ///< index 0 is region 1; NaN leaves it unfilled
    /// Text drawn centred in each region, empty for none; index 0 is region
    /// 1. The last of several '\n'-separated lines is a figure in regular
    /// type, the text before it a name in bold, wrapped at hyphens into two
    /// lines at most and elided to the cell.
    std::array<QString, kRegionCount> labels{};
    double min = 0;
    double max = 1;
    QString title;
};

struct SceneLegendEntry
{
    QColor color;
    QString text;
    bool dashed = false; ///< the swatch is outlined dashed, as for head counts
};

/// An axis-aligned rectangle between two field points (mm), e.g. a rubber band.
struct SceneRect
{
    Vec2 a = Vec2::Zero();
    Vec2 b = Vec2::Zero();
};

/// A plain description of one frame; the renderer draws nothing else.
/// Items are drawn in a fixed order: heatmap, shades, corridors and
/// What a click on the hover cell would do, drawn on it (the paint tool).
enum class SceneCellMark
{
    Plain,
    Add,
    Remove
};

/// circles, arrows, robots, ball, overlays (legend, title).
struct FieldScene
{
    Field field;
    bool showGrid = true;
    bool showRegionNumbers = true;

    std::vector<SceneRegionShade> regions;
    std::vector<SceneCorridor> corridors;
    std::vector<SceneCircle> circles;
    std::vector<SceneArrow> arrows;
    std::vector<SceneRobot> robots;
    std::optional<Vec2> ball;
    std::optional<SceneHeatmap> heatmap;
    std::vector<SceneLegendEntry> legend;
    /// Keep the legend's first row even while it is empty, so that the field
    /// does not move when the first entry appears (the editor's board).
    bool reserveLegendRow = false;
    QString title;
    QString subtitle;
    /// The coach's note on the shown step (Step::note), drawn as a small
    /// note box in the field's top right corner; empty for none.
    QString note;
    std::optional<SceneRect> rubberBand;
    int hoverCell = 0; ///< region under the pointer, 0 = none
    SceneCellMark hoverCellMark = SceneCellMark::Plain;

    double robotRadius = 125;   ///< mm as drawn (larger than the real 90, for the labels)
    Theme theme = Theme::Board; ///< how the colours are shown
    double ballRadius = 50;     ///< mm as drawn
};

/// What the pointer marks, cleared: nothing is under it once it has left
/// the board, and an exported picture shows no pointer.
inline void clearHover(FieldScene &scene)
{
    scene.hoverCell = 0;
    scene.hoverCellMark = SceneCellMark::Plain;
    for (SceneRegionShade &shade : scene.regions)
        shade.hovered = false;
    for (SceneRobot &robot : scene.robots)
        robot.hovered = false;
    for (SceneArrow &arrow : scene.arrows)
        arrow.hovered = false;
}

} // namespace sc
