// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/situationcommands.h"

#include <QCoreApplication>

#include <tuple>

namespace sc {

namespace {
QString teamWord(Team team)
{
    return team == Team::Own ? QCoreApplication::translate("sc::SituationCommands", "robot")
                             : QCoreApplication::translate("sc::SituationCommands", "opponent");
}
} // namespace

MoveRobot::MoveRobot(SituationDocument *document, Team team, int id, const Vec2 &to, bool carryBall,
                     int mergeKey)
    : SituationCommand(document), mTeam(team), mBallBefore(document->situation().ball), mTo(to),
      mCarryBall(carryBall && mBallBefore), mMergeKey(mergeKey)
{
    if (const Robot *robot = document->robot(team, id))
        mBefore = *robot;
    mBefore.id = id;
    setText(QCoreApplication::translate("sc::SituationCommands", "Move %1 %2")
                .arg(teamWord(team))
                .arg(id));
}

int MoveRobot::newMergeKey()
{
    static int next = 0;
    return ++next;
}

void MoveRobot::redo()
{
    SituationDocument::Batch batch(mDocument);
    mDocument->setRobotPosition(editKey(), mTeam, mBefore.id, mTo);
    if (mCarryBall)
        mDocument->setBall(editKey(), *mBallBefore + (mTo - mBefore.position));
}

void MoveRobot::undo()
{
    SituationDocument::Batch batch(mDocument);
    mDocument->setRobot(editKey(), mTeam, mBefore);
    if (mCarryBall)
        mDocument->setBall(editKey(), mBallBefore);
}

bool MoveRobot::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const MoveRobot *>(other);
    if (next->mMergeKey != mMergeKey || next->mTeam != mTeam || next->mBefore.id != mBefore.id)
        return false;
    mTo = next->mTo;
    // Back where it started (Esc): the stack drops the drag as if it never was.
    setObsolete(mTo == mBefore.position && mBefore.givenRegion == 0);
    return true;
}

MoveBall::MoveBall(SituationDocument *document, const Vec2 &to, int mergeKey)
    : SituationCommand(document), mBefore(document->situation().ball), mTo(to), mMergeKey(mergeKey)
{
    setText(QCoreApplication::translate("sc::SituationCommands", "Move the ball"));
}

void MoveBall::redo()
{
    mDocument->setBall(editKey(), mTo);
}

void MoveBall::undo()
{
    mDocument->setBall(editKey(), mBefore);
}

bool MoveBall::mergeWith(const QUndoCommand *other)
{
    const auto *next = static_cast<const MoveBall *>(other);
    if (next->mMergeKey != mMergeKey)
        return false;
    mTo = next->mTo;
    setObsolete(mBefore == mTo);
    return true;
}

AddRobot::AddRobot(SituationDocument *document, Team team, const Robot &robot)
    : SituationCommand(document), mTeam(team), mRobot(robot)
{
    setText(QCoreApplication::translate("sc::SituationCommands", "Add %1 %2")
                .arg(teamWord(team))
                .arg(robot.id));
}

void AddRobot::redo()
{
    const auto &list = mDocument->robots(mTeam);
    int index = 0;
    while (index < int(list.size()) && list[std::size_t(index)].id < mRobot.id)
        ++index;
    mDocument->addRobot(editKey(), mTeam, mRobot, index);
}

void AddRobot::undo()
{
    mDocument->removeRobot(editKey(), mTeam, mRobot.id);
}

RemoveRobot::RemoveRobot(SituationDocument *document, Team team, int id)
    : SituationCommand(document), mTeam(team), mId(id)
{
    setText(QCoreApplication::translate("sc::SituationCommands", "Delete %1 %2")
                .arg(teamWord(team))
                .arg(id));
}

void RemoveRobot::redo()
{
    SituationDocument::Batch batch(mDocument);
    mCarrierBefore = mDocument->situation().ballCarrierId;
    std::tie(mRobot, mIndex) = mDocument->removeRobot(editKey(), mTeam, mId);
    if (mTeam == Team::Own && mCarrierBefore == mId)
        mDocument->setBallCarrier(editKey(), std::nullopt);
}

void RemoveRobot::undo()
{
    if (mIndex < 0)
        return;
    SituationDocument::Batch batch(mDocument);
    mDocument->addRobot(editKey(), mTeam, mRobot, mIndex);
    if (mDocument->situation().ballCarrierId != mCarrierBefore)
        mDocument->setBallCarrier(editKey(), mCarrierBefore);
}

SetBallCarrier::SetBallCarrier(SituationDocument *document, std::optional<int> id)
    : SituationCommand(document), mBefore(document->situation().ballCarrierId), mAfter(id),
      mBallBefore(document->situation().ball), mBallAfter(mBallBefore)
{
    if (const Robot *robot = id ? document->robot(Team::Own, *id) : nullptr) {
        const Field f = document->situation().field.value_or(Field{});
        const double x = robot->position.x() + kBallOffset;
        // At the goal line the ball goes behind the robot rather than off the field.
        mBallAfter =
            Vec2(x <= f.length / 2 ? x : robot->position.x() - kBallOffset, robot->position.y());
    }
    setText(id ? QCoreApplication::translate("sc::SituationCommands", "Make robot %1 ball carrier")
                     .arg(*id)
               : QCoreApplication::translate("sc::SituationCommands", "Automatic ball carrier"));
}

void SetBallCarrier::redo()
{
    SituationDocument::Batch batch(mDocument);
    mDocument->setBallCarrier(editKey(), mAfter);
    if (mBallAfter != mBallBefore)
        mDocument->setBall(editKey(), mBallAfter);
}

void SetBallCarrier::undo()
{
    SituationDocument::Batch batch(mDocument);
    mDocument->setBallCarrier(editKey(), mBefore);
    if (mBallAfter != mBallBefore)
        mDocument->setBall(editKey(), mBallBefore);
}

SetGameState::SetGameState(SituationDocument *document, GameState state)
    : SituationCommand(document), mBefore(document->situation().gameState), mAfter(state)
{
    setText(QCoreApplication::translate("sc::SituationCommands", "Game state %1")
                .arg(gameStateName(state)));
}

} // namespace sc
