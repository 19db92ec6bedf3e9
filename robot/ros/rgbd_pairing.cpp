#include "robot/ros/rgbd_pairing.h"

#include <fmt/format.h>

#include <cmath>

#include "robot/ros/rgbd_messages.h"

namespace slamm::ros1 {
namespace {

constexpr std::size_t kKept = 5;  // unpaired images kept per topic

void keep(std::deque<sensor_msgs::ImageConstPtr>& q, sensor_msgs::ImageConstPtr msg) {
  q.push_back(std::move(msg));
  if (q.size() > kKept) q.pop_front();
}

}  // namespace

std::optional<RgbdFrameData> RgbdPairer::add_colour(sensor_msgs::ImageConstPtr msg) {
  keep(colour_, std::move(msg));
  return pair();
}

std::optional<RgbdFrameData> RgbdPairer::add_depth(sensor_msgs::ImageConstPtr msg) {
  keep(depth_, std::move(msg));
  return pair();
}

std::optional<RgbdFrameData> RgbdPairer::add_info(sensor_msgs::CameraInfoConstPtr msg) {
  info_ = std::move(msg);
  return pair();
}

// The newest depth image with the colour image nearest to it in time; the images up to the pair
// are dropped (a frame is handed out once, and never one older than it).
std::optional<RgbdFrameData> RgbdPairer::pair() {
  if (!info_) return std::nullopt;
  for (auto d = depth_.rbegin(); d != depth_.rend(); ++d) {
    auto best = colour_.end();
    double best_dt = tolerance_;
    for (auto c = colour_.begin(); c != colour_.end(); ++c) {
      const double dt = std::abs(((*d)->header.stamp - (*c)->header.stamp).toSec());
      if (dt <= best_dt) best_dt = dt, best = c;
    }
    if (best == colour_.end()) continue;
    RgbdFrameData f = decode(**best, **d);
    colour_.erase(colour_.begin(), best + 1);
    depth_.erase(depth_.begin(), d.base());
    return f;
  }
  return std::nullopt;
}

RgbdFrameData RgbdPairer::decode(const sensor_msgs::Image& c, const sensor_msgs::Image& d) const {
  RgbdFrameData f;
  f.rgba = decode_colour(c, topics_.rgb);
  f.depth_mm = decode_depth_mm(d, topics_.depth);
  if (c.width != d.width || c.height != d.height)
    throw RgbdTopicError(topics_.depth, fmt::format("depth is {}x{} but colour ({}) is {}x{}", d.width, d.height,
                                                    topics_.rgb, c.width, c.height));
  f.width = static_cast<int>(d.width);
  f.height = static_cast<int>(d.height);
  f.stamp = d.header.stamp.toSec();
  decode_camera_info(*info_, topics_.info, f);
  return f;
}

}  // namespace slamm::ros1
