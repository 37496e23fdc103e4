// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/coachpanel.h"

#include "ui/editor/coach/coachmaptab.h"
#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/executionpanel.h"
#include "ui/editor/coach/learningpanel.h"
#include "ui/editor/coach/memorypanel.h"
#include "ui/editor/coach/planstatustree.h"
#include "ui/editor/coach/selectionoptionsrow.h"
#if SC_HAVE_PHYSICS
#include "ui/editor/coach/physicspanel.h"
#endif
#include "ui/editor/situation/situationcontroller.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QMessageBox>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

namespace sc {

CoachPanel::CoachPanel(CoachSession *session, SituationController *situations, QWidget *parent)
    : QWidget(parent), mSession(session), mSituations(situations)
{
    setObjectName(QStringLiteral("coachPanel"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(buildHeader());
    mTabs = new QTabWidget;
    mTabs->setObjectName(QStringLiteral("coachTabs"));

    mTabs->addTab(buildPlansPage(), tr("Plans"));
    mMemory = new MemoryPanel(session);
    mTabs->addTab(mMemory, tr("Memory"));
    mMap = new CoachMapTab(session, situations);
    mTabs->addTab(mMap, tr("Map"));
    mLearning = new LearningPanel(session);
    mTabs->addTab(mLearning, tr("Learning"));
#if SC_HAVE_PHYSICS
    mPhysics = new PhysicsPanel(session, situations, mTree);
    mTabs->addTab(mPhysics, tr("Physics"));
#endif
    layout->addWidget(mTabs, 1);

    connectViews();
    updateHeader();
}

QWidget *CoachPanel::buildPlansPage()
{
    auto *plans = new QSplitter(Qt::Vertical);
    plans->setObjectName(QStringLiteral("coachPlansSplitter"));
    plans->setChildrenCollapsible(false);
    mTree = new PlanStatusTree(mSession);
    mTree->setMinimumHeight(mTree->fontMetrics().height() * 8);
    mExecution = new ExecutionPanel(mSession);
    plans->addWidget(mTree);
    plans->addWidget(buildDetailsArea());
    plans->setStretchFactor(0, 3);
    plans->setStretchFactor(1, 2);
    // The list first: two thirds of the height to start with (sizes scale).
    plans->setSizes({660, 340});
    // The note explains the Probability column, so it sits above it: in the
    // header it made every tab two lines shorter, and the Learning tab's
    // chart lost its legend.
    auto *plansPage = new QWidget;
    auto *plansLayout = new QVBoxLayout(plansPage);
    plansLayout->setContentsMargins(0, 0, 0, 0);
    plansLayout->setSpacing(0);
    mSelectionNote = new QLabel;
    mSelectionNote->setObjectName(QStringLiteral("selectionNote"));
    mSelectionNote->setWordWrap(true);
    mSelectionNote->setContentsMargins(4, 2, 4, 2);
    mSelectionNote->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    mSelectionNote->hide(); // the paper's probabilities need no note
    plansLayout->addWidget(mSelectionNote);
    plansLayout->addWidget(plans, 1);
    return plansPage;
}

/// The list, the execution controls and the session keep each other and
/// the board's overlay up to date.
void CoachPanel::connectViews()
{
    connect(mTree, &PlanStatusTree::currentPlanChanged, this, [this](int plan) {
        mExecution->setPlan(plan);
        updateDetails();
        mPlaybackTime.reset();
        updateOverlay();
    });
    connect(mExecution, &ExecutionPanel::picked, mTree, &PlanStatusTree::selectPlan);
    connect(mExecution, &ExecutionPanel::playbackTime, this, [this](double t) {
        mPlaybackTime = t;
        updateOverlay();
    });
    connect(mExecution, &ExecutionPanel::playbackStopped, this, [this] {
        mPlaybackTime.reset();
        updateOverlay();
    });
    // The memory follows the opponent: one file per profile chosen.
    connect(mSession, &CoachSession::profileChanged, this, [this] {
        if (mSession->profile()) // the profile's name, else its file's
            mMemory->followOpponent(mProfile->currentText());
    });
    connect(mSession, &CoachSession::reportChanged, this, [this] {
        updateHeader();
        updateDetails();
        updateOverlay();
    });
}

QWidget *CoachPanel::buildDetailsArea()
{
    // Under the list, scrolled on its own: what the execution shows (a pick,
    // a step, an outcome) never takes height from the list.
    auto *content = new QWidget;
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(0, 0, 0, 0);
    mDetails = new QLabel;
    mDetails->setObjectName(QStringLiteral("planDetails"));
    mDetails->setWordWrap(true);
    mDetails->setContentsMargins(6, 2, 6, 2);
    mDetails->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    mDetails->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(mDetails);
    layout->addWidget(mExecution);
    layout->addStretch(1);
    auto *scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("coachDetailsArea"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setWidget(content);
    // Its scroll bar must not widen the dock (and so move the board).
    scroll->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
    return scroll;
}

void CoachPanel::updateDetails()
{
    const QString text = mTree->detailsText(mTree->currentPlan());
    mDetails->setText(text.isEmpty() ? tr("Select a plan to see its binding, experts and "
                                          "reasons.")
                                     : text);
}

QWidget *CoachPanel::buildHeader()
{
    auto *box = new QWidget;
    auto *form = new QFormLayout(box);
    form->setContentsMargins(6, 4, 6, 0);
    mProfile = new QComboBox;
    mProfile->setObjectName(QStringLiteral("profileBox"));
    mProfile->setToolTip(tr("The simulated opponent that decides outcomes and true chances"));
    mProfile->addItem(tr("None"), QString());
    mProfile->addItem(tr("Open\u2026"), QStringLiteral("?"));
    connect(mProfile, &QComboBox::activated, this, &CoachPanel::profileActivated);
    form->addRow(tr("Opponent profile:"), mProfile);
    mSelection = new SelectionOptionsRow;
    mSelection->setOptions(mSession->options());
    connect(mSelection, &SelectionOptionsRow::edited, this,
            [this] { mSession->setOptions(mSelection->options(mSession->options())); });
    form->addRow(mSelection); // the whole width: the dock stays narrow
    mCarrier = new QLabel;
    mCarrier->setObjectName(QStringLiteral("ballCarrierLabel"));
    mCarrier->setWordWrap(true);
    form->addRow(tr("Ball carrier:"), mCarrier);
    mTiming = new QLabel;
    mTiming->setObjectName(QStringLiteral("coachTiming"));
    mTiming->setEnabled(false);
    // Texts that change with every move must not resize the dock (and so the
    // board under the pointer): they take the width they are given.
    for (QLabel *label : {mCarrier, mTiming})
        label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    form->addRow(QString(), mTiming);
    // Live mode: the plan the live Coach is playing on this frame.
    mUnderWay = new QLabel;
    mUnderWay->setObjectName(QStringLiteral("coachUnderWay"));
    mUnderWay->setWordWrap(true);
    mUnderWay->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    form->addRow(tr("Under way:"), mUnderWay);
    mForm = form;
    form->setRowVisible(mUnderWay, false);
    return box;
}

void CoachPanel::setProfileDirectory(const QString &directory)
{
    const QDir dir(directory);
    for (const QString &f : dir.entryList({QStringLiteral("*.opponent.xml")}, QDir::Files)) {
        const QString path = dir.absoluteFilePath(f);
        if (mProfile->findData(path) >= 0)
            continue;
        mProfile->insertItem(mProfile->count() - 1, f.chopped(int(qstrlen(".opponent.xml"))), path);
    }
}

bool CoachPanel::selectProfile(const QString &fileName, QString *error)
{
    OpponentReadResult r = readOpponentFile(fileName);
    if (!r.value) {
        QStringList lines;
        for (const Diagnostic &d : r.diagnostics)
            lines << d.toString();
        if (error)
            *error = lines.join(QLatin1Char('\n'));
        return false;
    }
    int index = mProfile->findData(QFileInfo(fileName).absoluteFilePath());
    if (index < 0) {
        index = mProfile->count() - 1;
        mProfile->insertItem(
            index, r.value->name.isEmpty() ? QFileInfo(fileName).baseName() : r.value->name,
            QFileInfo(fileName).absoluteFilePath());
    }
    mProfile->setCurrentIndex(index);
    mSession->setProfile(std::move(r.value));
    return true;
}

void CoachPanel::profileActivated(int index)
{
    const QString data = mProfile->itemData(index).toString();
    if (data.isEmpty()) {
        mSession->setProfile(std::nullopt);
        return;
    }
    QString file = data;
    if (data == QLatin1String("?")) {
        file = QFileDialog::getOpenFileName(this, tr("Open opponent profile"), QString(),
                                            tr("Opponent profiles (*.opponent.xml)"));
        if (file.isEmpty()) {
            mProfile->setCurrentIndex(0);
            mSession->setProfile(std::nullopt);
            return;
        }
    }
    QString error;
    if (!selectProfile(file, &error)) {
        QMessageBox::warning(this, tr("Opponent profile"), error);
        mProfile->setCurrentIndex(0);
        mSession->setProfile(std::nullopt);
    }
}

void CoachPanel::updateHeader()
{
    const CoachSession::Report &r = mSession->report();
    if (!r.valid)
        mCarrier->setText(tr("the planbase has problems; the Coach runs once they are fixed"));
    else if (!r.idle.isEmpty())
        mCarrier->setText(r.idle);
    else if (r.ballCarrierId < 0)
        mCarrier->setText(tr("none: no own robot within 200 mm of the ball, so no plan applies"));
    else if (r.explicitCarrier)
        mCarrier->setText(tr("robot %1 (set explicitly)").arg(r.ballCarrierId));
    else
        mCarrier->setText(tr("robot %1 (nearest the ball, within 200 mm)").arg(r.ballCarrierId));
    mTiming->setText(tr("%1 applicable \u00b7 engine %2 \u00b5s")
                         .arg(r.assessed.size())
                         .arg(double(r.engineNanoseconds) / 1000.0, 0, 'f', 1));
    const bool underWay = r.underWay >= 0 && r.underWay < int(mSession->planbase().plans.size());
    if (underWay)
        mUnderWay->setText(tr("%1, step %2")
                               .arg(mSession->planbase().plans[std::size_t(r.underWay)].name)
                               .arg(r.underWayStep));
    mForm->setRowVisible(mUnderWay, underWay);
    const CoachOptions &o = mSession->options();
    mSelection->setOptions(o);
    switch (o.selection) {
    case SelectionRule::Proportional:
        mSelectionNote->setText(QString());
        break;
    case SelectionRule::Thompson:
        mSelectionNote->setText(
            tr("Probabilities: Thompson estimates from %1 draws").arg(o.samples));
        break;
    case SelectionRule::GreedyMode:
        mSelectionNote->setText(tr("Probabilities: greedy-mode always takes the best score"));
        break;
    }
    mSelectionNote->setVisible(!mSelectionNote->text().isEmpty());
}

void CoachPanel::updateOverlay()
{
    if (!mSituations)
        return;
    const int plan = mTree->currentPlan();
    const auto &rows = mSession->report().rows;
    if (plan < 0 || plan >= int(rows.size())) {
        // Take back only what the panel put there; others may draw overlays too.
        if (mOwnsOverlay)
            mSituations->setPlanOverlay(std::nullopt);
        mOwnsOverlay = false;
        return;
    }
    const CoachSession::PlanRow &row = rows[std::size_t(plan)];
    PlanOverlay overlay;
    overlay.plan = plan;
    if (row.group == CoachSession::Group::Applicable) {
        overlay.variant =
            mSession->report().assessed[std::size_t(row.assessment)].applicable.variant;
        overlay.binding = row.binding;
    }
    overlay.time = mPlaybackTime;
    if (mPlaybackTime)
        overlay.step = std::min(int(*mPlaybackTime) + 1,
                                int(mSession->planbase().plans[std::size_t(plan)].steps.size()));
    mSituations->setPlanOverlay(overlay);
    mOwnsOverlay = true;
}

} // namespace sc
