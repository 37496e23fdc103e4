// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/learningpanel.h"

#include "ui/editor/coach/coachsession.h"
#include "ui/editor/coach/learningchart.h"
#include "ui/editor/coach/learningrun.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace sc {

LearningPanel::LearningPanel(CoachSession *session, QWidget *parent)
    : QWidget(parent), mSession(session)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto *grid = new QGridLayout;
    mEpisodes = new QSpinBox;
    mEpisodes->setObjectName(QStringLiteral("learningEpisodesBox"));
    mEpisodes->setRange(1, 10000000);
    mEpisodes->setValue(500);
    mEpisodes->setSuffix(tr(" episodes"));
    mSeed = new QSpinBox;
    mSeed->setObjectName(QStringLiteral("learningSeedBox"));
    mSeed->setRange(0, std::numeric_limits<int>::max());
    mSeed->setValue(1);
    mSeed->setPrefix(tr("seed "));
    grid->addWidget(mEpisodes, 0, 0);
    grid->addWidget(mSeed, 0, 1);
    auto *policies = new QHBoxLayout;
    for (const SimulationPolicy p : {SimulationPolicy::Coach, SimulationPolicy::Weights,
                                     SimulationPolicy::Uniform, SimulationPolicy::Oracle}) {
        auto *box = new QCheckBox(policyName(p));
        box->setObjectName(policyName(p) + QStringLiteral("PolicyBox"));
        box->setChecked(true);
        box->setProperty("policy", int(p));
        mPolicyBoxes << box;
        policies->addWidget(box);
    }
    grid->addLayout(policies, 1, 0, 1, 2);
    mFromMemory = new QCheckBox(tr("coach starts from the current memory"));
    mFromMemory->setObjectName(QStringLiteral("fromMemoryBox"));
    grid->addWidget(mFromMemory, 2, 0, 1, 2);
    layout->addLayout(grid);

    auto *row = new QHBoxLayout;
    mStart = new QPushButton(tr("Run"));
    mStart->setObjectName(QStringLiteral("learningRunButton"));
    connect(mStart, &QPushButton::clicked, this, &LearningPanel::start);
    mCancel = new QPushButton(tr("Cancel"));
    mCancel->setObjectName(QStringLiteral("learningCancelButton"));
    mCancel->setEnabled(false);
    connect(mCancel, &QPushButton::clicked, this, &LearningPanel::cancel);
    mProgress = new QProgressBar;
    mProgress->setObjectName(QStringLiteral("learningProgress"));
    mProgress->setRange(0, 1000);
    mProgress->setValue(0);
    row->addWidget(mStart);
    row->addWidget(mCancel);
    row->addWidget(mProgress, 1);
    layout->addLayout(row);
    mStatus = new QLabel;
    mStatus->setObjectName(QStringLiteral("learningStatus"));
    mStatus->setWordWrap(true);
    mStatus->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(mStatus);
    mChart = new LearningChart;
    layout->addWidget(mChart, 1);
    connect(mSession, &CoachSession::profileChanged, this, &LearningPanel::showReadiness);
    showReadiness();
}

void LearningPanel::showReadiness()
{
    if (isRunning())
        return; // its progress is what the status says now
    if (!mSession->profile())
        mStatus->setText(tr("Choose an opponent profile, then Run."));
    else
        mStatus->setText(tr("Run plays the policies against %1.")
                             .arg(mSession->profile()->name.isEmpty()
                                      ? tr("the chosen opponent profile")
                                      : mSession->profile()->name));
}

LearningPanel::~LearningPanel()
{
    if (mRun) {
        mRun->cancel();
        mRun->wait();
    }
}

LearningRun *LearningPanel::currentRun() const
{
    return mRun;
}

bool LearningPanel::isRunning() const
{
    return mRun && mRun->isRunning();
}

bool LearningPanel::start()
{
    if (isRunning())
        return false;
    if (!mSession->coach()) {
        mStatus->setText(tr("The planbase has problems: fix them first."));
        return false;
    }
    if (!mSession->profile()) {
        mStatus->setText(tr("Choose an opponent profile first."));
        return false;
    }
    if (mSession->report().assessed.empty()) {
        mStatus->setText(tr("No plan is applicable in this situation."));
        return false;
    }
    LearningRun::Input in;
    in.planbase = mSession->planbase();
    in.situation = mSession->situation();
    in.profile = *mSession->profile();
    if (mFromMemory->isChecked())
        in.memory = mSession->memory();
    in.options = mSession->options();
    for (QCheckBox *box : mPolicyBoxes)
        if (box->isChecked())
            in.policies.push_back(SimulationPolicy(box->property("policy").toInt()));
    in.episodes = mEpisodes->value();
    in.seed = std::uint64_t(mSeed->value());
    if (in.policies.empty()) {
        mStatus->setText(tr("Choose at least one policy."));
        return false;
    }
    if (mRun)
        mRun->deleteLater();
    mRun = new LearningRun(std::move(in), this);
    connect(mRun, &LearningRun::progress, this, [this](qint64 done, qint64 total) {
        mProgress->setValue(total ? int(done * 1000 / total) : 0);
    });
    connect(mRun, &QThread::finished, this, &LearningPanel::finished);
    mProgress->setValue(0);
    mStart->setEnabled(false);
    mCancel->setEnabled(true);
    mStatus->setText(tr("Running %1 episodes per policy against %2\u2026")
                         .arg(mRun->input().episodes)
                         .arg(mRun->input().profile.name));
    mRun->start();
    return true;
}

void LearningPanel::cancel()
{
    if (mRun)
        mRun->cancel();
}

void LearningPanel::finished()
{
    mStart->setEnabled(true);
    mCancel->setEnabled(false);
    if (!mRun)
        return;
    const auto &reports = mRun->reports();
    if (mRun->isCancelled()) {
        mStatus->setText(tr("Cancelled."));
    } else {
        QStringList lines;
        for (const SimulationReport &r : reports)
            lines << tr("%1 %2").arg(policyName(r.policy)).arg(r.successRate(), 0, 'f', 3);
        mStatus->setText(tr("Success rates: %1; the best plan's true rate is %2.")
                             .arg(lines.join(QStringLiteral(", ")))
                             .arg(reports.empty() ? 0.0 : reports.front().oracleRate, 0, 'f', 3));
        mProgress->setValue(mProgress->maximum());
    }
    mChart->setReports(reports);
    emit runFinished();
}

} // namespace sc
