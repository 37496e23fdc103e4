// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/tools/selecttool.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/boardcontroller.h"

#include <QKeyEvent>
#include <QUndoStack>

#include <algorithm>

namespace sc {

SelectTool::SelectTool(BoardController *board)
    : AbstractTool({QStringLiteral("selectTool"), tr("Select and move"), QKeySequence(Qt::Key_V),
                    QStringLiteral("\u2196"),
                    tr("Select roles, zones and arrows; drag to move them")},
                   board)
{
    connect(board, &BoardController::pageChanged, this, [this] {
        mSelection.clear();
        mHoverRole.clear();
        updateStatus();
    });
    // A role under the pointer that is gone (another plan, an undo) is no
    // longer what a click would select.
    connect(board, &BoardController::contentChanged, this, [this] {
        if (!mHoverRole.isEmpty() && !this->board()->rolePosition(mHoverRole)) {
            mHoverRole.clear();
            updateStatus();
        }
    });
}

void SelectTool::activate()
{
    updateStatus();
}

bool SelectTool::isCarried(const QString &role) const
{
    const Plan *plan = board()->plan();
    return plan && !role.isEmpty() && !planedit::pageNamesRole(*plan, board()->page(), role);
}

int SelectTool::conditionAt(const CanvasMouseEvent &event) const
{
    const QString role = board()->roleAt(event.field);
    if (!role.isEmpty())
        return board()->assignmentOf(role);
    if (const int shaded = board()->assignmentAt(event.region); shaded >= 0)
        return shaded;
    return board()->zoneAt(event.region);
}

void SelectTool::mousePressed(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton || !board()->plan())
        return;
    mPressRegion = event.region;
    mPressPoint = event.field;
    mPointer = event.field;
    const int hit = conditionAt(event);
    const bool extend = event.modifiers & Qt::ShiftModifier;
    const QString role = board()->roleAt(event.field);
    mCarriedRole = isCarried(role) ? role : QString();
    if (hit >= 0) {
        if (extend && mSelection.count(hit)) {
            mSelection.erase(hit);
            return board()->refresh();
        }
        if (!extend && !mSelection.count(hit))
            mSelection.clear();
        mSelection.insert(hit);
        board()->select(board()->page().conditionPath(hit));
        mMode = Mode::Moving;
        mDragStart = *board()->plan();
        mMergeKey = EditPlan::newMergeKey();
    } else if (const int action = board()->actionAt(event.field); action >= 0) {
        mSelection.clear();
        board()->select(board()->page().actionPath(action));
    } else {
        if (!extend)
            mSelection.clear();
        mMode = Mode::RubberBand;
    }
    updateStatus();
    board()->refresh();
}

void SelectTool::mouseMoved(const CanvasMouseEvent &event)
{
    mPointer = event.field;
    mHoverRole = board()->roleAt(event.field);
    mHoverRegion = event.region;
    if (mMode == Mode::Moving && mDragStart && event.region != 0) {
        const int rows = regionRow(event.region) - regionRow(mPressRegion);
        const int columns = regionColumn(event.region) - regionColumn(mPressRegion);
        auto *command =
            new MoveRoles(board()->document(), board()->page(), *mDragStart,
                          {mSelection.begin(), mSelection.end()}, rows, columns, mMergeKey);
        board()->push(command);
    }
    updateStatus();
    board()->refresh();
}

void SelectTool::mouseReleased(const CanvasMouseEvent &event)
{
    if (event.button != Qt::LeftButton)
        return;
    if (mMode == Mode::RubberBand) {
        const Vec2 lo = mPressPoint.cwiseMin(event.field);
        const Vec2 hi = mPressPoint.cwiseMax(event.field);
        for (const SceneRobot &robot : board()->scene().robots) {
            const bool inside = (robot.position.array() >= lo.array()).all() &&
                                (robot.position.array() <= hi.array()).all();
            if (inside && !robot.role.isEmpty())
                if (const int c = board()->assignmentOf(robot.role); c >= 0)
                    mSelection.insert(c);
        }
        if (mSelection.size() == 1)
            board()->select(board()->page().conditionPath(*mSelection.begin()));
    }
    mMode = Mode::Idle;
    mDragStart.reset();
    updateStatus();
    board()->refresh();
}

