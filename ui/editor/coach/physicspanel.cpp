// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/physicspanel.h"

#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/physicsplayer.h"
#include "ui/editor/coach/physicsrun.h"
#include "ui/editor/coach/planstatustree.h"
#include "ui/editor/situation/situationcontroller.h"

#include "engine/execution/playevent.h"
#include "sim/episode/episodetally.h"

#include <QComboBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace sc {

namespace {

/// "failed: intercepted at step 2, action 1, 3.40 s" (the cause's engine name).
QString outcomeText(const sim::PlayedEpisode &p)
{
    const sim::EpisodeResult &r = p.result;
    QString text =
        QStringLiteral("%1: %2 at step %3, action %4, %5 s")
            .arg(r.end.outcome.isSuccess() ? QStringLiteral("success") : QStringLiteral("failed"),
                 playCauseName(r.end.cause))
            .arg(r.step)
            .arg(r.action)
            .arg(r.seconds, 0, 'f', 2);
    if (!r.end.learned())
        text += QStringLiteral(" (not learned: %1)").arg(PlayEnd::notLearnedName(r.end.notLearned));
    return text;
}

/// The causes, most frequent first: "intercepted 7, completed 3".
QString causesText(const std::map<QString, int> &causes)
{
    std::vector<std::pair<QString, int>> sorted(causes.begin(), causes.end());
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto &a, const auto &b) { return a.second > b.second; });
    QStringList parts;
    for (const auto &[cause, n] : sorted)
        parts << QStringLiteral("%1 %2").arg(cause).arg(n);
    return parts.join(QStringLiteral(", "));
}

QTableWidgetItem *numberItem(const QString &text, double value)
{
    auto *item = new QTableWidgetItem(text);
    item->setData(Qt::UserRole, value);
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return item;
}

} // namespace

PhysicsPanel::PhysicsPanel(CoachSession *session, SituationController *situations,
                           PlanStatusTree *tree, QWidget *parent)
    : QWidget(parent), mSession(session), mSituations(situations), mTree(tree)
{
    setObjectName(QStringLiteral("physicsPanel"));
    if (situations) {
        mPlayer = new PhysicsPlayer(situations, this);
        connect(mPlayer, &PhysicsPlayer::stateChanged, this, &PhysicsPanel::updatePlayState);
    }
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(buildPlayRow());
    mOutcome = new QLabel(tr("Select a plan in the Plans tab, then Play in physics."));
    mOutcome->setObjectName(QStringLiteral("physicsOutcome"));
    mOutcome->setWordWrap(true);
    mOutcome->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(mOutcome);
    layout->addWidget(buildRunRow());
    mTable = new QTableWidget(0, ColumnCount);
    mTable->setObjectName(QStringLiteral("physicsTable"));
    mTable->setHorizontalHeaderLabels(
        {tr("Plan"), tr("Expert score"), tr("Physics"), tr("95% interval"), tr("Causes")});
    mTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    mTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    mTable->verticalHeader()->hide();
    mTable->horizontalHeader()->setStretchLastSection(true);
    mTable->setWordWrap(false);
    layout->addWidget(mTable, 1);
    auto *bottom = new QHBoxLayout;
    mOpenLive = new QPushButton(tr("Open in Live mode"));
    mOpenLive->setObjectName(QStringLiteral("physicsOpenLiveButton"));
    mOpenLive->setToolTip(tr("The last episodes played, as an SSL log in Live mode's timeline"));
    mOpenLive->setEnabled(false);
    connect(mOpenLive, &QPushButton::clicked, this, &PhysicsPanel::openLastLog);
    mStatus = new QLabel;
    mStatus->setObjectName(QStringLiteral("physicsStatus"));
    mStatus->setWordWrap(true);
    mStatus->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    bottom->addWidget(mOpenLive);
    bottom->addWidget(mStatus, 1);
    layout->addLayout(bottom);
    updatePlayState();
}

PhysicsPanel::~PhysicsPanel()
{
    if (mRun) {
        mRun->cancel();
        mRun->wait();
    }
}

