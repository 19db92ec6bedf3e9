#include "host/objects/robot_exclusion.h"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace slamm::objects {

Image<std::uint32_t> robot_exclusion(const Image<std::uint32_t>& robot, const Image<std::uint16_t>& depth,
                                     float depth_scale, const RobotExclusionParams& params) {
  if (robot.pixels.empty()) return {};
  if (robot.width != depth.width || robot.height != depth.height) {
    throw std::invalid_argument("robot_exclusion: the self-mask and the depth differ in size");
  }
  // Only the pixels within the margin of the robot's bounding box can be excluded: the work
  // (a grey erosion and two passes) stays there, since most frames show the arm in a corner
  // of the image or not at all (a full frame cost each object ~2 ms a frame in slamm bench).
  int x0 = robot.width, y0 = robot.height, x1 = -1, y1 = -1;
  for (int y = 0; y < robot.height; ++y) {
    for (int x = 0; x < robot.width; ++x) {
      if (robot.at(x, y) == 0) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) return {};
  const int m = std::max(0, params.margin_px);
  const cv::Rect box = cv::Rect(cv::Point(x0 - m, y0 - m), cv::Point(x1 + m + 1, y1 + m + 1)) &
                       cv::Rect(0, 0, robot.width, robot.height);
  // The nearest link surface within the margin: a grey erosion (minimum) of the link depths,
  // with "no link" as the largest value (also beyond the box's edges, erode's default border).
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint16_t>::max();
  cv::Mat1w nearest(box.height, box.width);
  for (int y = 0; y < box.height; ++y) {
    for (int x = 0; x < box.width; ++x) {
      const std::uint32_t mm = robot.at(box.x + x, box.y + y);
      nearest(y, x) = static_cast<std::uint16_t>(mm == 0 || mm > kNone ? kNone : mm);
    }
  }
  if (m > 0) cv::erode(nearest, nearest, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * m + 1, 2 * m + 1}));
  const double mm_per_unit = 1000.0 * static_cast<double>(depth_scale);
  const double in_front_mm = 1000.0 * params.in_front_m;
  Image<std::uint32_t> out(robot.width, robot.height, 0u);
  for (int y = 0; y < box.height; ++y) {
    for (int x = 0; x < box.width; ++x) {
      if (nearest(y, x) == kNone) continue;
      const std::uint16_t raw = depth.at(box.x + x, box.y + y);
      const bool in_front = raw != 0 && mm_per_unit * raw < nearest(y, x) - in_front_mm;
      out.at(box.x + x, box.y + y) = in_front ? 0u : 1u;
    }
  }
  return out;
}

}  // namespace slamm::objects
