// Dense SLAM of the dominant object O_0 (the scene), KinectFusion style: every frame is
// preprocessed, tracked against the ray cast of the model (E), fused into the TSDF S_0 (F), and
// S_0 is ray cast at the new pose (Upsilon) for the next frame and for figures. process_frame()
// reads like the paper: track -> integrate -> raycast.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/icp_tracker.h"
#include "host/slam/preprocessor.h"
#include "host/slam/raycaster.h"
#include "host/slam/reference_pyramid.h"
#include "host/slam/tsdf_integrator.h"
#include "host/slam/tsdf_volume.h"

namespace slamm {

struct SceneSlamConfig {
  TsdfVolumeConfig volume;
  // KinectFusion's 7x7 bilateral (PCL KinFu: sigma 4.5 px, 30 mm): a quarter of the 13x13
  // window's taps (its 44 ms was most of preprocessing on lavapipe), and on 7-Scenes the
  // tracking is no worse (ATE 10.8 -> 10.3 mm). Objects keep the 13x13 window: on a 2 mm
  // voxel model their fused signed distances follow the live normals, and the 7x7 one left the
  // carried box's model 1.6 -> 1.9 mm off.
  PreprocessParams preprocess{.sigma_space = 4.5f, .radius = 3};
  // E iterates at all three levels. Without level 0 ({0, 20, 10}: level 1 needs up to 20, with
  // a cap of 5 it stopped short, 12 simulated frames ATE 13 mm) E costs ~40 % of its time
  // (a level-1 iteration is a quarter of a level-0 one) and tracks as well or better: 7-Scenes
  // ATE 10.21 against 10.25 mm, 12 simulated frames 2.8 against 4.9 mm. Level 0 stays until
  // the runs are within their bars without it. Session 25 ran both with {0, 20, 10} (and F's
  // column kernel, which changes no voxel): the workbench passed (green book 2.01 mm, all five
  // within 3), but the default run (tests/e2e/test_run_cli.cpp) did not: gray_box 7.8 mm and
  // the figure 3.4 mm, its regrasp failed. It is not a worse camera: on `slamm sim --frames 60`
  // it tracks better (ATE 4.0 against 5.3 mm). More likely the run is sensitive to any change of
  // S_0 and the camera; the gray box's model and the figure's regrasp are where it broke.
  IcpParams icp;
  // The pyramid level E's reference is ray cast at; the coarser levels are derived from the
  // cast as the live ones are from the frame (block averages). No coarser than E's finest
  // level with iterations. A cast at level 1 reads a quarter of the rays (7-Scenes: the frame
  // at ~0.7 of the time, the same ATE), but it left the simulated table's camera 3-5 mm off
  // after 12 frames where a cast at 0 keeps it under 3 (tests/ros/test_ros_bag.cpp's bar), so
  // 0 is the default. Likely because at 0 both sides of E's levels are block averages, while a
  // level-1 cast point-samples the model (a 2 cm depth_jump, fewer blended edges, did not help).
  // At a coarser cast the full-resolution virtual view is cast where it is used
  // (virtual_view()).
  int reference_level = 0;
  ViewRange range;
};

struct FrameReport {
  bool tracked = false;       // false for the first frame and when E reported failure
  std::string failure;        // E's reason when it failed
  double inlier_ratio = 0;    // E's inlier share at its finest level that ran
  int iterations = 0;
  Pose world_from_camera;     // the pose used for fusion (the last good one after a failure)
  Pose tracked_pose;          // E's estimate (equal to world_from_camera unless a pose was given)
  double preprocess_ms = 0, track_ms = 0, integrate_ms = 0, raycast_ms = 0;  // GPU time
  double frame_ms = 0;        // wall-clock of the whole frame on the host
};

// What a progress line says of a frame's tracking ("tracking ok", "tracking lost: <why>"; the
// first frame is not tracked, it starts the model).
inline std::string tracking_label(const FrameReport& r, bool first_frame) {
  if (first_frame) return "first frame";
  return r.tracked ? "tracking ok" : "tracking lost: " + r.failure;
}

// Fusion::off tracks and ray casts but leaves S_0 as it is: while the robot moves things, motion
// verification compares the live frames against the scene as it was mapped.
enum class Fusion { on, off };

// What process_frame may know of a frame besides its images.
struct FrameHints {
  // Fused at this pose (e.g. ground truth) instead of the tracked one; tracking still runs, and
  // the report holds its estimate in `tracked_pose`.
  const Pose* known_pose = nullptr;
  // Where E starts from instead of the last pose: the robot's head kinematics predict the
  // camera's motion. A table seen from above with little on it constrains the camera's turn
  // about the table's normal only through its texture and a few object sides; from the last
  // pose, a head panning 2.3 degrees a frame was followed by a tenth of it and SLAM drifted
  // 9 cm in 40 frames (one box on the default table). From the prediction E has only the
  // kinematics' error to correct.
  std::optional<Pose> guess;
  Fusion fusion = Fusion::on;
};

class SceneSlam {
 public:
  SceneSlam(engine::Context& context, const Intrinsics& intrinsics, const SceneSlamConfig& config,
            const Pose& initial_world_from_camera);

