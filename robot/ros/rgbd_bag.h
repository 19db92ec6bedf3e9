// RGB-D runs as rosbags (librosbag_storage): the writer records what the simulated head camera
// and the joint encoders saw (`slamm sim --out-bag`), the reader gives a recorded run's frames
// in time order (host/io/bag_dataset.h makes it a data set every verb reads). Topics and
// encodings are those of a live camera (rgbd_topics.h, rgbd_decoding.h), so a bag recorded
// from a real robot with `rosbag record` reads the same way.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/hardware/robot_interface.h"
#include "robot/ros/rgbd_publisher.h"
#include "robot/ros/rgbd_subscriber.h"
#include "robot/ros/rgbd_topics.h"

namespace slamm::ros1 {

// A bag slamm cannot read; what() is one line naming the bag (and the topic, if it is one's).
struct RgbdBagError : std::runtime_error {
  RgbdBagError(const std::filesystem::path& bag, const std::string& problem)
      : std::runtime_error(bag.string() + ": " + problem), problem_(problem) {}
  const std::string& problem() const { return problem_; }

 private:
  std::string problem_;
};

// Writes under a temporary name beside `path` and renames it into place in close(): a bag that
// was not closed (an error, Ctrl-C) is removed, never left looking complete.
class RgbdBagWriter {
 public:
  explicit RgbdBagWriter(std::filesystem::path path, RgbdTopics topics = {});
  ~RgbdBagWriter();
  RgbdBagWriter(const RgbdBagWriter&) = delete;
  RgbdBagWriter& operator=(const RgbdBagWriter&) = delete;

  // frame.stamp must be > 0 (ROS time starts there).
  void write_frame(const RgbdFrameView& frame);
  void write_joint_state(const robot::RobotModel& model, const hardware::JointState& state, double stamp);
  void close();

 private:
  struct Wire;
  std::unique_ptr<Wire> wire_;
};

class RgbdBagReader {
 public:
  // Indexes the bag's colour/depth pairs (nearest stamps within `tolerance_s`). Throws
  // RgbdBagError when the file is not a readable bag, a topic has no messages (naming the topics
  // the bag has), or no colour and depth images pair up.
  explicit RgbdBagReader(std::filesystem::path path, RgbdTopics topics = {}, double tolerance_s = 0.02);
  ~RgbdBagReader();

  std::size_t size() const;
  // Frame i, decoded. Throws RgbdBagError (an unreadable encoding or size, naming the topic).
  RgbdFrameData load(std::size_t i) const;
  const std::filesystem::path& path() const;

 private:
  struct Index;
  std::unique_ptr<Index> index_;
};

}  // namespace slamm::ros1
