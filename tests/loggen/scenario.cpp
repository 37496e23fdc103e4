// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenario.h"

#include "scenariowriter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sc::loggen {

namespace {

constexpr int kStop = 1;
constexpr int kForceStart = 3;
constexpr double kHold = 100; // mm from a robot's centre to the ball it holds

Vec2 towards(const Vec2 &from, const Vec2 &to, double distance)
{
    return from + distance * (to - from).normalized();
}

/// From @p a at @p t0 to @p b at @p t1, starting and stopping smoothly
/// (smoothstep: the top speed is 1.5 times the mean).
Vec2 glide(double t, double t0, double t1, const Vec2 &a, const Vec2 &b)
{
    const double u = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    return a + u * u * (3 - 2 * u) * (b - a);
}

/// From @p a at @p t0 towards @p b at @p speed (mm/s), stopping at @p b.
Vec2 roll(double t, double t0, double speed, const Vec2 &a, const Vec2 &b)
{
    const double length = (b - a).norm();
    const double travelled = std::clamp((t - t0) * speed, 0.0, length);
    return length > 0 ? a + travelled / length * (b - a) : a;
}

/// The ball carried round @p centre at kHold, from the direction of @p from
/// to that of @p to, between @p t0 and @p t1.
Vec2 turn(double t, double t0, double t1, const Vec2 &centre, const Vec2 &from, const Vec2 &to)
{
    const double a0 = std::atan2(from.y() - centre.y(), from.x() - centre.x());
    double a1 = std::atan2(to.y() - centre.y(), to.x() - centre.x());
    if (a1 - a0 > std::numbers::pi)
        a1 -= 2 * std::numbers::pi;
    if (a0 - a1 > std::numbers::pi)
        a1 += 2 * std::numbers::pi;
    const double u = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    const double a = a0 + u * (a1 - a0);
    return centre + kHold * Vec2(std::cos(a), std::sin(a));
}

ScenarioOptions withLength(ScenarioOptions o, double seconds)
{
    if (o.seconds <= 0)
        o.seconds = seconds;
    return o;
}

bool writeScript(Script script, const ScenarioOptions &options, const QString &path, QString *error)
{
    script.seconds = options.seconds;
    return ScenarioWriter(std::move(script), options).write(path, error);
}

/// The still scenes: blue 0 keeps goal, 1-4 spread, 5 holds the ball
/// (kHold in front of it towards +x) at @p carrier; yellow 0 in goal at
/// (4400, -300), the others far from the ball; yellow 4 on x = 0, the
/// border of 2 and 4 cameras, where overlapping cameras disagree.
Scene stillScene(const Vec2 &carrier, const std::vector<RobotSpot> &others)
{
    Scene s;
    s.ball = carrier + Vec2(kHold, 0);
    s.blue = others;
    s.blue.push_back({5, carrier});
    s.yellow = {{0, Vec2(4400, -300)},  {1, Vec2(-1000, -2500)}, {2, Vec2(-2000, 2300)},
                {3, Vec2(-3000, -500)}, {4, Vec2(100, -2600)},   {5, Vec2(-3600, 1800)}};
    return s;
}

Scene chanceScene()
{
    return stillScene(Vec2(2600, 1500), {{0, Vec2(-4300, 0)},
                                         {1, Vec2(-2500, 1000)},
                                         {2, Vec2(-2500, -1000)},
                                         {3, Vec2(-500, -1500)},
                                         {4, Vec2(3150, -375)}});
}

RefereeCall stopThenForceStart(double t)
{
    return {t < 1 ? kStop : kForceStart, 0, 0};
}

/// Both pass scenarios without the ball: the runner's glide, the passer
/// still, yellow 1 beside the passer (so that no plan needing a free passer
/// applies), yellow 3 on the goal side of the pass line.
Scene passStart(const PassScript &p, double t)
{
    Scene s;
    s.blue = {{0, Vec2(-4300, 0)},
              {1, Vec2(-2800, 600)},
              {2, Vec2(-2800, -600)},
              {3, Vec2(-800, -1500)},
              {p.runner, glide(t, p.runnerStarts, p.runnerArrives, p.runnerFrom, p.runnerTo)},
              {p.passer, p.passerAt}};
    s.yellow = {{p.keeper, Vec2(4400, -300)}, {1, p.passerAt - Vec2(450, 0)},
                {2, Vec2(3300, -1500)},       {p.interceptor, p.interceptorFrom},
                {4, Vec2(-1500, -2000)},      {5, Vec2(-3000, 1000)}};
    return s;
}

Vec2 goalBall(const PassScript &p, double t)
{
    const Vec2 ball0 = towards(p.passerAt, p.runnerTo, kHold);
    const Vec2 received = towards(p.runnerTo, p.passerAt, kHold);
    const Vec2 shotFrom = towards(p.runnerTo, p.shotAim, kHold);
    if (t < p.passArrives)
        return roll(t, p.passAt, p.passSpeed, ball0, received);
    if (t < p.shotAt)
        return turn(t, p.passArrives, p.turnEnds, p.runnerTo, received, shotFrom);
    // The ball ends 100 mm behind the goal line, in the net.
    const Vec2 line = p.shotAim - shotFrom;
    const Vec2 inNet = shotFrom + (p.shotAim.x() + 100 - shotFrom.x()) / line.x() * line;
    return roll(t, p.shotAt, p.shotSpeed, shotFrom, inNet);
}

Vec2 interceptorAt(const PassScript &p, double t)
{
    if (t < p.dribbleStarts)
        return glide(t, p.interceptorMoves, p.interceptorArrives, p.interceptorFrom,
                     p.interceptorTo);
    return glide(t, p.dribbleStarts, p.interceptStop, p.interceptorTo, p.interceptorAway);
}

Vec2 interceptBall(const PassScript &p, double t)
{
    const Vec2 ball0 = towards(p.passerAt, p.runnerTo, kHold);
    const Vec2 stopsAt = towards(p.interceptorTo, p.passerAt, kHold);
    const Vec2 ahead = kHold * (p.interceptorAway - p.interceptorTo).normalized();
    if (t < p.intercepted)
        return roll(t, p.passAt, p.passSpeed, ball0, stopsAt);
    if (t < p.dribbleStarts)
        return turn(t, p.intercepted, p.dribbleStarts, p.interceptorTo, stopsAt,
                    p.interceptorTo + ahead);
    return interceptorAt(p, t) + ahead;
}

} // namespace

