// Learning one verified object's 3D model over a run (paper section III-C, issue 6): the model
// is seeded from discovery's frames (the candidate's segment, where the object stood still and
// the camera's poses came from the scene's SLAM), then every live frame while the robot moves
// it is tracked and fused: the model's predicted silhouette, inflated by what the object can
// move in a frame, bounds its pixels; the support plane and the robot's links are cut away.
// Until motion verification sees it move the object is fused where it stands, without E; while
// a hand carries it, E starts where the hand's kinematics put it, and where E cannot confirm a
// pose the object is tracked and fused there (a guided track, TrackOptions::guided).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <opencv2/core/mat.hpp>
#include <vector>

#include "engine/context.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/discovery/support_plane.h"
#include "host/objects/contour_alignment.h"
#include "host/objects/object_appearance.h"
#include "host/objects/object_model.h"
#include "host/objects/object_pixels.h"
#include "host/objects/robot_exclusion.h"
#include "host/verify/candidate_footprint.h"

namespace slamm::objects {

// One frame of the scene as the learner reads it.
struct LearnerFrame {
  const Image<std::uint16_t>* depth = nullptr;  // raw, config.preprocess.depth_scale units
  const Image<std::uint32_t>* rgba = nullptr;
  Pose world_from_camera = Pose::Identity();
};

struct ObjectLearnerConfig {
  ObjectModelConfig model;
  ObjectAppearanceConfig appearance;
  // The 2D model cuts the geometric mask to H(Phi), unless that would take more than this
  // share of it away: histograms that no longer match the object (its other side coming into
  // view, shadows) must not starve E of its pixels. Off by default: on the default scene it
  // made the gray box's model 0.3 -> 3.2 mm and on the second scene the book's 4.1 -> 12.5 mm
  // (the geometric mask alone is right for objects that stand apart; see session 7's note).
  bool use_appearance = false;
  double min_appearance_share = 0.5;
  ObjectPixelParams pixels;
  int inflate_px = 12;      // the silhouette's margin: ~2 cm at 1 m, what an object slides in a frame
  RobotExclusionParams robot;  // a finger touching the object; what is in front of the robot
  // Re-acquisition: once the object is lost (the hand hid it while pushing it away), it is
  // looked for this far around its last silhouette, among the pixels that moved.
  int search_px = 90;       // ~15 cm at 1 m
  double reacquired_motion_scale = 3;  // what the object may have moved and turned while hidden
  // A frame is fused only when this share of the predicted silhouette is seen: the object half
  // under the hand is tracked, but what little shows of it would not improve the model and a
  // finger the self-mask missed would be fused as object.
  double min_visible_share = 0.6;
  // E's pose of an object on the table (not carried) is refined by contour alignment: slid
  // and turned in the table's plane until its predicted outline meets its object pixels'.
  // On the second scene the green book went 3.7 -> 0.8 mm, the red tin 0.6 -> 0.4, the cube
  // 0.5 -> 0.8; on the default scene the tape dispenser 0.45 -> 1.2 mm (its model's outline
  // overhangs where the top is seen at a grazing angle, and pulls), the others within 0.05.
  bool align_contour = true;
  ContourAlignmentParams contour;
};

class ObjectLearner {
 public:
  ObjectLearner(engine::Context& context, const Intrinsics& intrinsics, const OrientedBox& box,
                const discovery::SupportPlane& plane, const ObjectLearnerConfig& config = {});

  // Fuses the discovery frames where `labels[t] == label` (the candidate's segment): returns how
  // many frames contributed.
  int seed(const std::vector<LearnerFrame>& frames, const std::vector<cv::Mat1i>& labels, int label);

  // Tracks and fuses one live frame; `robot` is the self-mask (non-zero = robot, the value the
  // depth in mm of its nearest surface, as RobotSelfMask makes it; may be empty); `moved`
  // (255 = the scene changed there, Gamma's motion; may be empty) tells when the object starts
  // to move (until then it is fused where it stands, without E) and is where a lost object is
  // looked for. `guess`: where the object is predicted to be (the hand that
  // carries it, GraspFollower): E starts there and is guided by it (TrackOptions::guided),
  // and a lost object is not searched for. The report holds the frame's device time by stage
  // and the host's time besides.
  ObjectFrameReport observe(const LearnerFrame& frame, const Image<std::uint32_t>& robot,
                            const cv::Mat1b& moved = {}, const Pose* guess = nullptr);

