// What `slamm run --ros` tells the ROS graph while it runs: its state on /slamm/status
// (std_msgs/String holding one JSON object, latched, so a node that joins late reads the
// latest), and each learned object's pose on /tf (tf2_msgs/TFMessage, as tf2_ros's broadcaster
// sends it) as the frame object_NN under Baxter's `base`. No ROS type appears here.
#pragma once

#include <Eigen/Geometry>

#include <memory>
#include <string>

namespace slamm::ros1 {

inline constexpr const char* kRunStatusTopic = "/slamm/status";
inline constexpr const char* kRobotBaseFrame = "base";

class RunStatusPublisher {
 public:
  // Needs join_ros_graph() first.
  RunStatusPublisher();
  ~RunStatusPublisher();
  RunStatusPublisher(const RunStatusPublisher&) = delete;
  RunStatusPublisher& operator=(const RunStatusPublisher&) = delete;

  void status(const std::string& json);
  // `child` (e.g. object_00) at `T_base_child`, stamped now.
  void transform(const std::string& child, const Eigen::Isometry3d& T_base_child);

 private:
  struct Wire;
  std::unique_ptr<Wire> wire_;
};

}  // namespace slamm::ros1
