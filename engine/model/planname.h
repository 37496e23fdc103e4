// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

namespace sc {

/// The name of a plan mirrored across the long axis (left wing <-> right
/// wing): every whole word "left" becomes "right" and back, keeping its
/// case ("left-wing" -> "right-wing", "wing-Left" -> "wing-Right",
/// "a-left-b" -> "a-right-b"). A name without a side word gets
/// " (mirrored)", and loses it again when mirrored back, so that mirroring
/// twice gives the original name. Pure, for the editor and any CLI alike;
/// making the name unique in a planbase is the caller's business.
QString mirroredPlanName(const QString &name);

} // namespace sc
