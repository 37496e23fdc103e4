// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "scenario.h"
#include "syntheticgame.h"

#include "engine/selection/rng.h"

#include <functional>
#include <optional>

namespace sc::ssl {
class LogWriter;
}

namespace sc::loggen {

/// What the cameras would see at one moment, without noise (vision
/// coordinates, mm).
struct Scene
{
    std::optional<Vec2> ball;
    std::vector<RobotSpot> blue;
    std::vector<RobotSpot> yellow;
};

/// What the referee says at one moment.
struct RefereeCall
{
    int command = 1; ///< a Referee::Command (1 STOP, 3 FORCE_START)
    std::uint32_t yellowScore = 0;
    std::uint32_t blueScore = 0;
};

/// A scenario: the world and the referee as functions of the time since the
/// start of the log (s).
struct Script
{
    Field field;
    double seconds = 10;
    int cameras = 2;
    std::function<Scene(double)> scene;
    std::function<RefereeCall(double)> referee;
    double geometryFrom = 0; ///< no geometry packet before this time (s)
    double halfUntil = 0;    ///< before this time (s) only the cameras of the -x half report
};

/// Writes a Script as an SSL_LOG_FILE: one vision packet per camera and
/// frame, geometry at geometryFrom and every 3 s after, referee messages at
/// 10 Hz and on every change, blue_team_on_positive_half false. The cameras
/// split the field into equal strips along x; with a disagreement they
/// overlap by kOverlap on each side of a border, and in that band the camera
/// on the -x side sees everything disagree/2 further towards -x, the other
/// camera disagree/2 towards +x. Noise is drawn from the seed in a fixed
/// order, so the same options write the same bytes.
class ScenarioWriter
{
public:
    static constexpr double kOverlap = 200; ///< mm each side of a camera border

    ScenarioWriter(Script script, const ScenarioOptions &options);
    bool write(const QString &path, QString *error);

    /// Whether camera @p k of @p n over @p field sees vision x @p x; with
    /// @p overlap, cameras reach kOverlap past their border.
    static bool sees(const Field &field, int k, int n, double x, bool overlap);

private:
    void writeCameras(ssl::LogWriter &log, double t, std::uint32_t frame, std::int64_t ns);
    std::vector<RobotSpot> view(const std::vector<RobotSpot> &robots, int k);
    Vec2 seenAt(const Vec2 &p, int k);
    int liveCameras(double t) const;

    Script mScript;
    ScenarioOptions mOptions;
    Rng mRng;
};

} // namespace sc::loggen
