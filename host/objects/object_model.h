// The 3D half of a verified object's model (paper section III-C): its own TSDF S_i, the pose
// T_wi of its frame in the world, and E, F and Upsilon run on the object's pixels only. The
// object's frame is the world frame at the moment the model was made (the object then stood
// where discovery saw it), so the model's voxels are placed by a fixed object-from-volume pose
// and its motion lives in T_wi alone. Per frame (the camera pose known from the scene):
//
//   cv::Mat1b silhouette = model.predict(world_from_camera);  // Upsilon at the predicted pose
//   mask = objects::object_pixels(depth, ..., inflate(silhouette), robot, ...);
//   model.track_and_fuse(depth, rgba, mask, world_from_camera);   // E on the masked pixels, then F
//
// The masked pixels are the frame with every other pixel's depth set to "no reading", run
// through the object's own preprocessor: the pyramid, the tracker and fusion then see nothing
// but the object, with no mask plumbing in any shader. All of it runs in a window of the image
// around the object (the model's volume as the camera sees it at the predicted pose): an
// object of 2 % of the image costs about 2 % of a whole frame's preprocessing and ICP.
#pragma once

#include <cstdint>
#include <functional>
#include <opencv2/core/mat.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pixel_window.h"
#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"
#include "host/mesh/mesh.h"
#include "host/slam/icp_tracker.h"
#include "host/slam/preprocessor.h"
#include "host/slam/raycaster.h"
#include "host/slam/reference_pyramid.h"
#include "host/slam/tsdf_integrator.h"
#include "host/slam/tsdf_volume.h"
#include "host/verify/candidate_footprint.h"

namespace slamm::objects {

struct ObjectModelConfig {
  double voxel = 0.002;      // metres (issue 6: at most 2 mm for table-top objects)
  double margin = 0.03;      // metres around the discovered box: its extents are only estimates
  int max_resolution = 256;  // voxels per side (0.5 m at 2 mm)
  int min_pixels = 150;      // a frame with fewer object pixels is neither tracked nor fused
  // Share of the masked pixels that must be ICP inliers at level 0 (the scene's rule, a share
  // of the whole image, means nothing for an object of 2 % of it).
  double min_inlier_share = 0.3;
  // The object's own motion per frame (in the world, about its frame's origin) beyond which a
  // track is implausible. E's jump rule judges the camera in the object's frame, where a turn
  // of the object swings the camera by its distance times the angle: it is off for objects.
  double max_translation = 0.05;     // metres: 1 m/s at 20 Hz
  double max_rotation_deg = 20;
  // A guided track (TrackOptions::guided) takes E's estimate only within this of the
  // prediction (the hand's kinematics): an estimate further off came from surface the model
  // has not seen, or from the fingers.
  double guide_max_translation = 0.006;
  double guide_max_rotation_deg = 4;
  // Pixels around the projected volume in the window the object is processed in (its mask is
  // the predicted silhouette inflated by the learner, which stays inside the volume's outline).
  int window_margin_px = 16;
  bool windowed = true;  // false: whole frames (the benchmark's baseline)
  IcpParams icp = object_icp_params();
  PreprocessParams preprocess{.sparse = true};  // the masked pixels in a window
  // The mesh keeps surface seen in more than this many frames: a table pixel just over the
  // height threshold, fused once or twice, is speckle around the object, not its surface
  // (faces seen only in discovery's ten frames are kept).
  float mesh_min_weight = 2.0f;
  // ... and only its components of at least this share of the largest one's triangles: what
  // is left of the speckle is crumbs apart from the object; parts like a figure's arms are
  // a tenth of its body or more.
  double mesh_min_component_share = 0.05;

  static IcpParams object_icp_params();
};

// Device time (ms) of an object's frame by stage: the model's ray cast (predict), the masked
// frame's preprocessing, E and F.
struct ObjectStageMs {
  double raycast = 0, preprocess = 0, track = 0, integrate = 0;
  double total() const noexcept { return raycast + preprocess + track + integrate; }
};

struct ObjectFrameReport {
  bool tracked = false;
  bool fused = false;
  // A guided track whose pose is the prediction: E failed or strayed (`failure` says why).
  bool at_prediction = false;
  std::string failure;  // why not tracked (or not fused; or why E's estimate was not taken)
  int pixels = 0;       // masked pixels of the frame
  double inlier_share = 0;
  ObjectStageMs gpu;
  // Wall-clock of the learner's frame less its device time: masks, contours, E's solves, and
  // the waits for the device (ObjectLearner::observe).
  double host_ms = 0;
};

struct TrackOptions {
  bool fuse = true;           // F at the tracked pose
  double motion_scale = 1.0;  // widens the plausible motion (see track_and_fuse)
  int coarsest_level = 2;     // IcpTracker::track's
  // The prediction (T_wi as place() set it before predict()) is known on its own: the hand's
  // kinematics while it carries the object. E's estimate is taken where it passes (the
  // unguided rules, and within config.guide_max_* of the prediction); where E fails or strays
  // the frame is tracked and fused at the prediction. A carried object turns sides into view
  // that the model has not seen, partly behind the fingers: E cannot confirm a pose on
  // surface it does not have, and without this those sides were never learned.
  bool guided = false;
  // Applied to E's accepted estimate before F: the pose to fuse at and to keep (the learner's
  // contour alignment of an object on the table). Not applied to a guided track's prediction.
  std::function<Pose(const Pose& world_from_object)> refine;
};

class ObjectModel {
 public:
  // A model for the object discovered in `box` (world frame): a cube of voxels of config.voxel
  // around it, aligned with the box's axes. Throws std::invalid_argument when the box needs
  // more than config.max_resolution voxels per side.
  ObjectModel(engine::Context& context, const Intrinsics& intrinsics, const OrientedBox& box,
              const ObjectModelConfig& config = {});

