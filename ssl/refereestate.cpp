// SPDX-License-Identifier: GPL-3.0-or-later
#include "ssl/refereestate.h"

#include "ssl_referee.pb.h"

namespace sc::ssl {

std::optional<TeamColor> parseTeamColor(QStringView text)
{
    if (text == u"yellow")
        return TeamColor::Yellow;
    if (text == u"blue")
        return TeamColor::Blue;
    return std::nullopt;
}

namespace {

/// An enum field of @p message: its value when set, else a value this
/// version does not name (proto2 keeps it among the unknown fields).
std::optional<int> enumField(const referee::Referee &message, bool has, int value, int number)
{
    if (has)
        return value;
    std::optional<int> unknown;
    const auto &fields = message.GetReflection()->GetUnknownFields(message);
    for (int i = 0; i < fields.field_count(); ++i) {
        const auto &f = fields.field(i);
        if (f.number() == number && f.type() == google::protobuf::UnknownField::TYPE_VARINT)
            unknown = int(std::int32_t(f.varint())); // the last one wins, as for a known value
    }
    return unknown;
}

} // namespace

std::optional<RefereeState> RefereeState::parse(QByteArrayView payload)
{
    // One message object per thread, reused: parsing allocates nothing new
    // once it has grown to the size of a typical message.
    thread_local referee::Referee message;
    if (!message.ParseFromArray(payload.data(), int(payload.size())) || !message.has_yellow() ||
        !message.has_blue())
        return std::nullopt;
    const std::optional<int> command = enumField(message, message.has_command(), message.command(),
                                                 referee::Referee::kCommandFieldNumber);
    const std::optional<int> stage = enumField(message, message.has_stage(), message.stage(),
                                               referee::Referee::kStageFieldNumber);
    if (!command || !stage)
        return std::nullopt;
    RefereeState s;
    s.command = *command;
    s.commandCounter = message.command_counter();
    s.stage = *stage;
    s.yellow = {QString::fromStdString(message.yellow().name()), message.yellow().score()};
    s.blue = {QString::fromStdString(message.blue().name()), message.blue().score()};
    if (message.has_blue_team_on_positive_half())
        s.blueOnPositiveHalf = message.blue_team_on_positive_half();
    return s;
}

bool RefereeState::isKnownCommand() const
{
    return referee::Referee::Command_IsValid(command);
}

QString RefereeState::commandName(int command)
{
    if (!referee::Referee::Command_IsValid(command))
        return QString::number(command);
    return QString::fromStdString(
        referee::Referee::Command_Name(referee::Referee::Command(command)));
}

bool RefereeState::ownGoalOnPositiveX(TeamColor ours) const
{
    // Without the field both teams are taken to keep the side they were
    // drawn on: our goal at -x.
    if (!blueOnPositiveHalf)
        return false;
    return ours == TeamColor::Blue ? *blueOnPositiveHalf : !*blueOnPositiveHalf;
}

} // namespace sc::ssl