  // The object stands still again (its manipulation ended and the scene settled; the next
  // one begins): until Gamma's motion next reaches it, it is fused where it stands, without E.
  // Tracked while the arm approached for the grasp, the default scene's figure drifted: its
  // predicted silhouette grew from 955 to 1040 pixels against 715 object pixels, and the carry
  // began 8 degrees off.
  void come_to_rest() noexcept { at_rest_ = true; }

  // A point to go back to (roll_back). A grasp that loses its object fuses the frames while
  // the object slips out of the fingers where the hand holds it, not where the object is: on
  // the default scene, 21 such frames took the figure's model from 1.47 to 3.44 mm. The slip
  // begins before the fingers tell it, so a grasp that dropped its object is undone as a whole.
  void checkpoint();
  // Back to the last checkpoint(): the model's voxels and pose, what the histograms learned,
  // where the object was last tracked and the last frame's mask (last_mask: the slip's masks
  // are not the model's); the object stands still there (come_to_rest). Returns
  // how many fused frames were undone. Throws std::logic_error without a checkpoint.
  int roll_back();

  const ObjectModel& model() const noexcept { return model_; }
  int frames_tracked() const noexcept { return frames_tracked_; }
  int reacquisitions() const noexcept { return reacquisitions_; }
  int frames_lost() const noexcept { return frames_lost_; }
  // Tracked frames whose pose is the guess, not E's (E failed or strayed from it).
  int frames_at_guess() const noexcept { return frames_at_guess_; }
  // Tracked frames whose pose contour alignment corrected.
  int frames_contour_aligned() const noexcept { return frames_contour_aligned_; }
  const cv::Mat1b& last_mask() const noexcept { return last_mask_; }  // 255 = the object's pixels
  // Why frames were lost, and how often (the failure's text with its digits as '#').
  const std::map<std::string, int>& lost_reasons() const noexcept { return lost_reasons_; }

 private:
  // observe() less its timing.
  ObjectFrameReport learn(const LearnerFrame& frame, const Image<std::uint32_t>& robot, const cv::Mat1b& moved,
                          const Pose* guess);
  const Intrinsics intrinsics_;
  discovery::SupportPlane plane_;
  ObjectLearnerConfig config_;
  ObjectModel model_;
  std::optional<ObjectAppearance> appearance_;  // with config.use_appearance
  cv::Mat1b last_mask_, last_domain_;
  // The object's pixels in the domain around `silhouette`: above the plane, not the robot, and
  // (once the histograms know the object) inside H(Phi).
  cv::Mat1b mask_from(const LearnerFrame& frame, const cv::Mat1b& silhouette, const Image<std::uint32_t>& exclude);
  // Re-acquires a lost object: the largest blob of object pixels that moved within the search
  // margin of where the object was last tracked, and the model moved from there so that its
  // predicted surface's centroid meets the blob's. False (T_wi as it was) when none is there.
  bool reacquire(const LearnerFrame& frame, const Image<std::uint32_t>& exclude, const cv::Mat1b& moved);
  // E's estimate of an object on the table, refined by contour alignment of the outline of
  // `prediction` (made at T_wi = predicted_at) against the object's pixels (last_mask_).
  Pose aligned(const LearnerFrame& frame, const ObjectModel::Prediction& prediction, const Pose& predicted_at,
               const Pose& estimate, const Image<std::uint32_t>& exclude);

  // True until motion verification first sees the scene change around the object's predicted
  // silhouette: until then the object stands where the model's frame was set, and each frame
  // is fused there without E. A plain box seen from above shows E its top and a side or two,
  // which leave it free to slide along them; tracked while it stood still, the default
  // scene's blue box crept along its front face and its silhouette grew from 2100 to 3300
  // pixels before the hand arrived, every frame fused a little further along.
  bool at_rest_ = true;
  // Whether the object is still at rest (no motion in `moved` within the inflated silhouette);
  // false for good once it was not, and whenever `moved` is empty (nothing says so).
  bool still_untouched(const cv::Mat1b& silhouette, const cv::Mat1b& moved);
  int frames_tracked_ = 0, frames_lost_ = 0, lost_streak_ = 0, reacquisitions_ = 0, frames_at_guess_ = 0;
  int frames_contour_aligned_ = 0;
  Pose last_tracked_ = Pose::Identity();  // T_wi when the object was last tracked (or seeded)
  std::map<std::string, int> lost_reasons_;
  struct Checkpoint {
    ObjectModel::Snapshot model;
    Pose last_tracked;
    std::optional<ColourHistograms> histograms;  // with appearance_
    cv::Mat1b last_mask;  // the last frame's object pixels: a figure of the model pairs them with that frame
  };
  std::optional<Checkpoint> checkpoint_;
};

}  // namespace slamm::objects
