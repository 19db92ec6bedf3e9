// Issue 5's targets end to end, with every default: a short simulated explore of the default
// scene, then `slamm discover --method all` on 10 frames. D (spectral superpixels) must find
// the scene's items - every object and the paper sheet (a decal: appearance cannot tell it is
// not an object) - with mean pixel recall >= 0.9 and precision >= 0.85, beat both baselines on
// F1, and call nothing that lies mostly on the table or the floor.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <set>
#include <string>

#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::read_json;
using test::run_slamm;

std::string quoted(const std::filesystem::path& p) {
  std::string q = "'";
  q += p.string();
  q += "'";
  return q;
}

TEST(DiscoverTargets, SpectralFindsEverySceneItemAndBeatsTheBaselines) {
  const test::TempDir data, out;
  constexpr int kFrames = 10;
  const auto sim = run_slamm("sim --script explore --frames " + std::to_string(kFrames) + " --out " + quoted(data.path()));
  ASSERT_EQ(sim.status, 0) << sim.out << sim.err;
  const auto r = run_slamm("discover --dataset " + quoted(data.path()) + " --out " + quoted(out.path()) +
                           " --method all --frames " + std::to_string(kFrames));
  ASSERT_EQ(r.status, 0) << r.out << r.err;

  const auto pr = read_json(out.path() / "pr.json");
  const auto& methods = pr["methods"];
  for (const char* m : {"spectral", "fh", "gbh"}) ASSERT_TRUE(methods.contains(m)) << m;
  const auto& spectral = methods["spectral"];
  ASSERT_EQ(spectral["precision"].size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(spectral["recall"].size(), static_cast<std::size_t>(kFrames));
  const double f1 = spectral["f1_mean"].get<double>();
  EXPECT_GE(spectral["recall_mean"].get<double>(), 0.9) << r.out;
  EXPECT_GE(spectral["precision_mean"].get<double>(), 0.85) << r.out;
  EXPECT_GT(f1, methods["fh"]["f1_mean"].get<double>()) << r.out;
  EXPECT_GT(f1, methods["gbh"]["f1_mean"].get<double>()) << r.out;
  // The split of D's time.
  for (const char* stage : {"flow", "affinities", "eigen", "kmeans", "labelling", "merge", "total"})
    EXPECT_GT(spectral["seconds"][stage].get<double>(), 0.0) << stage;

  // Every scene item of objects.json is found: some candidate lies mostly on it, and the
  // candidates matched to it cover at least half of its pixels.
  const auto scene = read_json(data.path() / "objects.json");
  std::set<int> items;
  for (const char* list : {"objects", "decals"})
    for (const auto& item : scene[list]) items.insert(item["id"].get<int>());
  ASSERT_GE(items.size(), 7u) << "six objects and the paper sheet";
  ASSERT_TRUE(items.count(500)) << "the paper sheet's mask id";
  const auto metrics = read_json(out.path() / "metrics.json");
  const auto& d = metrics["methods"]["spectral"];
  std::set<int> lain_on;
  for (const auto& c : d["candidate_purity"]) {
    EXPECT_LE(c["background_fraction"].get<double>(), 0.5)
        << "candidate " << c["candidate"] << " lies mostly on the table or the floor";
    if (c["item"].get<int>() > 0) lain_on.insert(c["item"].get<int>());
  }
  for (const int id : items) {
    EXPECT_TRUE(lain_on.count(id)) << "no candidate on scene item " << id;
    bool covered = false;
    for (const auto& c : d["items"])
      if (c["id"].get<int>() == id) covered = c["recall"].get<double>() >= 0.5;
    EXPECT_TRUE(covered) << "scene item " << id << " is mostly missed";
  }

  // Fig. 10 and the per-frame pictures.
  const cv::Mat plot = cv::imread((out.path() / "pr.png").string());
  ASSERT_FALSE(plot.empty());
  EXPECT_GT(plot.cols, 400);
  for (const char* m : {"spectral", "fh", "gbh"})
    for (const char* frame : {"000000", "000009"}) {
      const auto p = out.path() / "segments" / (std::string(m) + "_" + frame + ".png");
      EXPECT_TRUE(std::filesystem::exists(p)) << p;
    }
}

}  // namespace
}  // namespace slamm
