// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "sim/defence/defence.h"
#include "sim/robotcommand.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>

/// A world for the defence tests without physics: defenders move exactly as
/// commanded (x += v dt), the ball and our robots with their velocities.
struct DefenceScene
{
    static constexpr double kPeriod = 1.0 / 60;

    sc::Field field;
    sc::sim::WorldView view;
    /// Highest commanded speed per defender id, and the closest two
    /// defenders came, over every run() so far.
    std::map<int, double> maxSpeed;
    double minDefenderDistance = std::numeric_limits<double>::infinity();

    static sc::sim::BodyState body(int id, double x, double y)
    {
        sc::sim::BodyState b;
        b.id = id;
        b.position = {x, y};
        return b;
    }
    sc::sim::BodyState &theirs(int id) { return find(view.theirs, id); }
    sc::sim::BodyState &ours(int id) { return find(view.ours, id); }

    /// Plays @p seconds of control periods; @p before (if given) may change
    /// the world before each one (a pass, an attacker running).
    void run(sc::sim::Defence &defence, double seconds,
             const std::function<void(sc::sim::WorldView &)> &before = {})
    {
        const int steps = int(seconds / kPeriod + 0.5);
        for (int i = 0; i < steps; ++i) {
            if (before)
                before(view);
            const std::vector<sc::sim::RobotCommand> commands = defence.commands(view);
            for (std::size_t k = 0; k < view.theirs.size(); ++k) {
                sc::sim::BodyState &b = view.theirs[k];
                b.velocity = commands.at(k).velocity;
                b.position += b.velocity * kPeriod;
                b.heading += commands[k].angularVelocity * kPeriod;
                maxSpeed[b.id] = std::max(maxSpeed[b.id], b.velocity.norm());
            }
            for (sc::sim::BodyState &b : view.ours)
                b.position += b.velocity * kPeriod;
            view.ball += view.ballVelocity * kPeriod;
            view.time += kPeriod;
            noteDistances();
        }
    }

private:
    static sc::sim::BodyState &find(std::vector<sc::sim::BodyState> &bodies, int id)
    {
        return *std::find_if(bodies.begin(), bodies.end(),
                             [id](const sc::sim::BodyState &b) { return b.id == id; });
    }
    void noteDistances()
    {
        for (std::size_t i = 0; i < view.theirs.size(); ++i)
            for (std::size_t j = i + 1; j < view.theirs.size(); ++j)
                minDefenderDistance =
                    std::min(minDefenderDistance,
                             (view.theirs[i].position - view.theirs[j].position).norm());
    }
};
