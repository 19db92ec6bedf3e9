#include "host/objects/level_set_params.h"

#include <stdexcept>

namespace slamm::objects {

gpu::LevelsetPush make_push(const LevelSetParams& params, int width, int height,
                            const cv::Rect& window) {
  if (window.x < 0 || window.y < 0 || window.width < 0 || window.height < 0 ||
      window.x + window.width > width || window.y + window.height > height) {
    throw std::invalid_argument("level set: dispatch window outside the image");
  }
  if (params.epsilon <= 0.0f) throw std::invalid_argument("level set: epsilon must be positive");
  gpu::LevelsetPush push{};
  push.size = {static_cast<unsigned>(width), static_cast<unsigned>(height)};
  push.roi_origin = {static_cast<unsigned>(window.x), static_cast<unsigned>(window.y)};
  push.roi_size = {static_cast<unsigned>(window.width), static_cast<unsigned>(window.height)};
  push.time_step = params.time_step;
  push.epsilon = params.epsilon;
  push.data_weight = params.data_weight;
  push.distance_weight = params.distance_weight;
  push.curvature_weight = params.curvature_weight;
  push.min_gradient = params.min_gradient;
  return push;
}

}  // namespace slamm::objects
