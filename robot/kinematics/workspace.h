// Where an arm's end effector (each arm's gripper endpoint, the IK tool frame) may go, in the
// robot's base frame. One definition for the safety layer (robot/hardware), which refuses a
// trajectory that leaves it, and the planner (robot/planning), which plans inside it: with two
// copies a plan could be refused at execution (a transit at the box's top did exactly that).
// The base frame stands level (Baxter's torso), so "height" is base z.
#pragma once

#include <Eigen/Geometry>

namespace slamm::robot {

struct Workspace {
  Eigen::AlignedBox3d box;  // the endpoint stays inside; empty: no bound (a scene without one)
  double table_top_z = 0;   // height of the table top
  // The endpoint stays at least this far above the table top. The endpoint sits 2.5 mm above
  // the fingertips of a gripper pointing down, so 5 mm lets a poke or grasp skim the table;
  // negative values would allow the endpoint to dip below the top by that much.
  double min_height_above_table = 0.005;

  bool bounded() const { return !box.isEmpty(); }
  double floor() const { return table_top_z + min_height_above_table; }
  // How far p is inside: the smallest distance to a face of the box or down to the floor
  // (negative: outside by that much). +infinity when unbounded.
  double clearance(const Eigen::Vector3d& p) const;
};

}  // namespace slamm::robot
