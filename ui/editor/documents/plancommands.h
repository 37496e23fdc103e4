// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"
#include "ui/editor/documents/commandid.h"
#include "ui/editor/documents/planbasecommand.h"
#include "ui/editor/plan/planedit.h"

#include <type_traits>

namespace sc {

/// Undo commands inside one plan. Plans are small, so a command keeps the
/// plan as it was and as it becomes; the named subclasses say what the
/// change is and compute it. A command with a merge key merges with the
/// next one of the same key: one drag, one stroke or one typed field is one
/// undo step.
class EditPlan : public PlanbaseCommand
{
public:
    EditPlan(PlanbaseDocument *document, int plan, Plan after, const QString &text,
             int mergeKey = 0);

    void redo() override;
    void undo() override;
    int id() const override { return mergeId(CommandId::EditPlan, mMergeKey != 0); }
    bool mergeWith(const QUndoCommand *other) override;

    /// A key no command has used yet, for a drag that starts now.
    static int newMergeKey();
    /// True when the command would change nothing (the caller may drop it).
    bool isNoOp() const { return mBefore == mAfter; }

protected:
    int mPlan;
    Plan mBefore;
    Plan mAfter;
    int mMergeKey;
};

class AddCondition : public EditPlan
{
public:
    AddCondition(PlanbaseDocument *document, const BoardPage &page, const Condition &condition);
};

class RemoveCondition : public EditPlan
{
public:
    RemoveCondition(PlanbaseDocument *document, const ElementPath &path);
};

class AddAction : public EditPlan
{
public:
    AddAction(PlanbaseDocument *document, const BoardPage &page, const Action &action);
};

class RemoveAction : public EditPlan
{
public:
    RemoveAction(PlanbaseDocument *document, const ElementPath &path);
};

/// Removes a role from a page with every condition and action naming it.
class RemoveRole : public EditPlan
{
public:
    RemoveRole(PlanbaseDocument *document, const BoardPage &page, const QString &role);
};

/// Moves the regions of roles (and of head-count zones) on a page by whole
/// rows and columns; @p rows and @p columns count from where the drag began.
class MoveRoles : public EditPlan
{
public:
    MoveRoles(PlanbaseDocument *document, const BoardPage &page, const Plan &dragStart,
              const std::vector<int> &conditions, int rows, int columns, int mergeKey);
};

/// A role renamed everywhere in its plan.
class RenameRole : public EditPlan
{
public:
    RenameRole(PlanbaseDocument *document, int plan, const QString &from, const QString &to);
};

class AddStep : public EditPlan
{
public:
    AddStep(PlanbaseDocument *document, int plan, int index, const Step &step);
};

class RemoveStep : public EditPlan
{
public:
    RemoveStep(PlanbaseDocument *document, int plan, int index);
};

/// Moves step @p from to index @p to. Conditions travel with their step,
/// except that the first step never has any.
class ReorderSteps : public EditPlan
{
public:
    ReorderSteps(PlanbaseDocument *document, int plan, int from, int to);
};

class AddVariant : public EditPlan
{
public:
    AddVariant(PlanbaseDocument *document, int plan, const Variant &variant);
};

class RemoveVariant : public EditPlan
{
public:
    RemoveVariant(PlanbaseDocument *document, int plan, int index);
};

/// Left wing <-> right wing: every region of the plan across the long axis.
class MirrorPlan : public EditPlan
{
public:
    MirrorPlan(PlanbaseDocument *document, int plan);
};

class SetPlanDescription : public EditPlan
{
public:
    SetPlanDescription(PlanbaseDocument *document, int plan, const QString &description);
};

/// A plan's tags replaced (the Inspector's Tags field, on Enter).
class SetPlanTags : public EditPlan
{
public:
    SetPlanTags(PlanbaseDocument *document, int plan, const QStringList &tags);
};

/// A step's note replaced (the Inspector's Note field, on Enter).
class SetStepNote : public EditPlan
{
public:
    SetStepNote(PlanbaseDocument *document, int plan, int step, const QString &note);
};

/// One condition or action replaced in place (the inspector's edits, a
/// region stroke); edits with the same merge key merge.
template <class Element> class SetElement : public PlanbaseCommand
{
public:
    static constexpr CommandId kId =
        std::is_same_v<Element, Condition> ? CommandId::SetCondition : CommandId::SetAction;
    SetElement(PlanbaseDocument *document, const ElementPath &path, const Element &element,
               int mergeKey, const QString &text);
    void redo() override;
    void undo() override;
    int id() const override { return mergeId(kId, mMergeKey != 0); }
    bool mergeWith(const QUndoCommand *other) override;
    /// True when the element would stay as it is (the caller may drop it).
    bool isNoOp() const { return mBefore == mAfter; }

private:
    void apply(const Element &element);
    ElementPath mPath;
    Element mBefore;
    Element mAfter;
    int mMergeKey;
};

class SetCondition : public SetElement<Condition>
{
public:
    SetCondition(PlanbaseDocument *document, const ElementPath &path, const Condition &condition,
                 int mergeKey = 0, const QString &text = {});
};

/// A condition's region set painted or typed; a stroke is one step.
class SetRegions : public SetCondition
{
public:
    SetRegions(PlanbaseDocument *document, const ElementPath &path, const RegionSet &regions,
               int mergeKey = 0);
};

class SetAction : public SetElement<Action>
{
public:
    SetAction(PlanbaseDocument *document, const ElementPath &path, const Action &action,
              int mergeKey = 0);
};

/// Whether @p command is a plan edit that would change nothing. Pushing one
/// would put a step in History that undoes nothing, and would drop the
/// steps Redo could bring back; the board does not push them.
bool changesNothing(const QUndoCommand &command);

} // namespace sc
