// `slamm run` end to end on the default simulated scene: explore, discover, poke every
// candidate, verify by motion, learn and export each verified object's model. Judged against
// the simulator's ground truth (the `truth` and `name_gt` fields the run writes for
// evaluation): every real object is verified, the paper sheet is rejected, nothing else is
// reported as an object, and every object's model is a glTF file that passes the Khronos
// validator.
#include <gtest/gtest.h>

#include "tests/e2e/run_expectations.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::run_slamm;
using test::TempDir;

TEST(RunCli, VerifiesTheObjectsThatMoveAndRejectsTheSheetAndLearnsTheGraspedFigureAllRound) {
  const TempDir out;
  const auto r = run_slamm("run --out '" + out.path().string() + "' --explore-frames 60 --grasp");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // Issue 6 asks for every model within 3 mm. Since a still object is fused where it stands
  // (not tracked) all six are: 0.2-1.5 mm; the blue box, tracked while it stood still, was
  // 4.5-6.2 mm before. The figure is grasped and turned before the camera with the hand beside
  // it, put back and grasped again with the fingers across the first grasp's. Whether that
  // second grasp holds turns on rounding (README): held, its model covered 0.85 of its surface,
  // its least covered side 0.60, at 1.5 mm; slipped out and undone, it covers 0.73, its least
  // side 0.48, at 1.5 mm (held once: 0.76 and 0.55 at 1.1 mm; with the hand above it 0.61 and
  // 0.39-0.42).
  test::expect_run(out.path(),
                   {.objects = {"gray_box", "tape_dispenser", "yellow_button", "green_android", "blue_box", "yellow_figure"},
                    .rejected = {{"white_paper", "no motion in its footprint"}},
                    .within_3mm = 6,
                    .grasped = "yellow_figure",
                    .grasped_least_side = 0.45,
                    .grasped_coverage = 0.7,
                    .regrasped = true},
                   r.out);
}

}  // namespace
}  // namespace slamm
