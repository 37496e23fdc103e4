// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/planbase.h"

#include <QString>

#include <vector>

namespace sc {

/// One broken rule of the planbase format, on the element it concerns. The
/// message stands on its own (it names the plan, the variant or step, the
/// role), so that an editor can show it as it is.
struct ValidationIssue
{
    ElementPath path;
    QString message;
    bool operator==(const ValidationIssue &) const = default;
};

/// Every semantic rule of the planbase format (docs/formats.md, "2. Planbase") on the
/// in-memory model: names, variants, steps, role bindings, values. The
/// readers run it on what they read; the editor runs it live.
std::vector<ValidationIssue> validatePlanbase(const Planbase &planbase);

/// The rules across plans: every plan has a name, and no two share one.
std::vector<ValidationIssue> validatePlanNames(const Planbase &planbase);

/// The rules within the plan at @p planIndex: at least one variant and one
/// step, exactly one ballcarrier per variant, step 1 without conditions and
/// every later step with some, every step with actions, roles bound before
/// they are used, passes to someone else, targets and values in range.
///
/// Roles: an Assignment condition (ballcarrier, player) binds its role. A
/// Dependent condition of a variant may name the roles the Assignment
/// conditions of that variant bind. In step k, a condition or an action may
/// name a role that every variant binds (any variant may be the one that
/// applied), or that an Assignment condition of steps 2..k binds.
std::vector<ValidationIssue> validatePlan(const Planbase &planbase, int planIndex);

} // namespace sc
