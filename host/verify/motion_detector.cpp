#include "host/verify/motion_detector.h"

#include <stdexcept>

#include "host/core/gpu_image.h"
#include "engine/texel_view.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {


std::uint64_t pixels(const Intrinsics& k) {
  return static_cast<std::uint64_t>(k.width) * static_cast<std::uint64_t>(k.height);
}

}  // namespace

MotionDetector::MotionDetector(engine::Context& context, const Intrinsics& intrinsics, const MotionParams& params)
    : context_(&context),
      intrinsics_(intrinsics),
      params_(params),
      kernel_(context, {&shaders::verify_motion_diff, engine::texel_inputs(5, 1),
                        sizeof(gpu::MotionPush), {16, 8, 1}, {}}),
      codes_(context, pixels(intrinsics) * sizeof(std::uint32_t), engine::MemoryIntent::DeviceLocal, "motion codes") {}

void MotionDetector::record(engine::Stream& s, const RaycastMaps& virtual_view, const engine::Buffer& live_depth,
                            const engine::Buffer& live_intensity, const engine::Buffer* exclude) const {
  if (virtual_view.intrinsics.width != intrinsics_.width || virtual_view.intrinsics.height != intrinsics_.height) {
    throw std::invalid_argument("motion verification: the virtual view is not the size of the live frame");
  }
  const gpu::MotionPush push = motion_push(params_, intrinsics_.width, intrinsics_.height, exclude != nullptr);
  // Without an exclusion mask any buffer may stand in for it: the shader does not read it.
  s.time("motion", [&] {
    constexpr VkFormat kFloat = VK_FORMAT_R32_SFLOAT;
    s.dispatch_2d(kernel_,
                  {virtual_view.depth.texels(kFloat), virtual_view.intensity.texels(kFloat), live_depth.texels(kFloat),
                   live_intensity.texels(kFloat), (exclude ? *exclude : live_depth).texels(VK_FORMAT_R32_UINT), codes_},
                  push, push.size.x, push.size.y);
    s.barrier();
  });
}

Image<std::uint32_t> MotionDetector::read_back() const {
  return download_image<std::uint32_t>(*context_, codes_, intrinsics_.width, intrinsics_.height);
}

}  // namespace slamm
