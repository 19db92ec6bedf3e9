#include "host/objects/robot_exclusion.h"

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
  // The nearest link surface within the margin: a grey erosion (minimum) of the link depths,
  // with "no link" as the largest value.
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint16_t>::max();
  cv::Mat1w nearest(robot.height, robot.width);
  for (int y = 0; y < robot.height; ++y) {
    for (int x = 0; x < robot.width; ++x) {
      const std::uint32_t mm = robot.at(x, y);
      nearest(y, x) = static_cast<std::uint16_t>(mm == 0 || mm > kNone ? kNone : mm);
    }
  }
  if (params.margin_px > 0) {
    const int side = 2 * params.margin_px + 1;
    cv::erode(nearest, nearest, cv::getStructuringElement(cv::MORPH_ELLIPSE, {side, side}));
  }
  const double mm_per_unit = 1000.0 * static_cast<double>(depth_scale);
  const double in_front_mm = 1000.0 * params.in_front_m;
  Image<std::uint32_t> out(robot.width, robot.height, 0u);
  for (int y = 0; y < robot.height; ++y) {
    for (int x = 0; x < robot.width; ++x) {
      if (nearest(y, x) == kNone) continue;
      const double z_mm = mm_per_unit * depth.at(x, y);
      const bool in_front = depth.at(x, y) != 0 && z_mm < nearest(y, x) - in_front_mm;
      out.at(x, y) = in_front ? 0u : 1u;
    }
  }
  return out;
}

}  // namespace slamm::objects
