// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/action.h"
#include "engine/model/condition.h"
#include "engine/model/field.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace sc {

/// Entry conditions of a plan; exactly one of them is a `ballcarrier`.
struct Variant
{
    std::vector<Condition> conditions; ///< in document order
    bool operator==(const Variant &) const = default;
};

/// A plan step: the conditions to enter it (none for step 1) and its actions.
struct Step
{
    /// Longest note a step may carry: a few lines on the board, not an essay.
    static constexpr qsizetype kMaxNoteLength = 280;

    std::vector<Condition> conditions; ///< in document order
    std::vector<Action> actions;       ///< in document order
    /// The coach's free text for this step, empty = none; the Coach ignores
    /// it. Last and defaulted, so that `Step{conditions, actions}` still reads.
    QString note = {};
    bool operator==(const Step &) const = default;
};

struct Plan
{
    /// Longest tag: tags are short labels shown beside the plan's name.
    static constexpr qsizetype kMaxTagLength = 32;

    QString name;
    QString description;
    std::vector<Variant> variants;
    std::vector<Step> steps;
    /// Labels for finding plans, in document order; the Coach ignores them.
    /// Last and defaulted, so that `Plan{name, description, variants, steps}` still reads.
    QStringList tags = {};
    bool operator==(const Plan &) const = default;
};

/// A planbase document: the unit that is loaded, edited and saved.
struct Planbase
{
    static constexpr int kFormat = 1;

    QString name;
    QString description;
    std::optional<Field> field; ///< as written in the document; nullopt = default
    std::vector<Plan> plans;

    Field effectiveField() const { return field.value_or(Field{}); }
    /// Index of the plan called @p name, -1 if none.
    int indexOfPlan(QStringView name) const;
    bool operator==(const Planbase &) const = default;
};

/// The tags in @p text, separated by white space (how a planbase and the
/// Inspector write them).
QStringList splitTags(QStringView text);
/// Why @p tags cannot be a plan's tags ("tag 'x' appears twice"), empty if
/// they can: every tag one word of at most Plan::kMaxTagLength characters,
/// none twice. The validator and the Inspector share it.
QString tagsProblem(const QStringList &tags);

/// Names one element of a planbase by indices (all 0-based, -1 = not
/// applicable). Diagnostics and editors refer to elements this way.
struct ElementPath
{
    int plan = -1;
    int variant = -1;
    int step = -1;
    int condition = -1;
    int action = -1;

    static ElementPath ofPlan(int p) { return {p}; }
    static ElementPath ofVariant(int p, int v) { return {p, v}; }
    static ElementPath ofStep(int p, int s) { return {p, -1, s}; }
    static ElementPath ofVariantCondition(int p, int v, int c) { return {p, v, -1, c}; }
    static ElementPath ofStepCondition(int p, int s, int c) { return {p, -1, s, c}; }
    static ElementPath ofAction(int p, int s, int a) { return {p, -1, s, -1, a}; }

    auto operator<=>(const ElementPath &) const = default;
};

} // namespace sc
