// The one contract every robot backend speaks (the ros2_control / Drake pattern): the planner
// and the pipeline talk to a RobotInterface and never know whether MuJoCo or a real Baxter is
// behind it. The public calls are not virtual: each one runs the shared safety layer
// (safety.h) and the one-command-at-a-time rule here, then hands the checked command to the
// backend through the protected hooks. A backend cannot skip the checks.
//
// Commands run asynchronously: send_trajectory / gripper / head_pan return at once (accepted,
// or rejected with a reason), then poll() or wait() tell how it ends. Only one command runs at
// a time; anything sent meanwhile is rejected as `busy`. stop() is always accepted.
#pragma once

#include "robot/hardware/command_result.h"
#include "robot/hardware/joint_trajectory.h"
#include "robot/hardware/safety.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"

namespace slamm::hardware {

// Measured joints: positions and velocities of both arms, the head pan and the grippers'
// finger joints (robot::RobotState layout: gripper = finger joint position in m, 0 = closed).
struct JointState {
  robot::RobotState position;
  robot::RobotState velocity;
  double time = 0;  // s on the backend's clock (simulated time in the simulator)
};

enum class GripperAction { open, close };

class RobotInterface {
 public:
  virtual ~RobotInterface() = default;
  RobotInterface(const RobotInterface&) = delete;
  RobotInterface& operator=(const RobotInterface&) = delete;

  const robot::RobotModel& model() const { return model_; }
  const SafetyLimits& safety_limits() const { return limits_; }

  JointState joint_state() { return read_joint_state(); }

  // Checked against the safety limits from the measured state, then started.
  CommandResult send_trajectory(const JointTrajectory& trajectory);
  // Open: fingers to the open end of their stroke. Close: towards the closed end until they
  // stop - at the end of the stroke, or squeezing an object with the gripper's full effort.
  CommandResult gripper(Side side, GripperAction action);
  CommandResult head_pan(double angle);

  // Never blocks.
  CommandStatus poll() { return command_status(); }
  // Blocks until the running command ends or `timeout_s` passes on the robot's clock; returns
  // the command's result, or `timeout` (the command keeps running). With nothing running it
  // returns the last result at once.
  CommandResult wait(double timeout_s);
  // Halts every motion where it is and ends the running command as `stopped`. The grippers
  // keep their grip: stopping must not drop what the robot holds.
  void stop() { halt(); }

 protected:
  RobotInterface(robot::RobotModel model, SafetyLimits limits)
      : model_(std::move(model)), limits_(std::move(limits)) {}

  // The backend's hooks. start_* receive commands that passed every check while nothing was
  // running; they return at once, with a failure only if the backend cannot take it.
  virtual JointState read_joint_state() = 0;
  virtual CommandResult start_trajectory(const JointTrajectory& trajectory) = 0;
  virtual CommandResult start_gripper(Side side, GripperAction action) = 0;
  virtual CommandResult start_head_pan(double angle) = 0;
  virtual CommandStatus command_status() = 0;
  virtual CommandResult wait_for_command(double timeout_s) = 0;
  virtual void halt() = 0;

 private:
  CommandResult reject_if_busy();

  robot::RobotModel model_;
  SafetyLimits limits_;
};

}  // namespace slamm::hardware
