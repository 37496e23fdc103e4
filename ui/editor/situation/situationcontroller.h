// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/binding.h"
#include "engine/model/situation.h"
#include "ui/editor/documents/situationdocument.h"
#include "ui/render/scene/fieldscene.h"

#include <QObject>
#include <QPointer>

#include <memory>
#include <optional>

class QUndoCommand;

namespace sc {

class DocumentManager;
class FieldCanvas;
class SituationTool;

/// What the Coach panel draws over the situation.
struct PlanOverlay
{
    int plan = -1;                  ///< index into the current planbase document's planbase
    int variant = 0;                ///< 0-based
    Binding binding;                ///< role -> own robot id; empty = no consistent variant
    std::optional<int> step;        ///< 1-based step to show, nullopt = whole plan
    std::optional<Situation> shown; ///< if set, drawn instead of the document's
    /// Playback time (PlanTimeline::at): roles and ball where they are then.
    std::optional<double> time;
};

/// Situation mode's board: puts the current situation on the canvas (alone,
/// or under a plan overlay) and owns the situation tool. The canvas is
/// shared with the plan board; only the active one draws on it and takes
/// its input (MainWindow::setMode switches).
///
/// The controller owns its document: setDocument() takes it over and
/// deletes the one before (ask about unsaved changes first:
/// SituationActions does). Its undo stack joins the manager's undo group and
/// is the active one while the controller is active.
class SituationController : public QObject
{
    Q_OBJECT
public:
    SituationController(DocumentManager *manager, FieldCanvas *canvas, QObject *parent = nullptr);
    ~SituationController() override;

    DocumentManager *manager() const { return mManager; }
    FieldCanvas *canvas() const { return mCanvas; }
    SituationTool *tool() const { return mTool; }

    SituationDocument *document() const { return mDocument; }
    /// Takes ownership of @p document (may be null) and deletes the previous one.
    void setDocument(SituationDocument *document);

    /// Rebuilds the scene with buildPlanScene(planbase, plan, step, &situation,
    /// &binding, variant), situation = overlay's `shown` or the document's
    /// (an overlay whose plan is out of range draws the situation alone).
    void setPlanOverlay(std::optional<PlanOverlay> overlay);
    const std::optional<PlanOverlay> &planOverlay() const { return mOverlay; }
    /// A layer drawn under the robots, e.g. the Coach map: its heatmap,
    /// region shades and legend join the situation's scene.
    void setMapScene(std::optional<FieldScene> map);
    const std::optional<FieldScene> &mapScene() const { return mMap; }

    bool isActive() const { return mActive; }
    /// Takes the canvas (draws on it, gets its input) or lets it go.
    void setActive(bool active);

    /// The situation's own field, else the current planbase's, else the default.
    Field field() const;
    /// The same for any situation (a frame of Live mode).
    Field fieldOf(const Situation &situation) const;
    /// The scene this controller draws, for @p situation instead of the
    /// document's: under the plan overlay and with the map layer, if any.
    /// Live mode shows its frames through it.
    FieldScene sceneOf(const Situation &situation, const QString &title) const;
    /// The scene as built, before the tool's decoration.
    const FieldScene &scene() const { return mScene; }
    /// The robot drawn under @p p (nearest within its drawn radius), if any.
    std::optional<RobotRef> robotAt(const Vec2 &p) const;
    /// Where @p robot is drawn (it may differ from the document under an overlay).
    std::optional<Vec2> drawnPosition(const RobotRef &robot) const;
    /// True if @p p is on the ball as drawn.
    bool isOnBall(const Vec2 &p) const;

    /// Pushes onto the document's undo stack (deletes @p command without a document).
    void push(QUndoCommand *command);
    /// Decorates the scene with the tool and hands it to the canvas (when active).
    void refresh();
    QString statusText() const;

signals:
    /// Another document became current (null: none).
    void documentChanged(sc::SituationDocument *document);
    /// The current document's situation changed (every move of a drag too).
    void situationChanged();
    void statusTextChanged(const QString &text);
    /// The scene was rebuilt: the situation, the overlay, the map or the
    /// planbase changed (sceneOf() gives something else now).
    void sceneChanged();

private:
    void rebuildScene();
    void addMapLayer(FieldScene &scene) const;
    void claimUndoStack();

    DocumentManager *mManager;
    FieldCanvas *mCanvas;
    SituationTool *mTool = nullptr;
    QPointer<SituationDocument> mDocument;
    std::optional<PlanOverlay> mOverlay;
    std::optional<FieldScene> mMap;
    FieldScene mScene;
    bool mActive = false;
};

} // namespace sc
