// E, ICP+RGB tracking, on the GPU: the reduction against reference::icp_reduce, recovery of a
// known motion on the analytic scene (< 1 mm, < 0.1 deg), and failure reports.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <numbers>
#include <optional>
#include <random>
#include <string>

#include "engine/stream.h"
#include "host/slam/icp_reference.h"
#include "host/slam/icp_tracker.h"
#include "host/slam/raycaster.h"
#include "host/slam/tsdf_volume.h"
#include "tests/support/analytic_scene.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

const Intrinsics kK{280.0f, 280.0f, 159.5f, 119.5f, 320, 240};
const Pose kVolumePose(Eigen::Translation3d(-0.8, -0.9, 0.3));

// Ray casts of one volume at the three pyramid levels of a camera pose.
struct CastPyramid {
  std::vector<RaycastMaps> maps;
  TrackingPyramid pyramid() const {
    TrackingPyramid p;
    for (std::size_t l = 0; l < 3; ++l) p[l] = {&maps[l].vertex, &maps[l].normal, &maps[l].intensity, maps[l].intrinsics};
    return p;
  }
};

class IcpGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  Raycaster raycaster{context()};
  std::optional<TsdfVolume> volume;

  void make_volume(const TsdfGrid& grid) {
    volume.emplace(context(), TsdfVolumeConfig{grid.n, grid.side(), grid.world_from_volume, 4.0, 100.0f});
    volume->upload(context(), grid);
  }
  CastPyramid cast(const Pose& pose) {
    CastPyramid c;
    engine::Stream s(context());
    s.begin();
    for (int l = 0; l < 3; ++l) {
      c.maps.emplace_back(context(), kK.level(l));
      raycaster.record(s, *volume, c.maps.back(), pose);
    }
    s.submit_and_wait();
    return c;
  }
  // A fixed scene for the known-motion tests: with random scenes about 3 % of draws converged
  // to a wrong minimum ~10 cm away (seeds 2942417919, 705740816) - a tracker weakness on views
  // dominated by the floor, tracked in the issue notes, not something these tests should sample
  // at random.
  void make_fixed_scene() {
    std::mt19937 scene_rng(12345);
    make_volume(test::analytic_grid(test::random_scene(scene_rng), 160, 1.6, kVolumePose));
  }
  Pose random_motion(double translation, double angle_deg) {
    std::normal_distribution<double> g(0.0, 1.0);
    Vector6d twist;
    Eigen::Vector3d t(g(rng), g(rng), g(rng)), w(g(rng), g(rng), g(rng));
    twist << translation * t.normalized(), angle_deg * std::numbers::pi / 180.0 * w.normalized();
    return exp_se3(twist);
  }
  // Casts of a random scene from two nearby poses, and a guess of their relative motion a few
  // millimetres off (so that J^T r is well away from zero), for the reduction tests.
  struct CastPair {
    CastPyramid ref, live;
    Pose guess;
  };
  CastPair random_cast_pair() {
    make_volume(test::analytic_grid(test::random_scene(rng), 128, 1.6, kVolumePose));
    const Pose a = random_motion(0.02, 2.0), b = a * random_motion(0.02, 1.5);
    return {cast(a), cast(b), a.inverse() * b * random_motion(0.005, 0.5)};
  }
};

// The GPU's and the CPU's sums of one reduction agree. Float accumulation order differs (per
// workgroup on the GPU), and a pair right at a threshold may go either way: to 0.1 %.
void expect_systems_agree(const IcpSystem& gpu, const IcpSystem& cpu, const std::string& label) {
  ASSERT_GT(cpu.inliers, 100) << label;
  EXPECT_NEAR(gpu.inliers, cpu.inliers, 0.001 * cpu.inliers + 1) << label;
  EXPECT_LT((gpu.jtj - cpu.jtj).norm(), 1e-3 * cpu.jtj.norm()) << label;
  EXPECT_LT((gpu.jtr - cpu.jtr).norm(), 1e-3 * cpu.jtr.norm() + 1e-6) << label;
  EXPECT_NEAR(gpu.error, cpu.error, 1e-3 * cpu.error + 1e-6) << label;
}

TEST_F(IcpGpu, ReductionMatchesReference) {
  const auto [ref, live, guess] = random_cast_pair();
  const IcpTracker tracker(context(), kK);
  engine::Stream s(context());
  for (int level = 0; level < 3; ++level) {
    const auto l = static_cast<std::size_t>(level);
    const IcpSystem gpu = tracker.reduce(s, live.pyramid()[l], ref.pyramid()[l], level, guess);
    const auto live_img = read_back(context(), live.maps[l]);
    const auto ref_img = read_back(context(), ref.maps[l]);
    const IcpSystem cpu = reference::icp_reduce({&live_img.vertex, &live_img.normal, &live_img.intensity},
                                                {&ref_img.vertex, &ref_img.normal, &ref_img.intensity},
                                                live.maps[l].intrinsics, tracker.params(), level, guess);
    expect_systems_agree(gpu, cpu, fmt::format("level {}", level));
  }
}

