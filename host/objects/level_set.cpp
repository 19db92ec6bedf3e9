#include "host/objects/level_set.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "host/core/gpu_image.h"
#include "host/objects/signed_distance.h"

namespace slamm::objects {
namespace {

engine::Buffer device_buffer(engine::Context& context, int width, int height,
                             std::size_t bytes_per_pixel, const char* name) {
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  return engine::Buffer(context, pixels * bytes_per_pixel, engine::MemoryIntent::DeviceLocal, name);
}

}  // namespace

LevelSet::LevelSet(engine::Context& context, const LevelSetKernels& kernels, int width, int height)
    : context_(context),
      kernels_(kernels),
      width_(width),
      height_(height),
      phi_{device_buffer(context, width, height, sizeof(float), "level set phi 0"),
           device_buffer(context, width, height, sizeof(float), "level set phi 1")},
      posteriors_(device_buffer(context, width, height, sizeof(glm::vec2), "level set posteriors")),
      domain_(device_buffer(context, width, height, sizeof(std::uint32_t), "level set domain")),
      mask_(device_buffer(context, width, height, sizeof(std::uint32_t), "level set mask")) {}

void LevelSet::require_size(int width, int height, const char* what) const {
  if (width != width_ || height != height_) {
    throw std::invalid_argument(std::string("level set: ") + what + " is " + std::to_string(width) +
                                "x" + std::to_string(height) + ", not " + std::to_string(width_) +
                                "x" + std::to_string(height_));
  }
}

void LevelSet::set_phi(const Image<float>& phi) {
  require_size(phi.width, phi.height, "phi");
  upload_image(context_, phi_[0], phi);
  upload_image(context_, phi_[1], phi);
  sync_pending_ = false;
}

void LevelSet::set_domain(const TrackingDomain& domain) {
  require_size(domain.mask.width, domain.mask.height, "the domain");
  upload_image(context_, domain_, domain.mask);
  box_ = domain.box & cv::Rect(0, 0, width_, height_);
  sync_pending_ = true;
}

void LevelSet::set_posteriors(const Image<glm::vec2>& posteriors) {
  require_size(posteriors.width, posteriors.height, "the posteriors");
  upload_image(context_, posteriors_, posteriors);
}

void LevelSet::record_iterations(engine::Stream& s, int iterations, const LevelSetParams& params) {
  if (iterations <= 0 || box_.empty()) return;
  const auto push = make_push(params, width_, height_, box_);
  s.time("levelset", [&] {
    if (sync_pending_) {
      s.copy(phi_[current_], phi_[1 - current_]);
      s.barrier();
      sync_pending_ = false;
    }
    for (int i = 0; i < iterations; ++i) {
      kernels_.evolve(s, push, phi_[current_], posteriors_, domain_, phi_[1 - current_]);
      s.barrier();
      current_ = 1 - current_;
    }
  });
}

void LevelSet::record_mask(engine::Stream& s) const {
  kernels_.heaviside(s, make_push({}, width_, height_, cv::Rect(0, 0, width_, height_)), phi(),
                     mask_);
  s.barrier();
}

void LevelSet::evolve(engine::Stream& s, int iterations, const LevelSetParams& params) {
  if (params.reinit_interval <= 0)
    throw std::invalid_argument("level set: reinit_interval must be positive");
  do {
    const int n = std::min(iterations, std::max(1, params.reinit_interval - since_reinit_));
    s.begin();
    record_iterations(s, n, params);
    record_mask(s);
    s.submit_and_wait();
    iterations -= n;
    since_reinit_ += n;
    if (since_reinit_ >= params.reinit_interval) {
      reinitialise();
      since_reinit_ = 0;
    }
  } while (iterations > 0);
}

void LevelSet::reinitialise() { set_phi(signed_distance(read_mask())); }

Image<float> LevelSet::read_phi() const {
  return download_image<float>(context_, phi(), width_, height_);
}

Image<std::uint32_t> LevelSet::read_mask() const {
  return download_image<std::uint32_t>(context_, mask_, width_, height_);
}

}  // namespace slamm::objects
