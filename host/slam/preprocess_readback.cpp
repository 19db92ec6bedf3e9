#include "host/slam/preprocess_readback.h"

#include "host/core/gpu_image.h"

namespace slamm {

reference::Preprocessed read_back(engine::Context& context, const Preprocessor& pre) {
  reference::Preprocessed out;
  const auto& k0 = pre.intrinsics();
  out.raw_metres = download_image<float>(context, pre.raw_metres(), k0.width, k0.height);
  for (int l = 0; l < pre.level_count(); ++l) {
    const auto& level = pre.level(l);
    const int w = level.intrinsics.width, h = level.intrinsics.height;
    out.levels.push_back({download_image<float>(context, level.depth, w, h),
                          download_image<float>(context, level.intensity, w, h),
                          download_image<glm::vec4>(context, level.vertex, w, h),
                          download_image<glm::vec4>(context, level.normal, w, h)});
  }
  return out;
}

}  // namespace slamm
