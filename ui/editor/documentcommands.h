// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/planbase.h"

#include <QUndoCommand>

namespace sc {

class PlanbaseDocument;

/// Undo commands on the planbase as a whole: its plans and its properties.
/// Each changes the document only through its mutators.

class AddPlan : public QUndoCommand
{
public:
    AddPlan(PlanbaseDocument *document, int index, Plan plan, const QString &text = {});
    void redo() override;
    void undo() override;

private:
    PlanbaseDocument *mDocument;
    int mIndex;
    Plan mPlan;
};

class RemovePlan : public QUndoCommand
{
public:
    RemovePlan(PlanbaseDocument *document, int index);
    void redo() override;
    void undo() override;

private:
    PlanbaseDocument *mDocument;
    int mIndex;
    Plan mPlan;
};

class RenamePlan : public QUndoCommand
{
public:
    RenamePlan(PlanbaseDocument *document, int index, const QString &name);
    void redo() override;
    void undo() override;

private:
    void apply(const QString &name);
    PlanbaseDocument *mDocument;
    int mIndex;
    QString mOld;
    QString mNew;
};

class MovePlan : public QUndoCommand
{
public:
    MovePlan(PlanbaseDocument *document, int from, int to);
    void redo() override;
    void undo() override;

private:
    PlanbaseDocument *mDocument;
    int mFrom;
    int mTo;
};

/// The planbase's name and description; typing merges into one step.
class SetPlanbaseProperties : public QUndoCommand
{
public:
    enum
    {
        Id = 1001
    };
    SetPlanbaseProperties(PlanbaseDocument *document, const QString &name,
                          const QString &description);
    void redo() override;
    void undo() override;
    int id() const override { return Id; }
    bool mergeWith(const QUndoCommand *other) override;

private:
    PlanbaseDocument *mDocument;
    QString mOldName, mOldDescription, mNewName, mNewDescription;
};

} // namespace sc
