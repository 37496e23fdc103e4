// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/action.h"
#include "engine/model/condition.h"
#include "ui/render/scene/fieldscene.h"

#include <QString>
#include <QStringView>

#include <span>
#include <variant>

namespace sc {

/// An action or a condition, as the board adds it to the page.
using RoleElement = std::variant<Action, Condition>;

/// What a gesture of a role element tool ends with: the role it started at,
/// and the role and region it was released on (empty, 0 when none).
struct RoleElementEnds
{
    QString source;
    QString targetRole;
    int region = 0;
};

/// Everything the editor knows of one kind of element drawn from a role (a
/// pass, a dribble, a free-space condition ...): its tool, who may start it,
/// what it ends on, its texts and how it is built. roleElementKinds() holds
/// one entry per kind; the tool manager makes one tool of each, so a new
/// action kind is one entry there (plus the engine's own types).
///
/// The texts are untranslated source strings (QT_TRANSLATE_NOOP in the
/// context "sc::RoleElementTool"); roleElementText() translates them.
struct RoleElementKind
{
    /// Who may start the gesture.
    enum class Starter
    {
        BallCarrier, ///< only whoever holds the ball (passes, dribbles, shots)
        AnyRole
    };
    /// What the gesture ends on. None: a click on the role is the whole
    /// gesture (a click tool); else a drag to a role or a region.
    enum class Target
    {
        None,
        Role,
        Region
    };
    /// Which role acts when the palette item is dropped on the board.
    enum class DropSource
    {
        BallCarrier,
        RoleDroppedOn,
        SelectedRole ///< the role of the condition selected in the inspector
    };

    const char *objectName; ///< the tool's (ToolInfo::objectName)
    const char *name;
    const char *shortcut; ///< QKeySequence text
    QStringView iconText;
    const char *help;
    Starter starter;
    Target target;
    DropSource dropSource;
    /// The arrow previewing a drag (drag kinds only).
    ArrowKind preview = ArrowKind::Pass;
    /// The status before a press; %1 is the ball carrier for BallCarrier kinds.
    const char *idleStatus;
    /// The status before a press when no one holds the ball (BallCarrier kinds).
    const char *noCarrierStatus = nullptr;
    /// Why another role cannot start it: %1 that role, %2 the ball carrier
    /// (BallCarrier kinds).
    const char *notCarrierRefusal = nullptr;
    /// The status while dragging over a target: Role kinds get %1 the
    /// target, %2 the source; Region kinds %1 the region, %2 the source.
    const char *releaseStatus = nullptr;
    /// Why a release off any target adds nothing (drag kinds).
    const char *missedTargetRefusal = nullptr;
    /// Why a release on the source itself adds nothing (Role kinds); %1 the source.
    const char *selfTargetRefusal = nullptr;
    /// The element a finished gesture adds.
    RoleElement (*build)(const RoleElementEnds &ends);
};

/// The kinds in toolbar and palette order.
std::span<const RoleElementKind> roleElementKinds();

/// @p text of a RoleElementKind, translated.
QString roleElementText(const char *text);

} // namespace sc
