// `slamm run` stopped by Ctrl-C once it has written its first object model: it exits with
// status 130 and says so on one line, every model it wrote is whole (the glTF validator passes
// it, no temporary is left beside it), and report.json, which it had not reached, is absent
// rather than half written. Slow (the run must get through exploration, discovery and a poke),
// so it runs on the small scene of tests/e2e/scenes/box_and_paper.json, whose box is poked first.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/e2e/run_expectations.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(RunInterrupt, CtrlCAfterTheFirstModelLeavesOnlyWholeFiles) {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const fs::path first = out / "objects" / "object_00.glb";
  // The shell starts the run, waits for its first model (at most 20 minutes), sends SIGINT and
  // returns the run's exit status.
  const std::string script = "'" SLAMM_BINARY "' run --scene '" SLAMM_SOURCE_DIR
                             "/tests/e2e/scenes/box_and_paper.json' --out '" + out.string() + "' --explore-frames 40 >'" +
                             (dir.path() / "out.txt").string() + "' 2>'" + (dir.path() / "err.txt").string() +
                             "' & pid=$!; n=0; while [ ! -e '" + first.string() +
                             "' ] && kill -0 $pid 2>/dev/null && [ $n -lt 2400 ]; do sleep 0.5; n=$((n+1)); done; "
                             "kill -INT $pid; wait $pid";
  const int raw = std::system(script.c_str());  // std::system runs it with sh
  const std::string err = slurp(dir.path() / "err.txt"), log = slurp(dir.path() / "out.txt");
  ASSERT_TRUE(fs::exists(first)) << "the run never wrote a model\n" << log << err;
  ASSERT_TRUE(WIFEXITED(raw)) << "killed by the signal instead of stopping: " << raw << "\n" << err;
  EXPECT_EQ(WEXITSTATUS(raw), 130) << log << err;
  EXPECT_NE(err.find("slamm: interrupted by SIGINT"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(out / "report.json")) << "the report of a run that did not finish";
  int models = 0;
  for (const auto& e : fs::recursive_directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(name.front(), '.') << "a temporary was left: " << e.path();
    if (e.path().extension() != ".glb") continue;
    ++models;
    test::expect_valid_glb(e.path());
  }
  EXPECT_GE(models, 1);
}

}  // namespace
}  // namespace slamm
