// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/coach/learningrun.h"

#include "engine/selection/coach.h"

namespace sc {

namespace {
constexpr int kProgressEvery = 500;
} // namespace

LearningRun::LearningRun(Input input, QObject *parent) : QThread(parent), mInput(std::move(input))
{
}

LearningRun::~LearningRun()
{
    cancel();
    wait();
}

void LearningRun::run()
{
    const qint64 total = qint64(mInput.episodes) * qint64(mInput.policies.size());
    qint64 before = 0;
    for (const SimulationPolicy policy : mInput.policies) {
        if (mCancel.load())
            break;
        // A Coach of its own: the GUI's stays untouched by the simulation.
        Coach coach(mInput.planbase);
        coach.setMemory(mInput.memory);
        coach.setOptions(mInput.options);
        Simulator simulator(coach, mInput.situation, mInput.profile);
        const auto progress = [&](int done) {
            emit this->progress(before + done, total);
            return !mCancel.load();
        };
        SimulationReport report =
            simulator.run(policy, mInput.episodes, mInput.seed, progress, kProgressEvery);
        before += mInput.episodes;
        if (report.cancelled)
            break;
        mReports.push_back(std::move(report));
    }
}

} // namespace sc
