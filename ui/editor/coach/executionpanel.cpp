// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/executionpanel.h"

#include "ui/editor/coach/coachsession.h"
#include "ui/render/scene/planwording.h"

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVariantAnimation>
#include <QVBoxLayout>

namespace sc {

namespace {

QString outcomeText(const Outcome &o)
{
    switch (o.kind) {
    case Outcome::Kind::Success:
        return ExecutionPanel::tr("success");
    case Outcome::Kind::GoalOpportunity:
        return ExecutionPanel::tr("goal opportunity at step %1").arg(o.step);
    case Outcome::Kind::Failed:
        return ExecutionPanel::tr("failed at step %1, action %2").arg(o.step).arg(o.action);
    case Outcome::Kind::Aborted:
        return ExecutionPanel::tr("aborted after step %1").arg(o.step);
    }
    return {};
}

QSpinBox *smallSpin(int min, int max, int value, const QString &name)
{
    auto *box = new QSpinBox;
    box->setRange(min, max);
    box->setValue(value);
    box->setObjectName(name);
    return box;
}

} // namespace

ExecutionPanel::ExecutionPanel(CoachSession *session, QWidget *parent)
    : QWidget(parent), mSession(session)
{
    mPlayback = new QVariantAnimation(this);
    mPlayback->setEasingCurve(QEasingCurve::Linear);
    connect(mPlayback, &QVariantAnimation::valueChanged, this, [this](const QVariant &v) {
        // The planbase may have been edited under a running playback.
        const int steps = stepCount();
        if (steps == 0) {
            stopPlayback();
            return;
        }
        const double t = std::clamp(v.toDouble(), 0.0, double(steps));
        const int step = std::min(steps, int(t) + 1);
        const Plan &plan = mSession->planbase().plans[std::size_t(mPlan)];
        mStatus->setText(tr("Step %1 of %2: %3")
                             .arg(step)
                             .arg(steps)
                             .arg(planwording::actions(plan.steps[std::size_t(step - 1)].actions)));
        emit playbackTime(t);
    });

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(buildPickRow());
    mPickLabel = new QLabel(tr("Pick draws a plan as the Coach would, with the seed shown."));
    mPickLabel->setObjectName(QStringLiteral("pickLabel"));
    mPickLabel->setWordWrap(true);
    mPickLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    mPickLabel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(mPickLabel);
    layout->addWidget(buildOutcomeRow());
    mStatus = new QLabel;
    mStatus->setObjectName(QStringLiteral("executionStatus"));
    mStatus->setWordWrap(true);
    mStatus->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(mStatus);
    connect(mSession, &CoachSession::reportChanged, this, &ExecutionPanel::updateEnabled);
    connect(mSession, &CoachSession::profileChanged, this, &ExecutionPanel::updateEnabled);
    updateEnabled();
}

QWidget *ExecutionPanel::buildPickRow()
{
    auto *row = new QWidget;
    auto *h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto *pickButton = new QPushButton(tr("Pick"));
    pickButton->setObjectName(QStringLiteral("pickButton"));
    pickButton->setToolTip(tr("Draw one applicable plan in proportion to its probability"));
    connect(pickButton, &QPushButton::clicked, this, &ExecutionPanel::pick);
    mSeed = smallSpin(0, std::numeric_limits<int>::max(), 1, QStringLiteral("seedBox"));
    mSeed->setPrefix(tr("seed "));
    mExecute = new QPushButton(tr("\u25b6 Execute"));
    mExecute->setObjectName(QStringLiteral("executeButton"));
    mExecute->setToolTip(tr("Play the selected plan step by step on the field"));
    connect(mExecute, &QPushButton::clicked, this, &ExecutionPanel::execute);
    h->addWidget(pickButton);
    h->addWidget(mSeed);
    h->addStretch(1);
    h->addWidget(mExecute);
    return row;
}

QWidget *ExecutionPanel::buildOutcomeRow()
{
    auto *box = new QWidget;
    auto *grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    auto button = [this](const QString &text, const QString &name, auto slot) {
        auto *b = new QPushButton(text);
        b->setObjectName(name);
        connect(b, &QPushButton::clicked, this, slot);
        mOutcomeButtons << b;
        return b;
    };
    // Three columns, so that the panel fits the side dock.
    grid->addWidget(new QLabel(tr("How did it go?")), 0, 0, 1, 3);
    grid->addWidget(button(tr("Success"), QStringLiteral("successButton"),
                           [this] { markOutcome(Outcome::success()); }),
                    1, 0);
    grid->addWidget(button(tr("Goal chance"), QStringLiteral("goalOpportunityButton"),
                           [this] { markOutcome(Outcome::goalOpportunity(0)); }),
                    1, 1);
    grid->addWidget(button(tr("By opponent"), QStringLiteral("decideButton"),
                           &ExecutionPanel::decideByOpponent),
                    1, 2);
    mFailedStep = smallSpin(1, 99, 1, QStringLiteral("failedStepBox"));
    mFailedStep->setPrefix(tr("step "));
    mFailedAction = smallSpin(1, 99, 1, QStringLiteral("failedActionBox"));
    mFailedAction->setPrefix(tr("action "));
    grid->addWidget(
        button(
            tr("Failed at"), QStringLiteral("failedButton"),
            [this] { markOutcome(Outcome::failed(mFailedStep->value(), mFailedAction->value())); }),
        2, 0);
    grid->addWidget(mFailedStep, 2, 1);
    grid->addWidget(mFailedAction, 2, 2);
    mAbortedStep = smallSpin(0, 99, 1, QStringLiteral("abortedStepBox"));
    mAbortedStep->setPrefix(tr("after step "));
    grid->addWidget(button(tr("Aborted"), QStringLiteral("abortedButton"),
                           [this] { markOutcome(Outcome::aborted(mAbortedStep->value())); }),
                    3, 0);
    grid->addWidget(mAbortedStep, 3, 1, 1, 2);
    mEpisodes = smallSpin(1, 1000000, 100, QStringLiteral("episodesBox"));
    mEpisodes->setSuffix(tr(" episodes"));
    grid->addWidget(
        button(tr("Run"), QStringLiteral("runEpisodesButton"), &ExecutionPanel::runEpisodes), 4, 0);
    grid->addWidget(mEpisodes, 4, 1, 1, 2);
    for (QPushButton *b : mOutcomeButtons)
        b->setToolTip(b->objectName() == QLatin1String("goalOpportunityButton")
                          ? tr("The plan stopped because a chance to score arose")
                          : QString());
    return box;
}

void ExecutionPanel::setPlan(int plan)
{
    if (plan == mPlan)
        return;
    stopPlayback();
    mPlan = plan;
    const int steps = stepCount();
    mFailedStep->setMaximum(std::max(1, steps));
    mAbortedStep->setMaximum(std::max(0, steps));
    updateEnabled();
}

int ExecutionPanel::stepCount() const
{
    const auto &plans = mSession->planbase().plans;
    return mPlan >= 0 && mPlan < int(plans.size()) ? int(plans[std::size_t(mPlan)].steps.size())
                                                   : 0;
}

void ExecutionPanel::updateEnabled()
{
    const auto &rows = mSession->report().rows;
    const bool applicable = mPlan >= 0 && mPlan < int(rows.size()) &&
                            rows[std::size_t(mPlan)].group == CoachSession::Group::Applicable;
    mExecute->setEnabled(applicable);
    for (QPushButton *b : mOutcomeButtons) {
        const bool needsProfile = b->objectName() == QLatin1String("decideButton") ||
                                  b->objectName() == QLatin1String("runEpisodesButton");
        const bool ok = b->objectName() == QLatin1String("runEpisodesButton")
                            ? !mSession->report().assessed.empty()
                            : applicable;
        b->setEnabled(ok && (!needsProfile || mSession->profile().has_value()));
    }
}

void ExecutionPanel::pick()
{
    const CoachSession::Pick p = mSession->pick(std::uint64_t(mSeed->value()));
    const auto &assessed = mSession->report().assessed;
    if (p.assessment < 0) {
        mPickLabel->setText(tr("Seed %1: no plan is applicable here.").arg(p.seed));
        return;
    }
    if (p.u < 0) { // Thompson or greedy: no single number decides
        const int plan = assessed[std::size_t(p.assessment)].applicable.plan;
        mPickLabel->setText(
            tr("Seed %1: %2 → <b>%3</b> (chance %4)")
                .arg(p.seed)
                .arg(mSession->options().selection == SelectionRule::Thompson
                         ? tr("one Thompson draw")
                         : tr("the best score"))
                .arg(mSession->planbase().plans[std::size_t(plan)].name.toHtmlEscaped())
                .arg(assessed[std::size_t(p.assessment)].probability, 0, 'f', 3));
        mSeed->setValue(mSeed->value() + 1);
        emit picked(plan);
        return;
    }
    // Every plan's interval of [0, 1): the draw lands where u falls.
    QStringList intervals;
    double low = 0;
    for (int i = 0; i < int(assessed.size()); ++i) {
        const double high = low + assessed[std::size_t(i)].probability;
        const QString name =
            mSession->planbase().plans[std::size_t(assessed[std::size_t(i)].applicable.plan)].name;
        const QString text = QStringLiteral("%1 [%2, %3)")
                                 .arg(name.toHtmlEscaped())
                                 .arg(low, 0, 'f', 3)
                                 .arg(high, 0, 'f', 3);
        intervals << (i == p.assessment ? QStringLiteral("<b>%1</b>").arg(text) : text);
        low = high;
    }
    const int plan = assessed[std::size_t(p.assessment)].applicable.plan;
    mPickLabel->setText(tr("Seed %1: u = %2 \u2192 <b>%3</b><br>%4")
                            .arg(p.seed)
                            .arg(p.u, 0, 'f', 4)
                            .arg(mSession->planbase().plans[std::size_t(plan)].name.toHtmlEscaped())
                            .arg(intervals.join(QStringLiteral(" \u00b7 "))));
    mSeed->setValue(mSeed->value() + 1);
    emit picked(plan);
}

void ExecutionPanel::execute()
{
    const int steps = stepCount();
    if (steps == 0 || !mExecute->isEnabled())
        return;
    mPlayback->stop();
    mPlayback->setStartValue(0.0);
    mPlayback->setEndValue(double(steps));
    mPlayback->setDuration(int(steps * mSecondsPerStep * 1000));
    mPlayback->start();
}

void ExecutionPanel::stopPlayback()
{
    if (mPlayback->state() != QAbstractAnimation::Stopped)
        mPlayback->stop();
    emit playbackStopped();
}

void ExecutionPanel::markOutcome(const Outcome &outcome)
{
    const auto &plans = mSession->planbase().plans;
    if (mPlan < 0 || mPlan >= int(plans.size()))
        return;
    const QString problem = outcome.problemWith(plans[std::size_t(mPlan)]);
    if (!problem.isEmpty()) {
        mStatus->setText(tr("Not learnt: %1").arg(problem));
        return;
    }
    stopPlayback();
    mSession->learn(mPlan, outcome);
    mStatus->setText(
        tr("Learnt: %1 %2.").arg(plans[std::size_t(mPlan)].name, outcomeText(outcome)));
}

void ExecutionPanel::decideByOpponent()
{
    const std::uint64_t seed = std::uint64_t(mSeed->value());
    const std::optional<Outcome> outcome = mSession->decide(mPlan, seed);
    if (!outcome)
        return;
    mSeed->setValue(mSeed->value() + 1);
    markOutcome(*outcome);
}

void ExecutionPanel::runEpisodes()
{
    const SimulationReport r =
        mSession->runEpisodes(mEpisodes->value(), std::uint64_t(mSeed->value()));
    mSeed->setValue(mSeed->value() + 1);
    mStatus->setText(tr("%1 of %2 episodes succeeded (%3); the best plan's true rate is %4.")
                         .arg(r.successes)
                         .arg(r.episodes)
                         .arg(r.successRate(), 0, 'f', 3)
                         .arg(r.oracleRate, 0, 'f', 3));
}

} // namespace sc
