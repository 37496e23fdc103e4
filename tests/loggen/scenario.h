// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"

#include <QString>
#include <QStringList>

#include <cstdint>

namespace sc::loggen {

/// Imperfections of the cameras, all drawn from ScenarioOptions::seed.
struct VisionNoise
{
    double jitter = 0; ///< mm: each seen x and y moves by a uniform amount in [-jitter, jitter]
    double drop = 0;   ///< probability that a camera misses one robot detection
    double ballMissing = 0; ///< probability that no camera sees the ball in a frame
    /// mm: the cameras overlap (ScenarioWriter::kOverlap each side of a
    /// border) and, in an overlap band, the two see a robot or the ball
    /// disagree/2 apart from its place in opposite directions along x. 0: no
    /// overlap, each point is seen by exactly one camera.
    double disagree = 0;

    /// What a real vision system adds, as the live Coach's tests use it:
    /// 20 mm of jitter, 5 % of detections dropped, the ball missing in 3 %
    /// of frames, two cameras 10 mm apart where they overlap.
    static VisionNoise realistic() { return {20, 0.05, 0.03, 10}; }
};

struct ScenarioOptions
{
    double seconds = 0;     ///< 0: the scenario's own length
    double rate = 60;       ///< vision frames per second
    int cameras = 2;        ///< 1, 2 or 4 strips along x; `startup` always has 4
    std::uint64_t seed = 1; ///< of the noise
    VisionNoise noise;
    std::int64_t startNs = 1734000000LL * 1000000000LL;
};

/// The places (vision coordinates, mm) and moments (s from the start of the
/// log) of `scripted-goal` and `scripted-intercept`, which play plan
/// "left-underlap" of planbases/ssl-offense.planbase.xml with A = blue
/// passer, B = blue runner. The runner glides from region 27 to the centre
/// of region 28 (entering it halfway); the passer holds the ball in region 8
/// and passes at passAt; the ball rolls at passSpeed and stops 100 mm in
/// front of whoever takes it.
struct PassScript
{
    int passer = 5;      ///< blue, role A
    int runner = 4;      ///< blue, role B
    int interceptor = 3; ///< yellow
    int keeper = 0;      ///< yellow
    Vec2 passerAt;       ///< centre of region 8
    Vec2 runnerFrom;     ///< centre of region 27
    Vec2 runnerTo;       ///< centre of region 28
    Vec2 interceptorFrom;
    Vec2 interceptorTo; ///< on the pass line
    Vec2 interceptorAway;
    Vec2 shotAim{4500, 0};   ///< where the shot crosses the goal line
    double passSpeed = 3000; ///< mm/s
    double shotSpeed = 5000; ///< mm/s
    double runnerStarts = 0;
    double runnerEntersRegion = 0; ///< the runner's centre crosses into region 28
    double runnerArrives = 1.5;
    double passAt = 2.0;
    double passArrives = 0; ///< the ball stops in front of the runner
    double turnEnds = 0;    ///< the runner has turned the ball towards the goal
    double shotAt = 0;
    double shotCrosses = 0; ///< the ball's centre crosses x = 4500
    double goalCalled = 0;  ///< STOP and blue's score 0 -> 1
    double goalEnds = 0;    ///< end of scripted-goal
    double interceptorMoves = 1.9;
    double interceptorArrives = 2.2;
    double intercepted = 0; ///< the ball stops in front of the interceptor
    double dribbleStarts = 0;
    double interceptStop = 0; ///< STOP, 2 s after the interception
    double interceptEnds = 0; ///< end of scripted-intercept
};

PassScript passScript();

/// Division A as `startup` announces it.
Field divisionA();

/// `frozen-chance`, `frozen`, `scripted-goal`, `scripted-intercept`, `startup`.
QStringList scenarioNames();
/// A scenario's length when ScenarioOptions::seconds is 0; 0 for an unknown name.
double scenarioSeconds(const QString &name);

/// Writes the scenario @p name (see scenarioNames()) to @p path.
bool writeScenario(const QString &name, const QString &path, const ScenarioOptions &options,
                   QString *error);

/// 60 s, STOP for 1 s then FORCE_START; nothing moves. Blue 5 holds the ball
/// 2.4 m from the opponent goal with a free lane to it.
bool writeFrozenChance(const QString &path, const ScenarioOptions &options, QString *error);
/// As frozen-chance, the ball carrier (blue 5) in the middle of our half.
bool writeFrozen(const QString &path, const ScenarioOptions &options, QString *error);
/// FORCE_START; left-underlap played to a goal (PassScript).
bool writeScriptedGoal(const QString &path, const ScenarioOptions &options, QString *error);
/// FORCE_START; the same start, the pass intercepted by yellow 3 (PassScript).
bool writeScriptedIntercept(const QString &path, const ScenarioOptions &options, QString *error);
/// 5 s of FORCE_START on a Division A field with 4 cameras: for 0.5 s only
/// cameras 0 and 1 (x < 0) report, no geometry before 1.0 s.
bool writeStartup(const QString &path, const ScenarioOptions &options, QString *error);

} // namespace sc::loggen
