// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "engine/model/field.h"
#include "engine/model/opponentprofile.h"
#include "sim/defence/controller.h"
#include "sim/defence/viewhistory.h"
#include "sim/robotcommand.h"

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace sc::sim {

/// The simulated opponents ("theirs", defending the goal at +x): each robot
/// plays the behaviour its opponent profile gives it (keeper, mark, zone,
/// press or stand), with that behaviour's speed limit and reaction time,
/// and keeps clear of the other robots. Pure geometry: it says what
/// velocities the defenders want; the physics decides what they get.
class Defence
{
public:
    /// @p profile nullptr, or one without `<defence>`: the robot nearest its
    /// goal inside its penalty area keeps goal, the others stand. Who plays
    /// what is decided here, from @p start.
    Defence(const Field &field, const OpponentProfile *profile, const WorldView &start);
    ~Defence();
    Defence(const Defence &) = delete;
    Defence &operator=(const Defence &) = delete;

    /// One command per robot of @p view.theirs, in its order; called every
    /// control period with increasing view.time.
    std::vector<RobotCommand> commands(const WorldView &view);

    /// The behaviour robot @p id plays (robots the start did not assign play `others`).
    const OpponentProfile::Behaviour &behaviourOf(int id) const;

private:
    Controller &controllerFor(int id);
    RobotCommand commandFor(const BodyState &self, const WorldView &view);

    Field mField;
    std::map<int, OpponentProfile::Behaviour> mAssigned;
    OpponentProfile::Behaviour mOthers;
    std::map<int, std::unique_ptr<Controller>> mControllers;
    ViewHistory mHistory;
};

} // namespace sc::sim
