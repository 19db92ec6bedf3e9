// The camera backend's ROS side: subscribes to colour, registered depth and CameraInfo (names
// from RgbdTopics; openni/freenect by default), pairs colour and depth by stamp (nearest within
// a tolerance; drivers publishing registered depth give both one stamp) and hands out frames as
// plain arrays, depth in millimetres. Encodings: colour rgb8/bgr8/rgba8/bgra8, depth 16UC1 (mm)
// or 32FC1 (m); anything else ends the stream with an RgbdTopicError naming the topic.
// host/io/ros_camera.h turns these into the frames the pipeline reads from disk.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot/ros/rgbd_topics.h"

namespace slamm::ros1 {

struct RgbdFrameData {
  int width = 0, height = 0;
  std::vector<std::uint32_t> rgba;      // RGBA8, R in the low byte, row-major
  std::vector<std::uint16_t> depth_mm;  // 0 = no reading
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double stamp = 0;                     // s, the depth image's stamp
};

// A topic delivered something slamm cannot read; what() is one line naming the topic.
struct RgbdTopicError : std::runtime_error {
  RgbdTopicError(const std::string& topic, const std::string& problem)
      : std::runtime_error(topic + ": " + problem), topic_(topic), problem_(problem) {}
  const std::string& topic() const { return topic_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string topic_, problem_;
};

class RgbdSubscriber {
 public:
  // Needs join_ros_graph() first. `tolerance_s`: the most colour and depth stamps may differ.
  explicit RgbdSubscriber(const RgbdTopics& topics = {}, double tolerance_s = 0.02);
  ~RgbdSubscriber();
  RgbdSubscriber(const RgbdSubscriber&) = delete;
  RgbdSubscriber& operator=(const RgbdSubscriber&) = delete;

  // The next paired frame (with the latest CameraInfo), waiting up to `timeout_s`; nullopt when
  // none came. Frames that arrive while nobody asks are dropped but the newest (a live camera
  // runs at its own pace). Throws RgbdTopicError once a topic delivered something unreadable.
  std::optional<RgbdFrameData> next(double timeout_s);

  const RgbdTopics& topics() const;

 private:
  struct Wire;
  std::unique_ptr<Wire> wire_;
};

}  // namespace slamm::ros1
