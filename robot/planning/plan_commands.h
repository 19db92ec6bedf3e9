// A timed plan as the commands a RobotInterface (robot/hardware) takes, in order: the gripper
// set for the plan's start (closed for a poke, open for a grasp), then one joint trajectory
// per run of arm motion, split where the gripper closes on the object and where it lets go of
// it (a grasp that puts its object back). `slamm sim` and the tests that execute plans use
// this one conversion, so a test executes what the program does.
#pragma once

#include <string>
#include <vector>

#include "robot/hardware/joint_trajectory.h"
#include "robot/hardware/robot_interface.h"
#include "robot/planning/plan.h"

namespace slamm::planning {

struct PlanCommand {
  enum class Kind { gripper, trajectory };
  Kind kind = Kind::trajectory;
  robot::Side side = robot::Side::left;
  hardware::GripperAction grip = hardware::GripperAction::close;  // gripper
  hardware::JointTrajectory trajectory;                           // trajectory
  std::string label;  // "gripper close", "transit+poke+retreat", ...
  // A grasp's close on its object, and every command after it until the fingers open to put it
  // back: the fingers should hold the object (what a backend watches to tell that it was dropped).
  bool holds_object = false;
};

std::vector<PlanCommand> plan_commands(const ManipulationPlan& plan);

}  // namespace slamm::planning
