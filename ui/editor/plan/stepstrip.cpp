// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/plan/stepstrip.h"

#include "ui/editor/documents/documentmanager.h"
#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/documents/plancommands.h"
#include "ui/editor/plan/elementtext.h"
#include "ui/editor/plan/planedit.h"
#include "ui/editor/plan/planplayer.h"

#include <QAbstractItemModel>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QListWidget>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

namespace sc {

namespace {
const QSize kThumbnail(150, 100);
} // namespace

// Over 60 lines before .clang-tidy set the limit; split it when it next changes.
// NOLINTNEXTLINE(readability-function-size)
StepStrip::StepStrip(DocumentManager *manager, QWidget *parent)
    : QWidget(parent), mManager(manager), mList(new QListWidget), mAdd(new QToolButton),
      mRemove(new QToolButton), mPlay(new QToolButton), mNext(new QToolButton),
      mLoop(new QToolButton), mStop(new QToolButton), mRebuildTimer(new QTimer(this))
{
    mRebuildTimer->setSingleShot(true);
    mRebuildTimer->setInterval(100);
    connect(mRebuildTimer, &QTimer::timeout, this, &StepStrip::rebuild);
    setObjectName(QStringLiteral("stepStrip"));
    mList->setObjectName(QStringLiteral("stepList"));
    mList->setViewMode(QListView::IconMode);
    mList->setFlow(QListView::LeftToRight);
    mList->setWrapping(false);
    mList->setMovement(QListView::Snap);
    mList->setDragDropMode(QAbstractItemView::InternalMove);
    mList->setIconSize(kThumbnail);
    mList->setSpacing(4);
    mList->setFixedHeight(kThumbnail.height() + 44);
    mList->setToolTip(tr("Click a step to edit it; drag to reorder; keys 1\u20139 jump to a step"));

    mAdd->setText(QStringLiteral("+"));
    mAdd->setObjectName(QStringLiteral("addStepButton"));
    mAdd->setToolTip(tr("Add a step after the current one"));
    mRemove->setText(QStringLiteral("\u2212"));
    mRemove->setObjectName(QStringLiteral("removeStepButton"));
    mRemove->setToolTip(tr("Delete the current step"));
    const std::pair<QToolButton *, std::pair<const char *, QString>> playButtons[] = {
        {mPlay, {"playPlanButton", tr("Play the plan on the board, a second a step (F5)")}},
        {mNext, {"nextStepButton", tr("Show the plan at the start of the next step")}},
        {mLoop, {"loopPlanButton", tr("Play the plan again and again")}},
        {mStop, {"stopPlanButton", tr("Stop playing and edit the step again")}}};
    for (const auto &[button, what] : playButtons) {
        button->setObjectName(QString::fromLatin1(what.first));
        button->setToolTip(what.second);
        button->setEnabled(false);
    }
    mPlay->setText(QStringLiteral("\u25b6"));
    mNext->setText(QStringLiteral("\u25b6|"));
    mLoop->setText(QStringLiteral("\u27f2"));
    mLoop->setCheckable(true);
    mStop->setText(QStringLiteral("\u25a0"));
    // One width for play and pause, so that the steps do not shift when it toggles.
    mPlay->setText(QStringLiteral("\u275a\u275a"));
    const int width = mPlay->sizeHint().width();
    for (QToolButton *button : {mPlay, mNext, mLoop, mStop})
        button->setFixedWidth(width);
    mPlay->setText(QStringLiteral("\u25b6"));
    auto *buttons = new QVBoxLayout;
    buttons->addWidget(mAdd);
    buttons->addWidget(mRemove);
    buttons->addStretch();
    auto *play = new QGridLayout;
    play->addWidget(mPlay, 0, 0);
    play->addWidget(mNext, 0, 1);
    play->addWidget(mLoop, 1, 0);
    play->addWidget(mStop, 1, 1);
    play->setRowStretch(2, 1);
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(mList, 1);
    layout->addLayout(buttons);
    layout->addLayout(play);

    connect(mAdd, &QToolButton::clicked, this, &StepStrip::addStep);
    connect(mRemove, &QToolButton::clicked, this, &StepStrip::removeStep);
    connect(manager, &DocumentManager::currentChanged, this, &StepStrip::followCurrent);
    connect(mList, &QListWidget::currentRowChanged, this, [this](int row) {
        if (!mSyncing && mDocument && row >= 0 && mPlan >= 0)
            mManager->setCurrent(mDocument, ElementPath::ofStep(mPlan, row));
    });
    // A drop inside the list moves the row; the document then follows as one command.
    connect(mList->model(), &QAbstractItemModel::rowsMoved, this,
            [this](const QModelIndex &, int from, int, const QModelIndex &, int to) {
                rowsMoved(from, to > from ? to - 1 : to);
            });
    followCurrent();
}

bool StepStrip::canAddStep() const
{
    return mAdd->isEnabled();
}

bool StepStrip::canRemoveStep() const
{
    return mRemove->isEnabled();
}

void StepStrip::setPlayer(PlanPlayer *player)
{
    mPlayer = player;
    connect(mPlay, &QToolButton::clicked, player, &PlanPlayer::togglePlay);
    connect(mNext, &QToolButton::clicked, player, &PlanPlayer::stepForward);
    connect(mLoop, &QToolButton::toggled, player, &PlanPlayer::setLoop);
    connect(mStop, &QToolButton::clicked, player, &PlanPlayer::stop);
    connect(player, &PlanPlayer::stateChanged, this, &StepStrip::updatePlayButtons);
    updatePlayButtons();
}

void StepStrip::updatePlayButtons()
{
    const bool can = mPlayer && mPlayer->canPlay();
    mPlay->setEnabled(can);
    mNext->setEnabled(can);
    mLoop->setEnabled(can);
    mStop->setEnabled(mPlayer && mPlayer->isActive());
    const bool playing = mPlayer && mPlayer->isPlaying();
    mPlay->setText(playing ? QStringLiteral("\u275a\u275a") : QStringLiteral("\u25b6"));
    mPlay->setToolTip(playing ? tr("Pause (F5)")
                              : tr("Play the plan on the board, a second a step (F5)"));
}

void StepStrip::setThumbnailRenderer(ThumbnailRenderer renderer)
{
    mRenderer = std::move(renderer);
    rebuild();
}

int StepStrip::currentStep() const
{
    const ElementPath path = mManager->currentPath();
    return path.step >= 0 ? path.step : 0;
}

void StepStrip::followCurrent()
{
    mDocument.follow(mManager->currentDocument(), [this](PlanbaseDocument *document) {
        return std::vector{connect(document, &PlanbaseDocument::changed, mRebuildTimer,
                                   qOverload<>(&QTimer::start))};
    });
    const ElementPath path = mManager->currentPath();
    mPlan = path.plan;
    mVariant = BoardPage::of(path).variant;
    rebuild();
    updatePlayButtons();
}

void StepStrip::rebuild()
{
    mRebuildTimer->stop();
    mSyncing = true;
    mList->clear();
    const bool havePlan = mDocument && mPlan >= 0 && mPlan < mDocument->planCount();
    mAdd->setEnabled(havePlan);
    mRemove->setEnabled(havePlan && mDocument->plan(mPlan).steps.size() > 1);
    emit stepButtonsChanged(canAddStep(), canRemoveStep());
    if (havePlan) {
        const Plan &plan = mDocument->plan(mPlan);
        for (int s = 0; s < int(plan.steps.size()); ++s) {
            QStringList actions;
            for (const Action &a : plan.steps[s].actions)
                actions << describeAction(a);
            auto *item = new QListWidgetItem(tr("Step %1").arg(s + 1), mList);
            item->setToolTip(actions.isEmpty() ? tr("No actions yet") : actions.join(u'\n'));
            item->setFlags(item->flags() | Qt::ItemIsDragEnabled);
            if (mRenderer)
                item->setIcon(QIcon(QPixmap::fromImage(
                    mRenderer(mDocument->planbase(), mPlan, mVariant, s, kThumbnail))));
        }
        const ElementPath path = mManager->currentPath();
        mList->setCurrentRow(path.step >= 0 ? path.step : (path.variant >= 0 ? 0 : -1));
    }
    mSyncing = false;
}

void StepStrip::rowsMoved(int from, int to)
{
    if (mSyncing || !mDocument || mPlan < 0 || from == to)
        return;
    const int plan = mPlan;
    PlanbaseDocument *document = mDocument;
    // Rebuilding the list inside its own drop handler is unsafe; do it after.
    QMetaObject::invokeMethod(
        this,
        [this, document, plan, from, to] {
            document->undoStack()->push(new ReorderSteps(document, plan, from, to));
            mManager->setCurrent(document, ElementPath::ofStep(plan, to));
        },
        Qt::QueuedConnection);
}

void StepStrip::addStep()
{
    if (!mDocument || mPlan < 0)
        return;
    const int after = currentStep();
    const Step step = planedit::followingStep(mDocument->plan(mPlan), after);
    mDocument->undoStack()->push(new AddStep(mDocument, mPlan, after + 1, step));
    mManager->setCurrent(mDocument, ElementPath::ofStep(mPlan, after + 1));
}

void StepStrip::removeStep()
{
    if (!mDocument || mPlan < 0 || mDocument->plan(mPlan).steps.size() <= 1)
        return;
    const int step = currentStep();
    mDocument->undoStack()->push(new RemoveStep(mDocument, mPlan, step));
    mManager->setCurrent(mDocument, ElementPath::ofStep(mPlan, std::max(0, step - 1)));
}

} // namespace sc
