#include "host/slam/preprocess_params.h"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace slamm {
namespace {

void require(bool ok, const char* field, float value, const char* rule) {
  if (!ok) throw std::invalid_argument(fmt::format("preprocess {} = {}: {}", field, value, rule));
}

}  // namespace

void validate(const PreprocessParams& p) {
  require(std::isfinite(p.depth_scale) && p.depth_scale > 0, "depth_scale", p.depth_scale, "must be > 0");
  require(std::isfinite(p.min_depth) && p.min_depth >= 0, "min_depth", p.min_depth, "must be >= 0");
  require(std::isfinite(p.max_depth) && p.max_depth > p.min_depth, "max_depth", p.max_depth,
          "must exceed min_depth");
  require(std::isfinite(p.sigma_space) && p.sigma_space > 0, "sigma_space", p.sigma_space, "must be > 0");
  require(std::isfinite(p.sigma_range) && p.sigma_range > 0, "sigma_range", p.sigma_range, "must be > 0");
  require(p.radius >= 0 && p.radius <= 16, "radius", static_cast<float>(p.radius), "must be in [0, 16]");
  require(std::isfinite(p.depth_jump) && p.depth_jump > 0, "depth_jump", p.depth_jump, "must be > 0");
  require(std::isfinite(p.normal_jump_ratio) && p.normal_jump_ratio > 0, "normal_jump_ratio",
          p.normal_jump_ratio, "must be > 0");
  require(p.levels >= 1 && p.levels <= 5, "levels", static_cast<float>(p.levels), "must be in [1, 5]");
}

gpu::PreprocessPush make_push(const PreprocessParams& params, const Intrinsics& k, int input_width,
                              int input_height) {
  gpu::PreprocessPush push{};
  push.intrinsics = {k.fx, k.fy, k.cx, k.cy};
  push.size = {static_cast<gpu::uint>(k.width), static_cast<gpu::uint>(k.height)};
  push.input_size = {static_cast<gpu::uint>(input_width ? input_width : k.width),
                     static_cast<gpu::uint>(input_height ? input_height : k.height)};
  push.depth_scale = params.depth_scale;
  push.min_depth = params.min_depth;
  push.max_depth = params.max_depth;
  push.sigma_space = params.sigma_space;
  push.sigma_range = params.sigma_range;
  push.depth_jump = params.depth_jump;
  push.normal_jump_ratio = params.normal_jump_ratio;
  return push;
}

}  // namespace slamm
