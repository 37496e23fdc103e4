// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QString>

#include <optional>
#include <vector>

namespace sc {

/// What the board edits: one step of one plan. On step 0 (the first step)
/// the conditions are those of a variant; on later steps, the step's own.
struct BoardPage
{
    int plan = -1;
    int variant = 0;
    int step = 0;

    bool isValid() const { return plan >= 0; }
    /// The path of condition @p index of this page.
    ElementPath conditionPath(int index) const;
    ElementPath actionPath(int index) const { return ElementPath::ofAction(plan, step, index); }
    /// The page an element belongs to (a variant is shown with step 1).
    static BoardPage of(const ElementPath &path);
    bool operator==(const BoardPage &) const = default;
};

/// Pure edits of a plan that the undo commands and tools share. None of
/// them knows about widgets or documents.
namespace planedit {

/// The conditions a page shows and edits; empty when the page is out of range.
const std::vector<Condition> *pageConditions(const Plan &plan, const BoardPage &page);
std::vector<Condition> *pageConditions(Plan &plan, const BoardPage &page);

/// Roles bound anywhere in the plan, in the order they are first bound.
std::vector<QString> planRoles(const Plan &plan);
/// The first of A, B, C, ... Z, A2, ... that the plan does not use.
QString nextRoleName(const Plan &plan);
/// Index of the Assignment condition binding @p role on the page, -1 if none.
int assignmentIndex(const std::vector<Condition> &conditions, const QString &role);
/// The role that holds the ball on a page: the page's ball carrier, or the
/// holder after the previous steps' passes.
QString ballHolder(const Plan &plan, const BoardPage &page);

/// A region moved by whole rows and columns; 0 when it leaves the grid.
int shiftedRegion(int region, int rows, int columns);
/// The set moved, or nullopt when a region would leave the grid.
std::optional<RegionSet> shiftedRegions(const RegionSet &regions, int rows, int columns);
/// The rectangle of regions spanned by two corner regions.
RegionSet rectangle(int cornerA, int cornerB);

/// A new step after step @p after whose conditions say where the previous
/// steps leave every role: the ball's holder as the ball carrier, the others as players.
Step followingStep(const Plan &plan, int after);
/// A fresh plan: one empty variant and one empty first step.
Plan emptyPlan(const QString &name);
/// "plan", "plan 2", ...: a name no plan of @p planbase has.
QString uniquePlanName(const Planbase &planbase, const QString &base);

/// The condition or action at @p path (which must exist).
const Condition &conditionAt(const Planbase &planbase, const ElementPath &path);
const Action &actionAt(const Planbase &planbase, const ElementPath &path);
/// The region set of a condition that has one, else nullptr.
RegionSet *regionsOf(Condition &condition);
const RegionSet *regionsOf(const Condition &condition);

/// Every mention of role @p from in the plan renamed to @p to.
void renameRole(Plan &plan, const QString &from, const QString &to);

/// Whether a condition or action of the page names @p role (a role a page
/// does not name stands where the earlier steps left it).
bool pageNamesRole(const Plan &plan, const BoardPage &page, const QString &role);
/// Removes from a page every condition and action that names @p role.
void removeRoleFromPage(Plan &plan, const BoardPage &page, const QString &role);

} // namespace planedit
} // namespace sc
