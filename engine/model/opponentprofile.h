// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/io/readresult.h"
#include "engine/model/action.h"
#include "engine/model/regionset.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace sc {

/// A simulated opponent (docs/formats.md, "6. Simulated opponents"): how likely each kind of
/// action is to succeed against it, by target region.
struct OpponentProfile
{
    struct Rule
    {
        ActionKind kind = ActionKind::Pass;
        std::optional<RegionSet> regions; ///< nullopt: every region
        double success = 0.5;
        /// Where the actor stands when the action starts (the passer for a
        /// pass, the dribbler or shooter); nullopt: anywhere. An extension
        /// of docs/formats.md, "6. Simulated opponents" that a profile without it never notices.
        std::optional<RegionSet> from = std::nullopt;
        bool operator==(const Rule &) const = default;
    };

    static constexpr double kDefaultSuccess = 0.5;

    QString name;
    std::vector<Rule> rules; ///< in document order

    /// The success of the first rule, in document order, whose kind is
    /// @p kind, whose regions (if any) contain @p targetRegion and whose
    /// `from` (if any) contains @p fromRegion; 0.5 when none matches. A move
    /// always succeeds (1).
    double successFor(ActionKind kind, int targetRegion, int fromRegion = 0) const;
    bool operator==(const OpponentProfile &) const = default;
};

/// A profile, or (with any error) none and the diagnostics that say why.
using OpponentReadResult = ReadResult<OpponentProfile>;

/// Reads a `*.opponent.xml` file; diagnostics name @p path.
OpponentReadResult readOpponentFile(const QString &path);
/// Reads opponent XML: `<opponent [name]>` with `<rule kind [regions]
/// success [from]/>`, kind one of dribble, pass, goalshot and success in [0, 1].
OpponentReadResult readOpponent(const QByteArray &data, const QString &fileName);
/// The profile as canonical XML, rules in their order.
QByteArray writeOpponent(const OpponentProfile &profile);

} // namespace sc
