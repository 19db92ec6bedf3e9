// The numbers of the parallel gripper that grasp and poke generation need, measured from the
// robot description's collision shapes (not hard-coded), in the endpoint frame of the arm:
// z along the approach (out of the palm between the fingers), y the fingers' closing axis.
#pragma once

#include "robot/kinematics/robot_model.h"
#include "robot/planning/robot_collision_model.h"

namespace slamm::planning {

struct GripperGeometry {
  double open_width = 0, closed_width = 0;  // gap between the fingers at the stroke's ends
  double finger_length = 0;
  // How far behind the endpoint the palm starts: the nearest point along +z of the hand,
  // gripper base and wrist shapes (what must stay clear of the object's near face).
  double palm_depth = 0;
  // How far the finger shapes reach beyond the endpoint along +z.
  double tip_beyond = 0;
  // Half thickness of a finger along the endpoint's x (the push face in a poke).
  double finger_half_thickness = 0;
  // How far the hand, gripper base and wrist shapes reach from the approach axis along x
  // (a side grasp's approach is horizontal, x vertical: the gripper's reach below the grasp).
  double body_half_height = 0;
};

GripperGeometry gripper_geometry(const RobotCollisionModel& robot, robot::Side side);

}  // namespace slamm::planning
