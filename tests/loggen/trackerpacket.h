// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "syntheticgame.h"

#include <QByteArray>

#include <cstdint>
#include <string>
#include <vector>

namespace sc::loggen {

/// A serialized `TrackerWrapperPacket` with one tracked frame. Positions
/// are given in vision coordinates (mm) and written in metres, as the
/// tracker sends them; a robot's confidence is written as its visibility.
QByteArray trackerPacket(const std::string &uuid, std::uint32_t frame, double timestamp,
                         const std::vector<Vec2> &balls, const std::vector<RobotSpot> &yellow,
                         const std::vector<RobotSpot> &blue);

} // namespace sc::loggen
