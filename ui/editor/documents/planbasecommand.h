// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/documents/planbasedocument.h"

#include <QUndoCommand>

namespace sc {

/// The base of every undo command on a planbase: the one holder of the key
/// to the document's mutators, so that every change to a planbase is an
/// undo command (and every view hears of it) and the compiler says so.
class PlanbaseCommand : public QUndoCommand
{
protected:
    explicit PlanbaseCommand(PlanbaseDocument *document) : mDocument(document) {}

    /// Unlocks the document's mutators: `mDocument->setPlan(editKey(), ...)`.
    static PlanbaseDocument::EditKey editKey() { return {}; }

    PlanbaseDocument *const mDocument;
};

} // namespace sc
