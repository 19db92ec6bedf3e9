// `slamm run --ros`'s session (run_session.h): a Baxter through the real-robot backend
// (robot/ros/ros_robot.h) and the head's RGB-D camera from ROS topics (host/io/ros_camera.h) -
// the real ones, or `slamm sim --ros` behind the same wire. Built with ROS only.
//
// A live camera does not wait for the pipeline, which on a software renderer takes most of a
// second per frame, while the head pans at its own speed. So the exploration here is
// stop-and-go: the head turns by a small step, stops, and the first frame captured after it
// stopped is the next frame (frame-to-frame motion stays small whatever the pipeline's speed).
// Otherwise each step takes the newest frame not seen yet; the joints a frame shows are looked
// up at its stamp (RosRobot::joint_state_at), and the camera's pose follows from the head's
// kinematics, placed as `workspace` places the robot.
//
// The run's state goes to /slamm/status and each learned object to /tf
// (robot/ros/run_status_publisher.h).
#pragma once

#include <memory>

#include "host/pipeline/run_session.h"
#include "robot/ros/rgbd_topics.h"

namespace slamm {

struct RosSessionOptions {
  ros1::RgbdTopics topics;
  int explore_frames = 40;         // one sweep of the head from -amplitude to +amplitude
  double explore_amplitude = 0.3;  // rad either side of straight ahead
  double frame_timeout_s = 10;     // no frame for this long: the camera is gone
  double watchdog_s = 0.5;         // RosRobotOptions::watchdog_s
};

class RosSession final : public RunSession {
 public:
  // Joins the ROS graph (ROS_MASTER_URI), waits for the robot's joint states and the camera's
  // first frame; throws std::runtime_error / InputError with one line naming what is missing.
  RosSession(const sim::Scene& workspace, const RosSessionOptions& options);
  ~RosSession() override;

  const Intrinsics& intrinsics() const override;
  const robot::RobotModel& robot_model() const override;
  const sim::Scene& scene() const override;
  bool step(const std::function<void(const SimRecord&)>& sink) override;
  void manipulate(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                  Manipulation kind, const planning::GraspRequest& grasp) override;
  void look(double head_pan) override;
  bool idle() const override;
  const std::optional<std::string>& last_plan_failure() const override;
  const std::optional<std::string>& last_execution_failure() const override;
  const std::optional<std::string>& dropped() const override;
  std::optional<robot::Side> holding() const override;
  std::string frame_source_note() const override;
  void report_status(const std::string& json) override;
  void report_object(int id, const Pose& world_from_object) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slamm