  FrameReport process_frame(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                            const FrameHints& hints = {});

  // Preprocesses a frame (its metric depth and intensity only: live().level(0)'s depth, vertex
  // and normal maps are left as they were) and ray casts S_0 at a pose known from elsewhere,
  // without E or F: while
  // the robot manipulates, its head stands still and the camera pose follows from the head's
  // joint (the paper tracks O_0 with E here; with a still head that only adds noise and time).
  // The ray cast is skipped when the pose equals the last one cast.
  FrameReport view_frame(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                         const Pose& world_from_camera);

  // Heals S_0 where the scene changed, once a manipulation is over and everything is at rest:
  // the frame, at a pose known from elsewhere, is fused under `mask` - 0 skips a pixel (the
  // robot's), 1 fuses it as usual, 2 marks a pixel where motion verification saw the scene
  // differ from S_0: its voxels forget what they held and take this frame's measurement
  // (MaskUse::heal), so the surface an object left is gone and its new place is in S_0.
  // Then S_0 is ray cast at the pose (virtual_view()).
  FrameReport heal_frame(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                         const Pose& world_from_camera, const Image<std::uint32_t>& mask);

  const Pose& pose() const noexcept { return pose_; }
  const TsdfVolume& volume() const noexcept { return volume_; }
  // The model ray cast at the current pose, full resolution (the virtual image). After a
  // process_frame whose reference was cast at a coarser level this casts it (into maps of its
  // own, so that tracking does not depend on whether anyone looked); `gpu_ms`, if given, gets
  // that cast's device time (0 when none was needed).
  const RaycastMaps& virtual_view(double* gpu_ms = nullptr);
  std::size_t frames() const noexcept { return frames_; }
  // The last frame's preprocessed maps (its metric depth and intensity for motion verification).
  const Preprocessor& live() const noexcept { return preprocessor_; }

 private:
  engine::Context& context_;
  SceneSlamConfig config_;
  Preprocessor preprocessor_;
  TsdfVolume volume_;
  TsdfIntegrator integrator_;
  Raycaster raycaster_;
  IcpTracker tracker_;
  ReferencePyramid reference_;
  engine::Stream stream_;
  engine::Buffer heal_mask_;
  Pose pose_;
  std::size_t frames_ = 0;
  std::size_t fused_ = 0;
  std::optional<Pose> cast_pose_;  // where virtual_view() was cast by view_frame, if it was
  std::optional<RaycastMaps> view_;  // virtual_view() when the reference was cast coarser
  bool view_current_ = false;        // view_ shows the model as it is, at pose_
};

}  // namespace slamm
