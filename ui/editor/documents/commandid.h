// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace sc {

/// The ids of every undo command that merges (QUndoCommand::id()), in one
/// place: QUndoStack merges two commands whenever their ids are equal, so
/// two kinds of command sharing an id would be merged into each other.
enum class CommandId : int
{
    SetPlanbaseProperties = 1001,
    EditPlan = 1100,
    SetCondition = 1200,
    SetAction = 1300,
    MoveRobot = 1400,
    MoveBall = 1401,
};

/// What a command's id() returns: @p id while it has a merge key (one drag,
/// one stroke, one typed field), else -1, which QUndoStack never merges.
constexpr int mergeId(CommandId id, bool mergeable)
{
    return mergeable ? int(id) : -1;
}

} // namespace sc
