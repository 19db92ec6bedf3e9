// The simulated Baxter behind a real Baxter's wire contract (baxter.md sections 4-5), as Drake's
// hardware_sim puts its simulator behind the LCM messages of the real hardware: it publishes
// /robot/joint_states, serves control_msgs/FollowJointTrajectory at
// robot/limb/<side>/follow_joint_trajectory, and takes JointCommand (position modes), head pan,
// gripper grip/release and enable/stop, all by driving a SimRobot through the same
// RobotInterface every backend speaks. `slamm sim --ros` runs it; RosRobot talks to it exactly
// as to the real robot.
//
// Where it differs from a real Baxter: one command runs at a time (the hardware contract's
// rule), so goals of the two arms start together only when they carry the same start stamp
// (RosRobot does that), and a gripper or head command waits for a running trajectory; a goal
// for an arm that is moving preempts the running one; the robot starts enabled.
#pragma once

#include <functional>
#include <memory>

#include "robot/hardware/sim_robot.h"

namespace slamm::ros1 {

struct SimBaxterNodeOptions {
  double joint_state_rate_hz = 100;  // a real Baxter publishes /robot/joint_states at 100 Hz
};

class SimBaxterNode {
 public:
  // Needs join_ros_graph() first. Advertises the topics and starts the action servers.
  explicit SimBaxterNode(hardware::SimRobot& robot, const SimBaxterNodeOptions& options = {});
  ~SimBaxterNode();
  SimBaxterNode(const SimBaxterNode&) = delete;
  SimBaxterNode& operator=(const SimBaxterNode&) = delete;

  // One tick: handles what arrived, starts the commands that are due, advances the simulation
  // by `seconds` (whole physics steps), ends the goals whose motion ended and publishes the
  // joint states when due. Throws std::runtime_error if the physics diverges (the running goals
  // are aborted first).
  void step(double seconds);

  // Ticks every `tick_s` of wall time, so that simulated time keeps the wall clock's pace (or
  // falls behind it, if the machine cannot keep up), until keep_going() is false or ROS shuts
  // down. after_step() runs after each tick (the camera publishes from it).
  void run_in_real_time(const std::function<bool()>& keep_going,
                        const std::function<void()>& after_step = {}, double tick_s = 0.01);

  // Goals that reached their end, by outcome, since construction (for tests and the log).
  struct Counts {
    int succeeded = 0, aborted = 0, rejected = 0, canceled = 0;
  };
  Counts counts() const;

 private:
  struct Wire;
  std::unique_ptr<Wire> wire_;
};

}  // namespace slamm::ros1
