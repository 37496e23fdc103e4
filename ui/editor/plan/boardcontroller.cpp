// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/boardcontroller.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/tools/abstracttool.h"
#include "ui/render/scene/planscene.h"

#include <algorithm>

#include <QUndoStack>

namespace sc {

namespace {
// How close to an arrow a click counts as on it (mm).
constexpr double kArrowPickDistance = 180;
const std::vector<Condition> kNoConditions;
} // namespace

BoardController::BoardController(DocumentManager *manager, FieldCanvas *canvas, QObject *parent)
    : QObject(parent), mManager(manager), mCanvas(canvas)
{
    connect(manager, &DocumentManager::currentChanged, this, &BoardController::followCurrent);
    followCurrent();
}

BoardController::~BoardController()
{
    if (mCanvas)
        mCanvas->setInputHandler(nullptr);
}

const Plan *BoardController::plan() const
{
    if (!mDocument || mPage.plan < 0 || mPage.plan >= mDocument->planCount())
        return nullptr;
    return &mDocument->plan(mPage.plan);
}

Field BoardController::field() const
{
    return mDocument ? mDocument->planbase().effectiveField() : Field{};
}

const std::vector<Condition> &BoardController::conditions() const
{
    const Plan *p = plan();
    const auto *list = p ? planedit::pageConditions(*p, mPage) : nullptr;
    return list ? *list : kNoConditions;
}

QString BoardController::roleAt(const Vec2 &p) const
{
    QString best;
    double bestDistance = mScene.robotRadius * 1.5;
    for (const SceneRobot &robot : mScene.robots) {
        if (robot.team != SceneTeam::Own || robot.role.isEmpty() || robot.ghost)
            continue;
        const double d = (robot.position - p).norm();
        if (d <= bestDistance) {
            bestDistance = d;
            best = robot.role;
        }
    }
    return best;
}

std::optional<Vec2> BoardController::rolePosition(const QString &role) const
{
    for (const SceneRobot &robot : mScene.robots)
        if (robot.team == SceneTeam::Own && robot.role == role && !robot.ghost)
            return robot.position;
    return std::nullopt;
}

int BoardController::actionAt(const Vec2 &p) const
{
    // Hit-test what was drawn: each arrow carries the action it shows.
    int best = -1;
    double bestDistance = kArrowPickDistance * kArrowPickDistance;
    for (const SceneArrow &arrow : mScene.arrows) {
        if (arrow.step != mPage.step + 1 || arrow.action < 0)
            continue;
        const double d = squaredDistanceToSegment(p, arrow.from, arrow.to);
        if (d < bestDistance) {
            bestDistance = d;
            best = arrow.action;
        }
    }
    return best;
}

int BoardController::zoneAt(int region) const
{
    const auto &list = conditions();
    for (int i = int(list.size()) - 1; i >= 0; --i) {
        const bool zone = std::holds_alternative<OpponentsCondition>(list[i]) ||
                          std::holds_alternative<TeammatesCondition>(list[i]);
        if (zone && planedit::regionsOf(list[i])->contains(region))
            return i;
    }
    return -1;
}

int BoardController::assignmentAt(int region) const
{
    const auto &list = conditions();
    for (int i = int(list.size()) - 1; i >= 0; --i)
        if (conditionClass(list[i]) == ConditionClass::Assignment &&
            planedit::regionsOf(list[i])->contains(region))
            return i;
    return -1;
}

int BoardController::assignmentOf(const QString &role) const
{
    return planedit::assignmentIndex(conditions(), role);
}

QString BoardController::ballHolder() const
{
    const Plan *p = plan();
    return p ? planedit::ballHolder(*p, mPage) : QString();
}

void BoardController::push(QUndoCommand *command)
{
    // An edit that changes nothing has nothing to undo: History stays as it
    // is, redo steps included.
    if (changesNothing(*command)) {
        delete command;
        return;
    }
    if (mDocument)
        mDocument->undoStack()->push(command);
    else
        delete command;
}

void BoardController::select(const ElementPath &path)
{
    mManager->setCurrent(mDocument, path);
}

void BoardController::setTool(AbstractTool *tool)
{
    if (tool == mTool)
        return;
    if (mTool) {
        mTool->deactivate();
        disconnect(mTool, nullptr, this, nullptr);
    }
    mTool = tool;
    if (mActive)
        mCanvas->setInputHandler(tool);
    if (tool) {
        tool->activate();
        if (mActive)
            mCanvas->setCursor(tool->cursor());
        connect(tool, &AbstractTool::statusTextChanged, this, &BoardController::statusTextChanged);
        emit statusTextChanged(tool->statusText());
    }
    refresh();
}

void BoardController::setActive(bool active)
{
    if (active == mActive)
        return;
    mActive = active;
    if (!active) {
        if (mTool)
            mTool->cancel();
        return;
    }
    mCanvas->setInputHandler(mTool);
    if (mTool) {
        mCanvas->setCursor(mTool->cursor());
        emit statusTextChanged(mTool->statusText());
    }
    refresh();
}

void BoardController::followCurrent()
{
    mDocument.follow(mManager->currentDocument(), [this](PlanbaseDocument *document) {
        return std::vector{
            connect(document, &PlanbaseDocument::changed, this, &BoardController::rebuildScene)};
    });
    const BoardPage page = BoardPage::of(mManager->currentPath());
    const bool pageMoved = !(page == mPage);
    mPage = page;
    if (pageMoved && mTool)
        mTool->cancel();
    rebuildScene();
    if (pageMoved)
        emit pageChanged();
}

void BoardController::rebuildScene()
{
    if (plan() && mPlaybackTime) {
        // Step k plays during [k-1, k]: its actions are the highlighted ones.
        const int steps = int(plan()->steps.size());
        const int step = std::clamp(int(*mPlaybackTime) + 1, 1, std::max(1, steps));
        mScene = buildPlanScene(mDocument->planbase(), mPage.plan, step, nullptr, nullptr,
                                mPage.variant, *mPlaybackTime);
        mScene.subtitle = tr("playing step %1 of %2").arg(step).arg(steps);
    } else if (plan()) {
        // The scene builder counts steps from 1.
        mScene = buildPlanScene(mDocument->planbase(), mPage.plan, mPage.step + 1, nullptr, nullptr,
                                mPage.variant);
        fadeCarriedRoles();
    } else {
        mScene = FieldScene{};
        mScene.field = field();
        // A title band as a plan's board has, so that the field stays put
        // when a plan is added or picked; it says what to do.
        mScene.title = mDocument ? mDocument->planbase().name : QString();
        mScene.subtitle = mDocument ? tr("pick a plan in the tree, or add one (Ctrl+Shift+N)")
                                    : tr("open a planbase, or make a new one");
    }
    // The first role's legend entry must not move the field under the pointer.
    mScene.reserveLegendRow = true;
    refresh();
    emit contentChanged();
}

void BoardController::setPlaybackTime(std::optional<double> time)
{
    if (time == mPlaybackTime)
        return;
    if (time && !mPlaybackTime && mTool)
        mTool->cancel();
    mPlaybackTime = time;
    rebuildScene();
}

void BoardController::fadeCarriedRoles()
{
    // A later step that names a role nowhere (X deleted it there) only
    // carries it where the earlier steps left it: a pale disc, so that the
    // delete shows, and still a role to point at (a pass to it names it).
    if (mPage.step <= 0)
        return;
    for (SceneRobot &robot : mScene.robots)
        if (!robot.role.isEmpty() && !planedit::pageNamesRole(*plan(), mPage, robot.role))
            robot.faded = true;
}

void BoardController::decorateSelection(FieldScene &scene) const
{
    const ElementPath path = mManager->currentPath();
    if (path.condition < 0 || BoardPage::of(path) != mPage)
        return;
    const auto &list = conditions();
    if (path.condition >= int(list.size()))
        return;
    const Condition &c = list[path.condition];
    const QString role = assignedRole(c);
    for (SceneRegionShade &shade : scene.regions) {
        const RegionSet *regions = planedit::regionsOf(c);
        if ((!role.isEmpty() && shade.role == role) ||
            (role.isEmpty() && regions && shade.regions == *regions))
            shade.highlighted = true;
    }
    for (SceneRobot &robot : scene.robots)
        if (!role.isEmpty() && robot.role == role)
            robot.selected = true;
}

void BoardController::refresh()
{
    if (!mActive)
        return;
    FieldScene scene = mScene;
    decorateSelection(scene);
    if (mTool)
        mTool->decorate(scene);
    mCanvas->setScene(scene);
}

} // namespace sc
