#include "host/slam/icp_tracker.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/texel_view.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

// 128 invocations per workgroup, each taking about 16 pixels (strided) of the level.
constexpr std::uint32_t kLocal = 128, kPixelsPerInvocation = 16;
constexpr auto kTexels = engine::BindingType::StorageTexelBuffer;
constexpr VkFormat kVec4 = VK_FORMAT_R32G32B32A32_SFLOAT, kFloat = VK_FORMAT_R32_SFLOAT;

std::uint32_t groups(const Intrinsics& k) {
  const auto pixels = static_cast<std::uint64_t>(k.width) * static_cast<std::uint64_t>(k.height);
  return static_cast<std::uint32_t>(std::max<std::uint64_t>(1, pixels / (kLocal * kPixelsPerInvocation)));
}

}  // namespace

IcpTracker::IcpTracker(engine::Context& context, const Intrinsics& level0, const IcpParams& params)
    : params_(params),
      mark_(context, {&shaders::tracking_icp_mark_reference,
                      engine::texel_inputs(2, 1),
                      sizeof(gpu::IcpPush),
                      {kLocal, 1, 1},
                      {}}),
      kernel_(context, {&shaders::tracking_icp_reduce,
                        {kTexels, kTexels, kTexels, kTexels, kTexels, kTexels, engine::BindingType::StorageBuffer},
                        sizeof(gpu::IcpPush),
                        {kLocal, 1, 1},
                        {}}),
      partials_(context, std::uint64_t{groups(level0)} * SLAMM_ICP_TERMS * 4, engine::MemoryIntent::DeviceLocal,
                "icp partials"),
      marked_(context, static_cast<std::uint64_t>(level0.width) * static_cast<std::uint64_t>(level0.height) * 4,
              engine::MemoryIntent::DeviceLocal, "icp marked reference intensity"),
      readback_(context, std::uint64_t{groups(level0)} * SLAMM_ICP_TERMS * 4, engine::MemoryIntent::Readback,
                "icp readback") {}

IcpSystem IcpTracker::reduce(engine::Stream& s, const TrackingLevel& live, const TrackingLevel& ref, int level,
                             const Pose& ref_from_live, double* gpu_ms, bool mark) const {
  const Intrinsics& k = live.intrinsics;
  const auto pixels = static_cast<std::uint64_t>(k.width) * static_cast<std::uint64_t>(k.height);
  if (pixels * 4 > marked_.size()) {
    throw std::logic_error(fmt::format("E at {}x{}, larger than the level 0 it was made for", k.width, k.height));
  }
  const auto push = make_icp_push(params_, level, k, ref_from_live);
  const std::uint64_t bytes = std::uint64_t{groups(k)} * SLAMM_ICP_TERMS * 4;
  s.begin();
  s.time("track", [&] {
    if (mark) {
      s.dispatch(mark_, {ref.vertex->texels(kVec4), ref.intensity->texels(kFloat), marked_}, push, engine::groups_for_count(pixels, kLocal));
      s.barrier();
    }
    s.dispatch(kernel_,
               {live.vertex->texels(kVec4), live.normal->texels(kVec4), live.intensity->texels(kFloat),
                ref.vertex->texels(kVec4), ref.normal->texels(kVec4), marked_.texels(kFloat), partials_},
               push, engine::Groups{groups(k), 1, 1});
    s.barrier();
    s.copy(partials_, readback_, bytes);
  });
  s.submit_and_wait();
  if (gpu_ms) {
    for (const auto& t : s.timings()) *gpu_ms += t.ms;
  }
  IcpSystem system;
  const auto rows = readback_.mapped_as<const float>();
  system.add_partials(rows.first(static_cast<std::size_t>(bytes / 4)));
  return system;
}

TrackResult IcpTracker::track(engine::Stream& s, const TrackingPyramid& live, const TrackingPyramid& ref,
                              const Pose& world_from_ref, const Pose& guess, int coarsest_level) const {
  TrackResult result;
  result.world_from_live = guess;
  Pose ref_from_live = world_from_ref.inverse() * guess;
  IcpSystem last;
  for (int level = std::clamp(coarsest_level, 0, 2); level >= 0; --level) {
    const auto l = static_cast<std::size_t>(level);
    if (params_.iterations[l] > 0 && (ref[l].vertex == nullptr || live[l].vertex == nullptr)) {
      throw std::logic_error(fmt::format("E iterates at level {}, but its maps were not made", level));
    }
    for (int it = 0; it < params_.iterations[l]; ++it) {
      const IcpSystem system = reduce(s, live[l], ref[l], level, ref_from_live, &result.gpu_ms, it == 0);
      ++result.iterations;
      ++result.level_iterations[l];
      if (system.inliers < params_.min_inliers) {
        result.failure = fmt::format("too few inliers ({:.0f}) at level {}", system.inliers, level);
        return result;
      }
      const auto xi = system.solve(params_.damping);
      if (!xi) {
        result.failure = fmt::format("singular normal equations at level {}", level);
        return result;
      }
      ref_from_live = exp_se3(*xi) * ref_from_live;
      spdlog::trace("icp level {} iteration {}: {:.0f} inliers, rms {:.3f}, step {:.5f} m {:.4f} rad, "
                    "min eigenvalue per inlier {:.3g}", level, it, system.inliers,
                    std::sqrt(system.error / std::max(1.0, system.inliers)), xi->head<3>().norm(),
                    xi->tail<3>().norm(), system.min_eigenvalue_per_inlier());
      last = system;
      result.finest_level = level;
      const double converged = params_.converged_step[l];
      if (xi->head<3>().norm() < converged && xi->tail<3>().norm() < converged) break;
    }
  }
  const Intrinsics& k = live[static_cast<std::size_t>(result.finest_level)].intrinsics;
  result.inliers = last.inliers;
  result.inlier_ratio = last.inliers / (static_cast<double>(k.width) * k.height);
  result.rms_error = last.inliers > 0 ? std::sqrt(last.error / last.inliers) : 0;
  // Re-projected onto SO(3): this estimate is the next frame's reference pose, and without
  // it rounding in the rotation grows threefold per frame (see orthonormalized()) until the
  // ray casts, which take the transpose as the inverse, are cast from a skewed camera (the
  // tracking runaway that hit every sequence ~25 frames after tracking started).
  const Pose estimate = orthonormalized(world_from_ref * ref_from_live);
  const Pose jump = guess.inverse() * estimate;
  const double jump_deg = rotation_degrees(jump);
  if (result.inlier_ratio < params_.min_inlier_ratio) {
    result.failure = fmt::format("only {:.1f} % of pixels are inliers", 100 * result.inlier_ratio);
  } else if (last.min_eigenvalue_per_inlier() < params_.min_eigenvalue) {
    result.failure = fmt::format("ill-conditioned: the geometry constrains the pose poorly ({:.2g})",
                                 last.min_eigenvalue_per_inlier());
  } else if (jump.translation().norm() > params_.max_translation || jump_deg > params_.max_rotation_deg) {
    result.failure = fmt::format("implausible jump of {:.3f} m / {:.1f} deg", jump.translation().norm(), jump_deg);
  } else {
    result.ok = true;
    result.world_from_live = estimate;
  }
  return result;
}

}  // namespace slamm
