// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/editor/documents/plancommands.h"
#include "engine/model/planmirror.h"

#include "ui/editor/documents/planbasedocument.h"
#include "ui/editor/plan/elementtext.h"

#include <QCoreApplication>

namespace sc {

namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("sc::PlanCommands", text);
}

// The plan as it becomes: a copy of the current plan changed by @p edit.
template <class Edit> Plan edited(PlanbaseDocument *document, int plan, Edit edit)
{
    Plan p = document->plan(plan);
    edit(p);
    return p;
}

std::vector<Condition> &conditionsAt(Plan &plan, const ElementPath &path)
{
    return path.variant >= 0 ? plan.variants.at(path.variant).conditions
                             : plan.steps.at(path.step).conditions;
}

} // namespace

EditPlan::EditPlan(PlanbaseDocument *document, int plan, Plan after, const QString &text,
                   int mergeKey)
    : PlanbaseCommand(document), mPlan(plan), mBefore(document->plan(plan)),
      mAfter(std::move(after)), mMergeKey(mergeKey)
{
    setText(text);
}

void EditPlan::redo()
{
    mDocument->setPlan(editKey(), mPlan, mAfter);
}

void EditPlan::undo()
{
    mDocument->setPlan(editKey(), mPlan, mBefore);
}

bool EditPlan::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const EditPlan *>(other);
    if (o->mDocument != mDocument || o->mPlan != mPlan || o->mMergeKey != mMergeKey)
        return false;
    mAfter = o->mAfter;
    // A drag that ends where it began leaves nothing to undo.
    if (mBefore == mAfter)
        setObsolete(true);
    return true;
}

int EditPlan::newMergeKey()
{
    static int key = 0;
    return ++key;
}

AddCondition::AddCondition(PlanbaseDocument *document, const BoardPage &page,
                           const Condition &condition)
    : EditPlan(document, page.plan,
               edited(document, page.plan,
                      [&](Plan &p) {
                          if (auto *conditions = planedit::pageConditions(p, page))
                              conditions->push_back(condition);
                      }),
               tr("Add %1").arg(describeCondition(condition)))
{
}

RemoveCondition::RemoveCondition(PlanbaseDocument *document, const ElementPath &path)
    : EditPlan(
          document, path.plan,
          edited(document, path.plan,
                 [&](Plan &p) {
                     auto &conditions = conditionsAt(p, path);
                     conditions.erase(conditions.begin() + path.condition);
                 }),
          tr("Delete %1").arg(describeCondition(planedit::conditionAt(document->planbase(), path))))
{
}

AddAction::AddAction(PlanbaseDocument *document, const BoardPage &page, const Action &action)
    : EditPlan(document, page.plan,
               edited(document, page.plan,
                      [&](Plan &p) { p.steps.at(page.step).actions.push_back(action); }),
               tr("Add \u201c%1\u201d").arg(describeAction(action)))
{
}

RemoveAction::RemoveAction(PlanbaseDocument *document, const ElementPath &path)
    : EditPlan(document, path.plan,
               edited(document, path.plan,
                      [&](Plan &p) {
                          auto &actions = p.steps.at(path.step).actions;
                          actions.erase(actions.begin() + path.action);
                      }),
               tr("Delete \u201c%1\u201d")
                   .arg(describeAction(planedit::actionAt(document->planbase(), path))))
{
}

RemoveRole::RemoveRole(PlanbaseDocument *document, const BoardPage &page, const QString &role)
    : EditPlan(document, page.plan,
               edited(document, page.plan,
                      [&](Plan &p) { planedit::removeRoleFromPage(p, page, role); }),
               tr("Delete role %1 from step %2").arg(role).arg(page.step + 1))
{
}

MoveRoles::MoveRoles(PlanbaseDocument *document, const BoardPage &page, const Plan &dragStart,
                     const std::vector<int> &conditions, int rows, int columns, int mergeKey)
    : EditPlan(
          document, page.plan,
          [&] {
              // All or nothing: a move that pushes one region off the board is refused.
              Plan moved = dragStart;
              auto *movedList = planedit::pageConditions(moved, page);
              if (!movedList)
                  return document->plan(page.plan);
              for (int index : conditions) {
                  RegionSet *regions = planedit::regionsOf(movedList->at(index));
                  auto shifted =
                      regions ? planedit::shiftedRegions(*regions, rows, columns) : std::nullopt;
                  if (!shifted)
                      return document->plan(page.plan);
                  *regions = *shifted;
              }
              return moved;
          }(),
          tr("Move on the board"), mergeKey)
{
}

RenameRole::RenameRole(PlanbaseDocument *document, int plan, const QString &from, const QString &to)
    : EditPlan(document, plan,
               edited(document, plan, [&](Plan &p) { planedit::renameRole(p, from, to); }),
               tr("Rename role %1 to %2").arg(from, to))
{
}

AddStep::AddStep(PlanbaseDocument *document, int plan, int index, const Step &step)
    : EditPlan(
          document, plan,
          edited(document, plan, [&](Plan &p) { p.steps.insert(p.steps.begin() + index, step); }),
          tr("Add step %1").arg(index + 1))
{
}

RemoveStep::RemoveStep(PlanbaseDocument *document, int plan, int index)
    : EditPlan(document, plan,
               edited(document, plan,
                      [&](Plan &p) {
                          p.steps.erase(p.steps.begin() + index);
                          if (index == 0 && !p.steps.empty())
                              p.steps.front().conditions.clear();
                      }),
               tr("Delete step %1").arg(index + 1))
{
}

