#include "host/verify/robot_self_mask.h"

#include <opencv2/imgproc.hpp>

#include "host/sim/render_world.h"

namespace slamm {

Image<std::uint32_t> robot_pixels(const Image<std::uint32_t>& mask_ids, int dilate_px) {
  Image<std::uint32_t> out(mask_ids.width, mask_ids.height, 0u);
  cv::Mat1b robot(mask_ids.height, mask_ids.width, std::uint8_t{0});
  for (int y = 0; y < mask_ids.height; ++y) {
    for (int x = 0; x < mask_ids.width; ++x) robot(y, x) = mask_ids.at(x, y) >= robot_mask_id(0) ? 255 : 0;
  }
  if (dilate_px > 0) {
    cv::dilate(robot, robot,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * dilate_px + 1, 2 * dilate_px + 1)));
  }
  for (int y = 0; y < mask_ids.height; ++y) {
    for (int x = 0; x < mask_ids.width; ++x) out.at(x, y) = robot(y, x) != 0 ? 1u : 0u;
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
  return robot_pixels(renderer_.render(state_, T_world_camera).mask, dilate_px_);
}

}  // namespace slamm
