// One interface over the RGB-D data set layouts slamm reads (frame folders, TUM RGB-D), so that
// every verb reads real, simulated and benchmark data alike (DESIGN.md section 7).
// Every malformed input is an InputError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "robot/ros/rgbd_topics.h"  // plain names: no ROS needed

namespace slamm::io {

struct RgbdFrame {
  std::string id;  // "000150" (frame folder) or the depth timestamp as written (TUM)
  Image<std::uint16_t> depth;  // raw units; metres = raw * RgbdDataset::depth_scale()
  Image<std::uint32_t> rgba;
  double timestamp = 0;  // seconds
  std::optional<Pose> ground_truth;  // T_world_camera, when the data set has one for this frame
};

class RgbdDataset {
 public:
  virtual ~RgbdDataset() = default;

  virtual std::size_t size() const noexcept = 0;
  // K of the depth camera with the data set's image size.
  virtual const Intrinsics& intrinsics() const noexcept = 0;
  // Metres per raw depth unit.
  virtual double depth_scale() const noexcept = 0;
  // Reads frame i; its depth and colour have the camera's size and its depth holds at least one
  // valid reading (else InputError).
  virtual RgbdFrame load(std::size_t i) const = 0;
  // Whether the data set comes with ground-truth poses: a frame folder with a pose file for
  // every frame, or a TUM folder whose groundtruth.txt covers at least one frame (its time
  // range may leave others without one, so check RgbdFrame::ground_truth too).
  virtual bool has_ground_truth() const noexcept = 0;
  virtual const std::filesystem::path& path() const noexcept = 0;
};

enum class DatasetFormat { Auto, Frames, Tum, Bag };

// The --format names: auto, frames, tum, bag.
const std::map<std::string, DatasetFormat>& dataset_format_names();

// Opens the data set in `folder`. Auto picks a rosbag when `folder` is a file ending in .bag
// (host/io/bag_dataset.h; builds with ROS only), TUM when rgb.txt and depth.txt exist, else a
// frame folder when frame-*.depth.png files exist, else throws. `depth_scale` overrides the
// layout's default (frame folder: 0.001, millimetres; TUM: 1/5000; a bag's is always mm).
// `topics`: a bag's camera topics.
std::unique_ptr<RgbdDataset> open_dataset(const std::filesystem::path& folder,
                                          DatasetFormat format = DatasetFormat::Auto,
                                          std::optional<double> depth_scale = std::nullopt,
                                          const ros1::RgbdTopics& topics = {});

// For implementations: the checks every loaded frame must pass, with the files to blame.
void check_frame_images(const RgbdFrame& frame, const Intrinsics& k, const std::filesystem::path& depth_path,
                        const std::filesystem::path& colour_path);
// Throws InputError(folder, ...) unless the scale is positive and finite.
double checked_depth_scale(const std::filesystem::path& folder, double scale);

}  // namespace slamm::io
