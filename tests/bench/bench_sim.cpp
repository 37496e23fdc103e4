// SPDX-License-Identifier: GPL-3.0-or-later
// bench_sim: the physics simulator's cost for docs/performance.md, run by
// hand, never by ctest:
//   bench_sim PLANBASE SITUATION [--opponent PROFILE] [--steps N] [--episodes N]
// 1. The physics world alone: 8 + 8 robots driving circles at up to 3 m/s,
//    the ball kicked about, in 5 ms steps: microseconds a step and times
//    real time.
// 2. Whole episodes as `coach play` plays them (physics, skills, defence,
//    PlanRun at 60 Hz, the uniform policy): game seconds per second.
// Times are the thread's CPU time: the machine may be shared.
#include "engine/io/planbasereader.h"
#include "engine/io/situationio.h"
#include "sim/episode/episodesource.h"
#include "sim/physics/physicsworld.h"

#include <QCoreApplication>
#include <QTextStream>

#include <cmath>
#include <ctime>
#include <optional>

using namespace sc;
using namespace sc::sim;

namespace {

QTextStream out(stdout);

/// s of CPU this thread used: unlike the wall clock, not inflated by other
/// processes on a shared machine.
double cpuSeconds()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + double(t.tv_nsec) * 1e-9;
}

/// Part 1: @p steps physics steps of a field with 8 robots a team.
void benchPhysics(long steps)
{
    PhysicsWorld world(Field{}, PhysicsOptions{}, 1);
    for (int i = 0; i < 8; ++i) {
        world.addRobot(PhysicsWorld::Team::Ours, i, {-3000 + 400.0 * i, -1500}, 0);
        world.addRobot(PhysicsWorld::Team::Theirs, i, {-3000 + 400.0 * i, 1500}, M_PI);
    }
    world.setBall({0, 0}, {4000, 1500});
    const double start = cpuSeconds();
    for (long k = 0; k < steps; ++k) {
        if (k % 3 == 0) { // the control period of 60 Hz
            const double t = world.time();
            for (int i = 0; i < 8; ++i) {
                RobotCommand c;
                c.velocity = 2500 * Eigen::Vector2d(std::cos(t + i), std::sin(t + i));
                c.angularVelocity = 2;
                world.setCommand(PhysicsWorld::Team::Ours, i, c);
                c.velocity = -c.velocity;
                world.setCommand(PhysicsWorld::Team::Theirs, i, c);
            }
        }
        if (k % 400 == 0) // a new kick every 2 s
            world.setBall(world.view().ball, 5000 * Eigen::Vector2d(std::cos(k), std::sin(k)));
        world.step();
    }
    const double us = (cpuSeconds() - start) * 1e6 / double(steps);
    out << "physics, 8 + 8 robots and the ball: " << QString::number(us, 'f', 2) << " us a "
        << world.options().step * 1000 << " ms step, "
        << QString::number(world.options().step * 1e6 / us, 'f', 0) << " x real time\n";
}

/// Part 2: @p episodes episodes of the plans applicable in @p situation.
void benchEpisodes(Coach &coach, const Situation &situation,
                   const std::optional<OpponentProfile> &opponent, int episodes)
{
    Simulator simulator(coach, situation, opponent.value_or(OpponentProfile{}));
    EpisodeSource source(coach, situation, opponent, EpisodeOptions{});
    simulator.setOutcomeSource(source.sourceFor(simulator));
    const double start = cpuSeconds();
    simulator.run(SimulationPolicy::Uniform, episodes, 1);
    const double wall = cpuSeconds() - start;
    double game = 0;
    for (const PlayedEpisode &p : source.played())
        game += p.result.seconds;
    out << "episodes (" << situation.own.size() << " + " << situation.opponents.size()
        << " robots): " << episodes << " in " << QString::number(wall, 'f', 3) << " s, "
        << QString::number(game, 'f', 1) << " s of game, " << QString::number(game / wall, 'f', 0)
        << " x real time, " << QString::number(wall / episodes * 1000, 'f', 2)
        << " ms an episode\n";
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    long steps = 200000;
    int episodes = 200;
    QString opponentPath;
    for (int i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == u"--steps" || args[i] == u"--episodes" || args[i] == u"--opponent") {
            const QString value = args.takeAt(i + 1), name = args.takeAt(i--);
            if (name == u"--steps")
                steps = value.toLong();
            else if (name == u"--episodes")
                episodes = value.toInt();
            else
                opponentPath = value;
        }
    }
    if (args.size() != 2 || steps <= 0 || episodes <= 0) {
        QTextStream(stderr) << "usage: bench_sim PLANBASE SITUATION [--opponent PROFILE] "
                               "[--steps N] [--episodes N]\n";
        return 2;
    }
    auto planbase = readPlanbaseFile(args[0]);
    auto situation = readSituationFile(args[1]);
    std::optional<OpponentProfile> opponent;
    if (!opponentPath.isEmpty()) {
        auto read = readOpponentFile(opponentPath);
        if (!read.value) {
            QTextStream(stderr) << opponentPath << ": error: not an opponent profile\n";
            return 1;
        }
        opponent = std::move(*read.value);
    }
    if (!planbase.value || !situation.value) {
        QTextStream(stderr) << "bench_sim: error: cannot read the planbase or the situation\n";
        return 1;
    }
    benchPhysics(steps);
    Coach coach(std::move(*planbase.value));
    benchEpisodes(coach, *situation.value, opponent, episodes);
    return 0;
}
