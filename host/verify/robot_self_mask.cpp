#include "host/verify/robot_self_mask.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "host/sim/render_world.h"

namespace slamm {

Image<std::uint32_t> robot_pixels(const Image<std::uint32_t>& mask_ids, const Image<float>& depth, int dilate_px) {
  if (depth.width != mask_ids.width || depth.height != mask_ids.height) {
    throw std::invalid_argument("robot_pixels: the depth and the mask ids differ in size");
  }
  // Depth in mm where a link is drawn, the largest value elsewhere: a grey erosion (minimum)
  // spreads each link's nearest surface over the dilation.
  constexpr std::uint16_t kNone = std::numeric_limits<std::uint16_t>::max();
  cv::Mat1w nearest(mask_ids.height, mask_ids.width, kNone);
  for (int y = 0; y < mask_ids.height; ++y) {
    for (int x = 0; x < mask_ids.width; ++x) {
      if (mask_ids.at(x, y) < robot_mask_id(0)) continue;
      const double mm = std::ceil(1000.0 * static_cast<double>(depth.at(x, y)));
      nearest(y, x) = static_cast<std::uint16_t>(std::clamp(mm, 1.0, kNone - 1.0));
    }
  }
  if (dilate_px > 0) {
    cv::erode(nearest, nearest,
              cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * dilate_px + 1, 2 * dilate_px + 1)));
  }
  Image<std::uint32_t> out(mask_ids.width, mask_ids.height, 0u);
  for (int y = 0; y < mask_ids.height; ++y) {
    for (int x = 0; x < mask_ids.width; ++x) out.at(x, y) = nearest(y, x) == kNone ? 0u : nearest(y, x);
  }
  return out;
}

RobotSelfMask::RobotSelfMask(engine::Context& context, const sim::Scene& scene, const robot::RobotModel& robot,
                             int dilate_px)
    : state_(initial_sim_state(scene)),
      renderer_(context, scene, robot, {.draw_robot = true, .draw_scene = false}),
      dilate_px_(dilate_px) {}

Image<std::uint32_t> RobotSelfMask::render(const robot::RobotState& joints, const sim::Pose& T_world_camera) {
  // The objects are not drawn; their poses only have to be as many as the scene's.
  state_.robot = joints;
  const SimFrame frame = renderer_.render(state_, T_world_camera);
  return robot_pixels(frame.mask, frame.depth_ideal, dilate_px_);
}

}  // namespace slamm
