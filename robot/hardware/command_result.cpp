#include "robot/hardware/command_result.h"

namespace slamm::hardware {

const char* to_string(CommandError error) {
  switch (error) {
    case CommandError::none:
      return "none";
    case CommandError::busy:
      return "busy";
    case CommandError::empty_trajectory:
      return "empty_trajectory";
    case CommandError::not_finite:
      return "not_finite";
    case CommandError::bad_timing:
      return "bad_timing";
    case CommandError::start_mismatch:
      return "start_mismatch";
    case CommandError::position_limit:
      return "position_limit";
    case CommandError::velocity_limit:
      return "velocity_limit";
    case CommandError::below_table:
      return "below_table";
    case CommandError::outside_workspace:
      return "outside_workspace";
    case CommandError::stopped:
      return "stopped";
    case CommandError::tracking_error:
      return "tracking_error";
    case CommandError::goal_not_reached:
      return "goal_not_reached";
    case CommandError::timeout:
      return "timeout";
    case CommandError::backend_failure:
      return "backend_failure";
  }
  return "unknown";
}

const char* to_string(CommandKind kind) {
  switch (kind) {
    case CommandKind::none:
      return "none";
    case CommandKind::trajectory:
      return "trajectory";
    case CommandKind::gripper:
      return "gripper";
    case CommandKind::head_pan:
      return "head_pan";
  }
  return "unknown";
}

}  // namespace slamm::hardware