QWidget *PhysicsPanel::buildPlayRow()
{
    auto *box = new QWidget;
    auto *grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    const auto button = [&](const QString &text, const QString &name) {
        auto *b = new QPushButton(text);
        b->setObjectName(name);
        return b;
    };
    mPlay = button(tr("Play in physics"), QStringLiteral("physicsPlayButton"));
    mPlay->setToolTip(
        tr("Plays the plan selected in the Plans tab from the situation, in physics"));
    mPause = button(tr("Pause"), QStringLiteral("physicsPauseButton"));
    mStep = button(tr("Step"), QStringLiteral("physicsStepButton"));
    mStop = button(tr("Stop"), QStringLiteral("physicsStopButton"));
    mSpeed = new QComboBox;
    mSpeed->setObjectName(QStringLiteral("physicsSpeedBox"));
    for (const int s : {1, 2, 4, 8})
        mSpeed->addItem(QStringLiteral("%1\u00d7").arg(s), s);
    mTime = new QLabel;
    mTime->setObjectName(QStringLiteral("physicsTime"));
    connect(mPlay, &QPushButton::clicked, this, &PhysicsPanel::playSelected);
    connect(mPause, &QPushButton::clicked, this, [this] {
        if (mPlayer)
            mPlayer->isPlaying() ? mPlayer->pause() : mPlayer->play();
    });
    connect(mStep, &QPushButton::clicked, this, [this] {
        if (mPlayer)
            mPlayer->stepForward();
    });
    connect(mStop, &QPushButton::clicked, this, [this] {
        if (mPlayer)
            mPlayer->stop();
    });
    connect(mSpeed, &QComboBox::currentIndexChanged, this, [this] {
        if (mPlayer)
            mPlayer->setSpeed(mSpeed->currentData().toDouble());
    });
    grid->addWidget(mPlay, 0, 0, 1, 2);
    grid->addWidget(mSpeed, 0, 2);
    grid->addWidget(mTime, 0, 3);
    grid->addWidget(mPause, 1, 0);
    grid->addWidget(mStep, 1, 1);
    grid->addWidget(mStop, 1, 2);
    grid->setColumnStretch(3, 1);
    return box;
}

QWidget *PhysicsPanel::buildRunRow()
{
    auto *box = new QWidget;
    auto *grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    mEpisodes = new QSpinBox;
    mEpisodes->setObjectName(QStringLiteral("physicsEpisodesBox"));
    mEpisodes->setRange(1, 100000);
    mEpisodes->setValue(100);
    mEpisodes->setSuffix(tr(" per plan"));
    mSeed = new QSpinBox;
    mSeed->setObjectName(QStringLiteral("physicsSeedBox"));
    mSeed->setRange(0, 999999); // six digits: the row fits a 330 px dock
    mSeed->setValue(1);
    mSeed->setPrefix(tr("seed "));
    mRunButton = new QPushButton(tr("Run N"));
    mRunButton->setObjectName(QStringLiteral("physicsRunButton"));
    mRunButton->setToolTip(tr("Plays every applicable plan this many times in physics"));
    connect(mRunButton, &QPushButton::clicked, this, &PhysicsPanel::startRun);
    mCancel = new QPushButton(tr("Cancel"));
    mCancel->setObjectName(QStringLiteral("physicsCancelButton"));
    mCancel->setEnabled(false);
    connect(mCancel, &QPushButton::clicked, this, &PhysicsPanel::cancelRun);
    mProgress = new QProgressBar;
    mProgress->setObjectName(QStringLiteral("physicsProgress"));
    mProgress->setRange(0, 1000);
    mProgress->setValue(0);
    // Two columns, so that the panel fits the Coach dock's 330 px.
    grid->addWidget(mRunButton, 0, 0);
    grid->addWidget(mEpisodes, 0, 1);
    grid->addWidget(mCancel, 1, 0);
    grid->addWidget(mSeed, 1, 1);
    grid->addWidget(mProgress, 2, 0, 1, 2);
    grid->setColumnStretch(1, 1);
    grid->setColumnStretch(2, 1);
    return box;
}

bool PhysicsPanel::isRunning() const
{
    return mRun && mRun->isRunning();
}

QString PhysicsPanel::logPath(const QString &name) const
{
    return mLogs.isValid() ? mLogs.filePath(name) : QString();
}

bool PhysicsPanel::canPlay(QString *why) const
{
    if (!mSession->coach())
        *why = tr("The planbase has problems: fix them first.");
    else if (!mSituations || !mSituations->isActive() || !mSession->report().idle.isEmpty())
        *why = tr("Physics plays in Situation mode: switch to it first.");
    else if (mSession->report().assessed.empty())
        *why = tr("No plan is applicable in this situation.");
    else
        return true;
    return false;
}

bool PhysicsPanel::playSelected()
{
    QString why;
    if (!canPlay(&why)) {
        mOutcome->setText(why);
        return false;
    }
    const int plan = mTree ? mTree->currentPlan() : -1;
    const auto &rows = mSession->report().rows;
    if (plan < 0 || plan >= int(rows.size()) || rows[std::size_t(plan)].assessment < 0) {
        mOutcome->setText(tr("Select an applicable plan in the Plans tab (or Pick one) first."));
        return false;
    }
    PhysicsRun::Input in;
    in.planbase = mSession->planbase();
    in.situation = mSession->situation();
    in.opponent = mSession->profile();
    in.options = mSession->options();
    in.plans = {plan};
    in.episodes = 1;
    in.seed = std::uint64_t(mSeed->value());
    in.logPath = logPath(QStringLiteral("play.log.gz"));
    in.keepFrames = true;
    PhysicsRun run(std::move(in)); // one episode: milliseconds, so at once
    run.execute();
    if (run.played().empty()) {
        mOutcome->setText(run.error());
        return false;
    }
    mOutcome->setText(tr("%1 (seed %2): %3")
                          .arg(mSession->planbase().plans[std::size_t(plan)].name)
                          .arg(mSeed->value())
                          .arg(outcomeText(run.played().front())));
    if (run.recorded())
        mLastLog = run.input().logPath;
    std::vector<sim::WorldView> frames = run.frames();
    std::vector<Situation> situations = run.frameSituations();
    mPlayer->setFrames(std::move(frames), std::move(situations));
    mPlayer->play();
    updatePlayState();
    return true;
}

