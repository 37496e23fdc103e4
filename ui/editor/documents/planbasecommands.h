// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/documents/commandid.h"
#include "ui/editor/documents/planbasecommand.h"

namespace sc {

/// Undo commands on the planbase as a whole: its plans and its properties.
/// Each changes the document only through its mutators.

class AddPlan : public PlanbaseCommand
{
public:
    AddPlan(PlanbaseDocument *document, int index, Plan plan, const QString &text = {});
    void redo() override;
    void undo() override;

private:
    int mIndex;
    Plan mPlan;
};

class RemovePlan : public PlanbaseCommand
{
public:
    RemovePlan(PlanbaseDocument *document, int index);
    void redo() override;
    void undo() override;

private:
    int mIndex;
    Plan mPlan;
};

class RenamePlan : public PlanbaseCommand
{
public:
    RenamePlan(PlanbaseDocument *document, int index, const QString &name);
    void redo() override;
    void undo() override;

private:
    void apply(const QString &name);
    int mIndex;
    QString mOld;
    QString mNew;
};

class MovePlan : public PlanbaseCommand
{
public:
    MovePlan(PlanbaseDocument *document, int from, int to);
    void redo() override;
    void undo() override;

private:
    int mFrom;
    int mTo;
};

/// The planbase's name and description; typing merges into one step.
class SetPlanbaseProperties : public PlanbaseCommand
{
public:
    SetPlanbaseProperties(PlanbaseDocument *document, const QString &name,
                          const QString &description);
    void redo() override;
    void undo() override;
    int id() const override { return int(CommandId::SetPlanbaseProperties); }
    bool mergeWith(const QUndoCommand *other) override;

private:
    QString mOldName, mOldDescription, mNewName, mNewDescription;
};

} // namespace sc
