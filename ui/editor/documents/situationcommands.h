// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/documents/commandid.h"
#include "ui/editor/documents/situationcommand.h"

#include <optional>

namespace sc {

/// Undo commands on a situation. Each changes the document only through its
/// mutators and names robots by team and id. A move with a merge key merges
/// with the next move of the same key and robot: one drag, one undo step.

/// Moves a robot to a point; the ball carrier takes the ball along.
class MoveRobot : public SituationCommand
{
public:
    MoveRobot(SituationDocument *document, Team team, int id, const Vec2 &to, bool carryBall,
              int mergeKey = 0);
    void redo() override;
    void undo() override;
    int id() const override { return mergeId(CommandId::MoveRobot, mMergeKey != 0); }
    bool mergeWith(const QUndoCommand *other) override;
    /// A key no drag has used yet, for a drag that starts now.
    static int newMergeKey();

private:
    Team mTeam;
    Robot mBefore;
    std::optional<Vec2> mBallBefore;
    Vec2 mTo;
    bool mCarryBall;
    int mMergeKey;
};

class MoveBall : public SituationCommand
{
public:
    MoveBall(SituationDocument *document, const Vec2 &to, int mergeKey = 0);
    void redo() override;
    void undo() override;
    int id() const override { return mergeId(CommandId::MoveBall, mMergeKey != 0); }
    bool mergeWith(const QUndoCommand *other) override;

private:
    std::optional<Vec2> mBefore;
    Vec2 mTo;
    int mMergeKey;
};

/// Adds a robot, kept in id order within its team.
class AddRobot : public SituationCommand
{
public:
    AddRobot(SituationDocument *document, Team team, const Robot &robot);
    void redo() override;
    void undo() override;

private:
    Team mTeam;
    Robot mRobot;
};

/// Removes a robot; an explicit ball carrier removed falls back to the automatic rule.
class RemoveRobot : public SituationCommand
{
public:
    RemoveRobot(SituationDocument *document, Team team, int id);
    void redo() override;
    void undo() override;

private:
    Team mTeam;
    int mId;
    Robot mRobot;
    int mIndex = -1;
    std::optional<int> mCarrierBefore;
};

/// Makes an own robot the explicit ball carrier, or (nullopt) returns to the
/// automatic rule: the own robot nearest the ball within 200 mm. A new
/// carrier gets the ball at its feet (kBallOffset in front of it, towards
/// the opponent goal), so that the picture and the rule agree.
class SetBallCarrier : public SituationCommand
{
public:
    /// Ball centre to robot centre for a ball at a robot's feet (mm).
    static constexpr double kBallOffset = 110;

    SetBallCarrier(SituationDocument *document, std::optional<int> id);
    void redo() override;
    void undo() override;

private:
    std::optional<int> mBefore;
    std::optional<int> mAfter;
    std::optional<Vec2> mBallBefore;
    std::optional<Vec2> mBallAfter;
};

/// Sets the situation's game state (running play or a set piece).
class SetGameState : public SituationCommand
{
public:
    SetGameState(SituationDocument *document, GameState state);
    void redo() override { mDocument->setGameState(editKey(), mAfter); }
    void undo() override { mDocument->setGameState(editKey(), mBefore); }

private:
    GameState mBefore;
    GameState mAfter;
};

} // namespace sc
