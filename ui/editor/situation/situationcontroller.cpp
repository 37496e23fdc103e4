// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/situation/situationcontroller.h"

#include "ui/canvas/fieldcanvas.h"
#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/tools/situationtool.h"
#include "ui/render/scene/planscene.h"
#include "ui/render/scene/situationscene.h"

#include <QUndoGroup>
#include <QUndoStack>

namespace sc {

namespace {
SceneTeam sceneTeam(Team team)
{
    return team == Team::Own ? SceneTeam::Own : SceneTeam::Opponent;
}
} // namespace

SituationController::SituationController(DocumentManager *manager, FieldCanvas *canvas,
                                         QObject *parent)
    : QObject(parent), mManager(manager), mCanvas(canvas)
{
    // Made here, not in the initializer list: the tool asks for the document.
    mTool = new SituationTool(this);
    connect(mTool, &SituationTool::statusTextChanged, this,
            &SituationController::statusTextChanged);
    // The plan under an overlay (and the field) belong to the current planbase.
    connect(manager, &DocumentManager::currentChanged, this, [this] {
        claimUndoStack();
        rebuildScene();
    });
    rebuildScene();
}

SituationController::~SituationController()
{
    if (mActive && mCanvas)
        mCanvas->setInputHandler(nullptr);
}

void SituationController::setDocument(SituationDocument *document)
{
    if (document == mDocument)
        return;
    mTool->cancel();
    mTool->setSelection(std::nullopt);
    delete mDocument.data();
    mDocument = document;
    if (document) {
        document->setParent(this);
        mManager->undoGroup()->addStack(document->undoStack());
        connect(document, &SituationDocument::changed, this, [this] {
            rebuildScene();
            emit situationChanged();
        });
    }
    claimUndoStack();
    rebuildScene();
    emit documentChanged(document);
    emit situationChanged();
}

void SituationController::setPlanOverlay(std::optional<PlanOverlay> overlay)
{
    mOverlay = std::move(overlay);
    rebuildScene();
}

void SituationController::setActive(bool active)
{
    if (active == mActive)
        return;
    mActive = active;
    mTool->cancel();
    if (active) {
        mCanvas->setInputHandler(mTool);
        mCanvas->setCursor(Qt::ArrowCursor);
        emit statusTextChanged(mTool->statusText());
    }
    claimUndoStack();
    refresh();
}

void SituationController::claimUndoStack()
{
    // The Edit menu's undo follows the group's active stack: in Situation
    // mode that is the situation's, whatever planbase becomes current.
    QUndoGroup *group = mManager->undoGroup();
    if (mActive)
        group->setActiveStack(mDocument ? mDocument->undoStack() : nullptr);
    else if (mManager->currentDocument())
        group->setActiveStack(mManager->currentDocument()->undoStack());
    else
        group->setActiveStack(nullptr);
}

Field SituationController::field() const
{
    return fieldOf(mDocument ? mDocument->situation() : Situation{});
}

Field SituationController::fieldOf(const Situation &situation) const
{
    if (situation.field)
        return *situation.field;
    if (PlanbaseDocument *planbase = mManager->currentDocument())
        return planbase->planbase().effectiveField();
    return Field{};
}

FieldScene SituationController::sceneOf(const Situation &situation, const QString &title) const
{
    PlanbaseDocument *planbase = mManager->currentDocument();
    FieldScene scene;
    if (mOverlay && planbase && mOverlay->plan >= 0 && mOverlay->plan < planbase->planCount()) {
        const Situation &shown = mOverlay->shown ? *mOverlay->shown : situation;
        const Binding *binding = mOverlay->binding.isEmpty() ? nullptr : &mOverlay->binding;
        scene = buildPlanScene(planbase->planbase(), mOverlay->plan, mOverlay->step, &shown,
                               binding, mOverlay->variant, mOverlay->time);
    } else {
        const Situation &shown = mOverlay && mOverlay->shown ? *mOverlay->shown : situation;
        scene = buildSituationScene(shown, fieldOf(situation), title);
    }
    addMapLayer(scene);
    return scene;
}

void SituationController::addMapLayer(FieldScene &scene) const
{
    if (!mMap)
        return;
    scene.heatmap = mMap->heatmap;
    scene.regions.insert(scene.regions.begin(), mMap->regions.begin(), mMap->regions.end());
    scene.legend.insert(scene.legend.end(), mMap->legend.begin(), mMap->legend.end());
    if (!mMap->subtitle.isEmpty())
        scene.subtitle = mMap->subtitle;
}

void SituationController::rebuildScene()
{
    if (mDocument) {
        mScene = sceneOf(mDocument->situation(), mDocument->displayName());
    } else {
        mScene = FieldScene{};
        mScene.field = field();
        addMapLayer(mScene);
    }
    refresh();
    emit sceneChanged();
}

void SituationController::setMapScene(std::optional<FieldScene> map)
{
    mMap = std::move(map);
    rebuildScene();
}

std::optional<RobotRef> SituationController::robotAt(const Vec2 &p) const
{
    std::optional<RobotRef> best;
    double bestDistance = mScene.robotRadius * 1.2;
    for (const SceneRobot &robot : mScene.robots) {
        if (robot.ghost || robot.id < 0)
            continue;
        const double d = (robot.position - p).norm();
        if (d <= bestDistance) {
            bestDistance = d;
            best = RobotRef{robot.team == SceneTeam::Own ? Team::Own : Team::Opponent, robot.id};
        }
    }
    return best;
}

std::optional<Vec2> SituationController::drawnPosition(const RobotRef &robot) const
{
    for (const SceneRobot &r : mScene.robots)
        if (!r.ghost && r.id == robot.id && r.team == sceneTeam(robot.team))
            return r.position;
    return std::nullopt;
}

bool SituationController::isOnBall(const Vec2 &p) const
{
    // The ball sits against its carrier: a little more than its radius, not the robot's.
    return mScene.ball && (*mScene.ball - p).norm() <= mScene.ballRadius * 1.6;
}

void SituationController::push(QUndoCommand *command)
{
    if (mDocument)
        mDocument->undoStack()->push(command);
    else
        delete command;
}

void SituationController::refresh()
{
    if (!mActive)
        return;
    FieldScene scene = mScene;
    mTool->decorate(scene);
    mCanvas->setScene(scene);
}

QString SituationController::statusText() const
{
    return mTool->statusText();
}

} // namespace sc
