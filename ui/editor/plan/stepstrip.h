// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/documents/documentfollower.h"

#include <QWidget>

#include <functional>

class QListWidget;
class QTimer;
class QToolButton;

namespace sc {

class DocumentManager;
class PlanbaseDocument;

/// The current plan's steps as thumbnails: click one to edit it, drag to
/// reorder, add and remove steps.
class PlanPlayer;

class StepStrip : public QWidget
{
    Q_OBJECT
public:
    /// Draws the thumbnail of one step, the roles placed by @p variant;
    /// without one the strip shows text only.
    using ThumbnailRenderer =
        std::function<QImage(const Planbase &, int plan, int variant, int step, QSize size)>;

    explicit StepStrip(DocumentManager *manager, QWidget *parent = nullptr);

    void setThumbnailRenderer(ThumbnailRenderer renderer);
    /// The play controls beside the steps drive @p player.
    void setPlayer(PlanPlayer *player);
    QListWidget *list() const { return mList; }
    /// Adds a step after the current one, its conditions saying where the
    /// previous steps leave the roles.
    void addStep();
    void removeStep();
    /// Whether there is a plan to add a step to, and a step it can spare.
    bool canAddStep() const;
    bool canRemoveStep() const;

signals:
    /// The + and − buttons were enabled or disabled (menus follow them).
    void stepButtonsChanged(bool canAdd, bool canRemove);

private:
    void followCurrent();
    void rebuild();
    void rowsMoved(int from, int to);
    int currentStep() const;
    void updatePlayButtons();

    DocumentManager *mManager;
    DocumentFollower<PlanbaseDocument> mDocument;
    int mPlan = -1;
    int mVariant = 0; ///< the variant the board shows: the thumbnails draw it too
    QListWidget *mList;
    QToolButton *mAdd;
    QToolButton *mRemove;
    QToolButton *mPlay;
    QToolButton *mNext;
    QToolButton *mLoop;
    QToolButton *mStop;
    PlanPlayer *mPlayer = nullptr;
    ThumbnailRenderer mRenderer;
    QTimer *mRebuildTimer; ///< coalesces the edits of a drag into one redraw
    bool mSyncing = false;
};

} // namespace sc
