// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArrayView>
#include <QString>

#include <cstdint>
#include <optional>

namespace sc::ssl {

enum class TeamColor
{
    Yellow,
    Blue
};

/// "yellow"/"blue".
std::optional<TeamColor> parseTeamColor(QStringView text);

/// What the Coach needs of the game controller's latest Referee message.
struct RefereeState
{
    struct Team
    {
        QString name;
        std::uint32_t score = 0;
    };

    /// Referee.Command value (0 HALT, 1 STOP, 2 NORMAL_START, 3 FORCE_START, ...);
    /// a newer game controller's value is kept as it came (play stops then).
    int command = 0;
    std::uint32_t commandCounter = 0;
    int stage = 0;
    Team yellow;
    Team blue;
    /// True when blue's goal is on +x; absent when the message did not say.
    std::optional<bool> blueOnPositiveHalf;

    /// Parses one Referee message; nullopt when it does not parse or lacks
    /// the command, the stage or a team (required on the wire). A command or
    /// stage this protocol version does not name is read as its number.
    static std::optional<RefereeState> parse(QByteArrayView payload);

    /// NORMAL_START or FORCE_START: the ball is in play.
    bool isRunning() const { return command == 2 || command == 3; }
    /// The command is one the protocol names (not a newer game controller's).
    bool isKnownCommand() const;
    /// The command's name as in the protocol ("FORCE_START").
    QString commandName() const { return commandName(command); }
    static QString commandName(int command);

    const Team &team(TeamColor color) const { return color == TeamColor::Blue ? blue : yellow; }
    /// Whether @p ours defends the goal on +x (then the world is turned by 180°).
    bool ownGoalOnPositiveX(TeamColor ours) const;
};

} // namespace sc::ssl
