#include "robot/hardware/robot_interface.h"

namespace slamm::hardware {

CommandResult RobotInterface::reject_if_busy() {
  const CommandStatus s = command_status();
  if (s.running()) {
    return CommandResult::failure(
        CommandError::busy, std::string("a ") + to_string(s.kind) + " command is still running");
  }
  return CommandResult::success();
}

CommandResult RobotInterface::send_trajectory(const JointTrajectory& trajectory) {
  if (CommandResult r = reject_if_busy(); !r.ok()) return r;
  const JointState now = read_joint_state();
  if (CommandResult r = check_trajectory(model_, limits_, now.position, trajectory); !r.ok())
    return r;
  return start_trajectory(trajectory);
}

CommandResult RobotInterface::gripper(Side side, GripperAction action) {
  if (CommandResult r = reject_if_busy(); !r.ok()) return r;
  return start_gripper(side, action);
}

CommandResult RobotInterface::head_pan(double angle) {
  if (CommandResult r = reject_if_busy(); !r.ok()) return r;
  if (CommandResult r = check_head_pan(model_, angle); !r.ok()) return r;
  return start_head_pan(angle);
}

CommandResult RobotInterface::wait(double timeout_s) {
  // A NaN or negative timeout means "do not wait": the answer is what poll() would say.
  return wait_for_command(timeout_s > 0 ? timeout_s : 0.0);
}

}  // namespace slamm::hardware