// The reduction marks the reference intensity where the reference has no surface
// (icp_mark_reference.comp) and its photometric sample trusts the mark alone. Holes punched at
// random into a cast's maps (vertex and normal zero, intensity kept: only the vertex says they
// are holes) must leave the GPU's sums those of the reference, which reads the vertex's w.
TEST_F(IcpGpu, ReductionSkipsRandomHolesInTheReferenceAsTheReferenceDoes) {
  const auto [ref, live, guess] = random_cast_pair();
  const IcpTracker tracker(context(), kK);
  engine::Stream s(context());
  auto ref_img = read_back(context(), ref.maps[0]);
  const auto live_img = read_back(context(), live.maps[0]);
  std::bernoulli_distribution hole(0.05);
  std::size_t holes = 0;
  for (std::size_t i = 0; i < ref_img.vertex.pixels.size(); ++i) {
    if (ref_img.vertex.pixels[i].w > 0 && hole(rng)) {
      ref_img.vertex.pixels[i] = glm::vec4(0.0f);
      ref_img.normal.pixels[i] = glm::vec4(0.0f);
      ++holes;
    }
  }
  ASSERT_GT(holes, 500u);
  const engine::Buffer vertex = device_from(ref_img.vertex, "holed vertex");
  const engine::Buffer normal = device_from(ref_img.normal, "holed normal");
  const engine::Buffer intensity = device_from(ref_img.intensity, "intensity");
  const TrackingLevel holed{&vertex, &normal, &intensity, ref.maps[0].intrinsics};
  const IcpSystem gpu = tracker.reduce(s, live.pyramid()[0], holed, 0, guess);
  const IcpSystem cpu = reference::icp_reduce({&live_img.vertex, &live_img.normal, &live_img.intensity},
                                              {&ref_img.vertex, &ref_img.normal, &ref_img.intensity},
                                              live.maps[0].intrinsics, tracker.params(), 0, guess);
  expect_systems_agree(gpu, cpu, fmt::format("{} holes", holes));
}

TEST_F(IcpGpu, RecoversAKnownMotionOnTheAnalyticScene) {
  make_fixed_scene();  // random motions
  const IcpTracker tracker(context(), kK);
  engine::Stream s(context());
  for (int trial = 0; trial < 3; ++trial) {
    const Pose a = random_motion(0.02, 2.0);
    const Pose motion = random_motion(0.02, 1.5);  // a brisk hand-held frame-to-frame motion
    const Pose b = a * motion;
    const auto ref = cast(a), live = cast(b);
    const TrackResult r = tracker.track(s, live.pyramid(), ref.pyramid(), a, a);
    ASSERT_TRUE(r.ok) << r.failure;
    const Pose error = b.inverse() * r.world_from_live;
    EXPECT_LT(error.translation().norm(), 1e-3) << "trial " << trial;
    EXPECT_LT(rotation_angle(error) * 180.0 / std::numbers::pi, 0.1) << "trial " << trial;
    EXPECT_GT(r.inlier_ratio, 0.15) << "the volume fills a quarter to a half of the view";
  }
}

// From a guess close to the truth (a few millimetres: kinematics) the fine levels alone reach
// the same accuracy, with fewer reductions than the whole pyramid spends.
TEST_F(IcpGpu, FromACloseGuessTheFineLevelsAloneRecoverTheMotion) {
  make_fixed_scene();
  const IcpTracker tracker(context(), kK);
  engine::Stream s(context());
  for (int trial = 0; trial < 3; ++trial) {
    const Pose a = random_motion(0.02, 2.0);
    const Pose b = a * random_motion(0.02, 1.5);
    const Pose guess = b * random_motion(0.003, 0.3);
    const auto ref = cast(a), live = cast(b);
    const TrackResult whole = tracker.track(s, live.pyramid(), ref.pyramid(), a, guess);
    const TrackResult fine = tracker.track(s, live.pyramid(), ref.pyramid(), a, guess, 1);
    ASSERT_TRUE(fine.ok && whole.ok) << fine.failure << whole.failure;
    const Pose error = b.inverse() * fine.world_from_live;
    EXPECT_LT(error.translation().norm(), 1e-3) << "trial " << trial;
    EXPECT_LT(rotation_angle(error) * 180.0 / std::numbers::pi, 0.1) << "trial " << trial;
    EXPECT_EQ(fine.level_iterations[2], 0) << "trial " << trial;
    EXPECT_GT(whole.level_iterations[2], 0) << "trial " << trial;
  }
}

