// From segments to object candidates C' (DESIGN.md section 5, D): the one step every method
// shares, so that the methods are compared on equal terms. A candidate is a segment (one label
// of a LabelVideo: a spatio-temporal segment, or one frame's segment of a per-frame method) of
// object size that stands on the support plane; it carries what the robot needs - its contour
// in every frame it appears in (for motion verification), its centroid and extents in the
// world frame (for grasp and poke generation).
#pragma once

#include <map>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "host/discovery/support_plane.h"
#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

// Defaults are for table-top objects seen from 0.5-1.5 m (the simulator's scene and the paper's).
struct CandidateParams {
  // Pixels per frame (mean over the frames the segment appears in), as fractions of the image:
  // 0.0004 is 123 px at 640x480 (a 2 cm cube at 1.2 m), 0.1 is a tenth of the view.
  double min_pixel_fraction = 0.0004;
  double max_pixel_fraction = 0.1;
  // At least this share of the segment's pixels has depth, or its 3D extent is not known.
  double min_depth_fraction = 0.5;
  // Largest extent along the plane (robust: 2nd to 98th percentile of the points), metres. The
  // upper bound keeps the table, the floor and walls out; a gripper-sized object is 2-30 cm.
  double min_extent_m = 0.02;
  double max_extent_m = 0.4;
  // On or over the plane: its lowest points (5th percentile of the height above the plane) lie
  // within [-max_sink_m, max_base_m] of it. That keeps out the floor below the table and things
  // far above it (the robot's arm seen from its head), yet admits a part of an object that a
  // method cut off from the rest: a box's top face alone starts at the box's height.
  double max_sink_m = 0.02;
  double max_base_m = 0.25;
  // Flat items: a segment whose top (95th percentile height) rises less than flat_rise_m above
  // the plane lies flat on it - the paper's white sheet, which appearance alone cannot tell from
  // an object (issue 5: it must be among the candidates; the robot's poke rejects it later). 1 cm
  // is well above the depth noise of a flat patch at 1 m (a few mm) and below every object's
  // height. A flat segment is admitted only when it lies inside the view: its bounding box
  // touches the image border (within border_px) in at most max_flat_border_share of the frames
  // it appears in. A piece of the table top that a method cut off is, in practice, the table
  // cut by the edge of the view (the whole table is far larger than max_extent_m and
  // max_pixel_fraction anyway); the floor lies below the plane (max_sink_m). admit_flat = false
  // keeps flat segments out altogether (then only things that rise flat_rise_m count).
  double flat_rise_m = 0.01;
  bool admit_flat = true;
  double max_flat_border_share = 0.5;
  int border_px = 2;
  // 3D statistics use at most this many points per segment, spread evenly over its pixels:
  // the percentiles above need no more, and a per-frame method has thousands of segments.
  std::size_t max_points = 2000;
};

struct Candidate {
  int id = 0;     // 0, 1, ... in the order of the labels
  int label = 0;  // the segment's id in the LabelVideo
  // Frame index in the video -> the segment's outer contours in it (cv::findContours with the
  // Teh-Chin approximation, CHAIN_APPROX_TC89_L1); several when the segment is split.
  std::map<std::size_t, std::vector<std::vector<cv::Point>>> contours;
  std::size_t pixel_count = 0;                      // over all frames
  Eigen::Vector3d centroid_world = Eigen::Vector3d::Zero();  // mean of its depth points
  // Columns: the major and minor horizontal axes (in the plane) and the plane's normal.
  Eigen::Matrix3d axes_world = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extents_m = Eigen::Vector3d::Zero();  // along the axes, 2nd to 98th percentile
  double height_m = 0;                                  // its top above the plane (95th percentile)
};

// Throws std::invalid_argument when labels do not match the video (check_labels).
std::vector<Candidate> extract_candidates(const DiscoveryVideo& video, const LabelVideo& labels,
                                          const SupportPlane& plane, const CandidateParams& params = {});

// Per frame, the labels of the candidates' pixels and -1 elsewhere: what a method "calls object".
LabelVideo candidate_label_video(const LabelVideo& labels, const std::vector<Candidate>& candidates);

}  // namespace slamm::discovery
