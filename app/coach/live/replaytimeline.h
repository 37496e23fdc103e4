// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "ssl/replay.h"

#include <QCommandLineOption>

namespace sc::cli {

/// The lines `coach replay` writes (docs/ssl.md, "coach replay"): one per change of the
/// command, the ball carrier, the applicable set, the plan or the step,
/// and a summary; JSON objects with their keys in the order shown there, or
/// text.
class ReplayTimeline
{
public:
    ReplayTimeline(const Planbase &planbase, bool json, Io &io)
        : mPlanbase(planbase), mJson(json), mIo(io)
    {
    }

    /// Adds "variant", "binding" and the current step's "actions" (with
    /// their targets in vision coordinates, mm) to every JSON line with a plan.
    void setDetails(bool details) { mDetails = details; }
    /// Writes a line for every merged frame, not only when the decision
    /// changes: the applicable set frame by frame, for a team's software
    /// that wants it (--every-frame).
    void setEveryFrame(bool everyFrame) { mEveryFrame = everyFrame; }
    /// Writes a line when the frame's decision differs from the last one written.
    void frame(const ssl::Frame &frame);
    void summary(const ssl::Replay &replay);

private:
    QString planName(int plan) const;
    QString details(const ssl::Frame &frame) const;
    /// How the plan ended on this frame, if it did: a JSON member or text.
    QString ended(const ssl::LiveDecision &d) const;
    QString causes(const ssl::PlanCounts &n) const;

    const Planbase &mPlanbase;
    bool mJson;
    bool mDetails = false;
    bool mEveryFrame = false;
    Io &mIo;
    std::optional<ssl::LiveDecision> mLast;
};

/// --every-frame, as `coach replay` and `coach live` take it.
QCommandLineOption everyFrameOption();

/// @p text as a JSON string literal.
QString jsonString(const QString &text);
/// Seconds with at most three decimals and at least one: 5.0, 1.016.
QString jsonSeconds(double t);

} // namespace sc::cli
