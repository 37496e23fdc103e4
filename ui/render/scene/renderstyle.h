// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>

namespace sc {

/// The blackboard look: slate, chalk and the chalk colours of the roles.
/// One place for every colour the renderer and the scene builders use.
namespace style {

inline const QColor kSlate{0x1d, 0x29, 0x23};      ///< board around the field
inline const QColor kSlateField{0x22, 0x33, 0x2a}; ///< playing surface
inline const QColor kChalk{0xf2, 0xf0, 0xe6};      ///< lines and text
inline const QColor kChalkDim{0xf2, 0xf0, 0xe6, 0x70};
inline const QColor kOwnTeam{0x6f, 0xa8, 0xdc};  ///< own robots without a role
inline const QColor kOpponent{0xe0, 0x5a, 0x4f}; ///< opponent robots
inline const QColor kBall{0xff, 0x9a, 0x1f};
inline const QColor kNotePaper{0xf6, 0xe7, 0xa1}; ///< a step's note box, a sticky note on the board
inline const QColor kNoteInk{0x2b, 0x2a, 0x22};
inline const QColor kSelection{0xff, 0xff, 0xff};
inline const QColor kOpponentZone{0xe0, 0x5a, 0x4f};
inline const QColor kTeammateZone{0x6f, 0xa8, 0xdc};
inline const QColor kAddMark{0x7d, 0xd8, 0x7d};    ///< a click adds this cell
inline const QColor kRemoveMark{0xff, 0x6b, 0x5e}; ///< a click removes this cell

/// Chalk colours for roles, in the order the roles first appear in a plan.
QColor roleColor(int index);
inline constexpr int kRoleColorCount = 8;

/// The heatmap's colour ramp at t in [0, 1] (dark violet to warm yellow).
QColor heatColor(double t);

} // namespace style
} // namespace sc
