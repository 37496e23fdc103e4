// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/action.h"
#include "engine/model/outcome.h"
#include "engine/selection/actioncontext.h"
#include "engine/selection/beta22.h"

#include <QString>

#include <memory>
#include <vector>

namespace sc {

struct Plan;
struct CompiledPlan;
class CoachMemory;

/// One use of an expert record by a plan: which record, how often (the
/// expert's value is the product of `uses` estimates). With context-aware
/// records, `context` names the context record that backs off to `key`
/// (blendedEstimate()); empty otherwise.
struct RecordUse
{
    QString key;
    int uses = 0;
    QString context;
};

/// How an outcome is counted: into the context records too (when given),
/// and with forgetting (CoachOptions::discount).
struct LearnOptions
{
    const ActionContexts *contexts = nullptr;
    double discount = 1;
};

/// One count an outcome makes in an expert's table: the record's key and
/// whether it counts a success or a failure.
struct Observation
{
    QString key;
    bool success = false;
    bool operator==(const Observation &) const = default;
};

/// An expert assesses one aspect of a plan from the outcomes it has seen
/// (paper §4.2) and learns from new outcomes. Its table lives in the coach
/// memory under name().
class Expert
{
public:
    virtual ~Expert() = default;

    virtual QString name() const = 0;
    /// The records the expert reads for @p plan; with @p contexts, one use per
    /// distinct context of the plan's actions.
    virtual std::vector<RecordUse> recordsFor(const Plan &plan, const CompiledPlan &compiled,
                                              const ActionContexts *contexts = nullptr) const = 0;
    /// The product of the Beta 2-2 modes of recordsFor() (blended with their
    /// context records when @p contexts is given); 1 when there are none.
    double assess(const Plan &plan, const CompiledPlan &compiled, const CoachMemory &memory,
                  Factors factors, const ActionContexts *contexts = nullptr) const;
    /// The estimate of one record use: the mode, or the blended estimate.
    double estimate(const RecordUse &use, const CoachMemory &memory, Factors factors) const;
    /// What @p outcome of @p plan counts into the expert's table, in order
    /// (with @p contexts, the context records too).
    virtual std::vector<Observation> observations(const Plan &plan, const Outcome &outcome,
                                                  const ActionContexts *contexts) const = 0;
    /// Counts the outcome into the expert's table: its observations(), each
    /// record discounted once, when the outcome first touches it.
    void learn(const Plan &plan, const Outcome &outcome, CoachMemory &memory,
               const LearnOptions &options = {}) const;
};

/// Dribble, Pass and Goalshot: every action of the kind shares one record,
/// keyed by the kind's name (docs/formats.md, "5. Assessment and learning"; memory format 1); with
/// context-aware records each action also has a record keyed by where it plays.
class ActionExpert final : public Expert
{
public:
    explicit ActionExpert(ActionKind kind) : mKind(kind) {}

    QString name() const override { return actionKindName(mKind); }
    ActionKind kind() const { return mKind; }
    std::vector<RecordUse> recordsFor(const Plan &plan, const CompiledPlan &compiled,
                                      const ActionContexts *contexts = nullptr) const override;
    std::vector<Observation> observations(const Plan &plan, const Outcome &outcome,
                                          const ActionContexts *contexts) const override;

private:
    ActionKind mKind;
};

/// The Standard expert rates the plan as a whole, keyed by its name.
class StandardExpert final : public Expert
{
public:
    static QString tableName() { return QStringLiteral("standard"); }
    QString name() const override { return tableName(); }
    std::vector<RecordUse> recordsFor(const Plan &plan, const CompiledPlan &compiled,
                                      const ActionContexts *contexts = nullptr) const override;
    std::vector<Observation> observations(const Plan &plan, const Outcome &outcome,
                                          const ActionContexts *contexts) const override;
};

/// The four experts of the paper, in the order the reports list them:
/// dribble, pass, goalshot, standard.
std::vector<std::unique_ptr<Expert>> makeStandardExperts();

/// Applies @p outcome to @p memory through every expert: what `coach learn`
/// and the executor both do.
void learnOutcome(const std::vector<std::unique_ptr<Expert>> &experts, const Plan &plan,
                  const Outcome &outcome, CoachMemory &memory, const LearnOptions &options = {});

} // namespace sc
