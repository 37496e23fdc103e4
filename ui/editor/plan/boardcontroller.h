// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/documents/documentfollower.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/plan/planedit.h"
#include "ui/render/scene/fieldscene.h"

#include <QObject>

#include <optional>

class QUndoCommand;

namespace sc {

class AbstractTool;
class DocumentManager;
class FieldCanvas;

/// Puts the current plan page on the canvas and answers the tools'
/// questions about it: which role is under the pointer, which action arrow,
/// which head-count zone. The picture comes from the shared scene builder;
/// the active tool decorates it (hover, previews, rubber band).
class BoardController : public QObject
{
    Q_OBJECT
public:
    BoardController(DocumentManager *manager, FieldCanvas *canvas, QObject *parent = nullptr);
    ~BoardController() override;

    DocumentManager *manager() const { return mManager; }
    FieldCanvas *canvas() const { return mCanvas; }
    PlanbaseDocument *document() const { return mDocument; }
    BoardPage page() const { return mPage; }
    /// The plan on the board, nullptr when none.
    const Plan *plan() const;
    Field field() const;
    /// The page's scene as built from the document, before decoration.
    const FieldScene &scene() const { return mScene; }

    /// The own role drawn under @p p, empty if none.
    QString roleAt(const Vec2 &p) const;
    std::optional<Vec2> rolePosition(const QString &role) const;
    /// Index among the page step's actions of the arrow under @p p, -1 if none.
    int actionAt(const Vec2 &p) const;
    /// The page condition index of a head-count zone covering @p region, -1 if none.
    int zoneAt(int region) const;
    /// The page condition index of a role whose regions cover @p region, -1 if none.
    int assignmentAt(int region) const;
    /// The page condition index binding @p role, -1 if none.
    int assignmentOf(const QString &role) const;
    /// Who holds the ball on this page.
    QString ballHolder() const;
    /// The page's conditions (empty when no plan).
    const std::vector<Condition> &conditions() const;

    /// Pushes onto the document's undo stack.
    void push(QUndoCommand *command);
    void select(const ElementPath &path);

    AbstractTool *tool() const { return mTool; }
    void setTool(AbstractTool *tool);
    /// Whether the board owns the canvas (Plan mode). An inactive board keeps
    /// its scene up to date but neither draws on the canvas nor takes its input.
    bool isActive() const { return mActive; }
    void setActive(bool active);
    /// Rebuilds the decorated scene and hands it to the canvas.
    void refresh();
    /// Shows the plan at playback @p time (PlanTimeline::at) instead of the
    /// page, or the page again (nullopt). PlanPlayer drives it.
    void setPlaybackTime(std::optional<double> time);
    std::optional<double> playbackTime() const { return mPlaybackTime; }

signals:
    void statusTextChanged(const QString &text);
    void pageChanged();
    /// The page's scene was rebuilt from the document.
    void contentChanged();

private:
    void followCurrent();
    void rebuildScene();
    void fadeCarriedRoles();
    void decorateSelection(FieldScene &scene) const;

    DocumentManager *mManager;
    FieldCanvas *mCanvas;
    DocumentFollower<PlanbaseDocument> mDocument;
    BoardPage mPage;
    std::optional<double> mPlaybackTime;
    FieldScene mScene;
    AbstractTool *mTool = nullptr;
    bool mActive = true;
};

} // namespace sc
