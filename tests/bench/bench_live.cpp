// SPDX-License-Identifier: GPL-3.0-or-later
// bench_live: the live Coach's cost per datagram, from a vision packet's
// arrival (its bytes in memory) to the decision, over a synthetic 30-minute
// stream: 4 cameras at 60 Hz, 11 robots a team on a Division A field,
// referee at 10 Hz; and the heap in use after the first minute and at the
// end. For docs/performance.md; run by hand, never by ctest:
//   bench_live PLANBASE [--minutes N] [--filter]
#include "syntheticgame.h"

#include "engine/io/planbasereader.h"
#include "ssl/livecoach.h"
#include "ssl/worldmodel.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>

#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace sc;

namespace {

/// 11 robots a team circling their half, the ball with blue robot 5.
void scene(double t, std::vector<loggen::RobotSpot> &blue, std::vector<loggen::RobotSpot> &yellow,
           Vec2 &ball)
{
    blue.clear();
    yellow.clear();
    for (int i = 0; i < 11; ++i) {
        const double a = 0.3 * t + i * 0.57;
        blue.push_back({i, Vec2(-3000 + 2500 * std::cos(a), 3500 * std::sin(a))});
        yellow.push_back({i, Vec2(3000 + 2500 * std::cos(-a), 3500 * std::sin(-a))});
    }
    ball = blue[5].position + Vec2(90, 0);
}

double percentile(std::vector<double> v, double p)
{
    if (v.empty())
        return 0;
    const auto k = std::size_t(p * double(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QTextStream out(stdout);
    const QStringList args = app.arguments();
    if (args.size() < 2) {
        out << "usage: bench_live PLANBASE [--minutes N] [--filter]\n";
        return 2;
    }
    const int minutes = args.size() > 3 && args[2] == u"--minutes" ? args[3].toInt() : 30;
    PlanbaseReadResult read = readPlanbaseFile(args[1]);
    if (!read.value)
        return 1;
    Coach coach(std::move(*read.value));
    ssl::WorldModel world(ssl::TeamColor::Blue);
    world.vision().setFiltering(args.contains(u"--filter")); // the Kalman filter's cost
    ssl::LiveCoach live(coach, ssl::TeamColor::Blue);
    Field divisionA;
    divisionA.length = 12000;
    divisionA.width = 9000;
    world.feedVision(loggen::geometryPacket(divisionA));
    world.feedReferee(loggen::refereePacket(3, 1, 0, 0, false, 1));

    std::vector<double> all;     // µs per vision datagram
    std::vector<double> decided; // µs per datagram that completed a frame
    std::vector<loggen::RobotSpot> blue, yellow, seenBlue, seenYellow;
    Vec2 ball;
    std::size_t heapAfterMinute = 0;
    QElapsedTimer clock;
    const int frames = minutes * 60 * 60;
    // Room for every sample from the start: the heap figures are the pipeline's.
    all.reserve(std::size_t(frames) * 4 / 7 + 8);
    decided.reserve(std::size_t(frames) * 4 / 7 + 8);
    for (int i = 0; i < frames; ++i) {
        const double t = i / 60.0;
        scene(t, blue, yellow, ball);
        if (i % 6 == 0)
            world.feedReferee(loggen::refereePacket(3, 1, 0, 0, false, std::uint64_t(t * 1e6)));
        for (int k = 0; k < 4; ++k) { // quadrants, no overlap
            auto mine = [k](const Vec2 &p) {
                return (p.x() >= 0) == (k % 2 == 1) && (p.y() >= 0) == (k >= 2);
            };
            seenBlue.clear();
            seenYellow.clear();
            for (const auto &r : blue)
                if (mine(r.position))
                    seenBlue.push_back(r);
            for (const auto &r : yellow)
                if (mine(r.position))
                    seenYellow.push_back(r);
            const std::vector<Vec2> balls =
                mine(ball) ? std::vector<Vec2>{ball} : std::vector<Vec2>{};
            const QByteArray packet = loggen::visionPacket(k, std::uint32_t(i), 1e9 + t, balls,
                                                           {0.9f}, seenYellow, seenBlue);
            clock.start();
            const bool frame = world.feedVision(packet) == ssl::WorldModel::Input::NewFrame;
            if (frame)
                live.update(t, world.situation(), world.referee());
            const double us = double(clock.nsecsElapsed()) / 1000;
            if (i % 7 == 0) // a sample keeps the bench's own memory flat
                (frame ? decided : all).push_back(us);
        }
        if (i == 3600)
            heapAfterMinute = mallinfo2().uordblks;
    }
    const std::size_t heapEnd = mallinfo2().uordblks;
    std::int64_t applicable = 0;
    std::int64_t picked = 0;
    for (const ssl::PlanCounts &c : live.counts()) {
        applicable += c.applicable;
        picked += c.picked;
    }
    out << "minutes " << minutes << ", datagrams " << frames * 4 << ", plans applicable in "
        << applicable << " frame-plans, picked " << picked << "\n"
        << "other datagrams: median " << percentile(all, 0.5) << " us, p99 "
        << percentile(all, 0.99) << " us\n"
        << "frame-completing datagrams (merge + Coach cycle): median " << percentile(decided, 0.5)
        << " us, p99 " << percentile(decided, 0.99) << " us\n"
        << "heap in use after 1 min " << heapAfterMinute << " B, at the end " << heapEnd
        << " B (the samples' storage is reserved before the first)\n";
    return 0;
}
