#include "host/io/frame_folder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

#include "host/core/input_error.h"
#include "host/io/image_io.h"

namespace slamm::io {
namespace {

constexpr const char* kIntrinsicsFile = "camera-intrinsics.txt";
// How far a pose file's rotation may be from orthonormal (max |R^T R - I|). 7-Scenes' poses come
// from KinectFusion tracking and every redkitchen frame is off by 1.5e-4 to 1.6e-4, above
// rigidity_problem's default; 1e-3 still rejects any real scale or shear (a 1 % scale is 2e-2),
// and orthonormalized() removes what is left.
constexpr double kPoseFileTolerance = 1e-3;

// Every whitespace-separated token of a small numeric text file, each of which must be a
// number (NaN and infinity parse; the callers decide whether they are allowed).
std::vector<double> read_numbers(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "file not found or unreadable");
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      throw InputError(path, fmt::format("'{}' is not a number", token));
    }
  }
  return values;
}

}  // namespace

Intrinsics read_intrinsics(const std::filesystem::path& path) {
  const std::vector<double> values = read_numbers(path);
  if (values.size() != 9) {
    throw InputError(path, fmt::format("expected a 3x3 matrix (9 numbers), found {}", values.size()));
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError(path, "matrix holds a non-finite value");
  }
  const bool shape = values[1] == 0 && values[3] == 0 && values[6] == 0 && values[7] == 0 &&
                     values[8] == 1;
  if (!shape || values[0] <= 0 || values[4] <= 0) {
    throw InputError(path, "not a pinhole K ([fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0)");
  }
  Intrinsics k;
  k.fx = static_cast<float>(values[0]);
  k.fy = static_cast<float>(values[4]);
  k.cx = static_cast<float>(values[2]);
  k.cy = static_cast<float>(values[5]);
  return k;
}

double read_frame_rate(const std::filesystem::path& path) {
  const std::vector<double> values = read_numbers(path);
  if (values.size() != 1) {
    throw InputError(path, fmt::format("expected one number (the frame rate in Hz), found {}", values.size()));
  }
  if (!std::isfinite(values[0]) || values[0] <= 0) {
    throw InputError(path, fmt::format("frame rate {} Hz: must be positive and finite", values[0]));
  }
  return values[0];
}

Pose read_pose_matrix(const std::filesystem::path& path) {
  const std::vector<double> values = read_numbers(path);
  if (values.size() != 16) {
    throw InputError(path, fmt::format("expected a 4x4 matrix (16 numbers), found {}", values.size()));
  }
  Eigen::Matrix4d m;
  for (Eigen::Index r = 0; r < 4; ++r) {
    for (Eigen::Index c = 0; c < 4; ++c) m(r, c) = values[static_cast<std::size_t>(4 * r + c)];
  }
  if (const std::string problem = rigidity_problem(m, kPoseFileTolerance); !problem.empty()) {
    throw InputError(path, problem);
  }
  return orthonormalized(m);
}

FrameFolder::FrameFolder(const std::filesystem::path& folder, double depth_scale)
    : folder_(folder), depth_scale_(checked_depth_scale(folder, depth_scale)) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw InputError(folder, "not a folder");
  const std::regex pattern(R"(frame-(\d+)\.depth\.png)");
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, pattern)) ids_.push_back(m[1]);
  }
  if (ec) throw InputError(folder, "cannot list the folder");
  if (ids_.empty()) throw InputError(folder, "no frame-NNNNNN.depth.png files (empty data set?)");
  std::sort(ids_.begin(), ids_.end());
  intrinsics_ = read_intrinsics(folder / kIntrinsicsFile);
  const auto first = read_depth_png(depth_path(0));
  intrinsics_.width = first.width;
  intrinsics_.height = first.height;
  // Without the file the folder is 7-Scenes-like: 30 Hz. A simulated data set records at the
  // scene camera's rate and says so, or its trajectory's times would be off by that ratio.
  if (std::filesystem::exists(folder / kFrameRateFile, ec)) rate_ = read_frame_rate(folder / kFrameRateFile);

  // Poses are all-or-nothing: a folder where some frames lack one is a broken copy, and a
  // trajectory with holes would silently skew every metric computed against it.
  std::vector<bool> has_pose(ids_.size());
  std::size_t with_pose = 0;
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    has_pose[i] = std::filesystem::exists(pose_path(i), ec);
    if (has_pose[i]) ++with_pose;
  }
  if (with_pose == 0) return;
  poses_.reserve(ids_.size());
  for (std::size_t i = 0; i < ids_.size(); ++i) {
    if (!has_pose[i]) {
      throw InputError(pose_path(i), fmt::format("pose file missing ({} of the {} frames have one)", with_pose,
                                                 ids_.size()));
    }
    poses_.push_back(read_pose_matrix(pose_path(i)));
  }
}

std::filesystem::path FrameFolder::depth_path(std::size_t i) const {
  return folder_ / fmt::format("frame-{}.depth.png", ids_.at(i));
}

std::filesystem::path FrameFolder::colour_path(std::size_t i) const {
  return folder_ / fmt::format("frame-{}.color.png", ids_.at(i));
}

std::filesystem::path FrameFolder::pose_path(std::size_t i) const {
  return folder_ / fmt::format("frame-{}.pose.txt", ids_.at(i));
}

std::optional<Pose> FrameFolder::ground_truth(std::size_t i) const {
  if (poses_.empty()) return std::nullopt;
  return poses_.at(i);
}

RgbdFrame FrameFolder::load(std::size_t i) const {
  RgbdFrame frame;
  frame.id = ids_.at(i);
  frame.depth = read_depth_png(depth_path(i));
  frame.rgba = read_colour_image(colour_path(i));
  // The frame number, not the position in the folder, so that gaps in a subset keep their time.
  frame.timestamp = std::stod(frame.id) / rate_;
  frame.ground_truth = ground_truth(i);
  check_frame_images(frame, intrinsics_, depth_path(i), colour_path(i));
  return frame;
}

}  // namespace slamm::io
