// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "ui/editor/documents/situationdocument.h"

#include <QUndoCommand>

namespace sc {

/// The base of every undo command on a situation: the one holder of the key
/// to the document's mutators (as PlanbaseCommand is for planbases).
class SituationCommand : public QUndoCommand
{
protected:
    explicit SituationCommand(SituationDocument *document) : mDocument(document) {}

    /// Unlocks the document's mutators: `mDocument->setBall(editKey(), ...)`.
    static SituationDocument::EditKey editKey() { return {}; }

    SituationDocument *const mDocument;
};

} // namespace sc
