// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/coachsession.h"

#include "engine/io/memoryio.h"
#include "engine/io/planbasevalidator.h"

#include <QElapsedTimer>

#include <algorithm>

namespace sc {

CoachSession::CoachSession(QObject *parent) : QObject(parent) {}

CoachSession::~CoachSession() = default;

void CoachSession::setPlanbase(const Planbase &planbase)
{
    mPlanbase = planbase;
    mCycle.reset();
    mCoach.reset();
    if (validatePlanbase(mPlanbase).empty()) {
        mCoach = std::make_unique<Coach>(mPlanbase, mCheckOptions);
        mCoach->setMemory(mMemory);
        mCoach->setOptions(mOptions);
        mCycle = std::make_unique<SelectionCycle>(*mCoach);
    }
    refresh();
}

void CoachSession::setCheckOptions(CheckOptions options)
{
    mCheckOptions = options;
    setPlanbase(Planbase(mPlanbase));
}

void CoachSession::setSituation(const Situation &situation)
{
    mSituation = situation;
    refresh();
}

void CoachSession::setMemory(CoachMemory memory)
{
    mMemory = std::move(memory);
    mMemoryModified = true;
    if (mCoach)
        mCoach->setMemory(mMemory);
    emit memoryChanged();
    refresh();
}

void CoachSession::setFactors(Factors factors)
{
    CoachOptions o = mOptions;
    o.factors = factors;
    setOptions(o);
}

void CoachSession::setOptions(const CoachOptions &options)
{
    mOptions = options;
    if (mCoach)
        mCoach->setOptions(options);
    refresh();
}

void CoachSession::setOpponentName(const QString &name)
{
    mOpponentName = name;
}

bool CoachSession::loadMemory(const QString &fileName, QString *error)
{
    MemorySync sync(fileName);
    MemoryReadResult r = sync.load();
    if (!r.value) {
        if (error) {
            QStringList lines;
            for (const Diagnostic &d : r.diagnostics)
                lines << d.toString();
            *error = lines.join(QLatin1Char('\n'));
        }
        return false;
    }
    mMemorySync = std::move(sync);
    setMemory(std::move(*r.value));
    mMemoryModified = false;
    return true;
}

bool CoachSession::saveMemory(const QString &fileName, QString *error)
{
    // Into a file not loaded here, nothing of it was seen: all of this
    // memory is new to it and adds to what it holds.
    MemorySync sync = fileName == mMemorySync.path() ? mMemorySync : MemorySync(fileName);
    CoachMemory merged = mMemory;
    if (!sync.save(merged, error))
        return false;
    mMemorySync = std::move(sync);
    setMemory(std::move(merged)); // with what the other writers learnt meanwhile
    mMemoryModified = false;
    return true;
}

void CoachSession::setProfile(std::optional<OpponentProfile> profile)
{
    mProfile = std::move(profile);
    emit profileChanged();
}

CoachSession::Pick CoachSession::pick(std::uint64_t seed) const
{
    Pick p;
    p.seed = seed;
    // The proportional rule takes one number: the one shown.
    p.u = !mCoach || mOptions.selection == SelectionRule::Proportional ? Rng(seed).uniform() : -1;
    if (!mCoach)
        return p;
    Rng rng(seed);
    p.assessment = mCycle->choose(rng); // as `coach pick --seed`
    return p;
}

std::optional<Outcome> CoachSession::decide(int plan, std::uint64_t seed)
{
    if (!mCoach || !mProfile)
        return std::nullopt;
    const Simulator simulator(*mCoach, mSituation, *mProfile);
    const auto &applicable = simulator.applicable();
    for (int i = 0; i < int(applicable.size()); ++i) {
        if (applicable[std::size_t(i)].plan == plan) {
            Rng rng(seed);
            return simulator.play(i, rng);
        }
    }
    return std::nullopt;
}

SimulationReport CoachSession::runEpisodes(int episodes, std::uint64_t seed)
{
    if (!mCoach || !mProfile)
        return {};
    Simulator simulator(*mCoach, mSituation, *mProfile);
    SimulationReport report = simulator.run(SimulationPolicy::Coach, episodes, seed);
    mMemory = mCoach->memory();
    mMemoryModified = true;
    emit memoryChanged();
    refresh();
    emit learned();
    return report;
}

void CoachSession::learn(int plan, const Outcome &outcome)
{
    if (!mCoach || plan < 0 || plan >= int(mPlanbase.plans.size()))
        return;
    const auto &assessed = mReport.assessed;
    const auto a = std::find_if(assessed.begin(), assessed.end(), [plan](const PlanAssessment &x) {
        return x.applicable.plan == plan;
    });
    if (a != assessed.end())
        mCoach->learn(a->applicable, outcome); // where its actions played: context records
    else
        mCoach->learn(plan, outcome);
    mMemory = mCoach->memory();
    mMemoryModified = true;
    emit memoryChanged();
    refresh();
    emit learned();
}

void CoachSession::setSituation(const Situation &situation, std::optional<LiveState> live)
{
    mLive = std::move(live);
    setSituation(situation);
}

void CoachSession::refresh()
{
    Report r;
    r.valid = mCoach != nullptr;
    if (mLive) {
        r.idle = mLive->idle;
        r.underWay = mLive->plan;
        r.underWayStep = mLive->step;
    }
    const int carrier = mSituation.ballCarrierIndex();
    r.ballCarrierId = carrier >= 0 ? mSituation.own[std::size_t(carrier)].id : -1;
    r.explicitCarrier = mSituation.ballCarrierId.has_value();
    if (!mCoach) {
        mReport = std::move(r);
        emit reportChanged();
        return;
    }
    if (!r.idle.isEmpty()) {
        // The live Coach idles: nothing applies, whatever the robots show.
        r.rows.resize(mPlanbase.plans.size());
        for (int p = 0; p < int(r.rows.size()); ++p)
            r.rows[std::size_t(p)].plan = p;
        mReport = std::move(r);
        emit reportChanged();
        return;
    }
    QElapsedTimer timer;
    timer.start();
    CheckStats stats;
    mCycle->find(mSituation, &stats);
    mCycle->assess();
    const World &world = mCycle->world();
    const std::vector<int> &possible = mCoach->possiblyApplicable(world);
    const std::vector<PlanExplanation> why =
        explainNotApplicable(*mCoach, world, mCycle->applicable());
    r.assessed = mCycle->assessed();
    mCoach->estimateSelection(r.assessed); // the rule's chances; the paper's: unchanged

    const int plans = int(mPlanbase.plans.size());
    r.rows.resize(std::size_t(plans));
    for (int p = 0; p < plans; ++p)
        r.rows[std::size_t(p)].plan = p;
    for (int p : possible)
        r.rows[std::size_t(p)].group = Group::NotConsistent;
    for (int i = 0; i < int(r.assessed.size()); ++i) {
        PlanRow &row = r.rows[std::size_t(r.assessed[std::size_t(i)].applicable.plan)];
        row.group = Group::Applicable;
        row.assessment = i;
        row.binding = mCoach->bindingOf(r.assessed[std::size_t(i)].applicable, world);
    }
    for (const PlanExplanation &e : why)
        r.rows[std::size_t(e.plan)].why = e;
    for (int p : stats.exhaustedPlans)
        r.rows[std::size_t(p)].budgetExhausted = true;
    r.engineNanoseconds = timer.nsecsElapsed();
    mReport = std::move(r);
    emit reportChanged();
}

} // namespace sc
