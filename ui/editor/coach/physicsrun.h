// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/opponentprofile.h"
#include "engine/model/planbase.h"
#include "engine/model/situation.h"
#include "engine/selection/coach.h"
#include "sim/episode/episodesource.h"

#include <QString>
#include <QThread>

#include <atomic>
#include <optional>
#include <vector>

namespace sc {

/// Plans played in physics from one situation, `coach play --plan P
/// --episodes N --seed S` for each plan asked (same seeds, so the same
/// episodes as the CLI), recorded into an SSL log for Live mode. Runs in a
/// thread of its own (start()) for Run N, or at once (execute()) for the
/// single episode of Play in physics, whose frames it keeps for the board.
/// Everything it needs is copied in; results are read after it finished.
class PhysicsRun : public QThread
{
    Q_OBJECT
public:
    struct Input
    {
        Planbase planbase; ///< must be valid
        Situation situation;
        std::optional<OpponentProfile> opponent; ///< its defence; nullopt: the default one
        CoachOptions options;
        std::vector<int> plans; ///< planbase indices of applicable plans; empty: all applicable
        int episodes = 100;     ///< per plan
        std::uint64_t seed = 1;
        QString logPath; ///< where to record the episodes; empty: nothing recorded
        bool keepFrames = false;
    };

    explicit PhysicsRun(Input input, QObject *parent = nullptr);
    ~PhysicsRun() override;

    /// Plays everything in the calling thread (run() calls it too).
    void execute();
    /// Asks the run to stop after the episode under way.
    void cancel() { mCancel.store(true); }
    bool isCancelled() const { return mCancel.load(); }
    const Input &input() const { return mInput; }

    /// Every episode played, plan after plan.
    const std::vector<sim::PlayedEpisode> &played() const { return mPlayed; }
    /// With keepFrames: every frame of the episodes and what the engine saw in it.
    const std::vector<sim::WorldView> &frames() const { return mFrames; }
    const std::vector<Situation> &frameSituations() const { return mSituations; }
    /// Why nothing or not everything was played or recorded; empty when all went well.
    const QString &error() const { return mError; }
    /// Whether the log at Input::logPath was written completely.
    bool recorded() const { return mRecorded; }

signals:
    /// @p done of @p total episodes played, over all plans.
    void progress(qint64 done, qint64 total);

protected:
    void run() override;

private:
    bool playPlan(Coach &coach, int plan, qint64 before, qint64 total, const sim::FrameSink &sink);

    Input mInput;
    std::atomic<bool> mCancel{false};
    std::vector<sim::PlayedEpisode> mPlayed;
    std::vector<sim::WorldView> mFrames;
    std::vector<Situation> mSituations;
    QString mError;
    bool mRecorded = false;
    std::function<void()> mOnStart, mOnEnd; ///< the recorder's, when recording
};

} // namespace sc
