// The 2D model of an object (ObjectAppearance): taught the object's colours and its
// surroundings' on one frame, it segments the next by L from a silhouette that is off by a few
// pixels, and its H(Phi) keeps the object and drops a neighbour of another colour that now
// touches it - what the geometric mask (everything above the table near the silhouette)
// cannot tell apart.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "host/objects/object_appearance.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm::objects {
namespace {

constexpr int kW = 160, kH = 120;

// A wood-like noisy background, a red object at `object` and a blue neighbour touching its right side.
Image<std::uint32_t> scene(std::mt19937& rng, const cv::Rect& object, const cv::Rect& neighbour) {
  std::uniform_int_distribution<int> noise(-12, 12);
  Image<std::uint32_t> rgba(kW, kH);
  const auto pack = [&](int r, int g, int b) {
    const auto c = [&](int v) { return static_cast<std::uint32_t>(std::clamp(v + noise(rng), 0, 255)); };
    return c(r) | c(g) << 8 | c(b) << 16 | 0xff000000u;
  };
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const cv::Point p(x, y);
      rgba.at(x, y) = object.contains(p) ? pack(200, 40, 30) : neighbour.contains(p) ? pack(40, 60, 190) : pack(150, 110, 70);
    }
  }
  return rgba;
}

cv::Mat1b box_mask(const cv::Rect& r) {
  cv::Mat1b m(kH, kW, std::uint8_t{0});
  m(r & cv::Rect(0, 0, kW, kH)).setTo(255);
  return m;
}

cv::Mat1b dilated(const cv::Mat1b& m, int px) {
  cv::Mat1b out;
  cv::dilate(m, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * px + 1, 2 * px + 1}));
  return out;
}

class ObjectAppearanceGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
};

TEST_F(ObjectAppearanceGpu, KeepsTheObjectAndDropsATouchingNeighbourOfAnotherColour) {
  std::uniform_int_distribution<int> at(40, 60), size(24, 34), off(-4, 4);
  const cv::Rect object(at(rng), at(rng) - 10, size(rng), size(rng));
  const cv::Rect neighbour(object.x + object.width, object.y + 4, 20, object.height - 8);
  ObjectAppearance appearance(context(), kW, kH);
  EXPECT_FALSE(appearance.ready());
  // Taught on a frame where the neighbour stood 6 px away, inside the domain: its colour is
  // background. (A colour neither side has seen carries no evidence, and L leaves it be.)
  appearance.learn(scene(rng, object, neighbour + cv::Point(6, 0)), box_mask(object), dilated(box_mask(object), 12));
  ASSERT_TRUE(appearance.ready());
  // The next frame: the neighbour now touches it; the predicted silhouette is a few pixels off.
  const cv::Rect predicted = object + cv::Point(off(rng), off(rng));
  const cv::Mat1b silhouette = box_mask(predicted), domain = dilated(silhouette, 12);
  const cv::Mat1b h = appearance.segment(scene(rng, object, neighbour), silhouette, domain);
  const cv::Mat1b truth = box_mask(object);
  cv::Mat1b both, either, on_neighbour;
  cv::bitwise_and(h, truth, both);
  cv::bitwise_or(h, truth, either);
  cv::bitwise_and(h, box_mask(neighbour), on_neighbour);
  const double iou = cv::countNonZero(both) / static_cast<double>(cv::countNonZero(either));
  EXPECT_GT(iou, 0.9) << "object " << object << ", silhouette " << predicted;
  EXPECT_LT(cv::countNonZero(on_neighbour), neighbour.area() / 20) << "the neighbour is in H(Phi)";
  cv::Mat1b outside;
  cv::bitwise_and(h, ~domain, outside);
  EXPECT_EQ(cv::countNonZero(outside), 0) << "H(Phi) leaves the domain";
}

}  // namespace
}  // namespace slamm::objects
