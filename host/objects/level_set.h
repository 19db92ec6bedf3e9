// One object's level set on the GPU: its 2D SDF phi (two ping-pong buffers, so that each
// iteration of L reads one and writes the other), the domain Omega it may evolve in, the
// pixel-wise posteriors that drive it, and the foreground mask H(phi).
//
//   LevelSet ls(context, kernels, w, h);
//   ls.set_phi(signed_distance(initial_mask));
//   ls.set_domain(inflate_contour(contour, w, h, margin));
//   ls.set_posteriors(posteriors(histograms, rgba));
//   ls.evolve(stream, 100, params);           // re-initialises phi every params.reinit_interval
//   const auto mask = ls.read_mask();
//
// Or record the iterations into a stream of one's own (record_iterations, record_mask) and call
// reinitialise() from time to time. Iterations only write inside the domain's box; both
// buffers are kept equal outside it, so the buffer an iteration writes is its whole result.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>
#include <opencv2/core/types.hpp>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/objects/level_set_kernels.h"
#include "host/objects/level_set_params.h"
#include "host/objects/tracking_domain.h"

namespace slamm::objects {

class LevelSet {
 public:
  LevelSet(engine::Context& context, const LevelSetKernels& kernels, int width, int height);

  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }

  // Blocking uploads, for set-up and once per frame; no stream using this level set may be in
  // flight. Images must be width x height.
  void set_phi(const Image<float>& phi);
  void set_domain(const TrackingDomain& domain);
  void set_posteriors(const Image<glm::vec2>& posteriors);

  // Records `iterations` steps of L inside the domain, each followed by a barrier, under the
  // timing scope "levelset". phi() names the result from here on (once the stream completes).
  void record_iterations(engine::Stream& s, int iterations, const LevelSetParams& params);
  // Records H(phi) over the whole image into mask(), followed by a barrier.
  void record_mask(engine::Stream& s) const;

  // Runs `iterations` on `s` (begin .. submit_and_wait, as many times as needed), with a
  // re-initialisation every params.reinit_interval iterations counted across calls, and leaves
  // H of the result in mask().
  void evolve(engine::Stream& s, int iterations, const LevelSetParams& params);

  // phi <- the signed distance of mask(), which a completed record_mask() must have written.
  // On the CPU (cv::distanceTransform): an exact Euclidean transform is a sequential sweep that
  // does not map onto one dispatch (a GPU jump flood would be approximate and more code), and it
  // runs once per reinit_interval iterations, where one read-back and one upload of a frame cost
  // about as much as the transform itself.
  void reinitialise();

  // Blocking read-backs of the completed results.
  Image<float> read_phi() const;
  Image<std::uint32_t> read_mask() const;

  const engine::Buffer& phi() const noexcept { return phi_[current_]; }
  const engine::Buffer& mask() const noexcept { return mask_; }
  const cv::Rect& box() const noexcept { return box_; }

 private:
  void require_size(int width, int height, const char* what) const;

  engine::Context& context_;
  const LevelSetKernels& kernels_;
  int width_ = 0, height_ = 0;
  std::array<engine::Buffer, 2> phi_;
  std::size_t current_ = 0;
  engine::Buffer posteriors_, domain_, mask_;
  cv::Rect box_;
  // The domain changed since the buffers were last made equal: the next iterations copy the
  // current phi over the other first, or pixels of the old box would differ between the two.
  bool sync_pending_ = false;
  int since_reinit_ = 0;
};

}  // namespace slamm::objects
