#include "host/objects/colour_histograms.h"

#include <stdexcept>

namespace slamm::objects {
namespace {

// 256 / kBinsPerChannel levels per bin.
constexpr unsigned kShift = 4;
static_assert((256u >> kShift) == kBinsPerChannel);

void normalise(std::array<float, kColourBins>& h, float total) {
  if (total <= 0.0f) return;
  for (float& v : h) v /= total;
}

// One side (foreground or background) of update_histograms().
void blend(std::array<float, kColourBins>& model, float& model_area,
           const std::array<float, kColourBins>& observed, float observed_area, float rate) {
  if (observed_area <= 0.0f) return;
  if (model_area <= 0.0f) {
    model = observed;
    model_area = observed_area;
    return;
  }
  for (std::size_t i = 0; i < kColourBins; ++i)
    model[i] = (1.0f - rate) * model[i] + rate * observed[i];
  model_area = (1.0f - rate) * model_area + rate * observed_area;
}

}  // namespace

std::size_t colour_bin(std::uint32_t rgba) {
  const std::size_t r = (rgba & 0xffu) >> kShift;
  const std::size_t g = ((rgba >> 8) & 0xffu) >> kShift;
  const std::size_t b = ((rgba >> 16) & 0xffu) >> kShift;
  return (r * kBinsPerChannel + g) * kBinsPerChannel + b;
}

ColourHistograms build_histograms(const Image<std::uint32_t>& rgba,
                                  const Image<std::uint32_t>& mask,
                                  const Image<std::uint32_t>& domain) {
  if (mask.width != rgba.width || mask.height != rgba.height || domain.width != rgba.width ||
      domain.height != rgba.height) {
    throw std::invalid_argument("colour histograms: image sizes differ");
  }
  ColourHistograms h;
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    if (domain.pixels[i] == 0) continue;
    const std::size_t bin = colour_bin(rgba.pixels[i]);
    if (mask.pixels[i] != 0) {
      h.foreground[bin] += 1.0f;
      h.foreground_area += 1.0f;
    } else {
      h.background[bin] += 1.0f;
      h.background_area += 1.0f;
    }
  }
  normalise(h.foreground, h.foreground_area);
  normalise(h.background, h.background_area);
  return h;
}

void update_histograms(ColourHistograms& model, const ColourHistograms& observed, float rate) {
  if (rate < 0.0f || rate > 1.0f)
    throw std::invalid_argument("colour histograms: learning rate outside [0, 1]");
  blend(model.foreground, model.foreground_area, observed.foreground, observed.foreground_area,
        rate);
  blend(model.background, model.background_area, observed.background, observed.background_area,
        rate);
}

glm::vec2 pixel_posteriors(const ColourHistograms& model, std::uint32_t rgba) {
  const float total = model.foreground_area + model.background_area;
  if (total <= 0.0f) return {1.0f, 1.0f};
  const std::size_t bin = colour_bin(rgba);
  const float pf = model.foreground[bin], pb = model.background[bin];
  const float eta_f = model.foreground_area / total, eta_b = model.background_area / total;
  const float evidence = eta_f * pf + eta_b * pb;
  if (evidence <= 0.0f) return {1.0f, 1.0f};
  return {pf / evidence, pb / evidence};
}

Image<glm::vec2> posteriors(const ColourHistograms& model, const Image<std::uint32_t>& rgba) {
  Image<glm::vec2> out(rgba.width, rgba.height);
  for (std::size_t i = 0; i < rgba.size(); ++i)
    out.pixels[i] = pixel_posteriors(model, rgba.pixels[i]);
  return out;
}

}  // namespace slamm::objects