void SelectTool::cancel()
{
    // Esc during a drag puts everything back where the drag found it.
    if (mMode == Mode::Moving && mDragStart && board()->document())
        board()->push(new MoveRoles(board()->document(), board()->page(), *mDragStart,
                                    {mSelection.begin(), mSelection.end()}, 0, 0, mMergeKey));
    mMode = Mode::Idle;
    mDragStart.reset();
    updateStatus();
}

bool SelectTool::keyPressed(QKeyEvent *event)
{
    if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
        deleteSelection();
        return true;
    }
    return AbstractTool::keyPressed(event);
}

SelectTool::Deletion SelectTool::pendingDeletion() const
{
    Deletion deletion;
    const BoardPage page = board()->page();
    const ElementPath current = board()->manager()->currentPath();
    std::set<int> conditions = mSelection;
    if (current.condition >= 0 && BoardPage::of(current) == page)
        conditions.insert(current.condition);
    deletion.action = current.action >= 0 && BoardPage::of(current) == page && conditions.empty();
    // Roles go by name (indices shift as they go), zones from the back.
    for (int index : conditions) {
        if (index >= int(board()->conditions().size()))
            continue;
        const QString role = assignedRole(board()->conditions()[index]);
        if (role.isEmpty())
            deletion.zones.push_back(index);
        else
            deletion.roles.push_back(role);
    }
    std::reverse(deletion.zones.begin(), deletion.zones.end());
    return deletion;
}

void SelectTool::deleteSelection()
{
    PlanbaseDocument *document = board()->document();
    if (!document || !board()->plan())
        return;
    const Deletion deletion = pendingDeletion();
    if (!deletion.action && deletion.zones.empty() && deletion.roles.empty()) {
        // Nothing to delete is no step in History; say why instead.
        if (!mCarriedRole.isEmpty())
            return setStatusText(carriedRoleText(mCarriedRole, tr("Delete")));
        return setStatusText(tr("Nothing to delete: click a role, zone or arrow first."));
    }
    const BoardPage page = board()->page();
    QUndoStack *stack = document->undoStack();
    stack->beginMacro(tr("Delete selection"));
    if (deletion.action)
        stack->push(new RemoveAction(document, board()->manager()->currentPath()));
    for (int zone : deletion.zones)
        stack->push(new RemoveCondition(document, page.conditionPath(zone)));
    for (const QString &role : deletion.roles)
        stack->push(new RemoveRole(document, page, role));
    stack->endMacro();
    mSelection.clear();
    board()->select(page.step == 0 ? ElementPath::ofVariant(page.plan, page.variant)
                                   : ElementPath::ofStep(page.plan, page.step));
}

QString SelectTool::carriedRoleText(const QString &role, const QString &verb) const
{
    return tr("Step %1 does not name role %2: it stands where the earlier steps left it. "
              "%3 it in the step that places it.")
        .arg(board()->page().step + 1)
        .arg(role, verb);
}

void SelectTool::decorate(FieldScene &scene) const
{
    const auto &conditions = board()->conditions();
    for (int index : mSelection) {
        if (index >= int(conditions.size()))
            continue;
        const QString role = assignedRole(conditions[index]);
        for (SceneRobot &robot : scene.robots)
            if (!role.isEmpty() && robot.role == role)
                robot.selected = true;
        for (SceneRegionShade &shade : scene.regions)
            if ((!role.isEmpty() && shade.role == role) ||
                (role.isEmpty() && shade.regions == *planedit::regionsOf(conditions[index])))
                shade.highlighted = true;
    }
    if (mMode == Mode::RubberBand)
        scene.rubberBand = SceneRect{mPressPoint, mPointer};
    if (mMode == Mode::Idle)
        hoverRole(scene, mHoverRole);
}

void SelectTool::updateStatus()
{
    if (!board()->plan())
        return setStatusText(
            tr("Pick a plan in the tree, or add one with Plan \u25b8 New plan (Ctrl+Shift+N)."));
    switch (mMode) {
    case Mode::Moving:
        return setStatusText(tr("Release to drop; Esc puts it back."));
    case Mode::RubberBand:
        return setStatusText(tr("Release to select the roles inside the rectangle."));
    case Mode::Idle:
        break;
    }
    if (!mHoverRole.isEmpty() && isCarried(mHoverRole))
        return setStatusText(carriedRoleText(mHoverRole, tr("Select")));
    if (!mHoverRole.isEmpty())
        return setStatusText(
            tr("Click to select role %1, drag to move it by whole regions.").arg(mHoverRole));
    setStatusText(tr(
        "Click a role, zone or arrow to select it; Shift adds; drag empty board to select many."));
}

} // namespace sc
