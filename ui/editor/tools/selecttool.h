// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/tools/abstracttool.h"

#include <optional>
#include <set>
#include <vector>

namespace sc {

/// Select and move: click a role, a zone or an arrow to select it (Shift
/// adds), drag selected roles and zones by whole regions (one undo step per
/// drag), drag on empty board for a rubber band.
class SelectTool : public AbstractTool
{
    Q_OBJECT
public:
    explicit SelectTool(BoardController *board);

    void mousePressed(const CanvasMouseEvent &event) override;
    void mouseMoved(const CanvasMouseEvent &event) override;
    void mouseReleased(const CanvasMouseEvent &event) override;
    void mouseDoubleClicked(const CanvasMouseEvent &event) override { Q_UNUSED(event); }
    void cancel() override;
    void decorate(FieldScene &scene) const override;
    void activate() override;
    /// Delete or Backspace removes what is selected, as one undo step.
    bool keyPressed(QKeyEvent *event) override;

    /// The page conditions selected on the board.
    const std::set<int> &selection() const { return mSelection; }

private:
    enum class Mode
    {
        Idle,
        Moving,
        RubberBand
    };
    /// What Delete would remove: the selected action, zones (back to
    /// front) and roles.
    struct Deletion
    {
        bool action = false;
        std::vector<int> zones;
        std::vector<QString> roles;
    };
    void updateStatus() override;
    Deletion pendingDeletion() const;
    void deleteSelection();
    /// Whether @p role is on the board only because an earlier step left it
    /// there (the page names it nowhere).
    bool isCarried(const QString &role) const;
    QString carriedRoleText(const QString &role, const QString &verb) const;
    /// The page condition under the pointer: a role's assignment or a zone.
    int conditionAt(const CanvasMouseEvent &event) const;

    Mode mMode = Mode::Idle;
    std::set<int> mSelection;
    int mPressRegion = 0;
    Vec2 mPressPoint = Vec2::Zero();
    Vec2 mPointer = Vec2::Zero();
    std::optional<Plan> mDragStart;
    int mMergeKey = 0;
    QString mHoverRole;
    /// The role last clicked if the page does not name it.
    QString mCarriedRole;
    int mHoverRegion = 0;
};

} // namespace sc
