// `slamm run --grasp` when the grasp loses its object (tests/e2e/scenes/slippery_figure.json:
// the default scene's figure, too heavy and slippery for the fingers): the run goes on to its
// end and exits 0, the figure is verified by its poke and keeps the model its poke taught (the
// frames fused while it slipped out of the fingers are undone: ObjectLearner::roll_back), and
// the report says the grasp dropped it, how, and how many fused frames were undone.
#include <gtest/gtest.h>

#include <string>

#include "tests/e2e/run_expectations.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

TEST(RunGraspDrop, AFigureThatSlipsOutIsReportedDroppedAndKeepsThePokesModel) {
  const test::TempDir out;
  const auto r = test::run_slamm("run --scene '" SLAMM_SOURCE_DIR "/tests/e2e/scenes/slippery_figure.json' --out '" +
                                 out.path().string() + "' --explore-frames 40 --grasp");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  test::expect_run(out.path(), {.objects = {"yellow_figure"}, .within_3mm = 1}, r.out);
  const auto report = test::read_json(out.path() / "report.json");
  ASSERT_EQ(report["objects"].size(), 1u) << report.dump(1);
  const auto& figure = report["objects"][0];
  ASSERT_TRUE(figure.contains("grasp")) << "no grasp was tried: " << figure.dump(1);
  const auto& grasp = figure["grasp"];
  EXPECT_EQ(grasp["result"], "dropped") << grasp.dump(1);
  EXPECT_EQ(grasp["detail"].get<std::string>().rfind("the object slipped out", 0), 0u) << grasp.dump(1);
  EXPECT_GT(grasp["frames_undone"].get<int>(), 0) << "nothing of the slip was fused, or nothing was undone";
  EXPECT_EQ(figure["action"], "poke") << "the model is the poke's";
  EXPECT_NE(r.out.find("fused frames undone"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace slamm
