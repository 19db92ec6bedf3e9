// The real Baxter's backend of the hardware interface, over ROS1 (baxter.md section 4):
// joint state from /robot/joint_states; each arm's part of a trajectory as a goal of
// control_msgs/FollowJointTrajectory at robot/limb/<side>/follow_joint_trajectory, or, where no
// action server answers, streamed as JointCommand position targets at 100 Hz; the head through
// HeadPanCommand, the grippers through EndEffectorCommand (grip / release).
//
// The shared safety layer runs before anything is sent (robot_interface.h). On top of it a
// watchdog runs on its own thread: if joint states stop arriving while a command runs, or a
// trajectory is not done well after its last waypoint, it cancels the goals, commands the arms
// to hold where they were last seen, and ends the command as backend_failure with the reason.
//
// The same class drives `slamm sim --ros` (the simulated Baxter behind the same wire), which is
// how it is tested without a robot. Times are the ROS clock's (wall time).
#pragma once

#include <memory>

#include "robot/hardware/robot_interface.h"

namespace slamm::ros1 {

struct RosRobotOptions {
  hardware::SafetyLimits limits;
  // Joint states older than this while a command runs: the robot (or the link) is gone.
  double watchdog_s = 0.5;
  // A trajectory not done this long after its last waypoint (on top of its own goal time):
  // the goal is cancelled and reported.
  double goal_slack_s = 3.0;
  // Both arms' goals carry the same start stamp, this far ahead, so they start together.
  double start_delay_s = 0.1;
  // How long the constructor waits for the first joint states and the action servers.
  double connect_timeout_s = 5.0;
  // Streams JointCommand at 100 Hz instead of using the trajectory action (also what happens
  // when no action server answers within connect_timeout_s).
  bool stream_joint_commands = false;
};

class RosRobot final : public hardware::RobotInterface {
 public:
  // Needs join_ros_graph() first. Throws std::runtime_error with one line when no joint states
  // arrive on /robot/joint_states within connect_timeout_s.
  RosRobot(robot::RobotModel model, const RosRobotOptions& options);
  ~RosRobot() override;

  // True when trajectories go through the action (false: streamed JointCommands).
  bool uses_trajectory_action() const;

  // The joints as they were at `stamp` (s on the ROS clock), interpolated between the joint
  // states around it from the last 2 s: what the robot looked like in a camera frame with that
  // stamp (its self-mask must match the image, not the robot some 100 ms later). Outside the
  // history: the oldest state, or the newest.
  hardware::JointState joint_state_at(double stamp);

 protected:
  hardware::JointState read_joint_state() override;
  hardware::CommandResult start_trajectory(const hardware::JointTrajectory& trajectory) override;
  hardware::CommandResult start_gripper(hardware::Side side, hardware::GripperAction action) override;
  hardware::CommandResult start_head_pan(double angle) override;
  hardware::CommandStatus command_status() override;
  hardware::CommandResult wait_for_command(double timeout_s) override;
  void halt() override;

 private:
  struct Wire;  // everything of ROS: publishers, subscribers, action clients, the watchdog
  std::unique_ptr<Wire> wire_;
};

}  // namespace slamm::ros1
