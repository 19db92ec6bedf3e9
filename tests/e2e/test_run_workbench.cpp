// `slamm run --scene assets/scenes/workbench.json`: the whole loop on a second scene, unlike
// the default one in its table, objects and layout, so that the loop is not tuned to one
// scene. Its place mat must be rejected (it never moves) and its far box reported unreachable
// (no arm gets there): neither is fatal, and neither is reported as an object.
#include <gtest/gtest.h>

#include "tests/e2e/run_expectations.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

TEST(RunWorkbench, VerifiesTheObjectsThatMoveRejectsTheMatAndReportsTheUnreachableBox) {
  const test::TempDir out;
  const auto r = test::run_slamm("run --scene '" SLAMM_SOURCE_DIR "/assets/scenes/workbench.json' --out '" +
                                 out.path().string() + "' --explore-frames 60");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  // Issue 6 asks for every model within 3 mm. The green book, a flat plain slab that E slid
  // along its own top while it turned, was at 3.7-3.9 mm (two offset copies of it) until
  // contour alignment; with it all five were at 0.32-0.79 mm (session 13, the book 0.79). At
  // 338a919 they are at 0.35-0.89 mm but for the book at 2.94 (a tenth of it over 13 mm off; README).
  test::expect_run(out.path(),
                   {.objects = {"red_tin", "green_book", "white_mug", "purple_cube", "orange_puck"},
                    .rejected = {{"place_mat", "no motion in its footprint"}, {"far_box", "unreachable"}},
                    .within_3mm = 5},
                   r.out);
}

}  // namespace
}  // namespace slamm
