// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/execution/simulator.h"
#include "engine/model/opponentprofile.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "engine/selection/memory.h"

#include <QThread>

#include <atomic>
#include <vector>

namespace sc {

/// Simulated episodes of several policies against one opponent profile
/// (`coach simulate` semantics, one Simulator per policy with the same
/// seed), in a thread of its own so that the window stays responsive.
/// Everything it needs is copied in; results are read after finished().
class LearningRun : public QThread
{
    Q_OBJECT
public:
    struct Input
    {
        Planbase planbase; ///< must be valid
        Situation situation;
        OpponentProfile profile;
        CoachMemory memory;   ///< what the coach policy starts from
        CoachOptions options; ///< the coach policy's: factors, selection, context, discount
        std::vector<SimulationPolicy> policies;
        int episodes = 500;
        std::uint64_t seed = 1;
    };

    explicit LearningRun(Input input, QObject *parent = nullptr);
    ~LearningRun() override;

    /// Asks the run to stop at its next progress check (every 500 episodes).
    void cancel() { mCancel.store(true); }
    bool isCancelled() const { return mCancel.load(); }
    /// One report per policy run (fewer when cancelled), in Input order.
    const std::vector<SimulationReport> &reports() const { return mReports; }
    const Input &input() const { return mInput; }

signals:
    /// @p done of @p total episodes played, over all policies.
    void progress(qint64 done, qint64 total);

protected:
    void run() override;

private:
    Input mInput;
    std::atomic<bool> mCancel{false};
    std::vector<SimulationReport> mReports;
};

} // namespace sc