PassScript passScript()
{
    const Field f;
    PassScript p;
    p.passerAt = f.regionCenter(8);
    p.runnerFrom = f.regionCenter(27);
    p.runnerTo = f.regionCenter(28);
    p.interceptorTo = Vec2(p.passerAt.x(), (p.passerAt.y() + p.runnerTo.y()) / 2 - kHold);
    // On the goal side of the pass line, off every line from the passer to the runner's path.
    p.interceptorFrom = p.interceptorTo + Vec2(300, 0);
    p.interceptorAway = p.interceptorTo - Vec2(2000, 0);
    // The runner crosses into region 28 halfway: smoothstep is symmetric.
    const double border = f.regionMin(28).x();
    const double half = (border - p.runnerFrom.x()) / (p.runnerTo.x() - p.runnerFrom.x());
    p.runnerEntersRegion = p.runnerStarts + half * (p.runnerArrives - p.runnerStarts);
    const Vec2 ball0 = towards(p.passerAt, p.runnerTo, kHold);
    const Vec2 received = towards(p.runnerTo, p.passerAt, kHold);
    p.passArrives = p.passAt + (received - ball0).norm() / p.passSpeed;
    p.turnEnds = p.passArrives + 0.3;
    p.shotAt = p.turnEnds + 0.1;
    const Vec2 shotFrom = towards(p.runnerTo, p.shotAim, kHold);
    p.shotCrosses = p.shotAt + (p.shotAim - shotFrom).norm() / p.shotSpeed;
    p.goalCalled = p.shotCrosses + 0.2;
    p.goalEnds = p.goalCalled + 2;
    const Vec2 stopsAt = towards(p.interceptorTo, p.passerAt, kHold);
    p.intercepted = p.passAt + (stopsAt - ball0).norm() / p.passSpeed;
    p.dribbleStarts = p.intercepted + 0.2;
    p.interceptStop = p.intercepted + 2;
    p.interceptEnds = p.interceptStop + 1;
    return p;
}

Field divisionA()
{
    Field f;
    f.length = 12000;
    f.width = 9000;
    f.goalWidth = 1800;
    f.defenseDepth = 1800;
    f.defenseWidth = 3600;
    return f;
}