ReorderSteps::ReorderSteps(PlanbaseDocument *document, int plan, int from, int to)
    : EditPlan(document, plan,
               edited(document, plan,
                      [&](Plan &p) {
                          Step step = std::move(p.steps.at(from));
                          p.steps.erase(p.steps.begin() + from);
                          p.steps.insert(p.steps.begin() + to, std::move(step));
                          // The first step's entry conditions are the variants'.
                          p.steps.front().conditions.clear();
                      }),
               tr("Move step %1 to %2").arg(from + 1).arg(to + 1))
{
}

AddVariant::AddVariant(PlanbaseDocument *document, int plan, const Variant &variant)
    : EditPlan(document, plan,
               edited(document, plan, [&](Plan &p) { p.variants.push_back(variant); }),
               tr("Add variant"))
{
}

RemoveVariant::RemoveVariant(PlanbaseDocument *document, int plan, int index)
    : EditPlan(
          document, plan,
          edited(document, plan, [&](Plan &p) { p.variants.erase(p.variants.begin() + index); }),
          tr("Delete variant %1").arg(index + 1))
{
}

MirrorPlan::MirrorPlan(PlanbaseDocument *document, int plan)
    : EditPlan(document, plan, mirroredPlan(document->plan(plan)),
               tr("Mirror plan \u201c%1\u201d").arg(document->plan(plan).name))
{
}

SetPlanDescription::SetPlanDescription(PlanbaseDocument *document, int plan,
                                       const QString &description)
    : EditPlan(document, plan,
               edited(document, plan, [&](Plan &p) { p.description = description; }),
               tr("Edit description of \u201c%1\u201d").arg(document->plan(plan).name),
               // Typing into one plan's description is one step.
               -1 - plan)
{
}

SetPlanTags::SetPlanTags(PlanbaseDocument *document, int plan, const QStringList &tags)
    : EditPlan(document, plan, edited(document, plan, [&](Plan &p) { p.tags = tags; }),
               tr("Set tags of \u201c%1\u201d").arg(document->plan(plan).name))
{
}

SetStepNote::SetStepNote(PlanbaseDocument *document, int plan, int step, const QString &note)
    : EditPlan(
          document, plan,
          edited(document, plan, [&](Plan &p) { p.steps.at(std::size_t(step)).note = note; }),
          tr("Edit note of step %1 of \u201c%2\u201d").arg(step + 1).arg(document->plan(plan).name))
{
}

namespace {
const Condition &elementAt(const Planbase &planbase, const ElementPath &path, const Condition *)
{
    return planedit::conditionAt(planbase, path);
}
const Action &elementAt(const Planbase &planbase, const ElementPath &path, const Action *)
{
    return planedit::actionAt(planbase, path);
}
} // namespace

template <class Element>
SetElement<Element>::SetElement(PlanbaseDocument *document, const ElementPath &path,
                                const Element &element, int mergeKey, const QString &text)
    : PlanbaseCommand(document), mPath(path),
      mBefore(elementAt(document->planbase(), path, static_cast<const Element *>(nullptr))),
      mAfter(element), mMergeKey(mergeKey)
{
    setText(text);
}

template <class Element> void SetElement<Element>::redo()
{
    apply(mAfter);
}

template <class Element> void SetElement<Element>::undo()
{
    apply(mBefore);
}

template <class Element> void SetElement<Element>::apply(const Element &element)
{
    if constexpr (std::is_same_v<Element, Condition>)
        mDocument->setCondition(editKey(), mPath, element);
    else
        mDocument->setAction(editKey(), mPath, element);
}

template <class Element> bool SetElement<Element>::mergeWith(const QUndoCommand *other)
{
    const auto *o = static_cast<const SetElement *>(other);
    if (o->mDocument != mDocument || o->mPath != mPath || o->mMergeKey != mMergeKey)
        return false;
    mAfter = o->mAfter;
    setText(o->text());
    // Typed back to where it was: nothing to undo.
    if (mBefore == mAfter)
        setObsolete(true);
    return true;
}

template class SetElement<Condition>;
template class SetElement<Action>;

bool changesNothing(const QUndoCommand &command)
{
    if (const auto *edit = dynamic_cast<const EditPlan *>(&command))
        return edit->isNoOp();
    if (const auto *set = dynamic_cast<const SetElement<Condition> *>(&command))
        return set->isNoOp();
    if (const auto *set = dynamic_cast<const SetElement<Action> *>(&command))
        return set->isNoOp();
    return false;
}

SetCondition::SetCondition(PlanbaseDocument *document, const ElementPath &path,
                           const Condition &condition, int mergeKey, const QString &text)
    : SetElement(document, path, condition, mergeKey,
                 text.isEmpty() ? tr("Set %1").arg(describeCondition(condition)) : text)
{
}

SetRegions::SetRegions(PlanbaseDocument *document, const ElementPath &path,
                       const RegionSet &regions, int mergeKey)
    : SetCondition(
          document, path,
          [&] {
              Condition c = planedit::conditionAt(document->planbase(), path);
              if (RegionSet *r = planedit::regionsOf(c))
                  *r = regions;
              return c;
          }(),
          mergeKey, tr("Paint regions %1").arg(regions.toString()))
{
}

SetAction::SetAction(PlanbaseDocument *document, const ElementPath &path, const Action &action,
                     int mergeKey)
    : SetElement(document, path, action, mergeKey,
                 tr("Set \u201c%1\u201d").arg(describeAction(action)))
{
}

} // namespace sc
