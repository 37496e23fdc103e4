// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QUndoCommand>

#include <memory>
#include <utility>

class QUndoStack;

namespace sc {

/// One user action that changes two documents (a plan moved from one
/// planbase to another) as one command on each document's undo stack,
/// linked: undoing or redoing either side does the other side too, so one
/// Ctrl+Z puts the plan back whichever planbase has the focus.
///
/// Qt's QUndoGroup has no command spanning two stacks (Tiled has none
/// either); one shared history would change undo in every document. The
/// pair keeps each document's own history and its clean state, so that
/// saving after an undo writes what the coach sees.
///
/// Undoing a side undoes its partner's stack down to the partner (later
/// edits of that document first, as one shared history would); redoing
/// redoes the partner's stack up to it. Once either side is gone (its
/// document closed, or its redo discarded) the other does nothing more, so
/// it can neither lose the plan nor add it twice.
class LinkedCommand : public QUndoCommand
{
public:
    using Pair = std::pair<LinkedCommand *, LinkedCommand *>;
    /// The two sides: push the first onto @p firstStack, then the second
    /// onto @p secondStack. Each takes its text from the command it wraps.
    static Pair link(std::unique_ptr<QUndoCommand> first, QUndoStack *firstStack,
                     std::unique_ptr<QUndoCommand> second, QUndoStack *secondStack);
    ~LinkedCommand() override;

    void redo() override;
    void undo() override;

private:
    struct Link;
    LinkedCommand(std::unique_ptr<QUndoCommand> inner, std::shared_ptr<Link> link, int side);
    /// The partner's stack and the partner's index in it; -1 when the
    /// partner is gone or not (yet) on its stack.
    std::pair<QUndoStack *, int> partner() const;

    std::unique_ptr<QUndoCommand> mInner;
    std::shared_ptr<Link> mLink;
    const int mSide;
};

} // namespace sc
