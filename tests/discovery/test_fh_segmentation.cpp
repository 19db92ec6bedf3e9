// Felzenszwalb-Huttenlocher per frame, and the registry that runs every method by name.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "host/discovery/fh_segmentation.h"
#include "host/discovery/segment_video.h"
#include "tests/support/seed.h"

namespace slamm {
namespace {

using namespace slamm::discovery;

// A red left half and a blue right half with a little pixel noise, in each of `frames` frames.
DiscoveryVideo two_halves(int frames, std::mt19937& rng) {
  DiscoveryVideo v;
  v.K = Intrinsics{100, 100, 39.5f, 29.5f, 80, 60};
  std::uniform_int_distribution<int> noise(-6, 6);
  for (int t = 0; t < frames; ++t) {
    DiscoveryFrame f;
    f.bgr.create(60, 80);
    f.depth.create(60, 80);
    f.depth.setTo(1.0f);
    for (int y = 0; y < 60; ++y)
      for (int x = 0; x < 80; ++x) {
        const cv::Vec3i base = x < 40 ? cv::Vec3i(40, 40, 200) : cv::Vec3i(200, 60, 40);
        for (int c = 0; c < 3; ++c) f.bgr(y, x)[c] = cv::saturate_cast<std::uint8_t>(base[c] + noise(rng));
      }
    v.frames.push_back(f);
  }
  return v;
}

std::set<int> ids_of(const cv::Mat1i& l) {
  std::set<int> ids;
  for (int y = 0; y < l.rows; ++y)
    for (int x = 0; x < l.cols; ++x) ids.insert(l(y, x));
  return ids;
}

TEST(FhSegmentation, SplitsTheHalvesWithIdsUniqueOverTheVideo) {
  std::mt19937 rng(test::fresh_seed());
  const DiscoveryVideo v = two_halves(2, rng);
  // The smoothing (sigma) leaves a column or two of in-between colour at the edge, each a
  // segment of its own (60 px) until min_size merges it: 5 % of this small image is 240 px.
  FhParams params;
  params.min_size_fraction = 0.05;
  const LabelVideo labels = segment_fh(v, params);
  ASSERT_EQ(labels.size(), 2u);
  check_labels(v, labels);
  for (const cv::Mat1i& l : labels) {
    EXPECT_EQ(ids_of(l).size(), 2u);
    EXPECT_NE(l(30, 10), l(30, 70));
    EXPECT_EQ(l(5, 5), l(55, 35));
    EXPECT_EQ(l(5, 45), l(55, 75));
  }
  const std::set<int> first = ids_of(labels[0]), second = ids_of(labels[1]);
  for (const int id : second) EXPECT_EQ(first.count(id), 0u) << "frame 1 reuses frame 0's id " << id;
  for (const int id : first) EXPECT_GE(id, 0);
}

TEST(FhSegmentation, LargerKMergesMore) {
  std::mt19937 rng(test::fresh_seed());
  const DiscoveryVideo v = two_halves(1, rng);
  FhParams coarse;
  coarse.k = 1e7f;  // tau dwarfs the red-blue distance
  EXPECT_EQ(ids_of(segment_fh(v, coarse)[0]).size(), 1u);
}

TEST(SegmentationMethods, RunByNameOrAliasAndRejectUnknownOrUnbuiltNames) {
  std::mt19937 rng(test::fresh_seed());
  const DiscoveryVideo v = two_halves(1, rng);
  const LabelVideo by_name = segment_video("fh", v), by_alias = segment_video("egbis", v);
  EXPECT_EQ(cv::countNonZero(by_name[0] != segment_fh(v)[0]), 0);
  EXPECT_EQ(cv::countNonZero(by_alias[0] != by_name[0]), 0);
  try {
    segment_video("nope", v);
    ADD_FAILURE() << "no error for an unknown method";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--method nope"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fh"), std::string::npos) << "names the known methods: " << e.what();
  }
  for (const SegmentationMethod& m : segmentation_methods()) {
    EXPECT_EQ(&find_method(m.name), &m);
    if (!m.alias.empty()) {
      EXPECT_EQ(&find_method(m.alias), &m);
    }
    EXPECT_NE(m.run, nullptr) << m.name;
  }
}

}  // namespace
}  // namespace slamm
