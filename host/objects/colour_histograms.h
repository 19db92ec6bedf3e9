// The appearance half of an object's 2D model: joint RGB histograms of the foreground M_f and
// of the background M_b inside the tracking domain, and the pixel-wise posteriors of Bibby &
// Reid (2008) that drive the level set:
//
//   P_f(y) = p(y|M_f) / (eta_f p(y|M_f) + eta_b p(y|M_b)),
//   P_b(y) = p(y|M_b) / (eta_f p(y|M_f) + eta_b p(y|M_b)),
//
// with eta_f, eta_b the foreground's and background's shares of the domain's area. Joint
// rather than marginal histograms: an object is a few thousand pixels, enough to fill a
// 16^3 histogram where it matters, and joint bins tell "red and blue" from "purple".
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <glm/vec2.hpp>

#include "host/core/image.h"

namespace slamm::objects {

inline constexpr std::size_t kBinsPerChannel = 16;
inline constexpr std::size_t kColourBins = kBinsPerChannel * kBinsPerChannel * kBinsPerChannel;

// The bin of an RGBA8 pixel (R in the low byte): (r / 16 * 16 + g / 16) * 16 + b / 16.
std::size_t colour_bin(std::uint32_t rgba);

struct ColourHistograms {
  std::array<float, kColourBins> foreground{};  // p(y|M_f), sums to 1 (all 0 before any sample)
  std::array<float, kColourBins> background{};  // p(y|M_b), likewise
  float foreground_area = 0.0f;                 // pixels (blended like the histograms)
  float background_area = 0.0f;
};

// Histograms of the pixels of `rgba` inside `domain` (non-zero), split by `mask` (non-zero =
// foreground). All three images have one size.
ColourHistograms build_histograms(const Image<std::uint32_t>& rgba,
                                  const Image<std::uint32_t>& mask,
                                  const Image<std::uint32_t>& domain);

// Blends `observed` into `model`, side by side: model = (1 - rate) model + rate observed,
// histogram and area alike (rate in [0, 1]). A side the model has no pixels of yet takes the
// observed one as it is; a side `observed` has no pixels of stays as it was (no evidence is not
// evidence of absence).
void update_histograms(ColourHistograms& model, const ColourHistograms& observed, float rate);

// (P_f, P_b) of one colour. A colour that neither histogram has seen carries no evidence:
// (1, 1), which makes the level set's data term 0.
glm::vec2 pixel_posteriors(const ColourHistograms& model, std::uint32_t rgba);

// (P_f, P_b) for every pixel of `rgba`.
Image<glm::vec2> posteriors(const ColourHistograms& model, const Image<std::uint32_t>& rgba);

}  // namespace slamm::objects
