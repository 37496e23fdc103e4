// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/stepstrip.h"

#include "ui/editor/documentmanager.h"
#include "ui/editor/elementtext.h"
#include "ui/editor/planbasedocument.h"
#include "ui/editor/plancommands.h"
#include "ui/editor/planedit.h"

#include <QAbstractItemModel>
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

StepStrip::StepStrip(DocumentManager *manager, QWidget *parent)
    : QWidget(parent), mManager(manager), mList(new QListWidget), mAdd(new QToolButton),
      mRemove(new QToolButton), mRebuildTimer(new QTimer(this))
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
    auto *buttons = new QVBoxLayout;
    buttons->addWidget(mAdd);
    buttons->addWidget(mRemove);
    buttons->addStretch();
    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(mList, 1);
    layout->addLayout(buttons);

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
    PlanbaseDocument *document = mManager->currentDocument();
    if (document != mDocument) {
        if (mDocument) {
            disconnect(mDocument, nullptr, this, nullptr);
            disconnect(mDocument, nullptr, mRebuildTimer, nullptr);
        }
        mDocument = document;
        if (mDocument)
            connect(mDocument, &PlanbaseDocument::changed, mRebuildTimer,
                    qOverload<>(&QTimer::start));
    }
    const ElementPath path = mManager->currentPath();
    mPlan = path.plan;
    mVariant = BoardPage::of(path).variant;
    rebuild();
}

void StepStrip::rebuild()
{
    mRebuildTimer->stop();
    mSyncing = true;
    mList->clear();
    const bool havePlan = mDocument && mPlan >= 0 && mPlan < mDocument->planCount();
    mAdd->setEnabled(havePlan);
    mRemove->setEnabled(havePlan && mDocument->plan(mPlan).steps.size() > 1);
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