  // Upsilon at T_wi^-1 * world_from_camera: the model's silhouette (255 where a ray hit it)
  // and the centroid of the surface it shows (camera frame), kept as the reference of the next
  // track_and_fuse at the same camera pose. The silhouette is empty before anything was fused.
  struct Prediction {
    cv::Mat1b silhouette;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    // The surface points under the silhouette's boundary pixels (camera frame): the outline
    // contour alignment matches.
    std::vector<Eigen::Vector3d> outline;
  };
  Prediction predict(const Pose& world_from_camera);
  // Device time of the ray casts predict() made since the last call (ms).
  double take_raycast_ms() noexcept { return std::exchange(raycast_ms_, 0.0); }
  // Sets T_wi (re-acquiring an object that was lost: the next predict() looks for it there).
  void place(const Pose& world_from_object);
  // F at a known object pose (the object still where the model's frame was set: discovery's
  // frames, before anything touched it).
  ObjectFrameReport fuse(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                         const cv::Mat1b& mask, const Pose& world_from_camera);
  // E against the last predict() (which must have been at this camera pose), then, when
  // options.fuse, F at the tracked pose; T_wi follows the estimate. A failed track fuses
  // nothing and keeps T_wi (unless options.guided). options.motion_scale widens the plausible
  // motion (after a re-acquisition the object may have turned far while it was hidden).
  ObjectFrameReport track_and_fuse(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba,
                                   const cv::Mat1b& mask, const Pose& world_from_camera,
                                   const TrackOptions& options = {});

  const Pose& world_from_object() const noexcept { return world_from_object_; }
  // The image window of the last predict() or fuse() (empty: the volume is out of view).
  const PixelWindow& window() const noexcept { return window_; }
  const TsdfVolume& volume() const noexcept { return volume_; }
  // The Phong-shaded gray of the last predict() (for figures; the whole image, 0 outside the window).
  Image<float> predicted_gray() const;
  int frames_fused() const noexcept { return frames_fused_; }
  TsdfGrid download() const { return volume_.download(context_); }
  // What the model holds, to go back to: its voxels, T_wi and the frames fused into it.
  // Blocking copies (a table-top object's volume is a few MB).
  struct Snapshot {
    TsdfGrid grid;
    Pose world_from_object = Pose::Identity();
    int frames_fused = 0;
  };
  Snapshot snapshot() const { return {download(), world_from_object_, frames_fused_}; }
  void restore(const Snapshot& snapshot);
  // The model's surface in its own frame (marching cubes, config.mesh_min_weight and
  // mesh_min_component_share).
  Mesh mesh() const;

 private:
  ObjectFrameReport upload(const Image<std::uint16_t>& depth, const Image<std::uint32_t>& rgba, const cv::Mat1b& mask);
  // The window around the model's volume seen from object_from_camera.
  PixelWindow volume_window(const Pose& object_from_camera) const;
  void use_window(const PixelWindow& window);
  void record_fusion(const Pose& object_from_camera);
  // The middle of the model's volume in the world, at T_wi.
  Eigen::Vector3d centre() const;
  // Why E's estimate (`world_from_object`) is not a pose of the object; empty: it is.
  std::string implausible(const TrackResult& r, double inlier_share, const Pose& world_from_object,
                          const TrackOptions& options) const;

  engine::Context& context_;
  ObjectModelConfig config_;
  Intrinsics intrinsics_;
  Preprocessor preprocessor_;
  TsdfVolume volume_;
  TsdfIntegrator integrator_;
  Raycaster raycaster_;
  IcpTracker tracker_;
  ReferencePyramid reference_;
  engine::Stream stream_;
  Pose world_from_object_ = Pose::Identity();
  PixelWindow window_;
  Pose predicted_object_from_camera_ = Pose::Identity();
  bool predicted_ = false;
  double raycast_ms_ = 0;  // device time of the casts since take_raycast_ms()
  int frames_fused_ = 0;
};

// The volume of an object model for `box` (exposed for tests).
TsdfVolumeConfig object_volume(const OrientedBox& box, const ObjectModelConfig& config);

}  // namespace slamm::objects
