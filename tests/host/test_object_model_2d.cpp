// The CPU side of an object's 2D model: colour histograms and pixel-wise posteriors on
// hand-made data with exact expected values, G (tracking domain), the signed distance that
// initialises and re-initialises phi, and the level-set reference's behaviour on known shapes.
#include <gtest/gtest.h>

#include <cmath>

#include "host/objects/colour_histograms.h"
#include "host/objects/level_set_params.h"
#include "host/objects/level_set_reference.h"
#include "host/objects/signed_distance.h"
#include "host/objects/tracking_domain.h"

namespace slamm::objects {
namespace {

std::uint32_t rgb(std::uint32_t r, std::uint32_t g, std::uint32_t b) {
  return r | g << 8 | b << 16 | 0xff000000u;
}

const std::uint32_t kRed = rgb(250, 5, 5), kRed2 = rgb(255, 0, 10), kBlue = rgb(0, 0, 255),
                    kGreen = rgb(0, 255, 0), kWhite = rgb(255, 255, 255),
                    kGray = rgb(128, 128, 128);

TEST(ColourHistograms, BinIsJointRgbWithSixteenLevelsPerChannel) {
  EXPECT_EQ(colour_bin(rgb(0x12, 0x34, 0x56)), (1u * 16u + 3u) * 16u + 5u);
  EXPECT_EQ(colour_bin(rgb(0, 0, 0)), 0u);
  EXPECT_EQ(colour_bin(rgb(255, 255, 255)), kColourBins - 1);
  EXPECT_EQ(colour_bin(kRed), colour_bin(kRed2));
}

// 5x2 pixels:  R R B | G G      mask: 1 1 1 0 0     domain: all but the gray pixel
//              G B W   W gray         0 0 0 0 0
// foreground: R 2/3, B 1/3 (3 px); background: G 1/2, B 1/6, W 1/3 (6 px); eta_f 1/3, eta_b 2/3.
struct HandMade {
  Image<std::uint32_t> rgba{5, 2}, mask{5, 2}, domain{5, 2, 1u};
  HandMade() {
    rgba.pixels = {kRed, kRed2, kBlue, kGreen, kGreen, kGreen, kBlue, kWhite, kWhite, kGray};
    mask.pixels = {1, 1, 1, 0, 0, 0, 0, 0, 0, 0};
    domain.at(4, 1) = 0;
  }
};

TEST(ColourHistograms, BuildCountsTheDomainSplitByTheMask) {
  const HandMade d;
  const auto h = build_histograms(d.rgba, d.mask, d.domain);
  EXPECT_EQ(h.foreground_area, 3.0f);
  EXPECT_EQ(h.background_area, 6.0f);
  EXPECT_FLOAT_EQ(h.foreground[colour_bin(kRed)], 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(h.foreground[colour_bin(kBlue)], 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(h.background[colour_bin(kGreen)], 0.5f);
  EXPECT_FLOAT_EQ(h.background[colour_bin(kBlue)], 1.0f / 6.0f);
  EXPECT_FLOAT_EQ(h.background[colour_bin(kWhite)], 1.0f / 3.0f);
  EXPECT_EQ(h.background[colour_bin(kGray)], 0.0f) << "outside the domain";
  float fg = 0.0f, bg = 0.0f;
  for (std::size_t i = 0; i < kColourBins; ++i) {
    fg += h.foreground[i];
    bg += h.background[i];
  }
  EXPECT_FLOAT_EQ(fg, 1.0f);
  EXPECT_FLOAT_EQ(bg, 1.0f);
}

TEST(ColourHistograms, PosteriorsFollowBibbyAndReid) {
  const HandMade d;
  const auto h = build_histograms(d.rgba, d.mask, d.domain);
  // P = p(y|M) / (eta_f p(y|M_f) + eta_b p(y|M_b)); the evidence of red is 1/3 * 2/3 = 2/9.
  const auto red = pixel_posteriors(h, kRed);
  EXPECT_FLOAT_EQ(red.x, 3.0f);
  EXPECT_EQ(red.y, 0.0f);
  const auto blue = pixel_posteriors(h, kBlue);  // evidence 1/9 + 1/9
  EXPECT_FLOAT_EQ(blue.x, 1.5f);
  EXPECT_FLOAT_EQ(blue.y, 0.75f);
  const auto green = pixel_posteriors(h, kGreen);  // evidence 2/3 * 1/2
  EXPECT_EQ(green.x, 0.0f);
  EXPECT_FLOAT_EQ(green.y, 1.5f);
  const auto white = pixel_posteriors(h, kWhite);
  EXPECT_FLOAT_EQ(white.y, 1.5f);
  // A colour never seen carries no evidence either way.
  EXPECT_EQ(pixel_posteriors(h, kGray), glm::vec2(1.0f, 1.0f));
  // For every seen colour eta_f P_f + eta_b P_b = 1.
  for (const auto c : {kRed, kBlue, kGreen, kWhite}) {
    const auto p = pixel_posteriors(h, c);
    EXPECT_FLOAT_EQ(p.x / 3.0f + p.y * 2.0f / 3.0f, 1.0f);
  }
  const auto image = posteriors(h, d.rgba);
  for (std::size_t i = 0; i < image.size(); ++i)
    EXPECT_EQ(image.pixels[i], pixel_posteriors(h, d.rgba.pixels[i]));
}

TEST(ColourHistograms, UpdateBlendsWithTheLearningRate) {
  const HandMade d;
  ColourHistograms model;
  const auto first = build_histograms(d.rgba, d.mask, d.domain);
  update_histograms(model, first, 0.25f);  // an empty model takes the first observation whole
  EXPECT_EQ(model.foreground, first.foreground);
  EXPECT_EQ(model.background_area, 6.0f);

  // Second frame: foreground all green (2 px), no background pixels at all.
  Image<std::uint32_t> rgba(2, 1, kGreen), mask(2, 1, 1u), domain(2, 1, 1u);
  update_histograms(model, build_histograms(rgba, mask, domain), 0.25f);
  EXPECT_FLOAT_EQ(model.foreground[colour_bin(kRed)], 0.75f * 2.0f / 3.0f);
  EXPECT_FLOAT_EQ(model.foreground[colour_bin(kBlue)], 0.75f / 3.0f);
  EXPECT_FLOAT_EQ(model.foreground[colour_bin(kGreen)], 0.25f);
  EXPECT_FLOAT_EQ(model.foreground_area, 0.75f * 3.0f + 0.25f * 2.0f);
  EXPECT_EQ(model.background, first.background) << "no background pixels: the model keeps its own";
  EXPECT_EQ(model.background_area, 6.0f);
  EXPECT_THROW(update_histograms(model, first, 1.5f), std::invalid_argument);
}

// Brute force: the Euclidean distance from pixel (x, y) to the square [lo, hi]^2.
float distance_to_square(int x, int y, int lo, int hi) {
  const auto axis = [&](int v) { return static_cast<float>(std::max({lo - v, 0, v - hi})); };
  return std::hypot(axis(x), axis(y));
}

TEST(TrackingDomain, InflatesTheContourAndClipsToTheImage) {
  constexpr int w = 100, h = 80;
  constexpr float margin = 5.5f;
  // A square from -10 to 30 in x and y: partly outside the image.
  const std::vector<cv::Point> square{{-10, -10}, {30, -10}, {30, 30}, {-10, 30}};
  const auto domain = inflate_contour(square, w, h, margin);
  ASSERT_EQ(domain.mask.width, w);
  ASSERT_EQ(domain.mask.height, h);
  std::size_t wrong = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      wrong += (domain.mask.at(x, y) != 0) != (distance_to_square(x, y, -10, 30) <= margin);
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(domain.box, cv::Rect(0, 0, 36, 36));
}

TEST(TrackingDomain, BoxIsTheBoundOfTheInflatedMask) {
  Image<std::uint32_t> region(60, 40);
  region.at(50, 20) = 1;
  region.at(52, 22) = 1;
  const auto domain = inflate_mask(region, 10.0f);
  EXPECT_EQ(domain.box, cv::Rect(40, 10, 20, 23)) << "x 40..59 (clipped), y 10..32";
  EXPECT_NE(domain.mask.at(59, 20), 0u);
  EXPECT_EQ(domain.mask.at(41, 12), 0u) << "beyond 10 px of both pixels: a disc, not a square";
  const auto none = inflate_contour({{-50, -50}, {-40, -50}, {-40, -40}}, 60, 40, 5.0f);
  EXPECT_TRUE(none.box.empty());
  EXPECT_THROW(inflate_mask(region, -1.0f), std::invalid_argument);
}

TEST(SignedDistance, IsNegativeInsideWithTheZeroLevelBetweenPixels) {
  Image<std::uint32_t> mask(7, 5);
  for (int x = 2; x <= 4; ++x) mask.at(x, 2) = 1;  // a 3x1 bar
  const auto phi = signed_distance(mask);
  EXPECT_FLOAT_EQ(phi.at(3, 2), -0.5f);
  EXPECT_FLOAT_EQ(phi.at(3, 1), 0.5f);
  EXPECT_FLOAT_EQ(phi.at(3, 0), 1.5f);
  EXPECT_NEAR(phi.at(5, 1), std::sqrt(2.0f) - 0.5f, 1e-4f);
  EXPECT_FLOAT_EQ(phi.at(6, 2), 1.5f);
  EXPECT_EQ(reference::heaviside_mask(phi).pixels, mask.pixels);
  EXPECT_EQ(signed_distance(Image<std::uint32_t>(7, 5)).at(0, 0), 12.0f)
      << "no contour: far outside";
}

// The signed distance of a circle, exact (not pixel-snapped).
Image<float> circle_phi(int w, int h, float cx, float cy, float r) {
  Image<float> phi(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      phi.at(x, y) = std::hypot(static_cast<float>(x) - cx, static_cast<float>(y) - cy) - r;
  }
  return phi;
}

int area(const Image<float>& phi) {
  int n = 0;
  for (const float v : phi.pixels) n += v <= 0.0f;
  return n;
}

TEST(LevelSetReference, PosteriorsMoveTheFrontTheRightWay) {
  constexpr int w = 64, h = 64;
  const Image<std::uint32_t> domain(w, h, 1u);
  const auto start = circle_phi(w, h, 32.0f, 32.0f, 15.0f);
  const auto push = make_push(LevelSetParams{}, w, h, cv::Rect(0, 0, w, h));
  const auto run = [&](glm::vec2 posterior) {
    auto phi = start;
    const Image<glm::vec2> post(w, h, posterior);
    for (int i = 0; i < 20; ++i) phi = reference::evolve_once(phi, post, domain, push);
    return phi;
  };
  EXPECT_GT(area(run({1.5f, 0.5f})), area(start) + 100) << "colours of the foreground: it grows";
  EXPECT_LT(area(run({0.5f, 1.5f})), area(start) - 100) << "colours of the background: it shrinks";
  // No evidence: only the small curvature term acts, and a circle of radius 15 barely moves;
  // DRLSE leaves a signed distance as it is (away from the cone's tip at the centre).
  const auto still = run({1.0f, 1.0f});
  EXPECT_NEAR(area(still), area(start), 30);
  EXPECT_NEAR(still.at(32, 24), start.at(32, 24), 0.01f);
}

TEST(LevelSetReference, DistanceRegularisationPullsTheGradientTowardsOne) {
  constexpr int w = 48, h = 48;
  // A level set three times too steep. DRLSE relaxes it from the boundaries inwards, diffusion
  // fashion (slowly: re-initialisation is what restores a signed distance after big moves).
  auto phi = circle_phi(w, h, 24.0f, 24.0f, 10.0f);
  for (float& v : phi.pixels) v *= 3.0f;
  const Image<std::uint32_t> domain(w, h, 1u);
  const Image<glm::vec2> none(w, h, glm::vec2(1.0f, 1.0f));
  const auto push = make_push(LevelSetParams{}, w, h, cv::Rect(0, 0, w, h));
  for (int i = 0; i < 256; ++i) phi = reference::evolve_once(phi, none, domain, push);
  const float slope = phi.at(40, 24) - phi.at(39, 24);
  EXPECT_GT(slope, 1.2f);
  EXPECT_LT(slope, 2.0f);
}

}  // namespace
}  // namespace slamm::objects
