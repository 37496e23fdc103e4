// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/planbasecommands.h"

#include "ui/editor/documents/planbasedocument.h"

#include <QCoreApplication>

namespace sc {

namespace {
QString tr(const char *text)
{
    return QCoreApplication::translate("sc::PlanbaseCommands", text);
}
} // namespace

AddPlan::AddPlan(PlanbaseDocument *document, int index, Plan plan, const QString &text)
    : PlanbaseCommand(document), mIndex(index), mPlan(std::move(plan))
{
    setText(text.isEmpty() ? tr("Add plan \u201c%1\u201d").arg(mPlan.name) : text);
}

void AddPlan::redo()
{
    mDocument->insertPlan(editKey(), mIndex, mPlan);
}

void AddPlan::undo()
{
    mPlan = mDocument->takePlan(editKey(), mIndex);
}

RemovePlan::RemovePlan(PlanbaseDocument *document, int index)
    : PlanbaseCommand(document), mIndex(index), mPlan(document->plan(index))
{
    setText(tr("Delete plan \u201c%1\u201d").arg(mPlan.name));
}

void RemovePlan::redo()
{
    mPlan = mDocument->takePlan(editKey(), mIndex);
}

void RemovePlan::undo()
{
    mDocument->insertPlan(editKey(), mIndex, mPlan);
}

RenamePlan::RenamePlan(PlanbaseDocument *document, int index, const QString &name)
    : PlanbaseCommand(document), mIndex(index), mOld(document->plan(index).name), mNew(name)
{
    setText(tr("Rename plan \u201c%1\u201d to \u201c%2\u201d").arg(mOld, mNew));
}

void RenamePlan::redo()
{
    apply(mNew);
}

void RenamePlan::undo()
{
    apply(mOld);
}

void RenamePlan::apply(const QString &name)
{
    Plan plan = mDocument->plan(mIndex);
    plan.name = name;
    mDocument->setPlan(editKey(), mIndex, std::move(plan));
}

MovePlan::MovePlan(PlanbaseDocument *document, int from, int to)
    : PlanbaseCommand(document), mFrom(from), mTo(to)
{
    setText(tr("Move plan \u201c%1\u201d").arg(document->plan(from).name));
}

void MovePlan::redo()
{
    mDocument->movePlan(editKey(), mFrom, mTo);
}

void MovePlan::undo()
{
    mDocument->movePlan(editKey(), mTo, mFrom);
}

SetPlanbaseProperties::SetPlanbaseProperties(PlanbaseDocument *document, const QString &name,
                                             const QString &description)
    : PlanbaseCommand(document), mOldName(document->planbase().name),
      mOldDescription(document->planbase().description), mNewName(name),
      mNewDescription(description)
{
    setText(tr("Edit planbase properties"));
}

void SetPlanbaseProperties::redo()
{
    mDocument->setProperties(editKey(), mNewName, mNewDescription);
}

void SetPlanbaseProperties::undo()
{
    mDocument->setProperties(editKey(), mOldName, mOldDescription);
}

bool SetPlanbaseProperties::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const SetPlanbaseProperties *>(other);
    if (o->mDocument != mDocument)
        return false;
    mNewName = o->mNewName;
    mNewDescription = o->mNewDescription;
    return true;
}

} // namespace sc
