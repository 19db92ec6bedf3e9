// `slamm run` end to end on the small scene of tests/e2e/scenes/box_and_paper.json (one box and
// a paper sheet): explore, discover, poke both candidates, verify by motion, learn and export
// the box's model. The whole loop in the suite CI runs, in both builds (under the sanitizers
// too): the runs on the full scenes (test_run_cli, test_run_workbench) take 10-20 minutes each
// on lavapipe and are labelled slow.
#include <gtest/gtest.h>

#include "tests/e2e/run_expectations.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

TEST(RunSmallScene, VerifiesAndLearnsTheBoxAndRejectsTheSheet) {
  const test::TempDir out;
  const auto r = test::run_slamm("run --scene '" SLAMM_SOURCE_DIR "/tests/e2e/scenes/box_and_paper.json' --out '" +
                                 out.path().string() + "' --explore-frames 40");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  test::expect_run(out.path(),
                   {.objects = {"gray_box"}, .rejected = {{"white_paper", "no motion in its footprint"}}, .within_3mm = 1},
                   r.out);
}

}  // namespace
}  // namespace slamm