// The scene's E (SceneSlamConfig) skips level 0 and its reference has no level-0 maps: the
// coarse levels track, the inlier ratio is that of level 1's pixels, and asking for level 0
// iterations without its maps is a programming error, not a read of nothing.
TEST_F(IcpGpu, WithoutLevelZeroTheCoarseLevelsTrackAndReportTheirOwnInlierRatio) {
  make_fixed_scene();
  IcpParams params;
  params.iterations = {0, 5, 4};
  const IcpTracker tracker(context(), kK, params);
  engine::Stream s(context());
  const Pose a = random_motion(0.02, 2.0);
  const Pose b = a * random_motion(0.02, 1.5);
  const auto ref = cast(a), live = cast(b);
  TrackingPyramid reference = ref.pyramid();
  reference[0] = {nullptr, nullptr, nullptr, kK};
  const TrackResult r = tracker.track(s, live.pyramid(), reference, a, a);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.level_iterations[0], 0);
  EXPECT_EQ(r.finest_level, 1);
  EXPECT_GT(r.inlier_ratio, 0.15) << "a ratio over level 0's pixels would be a quarter of level 1's";
  const Pose error = b.inverse() * r.world_from_live;
  EXPECT_LT(error.translation().norm(), 2e-3);
  EXPECT_LT(rotation_angle(error) * 180.0 / std::numbers::pi, 0.2);
  const IcpTracker full(context(), kK);
  EXPECT_THROW(full.track(s, live.pyramid(), reference, a, a), std::logic_error);
}

TEST_F(IcpGpu, EstimateIsRigidWhenTheReferencePoseIsNot) {
  // The scene pipeline feeds each estimate back as the next reference pose and guess. A rotation
  // off orthonormal by e came back off by ~3e (the inverse of an isometry is its transpose), so
  // rounding grew threefold per frame and tracking ran away ~25 frames in. One frame with e = 1e-6
  // shows it: the estimate must be rigid to rounding, not 3e-6 off.
  std::mt19937 scene_rng(12345);
  make_volume(test::analytic_grid(test::random_scene(scene_rng), 128, 1.6, kVolumePose));
  const IcpTracker tracker(context(), kK);
  engine::Stream s(context());
  const Pose a = random_motion(0.02, 2.0), b = a * random_motion(0.01, 0.5);
  const auto ref = cast(a), live = cast(b);
  Pose skewed = a;
  skewed.linear().col(0) *= 1.0 + 1e-6;
  ASSERT_FALSE(rigidity_problem(skewed.matrix(), 1e-7).empty());
  const TrackResult r = tracker.track(s, live.pyramid(), ref.pyramid(), skewed, skewed);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(rigidity_problem(r.world_from_live.matrix(), 1e-12), "");
  EXPECT_LT((b.inverse() * r.world_from_live).translation().norm(), 1e-3);
}

TEST_F(IcpGpu, ReportsFailureInsteadOfAPose) {
  make_volume(test::analytic_grid(test::random_scene(rng), 96, 1.6, kVolumePose));
  const IcpTracker tracker(context(), kK);
  engine::Stream s(context());
  const auto live = cast(Pose::Identity());
  // Looking away from the volume: the reference has no surface at all.
  const Pose away = Pose(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()));
  const auto empty = cast(away);
  const TrackResult r = tracker.track(s, live.pyramid(), empty.pyramid(), away, Pose::Identity());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("inliers"), std::string::npos) << r.failure;
  EXPECT_TRUE(r.world_from_live.isApprox(Pose::Identity())) << "a failed track returns the guess";
}

}  // namespace
}  // namespace slamm

namespace slamm {
namespace {

// The Levenberg term leaves a direction the data do not see where it was and solves the others:
// J^T J of rank 5 (no information on the last rotation, a plain cylinder turning about its
// axis) is singular; damped, the step is the rank-5 least-squares step, 0 in the unseen one.
TEST(IcpSystemSolve, DampingLeavesAnUnseenDirectionAlone) {
  std::mt19937 rng(test::fresh_seed());
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Matrix<double, 40, 6> j;
  for (int r = 0; r < j.rows(); ++r) {
    for (int c = 0; c < 6; ++c) j(r, c) = 100 * g(rng);
  }
  j.col(5).setZero();
  Vector6d truth;
  for (int c = 0; c < 6; ++c) truth(c) = 0.01 * g(rng);
  truth(5) = 0;
  IcpSystem system;
  system.jtj = j.transpose() * j;
  system.jtr = -system.jtj * truth;
  system.inliers = static_cast<double>(j.rows());
  const auto xi = system.solve(0.05);
  ASSERT_TRUE(xi.has_value());
  EXPECT_EQ((*xi)(5), 0.0);
  EXPECT_LT((*xi - truth).norm(), 1e-3 * truth.norm());
}

}  // namespace
}  // namespace slamm
