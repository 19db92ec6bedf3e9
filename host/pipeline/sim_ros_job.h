// `slamm sim --ros`: the simulated world as a ROS node that behaves like a Baxter on the wire
// (robot/ros/sim_baxter_node.h: /robot/joint_states, the arms' follow_joint_trajectory actions,
// JointCommand, head pan, grippers, enable/stop) and publishes its head camera - rgb8 colour,
// 16UC1 depth in mm, CameraInfo - at the scene camera's rate (20 Hz) from the GPU renderer.
// Simulated time keeps the wall clock's pace, or falls behind it where the machine cannot keep
// up; messages carry wall-clock stamps. The camera renders on a thread of its own and drops
// frames where rendering (lavapipe) cannot keep its rate, so that the robot keeps its pace;
// each frame is stamped with the moment its state was captured. Runs until SIGINT/SIGTERM or
// for --duration simulated seconds.
#pragma once

#include <filesystem>
#include <optional>

#include "robot/ros/rgbd_topics.h"

namespace slamm {

struct SimRosOptions {
  std::optional<std::filesystem::path> scene;  // default: the embedded default scene
  double duration_s = 0;                       // simulated seconds; 0 = until interrupted
  bool camera = true;                          // false: the robot only (no GPU needed)
  ros1::RgbdTopics topics;
};

// Throws SceneError / InputError / std::runtime_error (no master) with one-line messages.
void run_sim_ros(const SimRosOptions& options);

}  // namespace slamm
