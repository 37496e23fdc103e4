// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "app/coach/command.h"

#include "engine/selection/coach.h"

#include <QJsonObject>

#include <memory>

namespace sc::cli {

/// A planbase, a situation and, optionally, a memory, loaded and ready for
/// the Coach: what `applicable`, `assess`, `pick` and `bench` share.
struct Session
{
    Situation situation;
    std::unique_ptr<Coach> coach;
    World world;
    qint64 loadMicroseconds = 0; ///< reading, validating and compiling the planbase

    /// Prints diagnostics and returns null when an input is invalid.
    static std::unique_ptr<Session> open(const QString &planbasePath, const QString &situationPath,
                                         const QString &memoryPath, Io &io,
                                         CheckOptions options = {});
    /// The JSON keys that say how a non-default selection was shown
    /// ({"selection", "samples"}); none for the paper's proportional draw,
    /// so its output stays as it was.
    void addSelectionJson(QJsonObject &object) const;
    /// ", selection thompson (probabilities from 1000 draws)" or empty.
    QString selectionText() const;

    /// {"plan", "variant" (1-based), "binding"} of an applicable plan.
    QJsonObject applicableJson(const ApplicablePlan &plan) const;
    QString planName(const ApplicablePlan &plan) const
    {
        return coach->planbase().plans[plan.plan].name;
    }
};

} // namespace sc::cli
