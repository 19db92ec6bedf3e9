// Where the robot's commanded joints live in MuJoCo's arrays, and the servo loop around them:
// reading joint positions and velocities as robot::RobotState, setting position targets, and
// the feed-forward torques (gravity compensation and velocity feed-forward) that the physics
// world applies every step.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"

namespace slamm::sim {

// What the servos are told: joint position targets, and the velocity and acceleration the
// trajectory has there. Velocity feeds the damping term forward and acceleration the inertia
// (M(q) a, coupling between joints included), so a moving target is tracked without lag; the
// position servo only corrects what the model does not know (contacts). Gripper entries of
// `velocity` and `acceleration` are unused: the fingers are servoed on position alone.
struct RobotTargets {
  robot::RobotState position;
  robot::RobotState velocity;
  robot::RobotState acceleration;
};

// Arms at baxter_interface's neutral pose, head straight ahead, grippers open: where the
// simulated robot starts.
robot::RobotState neutral_robot_state(const robot::RobotModel& model);

class RobotJoints {
 public:
  // Throws std::runtime_error if the model lacks a joint or actuator of the robot.
  RobotJoints(const mjModel& m, const robot::RobotModel& robot);

  robot::RobotState positions(const mjData& d) const;
  robot::RobotState velocities(const mjData& d) const;
  // Places the joints (velocities zero): for the initial configuration and tests, never a way
  // to move the robot during a run. Follow with mj_forward.
  void set_positions(const robot::RobotState& q, mjData& d) const;
  // Position targets into ctrl; the mimic finger gets its mimic rule's target.
  void set_position_targets(const robot::RobotState& q, mjData& d) const;
  // Between mj_step1 and mj_step2: qfrc_applied = bias (gravity, Coriolis) + damping * target
  // velocity + M(q) * target acceleration on every robot dof. Baxter compensates gravity in
  // its own controller; here the compensation is exact and costs no actuator effort.
  void apply_feedforward(const mjModel& m, const RobotTargets& targets, mjData& d);

  // Every robot dof (arms, head, both fingers of each gripper).
  const std::vector<int>& dofs() const { return dofs_; }

 private:
  struct Slot {
    int qpos = -1, dof = -1, actuator = -1;
  };
  Slot slot(const mjModel& m, const std::string& joint) const;

  std::array<std::array<Slot, robot::kArmDof>, 2> arms_{};
  Slot head_{};
  std::array<Slot, 2> finger_{}, mimic_{};
  std::array<robot::Mimic, 2> mimic_rule_{};
  std::vector<int> dofs_;
  std::vector<mjtNum> acceleration_, force_;  // nv-sized scratch for M * a
};

}  // namespace slamm::sim
