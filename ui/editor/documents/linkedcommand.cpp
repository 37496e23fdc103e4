// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/linkedcommand.h"

#include <QPointer>
#include <QUndoStack>

#include <array>

namespace sc {

namespace {
/// True while one side moves its partner's stack: the partner's own undo
/// or redo must not move the first stack back (it is mid-undo already), and
/// the later commands it passes on the way do not cascade further.
bool gSyncing = false;
} // namespace

struct LinkedCommand::Link
{
    std::array<LinkedCommand *, 2> sides{};
    std::array<QPointer<QUndoStack>, 2> stacks;
    /// Set once a side is deleted: the other then does nothing.
    bool broken = false;
};

LinkedCommand::Pair LinkedCommand::link(std::unique_ptr<QUndoCommand> first, QUndoStack *firstStack,
                                        std::unique_ptr<QUndoCommand> second,
                                        QUndoStack *secondStack)
{
    auto shared = std::make_shared<Link>();
    shared->stacks = {firstStack, secondStack};
    auto *a = new LinkedCommand(std::move(first), shared, 0);
    auto *b = new LinkedCommand(std::move(second), shared, 1);
    shared->sides = {a, b};
    return {a, b};
}

LinkedCommand::LinkedCommand(std::unique_ptr<QUndoCommand> inner, std::shared_ptr<Link> link,
                             int side)
    : mInner(std::move(inner)), mLink(std::move(link)), mSide(side)
{
    setText(mInner->text());
}

LinkedCommand::~LinkedCommand()
{
    mLink->sides[mSide] = nullptr;
    mLink->broken = true;
}

std::pair<QUndoStack *, int> LinkedCommand::partner() const
{
    const int other = 1 - mSide;
    QUndoStack *stack = mLink->stacks[other];
    const LinkedCommand *command = mLink->sides[other];
    if (!stack || !command)
        return {nullptr, -1};
    for (int i = 0; i < stack->count(); ++i)
        if (stack->command(i) == command)
            return {stack, i};
    return {stack, -1};
}

void LinkedCommand::redo()
{
    if (mLink->broken)
        return;
    mInner->redo();
    const auto [stack, at] = partner();
    if (gSyncing || at < 0 || at < stack->index())
        return; // the partner is done already (or not on its stack yet)
    gSyncing = true;
    stack->setIndex(at + 1);
    gSyncing = false;
}

void LinkedCommand::undo()
{
    if (mLink->broken)
        return;
    mInner->undo();
    const auto [stack, at] = partner();
    if (gSyncing || at < 0 || at >= stack->index())
        return; // the partner is undone already
    gSyncing = true;
    stack->setIndex(at);
    gSyncing = false;
}

} // namespace sc