void PhysicsPanel::updatePlayState()
{
    const bool active = mPlayer && mPlayer->isActive();
    mPause->setEnabled(active);
    mPause->setText(!active || mPlayer->isPlaying() ? tr("Pause") : tr("Resume"));
    mStep->setEnabled(active);
    mStop->setEnabled(active);
    mTime->setText(
        active ? tr("%1 / %2 s").arg(mPlayer->time(), 0, 'f', 2).arg(mPlayer->duration(), 0, 'f', 2)
               : QString());
    mOpenLive->setEnabled(!mLastLog.isEmpty() && !isRunning());
}

bool PhysicsPanel::startRun()
{
    QString why;
    if (isRunning())
        return false;
    if (!canPlay(&why)) {
        mStatus->setText(why);
        return false;
    }
    PhysicsRun::Input in;
    in.planbase = mSession->planbase();
    in.situation = mSession->situation();
    in.opponent = mSession->profile();
    in.options = mSession->options();
    in.episodes = mEpisodes->value();
    in.seed = std::uint64_t(mSeed->value());
    in.logPath = logPath(QStringLiteral("run.log.gz"));
    if (mRun)
        mRun->deleteLater();
    mRun = new PhysicsRun(std::move(in), this);
    connect(mRun, &PhysicsRun::progress, this, [this](qint64 done, qint64 total) {
        mProgress->setValue(total ? int(done * 1000 / total) : 0);
    });
    connect(mRun, &QThread::finished, this, &PhysicsPanel::runDone);
    mProgress->setValue(0);
    mRunButton->setEnabled(false);
    mCancel->setEnabled(true);
    mTable->setRowCount(0);
    mStatus->setText(tr("Playing %1 episodes of every applicable plan against %2\u2026")
                         .arg(mRun->input().episodes)
                         .arg(mRun->input().opponent ? mRun->input().opponent->name
                                                     : tr("the default defence")));
    mRun->start();
    updatePlayState();
    return true;
}

void PhysicsPanel::cancelRun()
{
    if (mRun)
        mRun->cancel();
}

void PhysicsPanel::runDone()
{
    mRunButton->setEnabled(true);
    mCancel->setEnabled(false);
    if (!mRun)
        return;
    if (mRun->recorded())
        mLastLog = mRun->input().logPath;
    if (mRun->isCancelled()) {
        mStatus->setText(tr("Cancelled after %1 episodes.").arg(mRun->played().size()));
    } else {
        mProgress->setValue(mProgress->maximum());
        mStatus->setText(mRun->error().isEmpty()
                             ? tr("%1 episodes played.").arg(mRun->played().size())
                             : mRun->error());
    }
    fillTable();
    updatePlayState();
    emit runFinished();
}

void PhysicsPanel::fillTable()
{
    const auto tallies = sim::tallyEpisodes(mRun->played());
    const CoachSession::Report &report = mSession->report();
    const Planbase &planbase = mRun->input().planbase;
    mTable->setRowCount(int(tallies.size()));
    int row = 0;
    for (const auto &[plan, t] : tallies) {
        double score = -1;
        if (plan < int(report.rows.size()) && report.rows[std::size_t(plan)].assessment >= 0)
            score = report.assessed[std::size_t(report.rows[std::size_t(plan)].assessment)].score;
        const auto [low, high] = sim::wilsonInterval(t.succeeded, t.picked);
        auto *name = new QTableWidgetItem(planbase.plans[std::size_t(plan)].name);
        name->setData(Qt::UserRole, plan);
        mTable->setItem(row, PlanColumn, name);
        mTable->setItem(
            row, ScoreColumn,
            numberItem(score < 0 ? QStringLiteral("\u2013") : QString::number(score, 'f', 3),
                       score));
        mTable->setItem(row, RateColumn,
                        numberItem(QStringLiteral("%1 (%2/%3)")
                                       .arg(t.successRate(), 0, 'f', 2)
                                       .arg(t.succeeded)
                                       .arg(t.picked),
                                   t.successRate()));
        auto *interval =
            numberItem(QStringLiteral("%1\u2013%2").arg(low, 0, 'f', 2).arg(high, 0, 'f', 2), low);
        interval->setData(Qt::UserRole + 1, high);
        mTable->setItem(row, IntervalColumn, interval);
        mTable->setItem(row, CausesColumn, new QTableWidgetItem(causesText(t.causes)));
        ++row;
    }
    mTable->resizeColumnsToContents();
}

bool PhysicsPanel::openLastLog()
{
    if (mLastLog.isEmpty() || !QFileInfo::exists(mLastLog)) {
        mStatus->setText(tr("Play or Run first: there are no recorded episodes."));
        return false;
    }
    if (mPlayer)
        mPlayer->stop();
    emit openInLive(mLastLog);
    return true;
}

} // namespace sc