QStringList scenarioNames()
{
    return {QStringLiteral("frozen-chance"), QStringLiteral("frozen"),
            QStringLiteral("scripted-goal"), QStringLiteral("scripted-intercept"),
            QStringLiteral("startup")};
}

double scenarioSeconds(const QString &name)
{
    const PassScript p = passScript();
    if (name == u"frozen-chance" || name == u"frozen")
        return 60;
    if (name == u"scripted-goal")
        return p.goalEnds;
    if (name == u"scripted-intercept")
        return p.interceptEnds;
    if (name == u"startup")
        return 5;
    return 0;
}

bool writeScenario(const QString &name, const QString &path, const ScenarioOptions &options,
                   QString *error)
{
    if (name == u"frozen-chance")
        return writeFrozenChance(path, options, error);
    if (name == u"frozen")
        return writeFrozen(path, options, error);
    if (name == u"scripted-goal")
        return writeScriptedGoal(path, options, error);
    if (name == u"scripted-intercept")
        return writeScriptedIntercept(path, options, error);
    if (name == u"startup")
        return writeStartup(path, options, error);
    *error = QStringLiteral("unknown scenario %1 (one of %2)")
                 .arg(name, scenarioNames().join(QStringLiteral(", ")));
    return false;
}

bool writeFrozenChance(const QString &path, const ScenarioOptions &options, QString *error)
{
    const Scene scene = chanceScene();
    Script s;
    s.cameras = options.cameras;
    s.scene = [scene](double) { return scene; };
    s.referee = stopThenForceStart;
    return writeScript(std::move(s), withLength(options, 60), path, error);
}

bool writeFrozen(const QString &path, const ScenarioOptions &options, QString *error)
{
    const Scene scene = stillScene(Vec2(-1500, 1200), {{0, Vec2(-4300, 0)},
                                                       {1, Vec2(-3000, -800)},
                                                       {2, Vec2(-2000, -1800)},
                                                       {3, Vec2(450, 1875)},
                                                       {4, Vec2(1350, -1875)}});
    Script s;
    s.cameras = options.cameras;
    s.scene = [scene](double) { return scene; };
    s.referee = stopThenForceStart;
    return writeScript(std::move(s), withLength(options, 60), path, error);
}

bool writeScriptedGoal(const QString &path, const ScenarioOptions &options, QString *error)
{
    const PassScript p = passScript();
    Script s;
    s.cameras = options.cameras;
    s.scene = [p](double t) {
        Scene scene = passStart(p, t);
        scene.ball = goalBall(p, t);
        return scene;
    };
    s.referee = [p](double t) {
        return t < p.goalCalled ? RefereeCall{kForceStart, 0, 0} : RefereeCall{kStop, 0, 1};
    };
    return writeScript(std::move(s), withLength(options, p.goalEnds), path, error);
}

bool writeScriptedIntercept(const QString &path, const ScenarioOptions &options, QString *error)
{
    const PassScript p = passScript();
    Script s;
    s.cameras = options.cameras;
    s.scene = [p](double t) {
        Scene scene = passStart(p, t);
        scene.yellow[std::size_t(p.interceptor)].position = interceptorAt(p, t);
        scene.ball = interceptBall(p, t);
        return scene;
    };
    s.referee = [p](double t) {
        return RefereeCall{t < p.interceptStop ? kForceStart : kStop, 0, 0};
    };
    return writeScript(std::move(s), withLength(options, p.interceptEnds), path, error);
}

bool writeStartup(const QString &path, const ScenarioOptions &options, QString *error)
{
    // frozen-chance stretched to Division A: every robot in the same region.
    const Field a = divisionA();
    const Vec2 stretch(a.length / Field().length, a.width / Field().width);
    Scene scene = chanceScene();
    for (auto *team : {&scene.blue, &scene.yellow})
        for (RobotSpot &r : *team)
            r.position = r.position.cwiseProduct(stretch);
    for (const RobotSpot &r : scene.blue)
        if (r.id == 5)
            scene.ball = r.position + Vec2(kHold, 0);
    Script s;
    s.field = a;
    s.cameras = 4;
    s.geometryFrom = 1.0;
    s.halfUntil = 0.5;
    s.scene = [scene](double) { return scene; };
    s.referee = [](double) { return RefereeCall{kForceStart, 0, 0}; };
    return writeScript(std::move(s), withLength(options, 5), path, error);
}

} // namespace sc::loggen
