#include "host/io/tum_dataset.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "host/core/input_error.h"
#include "host/io/frame_folder.h"
#include "host/io/image_io.h"
#include "host/io/text_lines.h"

namespace slamm::io {
namespace {

constexpr const char* kIntrinsicsFile = "camera-intrinsics.txt";

// The K that the TUM RGB-D file-format page documents as the default for its Kinect sequences
// (the "ROS default" calibration; the per-sequence Freiburg 1/2/3 values differ by a few px).
Intrinsics tum_default_intrinsics() {
  Intrinsics k;
  k.fx = 525.0f;
  k.fy = 525.0f;
  k.cx = 319.5f;
  k.cy = 239.5f;
  return k;
}

struct ListEntry {
  std::string stamp;  // as written, used as the frame id
  double timestamp = 0;
  std::filesystem::path file;
};

// rgb.txt / depth.txt, sorted by time (the benchmark's files are, but nothing requires it).
std::vector<ListEntry> read_image_list(const std::filesystem::path& folder, const char* name) {
  const auto path = folder / name;
  std::vector<ListEntry> entries;
  for (const TextLine& line : read_text_lines(path)) {
    expect_fields(path, line, 2, "timestamp filename");
    entries.push_back({line.fields[0], finite_field(path, line, 0), folder / line.fields[1]});
  }
  if (entries.empty()) throw InputError(path, "lists no images");
  std::stable_sort(entries.begin(), entries.end(),
                   [](const ListEntry& a, const ListEntry& b) { return a.timestamp < b.timestamp; });
  return entries;
}

// The entry of `sorted` nearest to t (the earlier one on a tie).
const ListEntry& nearest(const std::vector<ListEntry>& sorted, double t) {
  const auto after = std::lower_bound(sorted.begin(), sorted.end(), t,
                                      [](const ListEntry& e, double value) { return e.timestamp < value; });
  if (after == sorted.begin()) return *after;
  if (after == sorted.end()) return sorted.back();
  const auto before = std::prev(after);
  return (t - before->timestamp <= after->timestamp - t) ? *before : *after;
}

}  // namespace

std::optional<Pose> interpolate_pose(std::span<const StampedPose> sorted, double t, double max_gap) {
  const auto after = std::lower_bound(sorted.begin(), sorted.end(), t,
                                      [](const StampedPose& s, double value) { return s.timestamp < value; });
  if (after == sorted.end()) return std::nullopt;
  if (after->timestamp == t) return after->pose;
  if (after == sorted.begin()) return std::nullopt;
  const StampedPose& a = *std::prev(after);
  const StampedPose& b = *after;
  if (b.timestamp - a.timestamp > max_gap + kTumTimeTolerance) return std::nullopt;
  const double alpha = (t - a.timestamp) / (b.timestamp - a.timestamp);
  const Eigen::Quaterniond qa(a.pose.rotation()), qb(b.pose.rotation());
  Pose p = Pose::Identity();
  p.linear() = qa.slerp(alpha, qb).toRotationMatrix();
  p.translation() = (1 - alpha) * a.pose.translation() + alpha * b.pose.translation();
  return p;
}

TumDataset::TumDataset(const std::filesystem::path& folder, double depth_scale)
    : folder_(folder), depth_scale_(checked_depth_scale(folder, depth_scale)) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw InputError(folder, "not a folder");
  const auto colour = read_image_list(folder, kTumRgbList);
  const auto depth = read_image_list(folder, kTumDepthList);

  std::vector<StampedPose> ground_truth;
  const auto ground_truth_path = folder / kTumGroundTruth;
  if (std::filesystem::exists(ground_truth_path, ec)) {
    ground_truth = read_tum_trajectory(ground_truth_path);
    if (ground_truth.empty()) throw InputError(ground_truth_path, "lists no poses");
    std::stable_sort(ground_truth.begin(), ground_truth.end(),
                     [](const StampedPose& a, const StampedPose& b) { return a.timestamp < b.timestamp; });
  }

  for (const ListEntry& d : depth) {
    const ListEntry& c = nearest(colour, d.timestamp);
    if (std::abs(c.timestamp - d.timestamp) > kTumMaxColourGap + kTumTimeTolerance) continue;
    Entry e{d.stamp, d.timestamp, d.file, c.file, interpolate_pose(ground_truth, d.timestamp)};
    has_ground_truth_ = has_ground_truth_ || e.ground_truth.has_value();
    frames_.push_back(std::move(e));
  }
  if (frames_.empty()) {
    throw InputError(folder, fmt::format("no depth frame in {} has a colour frame in {} within {} s", kTumDepthList,
                                         kTumRgbList, kTumMaxColourGap));
  }

  const auto intrinsics_path = folder / kIntrinsicsFile;
  intrinsics_ = std::filesystem::exists(intrinsics_path, ec) ? read_intrinsics(intrinsics_path)
                                                             : tum_default_intrinsics();
  const auto first = read_depth_png(frames_.front().depth);
  intrinsics_.width = first.width;
  intrinsics_.height = first.height;
}

RgbdFrame TumDataset::load(std::size_t i) const {
  const Entry& e = frames_.at(i);
  RgbdFrame frame;
  frame.id = e.id;
  frame.depth = read_depth_png(e.depth);
  frame.rgba = read_colour_image(e.colour);
  frame.timestamp = e.timestamp;
  frame.ground_truth = e.ground_truth;
  check_frame_images(frame, intrinsics_, e.depth, e.colour);
  return frame;
}

}  // namespace slamm::io
