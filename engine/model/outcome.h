// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <optional>

namespace sc {

struct Plan;

/// How one execution of a plan ended (docs/formats.md, "5. Assessment and learning"). Steps and
/// actions are 1-based, as on the command line.
struct Outcome
{
    enum class Kind
    {
        Success,
        GoalOpportunity,
        Failed,
        Aborted
    };

    Kind kind = Kind::Success;
    /// GoalOpportunity: the last step executed (0 = every step);
    /// Failed: the step that failed; Aborted: the last step completed.
    int step = 0;
    /// Failed: the action of `step` that failed.
    int action = 0;

    static Outcome success() { return {Kind::Success}; }
    static Outcome goalOpportunity(int step) { return {Kind::GoalOpportunity, step}; }
    static Outcome failed(int step, int action) { return {Kind::Failed, step, action}; }
    static Outcome aborted(int step) { return {Kind::Aborted, step}; }

    bool isSuccess() const { return kind == Kind::Success || kind == Kind::GoalOpportunity; }
    /// "success", "goal-opportunity", "failed", "aborted".
    static QString kindName(Kind kind);
    static std::optional<Kind> parseKind(QStringView text);

    /// Why the outcome cannot belong to @p plan (a step or action out of
    /// range), or an empty string when it can.
    QString problemWith(const Plan &plan) const;

    bool operator==(const Outcome &) const = default;
};

} // namespace sc
