// The preprocess stage of DESIGN.md section 5 on the GPU: raw depth + RGB in, a 3-level pyramid
// of filtered depth, intensity, vertex and normal maps out, plus the unfiltered metric depth
// that fusion uses. Buffers are allocated once for a camera; each frame is upload() then
// record() into the caller's stream, so the stage pipelines with whatever follows it.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/slam/icp_tracker.h"
#include "host/slam/preprocess_kernels.h"
#include "host/slam/preprocess_params.h"

namespace slamm {

struct PyramidLevel {
  Intrinsics intrinsics;
  engine::Buffer depth;      // float metres, bilateral-filtered at level 0
  engine::Buffer intensity;  // float [0, 1]
  engine::Buffer vertex;     // vec4, camera frame
  engine::Buffer normal;     // vec4, camera frame
};

class Preprocessor {
 public:
  Preprocessor(engine::Context& context, const Intrinsics& intrinsics,
               const PreprocessParams& params = {});

  // From now on the stage processes a window of the camera's image (in_window(), no larger than
  // the intrinsics it was made for; full_window() goes back to whole frames).
  void set_window(const Intrinsics& window);
  // Copies a frame into the stage's upload buffers. Sizes must match the intrinsics (the
  // window's, after set_window).
  void upload(const Image<std::uint16_t>& raw_depth, const Image<std::uint32_t>& rgba);
  // Records the whole stage (upload copies, every kernel, barriers, one timing scope per kernel
  // and level). Outputs are ready after the stream's next barrier or submit.
  void record(engine::Stream& stream) const;
  // Only the first part: the metric depth (raw_metres) and level 0's intensity, which is all
  // motion verification compares (SceneSlam::view_frame).
  void record_metric(engine::Stream& stream) const;

  const Intrinsics& intrinsics() const noexcept { return intrinsics_; }
  const PreprocessParams& params() const noexcept { return params_; }
  const engine::Buffer& raw_metres() const noexcept { return raw_metres_; }
  const engine::Buffer& rgba() const noexcept { return rgba_; }  // the frame's colour, RGBA8
  const PyramidLevel& level(int i) const { return levels_.at(static_cast<std::size_t>(i)); }
  int level_count() const noexcept { return static_cast<int>(levels_.size()); }
  // The pyramid's vertex, normal and intensity maps as E reads the live frame.
  TrackingPyramid tracking() const;

 private:
  Intrinsics capacity_;    // what the buffers were made for
  Intrinsics intrinsics_;  // what they hold now
  PreprocessParams params_;
  PreprocessKernels kernels_;
  engine::Buffer raw_upload_;
  engine::Buffer rgba_upload_;
  engine::Buffer raw_;
  engine::Buffer rgba_;
  engine::Buffer raw_metres_;
  std::vector<PyramidLevel> levels_;
};

// Bytes of a packed uint16 depth image of n pixels (two per 32-bit word).
inline std::uint64_t packed_depth_bytes(std::uint64_t pixels) { return (pixels + 1) / 2 * 4; }

}  // namespace slamm
