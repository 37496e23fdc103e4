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

    /// What a simulated defender does (docs/formats.md, "Simulated
    /// opponents: behaviours"); the physics simulator's sim/defence plays it.
    enum class Role
    {
        Keeper, ///< on its goal line between ball and goal centre; goes for shots
        Mark,   ///< goal side of one attacker
        Zone,   ///< holds regions, steps into pass lines through them
        Press,  ///< runs at the ball carrier
        Stand   ///< holds its place
    };
    /// One robot's behaviour; unset numbers take the role's documented default.
    struct Behaviour
    {
        Role role = Role::Stand;
        std::optional<double> speed;    ///< mm/s, the speed limit
        std::optional<double> reaction; ///< s the robot sees the world late by
        std::optional<double>
            distance;              ///< mm: keeper off its line, marker and presser off the attacker
        std::optional<int> target; ///< mark: the attacker's robot id; nullopt: by rule
        std::optional<RegionSet> regions; ///< zone: the regions it holds (required for a zone)
        bool operator==(const Behaviour &) const = default;
    };
    /// `<robot id behaviour .../>`: a behaviour for one robot by its id.
    struct RobotBehaviour
    {
        int id = 0;
        Behaviour behaviour;
        bool operator==(const RobotBehaviour &) const = default;
    };
    /// `<assign behaviour [count] .../>`: a behaviour for the @c count robots
    /// the role's rule picks among those not yet given one.
    struct AssignRule
    {
        Behaviour behaviour;
        int count = 1;
        bool operator==(const AssignRule &) const = default;
    };
    /// The `<defence>` element: robots by id first, then the rules in
    /// document order, then `others` for the rest.
    struct Defence
    {
        std::vector<RobotBehaviour> robots; ///< in document order, ids distinct
        std::vector<AssignRule> rules;      ///< in document order
        std::optional<Behaviour> others;    ///< nullopt: stand
        bool operator==(const Defence &) const = default;
    };
    static constexpr int kMaxRobotId = 15;       ///< SSL robot ids are 0..15
    static constexpr double kMaxSpeed = 10000;   ///< mm/s
    static constexpr double kMaxReaction = 2;    ///< s
    static constexpr double kMaxDistance = 5000; ///< mm

    QString name;
    std::vector<Rule> rules; ///< in document order
    /// Behaviours of the simulated defenders; nullopt (no `<defence>`):
    /// the robot nearest its own goal inside its penalty area keeps goal,
    /// the others stand.
    std::optional<Defence> defence;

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
/// The name of a role in files: keeper, mark, zone, press, stand.
QString roleName(OpponentProfile::Role role);
/// The profile as canonical XML, rules in their order.
QByteArray writeOpponent(const OpponentProfile &profile);

} // namespace sc
