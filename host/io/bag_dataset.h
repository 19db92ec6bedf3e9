// A rosbag of an RGB-D run as a data set (robot/ros/rgbd_bag.h): colour, registered depth and
// CameraInfo on the camera's topics (openni names unless given), paired by stamp. Depth comes
// in millimetres (16UC1, or 32FC1 metres converted), so depth_scale() is 0.001. Bags carry no
// ground truth. Built with ROS only (SLAMM_WITH_ROS).
#pragma once

#include <memory>

#include "host/io/rgbd_dataset.h"
#include "robot/ros/rgbd_bag.h"

namespace slamm::io {

class BagDataset final : public RgbdDataset {
 public:
  // Throws InputError naming the bag (and the topic) when it cannot be read.
  explicit BagDataset(const std::filesystem::path& bag, const ros1::RgbdTopics& topics = {});

  std::size_t size() const noexcept override { return reader_->size(); }
  const Intrinsics& intrinsics() const noexcept override { return intrinsics_; }
  double depth_scale() const noexcept override { return 0.001; }
  RgbdFrame load(std::size_t i) const override;
  bool has_ground_truth() const noexcept override { return false; }
  const std::filesystem::path& path() const noexcept override { return path_; }

 private:
  std::filesystem::path path_;
  std::unique_ptr<ros1::RgbdBagReader> reader_;
  Intrinsics intrinsics_;
};

}  // namespace slamm::io
