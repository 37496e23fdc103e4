// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/gamestate.h"

#include <optional>
#include <vector>

namespace sc {

struct Robot
{
    int id = 0;
    Vec2 position = Vec2::Zero();
    /// The region the document placed the robot by (`region="34"`), 0 when
    /// it was given by x/y. Kept so that a written situation reads back the same.
    int givenRegion = 0;
    bool operator==(const Robot &) const = default;
};

/// A world model snapshot: where the ball and every robot are.
struct Situation
{
    static constexpr double kBallCarrierDistance = 200; ///< mm, ball to robot centre

    std::optional<Field> field;
    std::optional<Vec2> ball;
    std::vector<Robot> own;
    std::vector<Robot> opponents;
    std::optional<int> ballCarrierId; ///< explicit `<ballcarrier id>`
    /// Running play or a set piece (`<situation gamestate>`): decides which
    /// plans may apply (a plan without a `gamestate` condition: running only).
    GameState gameState = GameState::Running;

    /// Index into `own` of the ball carrier: the explicit one, else the own
    /// robot nearest the ball if within 200 mm of it; -1 if there is none.
    int ballCarrierIndex() const;
    /// Region of an own robot under @p f (its given region when placed by region).
    static int regionOf(const Robot &robot, const Field &f)
    {
        return robot.givenRegion ? robot.givenRegion : f.regionAt(robot.position);
    }
    int indexOfOwn(int id) const;
    bool operator==(const Situation &) const = default;
};

} // namespace sc
