// Straight-line motions of the poke probe, the stand-in for Baxter's fingertip (mjcf_writer.h):
// what the arm's Cartesian "line to the poke end" (DESIGN.md section 5, Robot) will do once the
// arms exist, reduced to a point that moves at constant speed.
#pragma once

#include <Eigen/Core>

#include "robot/sim/physics_world.h"

namespace slamm::sim {

// Moves the fingertip from where it is to `to` at `speed` (m/s), one increment per physics step,
// so that contacts push objects instead of teleporting through them. Returns the steps taken.
int move_probe_to(PhysicsWorld& world, const Eigen::Vector3d& to, double speed);

// One poke: the probe jumps from its park to `start` (which must be clear of every object),
// drives to `end`, backs out along the same line to `start`, and parks again.
// Returns the steps taken.
int poke(PhysicsWorld& world, const Eigen::Vector3d& start, const Eigen::Vector3d& end,
         double speed);

}  // namespace slamm::sim
