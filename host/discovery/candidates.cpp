#include "host/discovery/candidates.h"

#include <opencv2/imgproc.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "host/discovery/frame_points.h"

namespace slamm::discovery {
namespace {

struct FrameExtent {
  std::size_t pixels = 0, depth_pixels = 0;
  cv::Rect box;  // bounding box of the segment's pixels in the frame
};

// Each label's pixels per frame. Rows are walked in runs of one label, so a map lookup is paid
// per run rather than per pixel.
std::unordered_map<int, std::map<std::size_t, FrameExtent>> label_extents(const DiscoveryVideo& video,
                                                                          const LabelVideo& labels) {
  std::unordered_map<int, std::map<std::size_t, FrameExtent>> extents;
  for (std::size_t t = 0; t < labels.size(); ++t) {
    const cv::Mat1i& l = labels[t];
    const cv::Mat1f& depth = video.frames[t].depth;
    for (int y = 0; y < l.rows; ++y) {
      const int* row = l[y];
      const float* d = depth[y];
      for (int x0 = 0; x0 < l.cols;) {
        int x1 = x0;
        std::size_t with_depth = 0;
        for (; x1 < l.cols && row[x1] == row[x0]; ++x1)
          if (d[x1] > 0) ++with_depth;
        if (row[x0] >= 0) {
          FrameExtent& e = extents[row[x0]][t];
          const cv::Rect run(x0, y, x1 - x0, 1);
          e.box = e.pixels == 0 ? run : (e.box | run);
          e.pixels += static_cast<std::size_t>(x1 - x0);
          e.depth_pixels += with_depth;
        }
        x0 = x1;
      }
    }
  }
  return extents;
}

// Up to max_points depth points of each wanted segment in the world frame, every n-th of its
// pixels with depth (n from its count), gathered in one pass over the video in label runs.
std::unordered_map<int, std::vector<Eigen::Vector3d>> segment_points(const DiscoveryVideo& video,
                                                                     const LabelVideo& labels,
                                                                     const std::unordered_map<int, std::size_t>& wanted,
                                                                     std::size_t max_points) {
  struct Sampler {
    std::size_t every = 1, seen = 0;
    std::vector<Eigen::Vector3d> points;
  };
  std::unordered_map<int, Sampler> samplers;
  for (const auto& [label, depth_pixels] : wanted)
    samplers[label].every = std::max<std::size_t>(1, (depth_pixels + max_points - 1) / max_points);
  for (std::size_t t = 0; t < labels.size(); ++t)
    for (int y = 0; y < labels[t].rows; ++y) {
      const int* row = labels[t][y];
      for (int x0 = 0; x0 < labels[t].cols;) {
        int x1 = x0 + 1;
        while (x1 < labels[t].cols && row[x1] == row[x0]) ++x1;
        if (const auto it = samplers.find(row[x0]); it != samplers.end())
          for (int x = x0; x < x1; ++x)
            if (video.frames[t].depth(y, x) > 0 && it->second.seen++ % it->second.every == 0)
              it->second.points.push_back(*world_point(video.frames[t], video.K, x, y));
        x0 = x1;
      }
    }
  std::unordered_map<int, std::vector<Eigen::Vector3d>> points;
  for (auto& [label, sampler] : samplers) points[label] = std::move(sampler.points);
  return points;
}

// The q-quantile (0..1) of values by partial sorting; values is reordered.
double quantile(std::vector<double>& values, double q) {
  const auto k = static_cast<std::size_t>(std::lround(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

struct Shape {
  Eigen::Vector3d centroid, extents;
  Eigen::Matrix3d axes;
  double base, top;  // 5th and 95th percentile of the height above the plane
};

// Robust oriented box of points standing on the plane: horizontal axes by PCA of the points
// projected onto the plane, the plane's normal as the third; extents between percentiles so that
// the mixed pixels at depth edges (half object, half background) do not stretch it.
Shape shape_of(const std::vector<Eigen::Vector3d>& points, const SupportPlane& plane) {
  Shape s;
  s.centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) s.centroid += p;
  s.centroid /= static_cast<double>(points.size());
  const Eigen::Vector3d& n = plane.normal;
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d q((p - s.centroid).dot(e1), (p - s.centroid).dot(e2));
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
  const Eigen::Vector2d major = eig.eigenvectors().col(1);  // eigenvalues ascend
  s.axes.col(0) = (major.x() * e1 + major.y() * e2).normalized();
  s.axes.col(2) = n;
  s.axes.col(1) = n.cross(s.axes.col(0));
  for (int a = 0; a < 3; ++a) {
    std::vector<double> along;
    along.reserve(points.size());
    for (const auto& p : points) along.push_back(s.axes.col(a).dot(p));
    s.extents[a] = quantile(along, 0.98) - quantile(along, 0.02);
  }
  std::vector<double> heights;
  heights.reserve(points.size());
  for (const auto& p : points) heights.push_back(plane.height(p));
  s.base = quantile(heights, 0.05);
  s.top = quantile(heights, 0.95);
  return s;
}

// border_share: the fraction of the segment's frames in which it touches the image border.
bool object_sized(const Shape& s, double border_share, const CandidateParams& p) {
  const double horizontal = std::max(s.extents.x(), s.extents.y());
  if (!(horizontal >= p.min_extent_m && horizontal <= p.max_extent_m && s.extents.z() <= p.max_extent_m &&
        s.base >= -p.max_sink_m && s.base <= p.max_base_m))
    return false;
  if (s.top >= p.flat_rise_m) return true;
  return p.admit_flat && border_share <= p.max_flat_border_share;
}

bool touches_border(const cv::Rect& box, int width, int height, int margin) {
  return box.x <= margin || box.y <= margin || box.br().x >= width - margin || box.br().y >= height - margin;
}

std::vector<std::vector<cv::Point>> outer_contours(const cv::Mat1i& labels, int label, const cv::Rect& box) {
  cv::Mat1b mask;
  cv::compare(labels(box), label, mask, cv::CMP_EQ);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_TC89_L1, box.tl());
  return contours;
}

}  // namespace

std::vector<Candidate> extract_candidates(const DiscoveryVideo& video, const LabelVideo& labels,
                                          const SupportPlane& plane, const CandidateParams& params) {
  check_video(video);
  check_labels(video, labels);
  const double area = static_cast<double>(video.K.width) * static_cast<double>(video.K.height);
  const auto extents = label_extents(video, labels);
  std::vector<int> order;
  for (const auto& entry : extents) order.push_back(entry.first);
  std::sort(order.begin(), order.end());  // deterministic ids, whatever the map's order

  // Pixel counts first (cheap), 3D points only for the segments that pass them.
  std::unordered_map<int, std::size_t> wanted;  // label -> pixels with depth
  std::unordered_map<int, std::size_t> pixel_count;
  std::unordered_map<int, double> border_share;
  for (const int label : order) {
    const auto& frames = extents.at(label);
    std::size_t pixels = 0, depth_pixels = 0, on_border = 0;
    for (const auto& [t, e] : frames) {
      pixels += e.pixels;
      depth_pixels += e.depth_pixels;
      if (touches_border(e.box, video.K.width, video.K.height, params.border_px)) ++on_border;
    }
    border_share[label] = static_cast<double>(on_border) / static_cast<double>(frames.size());
    const double per_frame = static_cast<double>(pixels) / static_cast<double>(frames.size());
    if (per_frame < params.min_pixel_fraction * area || per_frame > params.max_pixel_fraction * area) continue;
    if (static_cast<double>(depth_pixels) < params.min_depth_fraction * static_cast<double>(pixels)) continue;
    wanted[label] = depth_pixels;
    pixel_count[label] = pixels;
  }
  const auto points = segment_points(video, labels, wanted, params.max_points);

  std::vector<Candidate> candidates;
  for (const int label : order) {
    const auto it = points.find(label);
    if (it == points.end() || it->second.size() < 3) continue;
    const Shape s = shape_of(it->second, plane);
    if (!object_sized(s, border_share.at(label), params)) continue;
    Candidate c;
    c.id = static_cast<int>(candidates.size());
    c.label = label;
    c.pixel_count = pixel_count.at(label);
    c.centroid_world = s.centroid;
    c.axes_world = s.axes;
    c.extents_m = s.extents;
    c.height_m = s.top;
    for (const auto& [t, e] : extents.at(label)) c.contours[t] = outer_contours(labels[t], label, e.box);
    candidates.push_back(std::move(c));
  }
  return candidates;
}

LabelVideo candidate_label_video(const LabelVideo& labels, const std::vector<Candidate>& candidates) {
  std::vector<int> kept;
  for (const Candidate& c : candidates) kept.push_back(c.label);
  std::sort(kept.begin(), kept.end());
  LabelVideo out;
  for (const cv::Mat1i& l : labels) {
    cv::Mat1i o(l.size(), -1);
    for (int y = 0; y < l.rows; ++y) {
      const int* row = l[y];
      for (int x0 = 0; x0 < l.cols;) {  // one search per run of a label
        int x1 = x0 + 1;
        while (x1 < l.cols && row[x1] == row[x0]) ++x1;
        if (std::binary_search(kept.begin(), kept.end(), row[x0])) o(cv::Rect(x0, y, x1 - x0, 1)) = row[x0];
        x0 = x1;
      }
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace slamm::discovery
