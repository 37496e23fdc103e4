// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <vector>

namespace sc::loggen {

/// One robot of a synthetic vision packet (vision coordinates, mm).
struct RobotSpot
{
    int id = 0;
    Vec2 position = Vec2::Zero();
    float confidence = 0.9f;
};

/// A serialized `SSL_WrapperPacket` with one camera's detections.
QByteArray visionPacket(int camera, std::uint32_t frame, double tCapture,
                        const std::vector<Vec2> &balls, const std::vector<float> &ballConfidence,
                        const std::vector<RobotSpot> &yellow, const std::vector<RobotSpot> &blue);
/// A serialized geometry-only `SSL_WrapperPacket` for a field.
QByteArray geometryPacket(const Field &field);
/// A serialized `Referee` message.
QByteArray refereePacket(int command, std::uint32_t counter, std::uint32_t yellowScore,
                         std::uint32_t blueScore, bool blueOnPositiveHalf,
                         std::uint64_t timestampUs);

struct GameOptions
{
    double seconds = 13; ///< the script is 13 s long and repeats
    int cameras = 2;     ///< 1, 2 or 4 cameras splitting the field along x
    bool index = false;  ///< append an index record (uncompressed files only)
    double rate = 60;    ///< vision frames per second
    std::int64_t startNs = 1734000000LL * 1000000000LL;
};

/// Writes a scripted game, from blue's point of view, to @p path (gzip when
/// it ends in "gz"); see docs/ssl.md for the script. Every 13 s cycle: a
/// STOP, blue's kick-off, blue robot 5 carrying the ball up the left wing
/// while robot 3 waits in front of goal, the cross, the shot and a goal
/// (blue scores); yellow's kick-off; a STOP, a FORCE_START with robot 5 on
/// the wing again, and a run into the corner alone (the plan aborts); a
/// STOP. Blue's goal is on +x in even cycles, on -x in odd ones. Geometry
/// every 3 s, referee messages at 10 Hz and on every change.
bool writeSyntheticGame(const QString &path, const GameOptions &options, QString *error);

} // namespace sc::loggen
