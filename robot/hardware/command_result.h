// Typed outcomes of robot commands: every rejection and every failure is a reason from one
// enum with a one-line detail, returned by value - never an exception from deep inside a
// backend. Both the shared safety layer and the backends report through these.
#pragma once

#include <string>

namespace slamm::hardware {

enum class CommandError {
  none,
  // Rejected before anything moved:
  busy,               // a previous command is unfinished (poll/wait for it, or stop)
  empty_trajectory,   // no waypoint for either arm
  not_finite,         // a NaN or infinity in a time, position or target
  bad_timing,         // waypoint times negative or not strictly increasing
  start_mismatch,     // a waypoint at t = 0 that is not where the arm is
  position_limit,     // a joint target outside the joint's limits
  velocity_limit,     // a segment faster than the joint's velocity limit (times the scale)
  below_table,        // the end effector would go below the table top plus its margin
  outside_workspace,  // the end effector would leave the workspace box
  // Ended without success after starting:
  stopped,           // stop() halted it
  tracking_error,    // the arm fell too far behind the trajectory (blocked?) and was halted
  goal_not_reached,  // not at the goal within the goal time after the last waypoint
  timeout,           // wait() ran out; the command is still running
  backend_failure,   // the backend failed (simulation diverged, connection lost)
};
const char* to_string(CommandError error);

struct CommandResult {
  CommandError error = CommandError::none;
  std::string detail;  // one line naming the arm, joint, waypoint and values involved

  bool ok() const { return error == CommandError::none; }
  static CommandResult success() { return {}; }
  static CommandResult failure(CommandError e, std::string why) { return {e, std::move(why)}; }
};

enum class CommandKind { none, trajectory, gripper, head_pan };
const char* to_string(CommandKind kind);

// What the robot is doing: nothing yet, running a command, or done with one (its result).
struct CommandStatus {
  enum class State { idle, running, finished };
  State state = State::idle;
  CommandKind kind = CommandKind::none;
  CommandResult result;  // meaningful when finished

  bool running() const { return state == State::running; }
};

}  // namespace slamm::hardware
