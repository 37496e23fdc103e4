// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/physicsrun.h"

#include "engine/execution/simulator.h"
#include "sim/episode/recorder.h"

#include <memory>

namespace sc {

PhysicsRun::PhysicsRun(Input input, QObject *parent) : QThread(parent), mInput(std::move(input)) {}

PhysicsRun::~PhysicsRun()
{
    cancel();
    wait();
}

void PhysicsRun::run()
{
    execute();
}

void PhysicsRun::execute()
{
    Coach probe(mInput.planbase);
    probe.setOptions(mInput.options);
    const Simulator applicable(probe, mInput.situation,
                               mInput.opponent.value_or(OpponentProfile{}));
    std::vector<int> plans = mInput.plans;
    if (plans.empty())
        for (const ApplicablePlan &a : applicable.applicable())
            plans.push_back(a.plan);
    const qint64 total = qint64(plans.size()) * mInput.episodes;

    std::unique_ptr<sim::Recorder> recorder;
    if (!mInput.logPath.isEmpty()) {
        recorder = std::make_unique<sim::Recorder>();
        const Field field = mInput.situation.field.value_or(mInput.planbase.effectiveField());
        if (!recorder->open(mInput.logPath, field, &mError))
            recorder.reset();
    }
    // The frames seen by the engine, as the board draws them.
    const sim::Episode viewer(probe, mInput.situation,
                              mInput.opponent ? &*mInput.opponent : nullptr, {});
    const sim::FrameSink sink = [&](const sim::WorldView &view) {
        if (recorder)
            recorder->frame(view);
        if (mInput.keepFrames) {
            mFrames.push_back(view);
            mSituations.push_back(viewer.situationOf(view));
        }
    };
    mOnStart = [&] {
        if (recorder)
            recorder->startEpisode();
    };
    mOnEnd = [&] {
        if (recorder)
            recorder->endEpisode();
    };
    qint64 before = 0;
    for (const int plan : plans) {
        // A Coach of its own per plan, as `coach play --plan` starts afresh.
        Coach coach(mInput.planbase);
        coach.setOptions(mInput.options);
        if (!playPlan(coach, plan, before, total, sink))
            break;
        before += mInput.episodes;
    }
    mOnStart = mOnEnd = nullptr;
    if (recorder)
        mRecorded = recorder->close(&mError);
}

bool PhysicsRun::playPlan(Coach &coach, int plan, qint64 before, qint64 total,
                          const sim::FrameSink &sink)
{
    Simulator simulator(coach, mInput.situation, mInput.opponent.value_or(OpponentProfile{}));
    int only = -1;
    for (int i = 0; i < int(simulator.applicable().size()); ++i)
        if (simulator.applicable()[std::size_t(i)].plan == plan)
            only = i;
    if (only < 0) {
        mError = tr("Plan %1 is not applicable in the situation.").arg(plan + 1);
        return true;
    }
    sim::EpisodeSource source(coach, mInput.situation, mInput.opponent, sim::EpisodeOptions{});
    source.onStart = mOnStart;
    source.onFrame = sink;
    source.onEnd = [this](const sim::PlayedEpisode &p) {
        mOnEnd();
        mPlayed.push_back(p);
    };
    simulator.setOutcomeSource(source.sourceFor(simulator));
    simulator.setOnlyPlan(only);
    const auto progress = [&](int done) {
        emit this->progress(before + done, total);
        return !mCancel.load();
    };
    simulator.run(SimulationPolicy::Coach, mInput.episodes, mInput.seed, progress, 1);
    return !mCancel.load();
}

} // namespace sc
