// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sim/defence/controller.h"

namespace sc::sim {

/// Holds its place: aims where it is, with a speed limit of 0, so its
/// command is always velocity 0 (a stand-in for a defender that does not
/// take part, and the default for robots without a behaviour).
class Stand : public Controller
{
public:
    Stand() : Controller({0, 0}) {}
    Eigen::Vector2d aim(const WorldView &, const BodyState &self) override { return self.position; }
};

} // namespace sc::sim
