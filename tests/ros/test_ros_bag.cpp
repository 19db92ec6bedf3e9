// RGB-D runs as rosbags (robot/ros/rgbd_bag.h, host/io/bag_dataset.h): a bag that `slamm sim
// --out-bag` records holds the frames of the frame folder recorded beside it and fuses, and bags that slamm cannot
// read - a depth encoding it does not take, a missing topic, a file that is no bag - are one-line
// errors naming the bag. C++17, like everything that includes ROS.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "host/io/rgbd_dataset.h"
#include "robot/ros/rgbd_bag.h"
#include "tests/support/cli.h"
#include "tests/support/pose_file.h"
#include "tests/support/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using slamm::test::expect_one_line_error;
using slamm::test::run_slamm;

// The poses of a TUM trajectory file, in order.
std::vector<Eigen::Isometry3d> read_poses(const fs::path& file) {
  std::ifstream in(file);
  std::vector<Eigen::Isometry3d> poses;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double t, x, y, z, qx, qy, qz, qw;
    s >> t >> x >> y >> z >> qx >> qy >> qz >> qw;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(x, y, z);
    poses.push_back(T);
  }
  return poses;
}

std::string fmt_frame(std::size_t i) {
  char name[64];
  std::snprintf(name, sizeof name, "frame-%06zu.pose.txt", i);
  return name;
}

TEST(RosBag, ABagFromTheSimulatorHoldsTheFramesOfItsFrameFolderAndFuses) {
  const slamm::test::TempDir dir;
  const fs::path folder = dir.path() / "run", bag = dir.path() / "run.bag";
  const auto sim = run_slamm("sim --frames 12 --out '" + folder.string() + "' --out-bag '" + bag.string() + "'");
  ASSERT_EQ(sim.status, 0) << sim.err;
  ASSERT_TRUE(fs::is_regular_file(bag));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << "left behind: " << e.path();

  // The same frames, bit for bit, through either reader.
  const auto from_folder = slamm::io::open_dataset(folder), from_bag = slamm::io::open_dataset(bag);
  ASSERT_EQ(from_bag->size(), from_folder->size());
  ASSERT_EQ(from_bag->size(), 12u);
  EXPECT_EQ(from_bag->intrinsics().fx, from_folder->intrinsics().fx);
  EXPECT_EQ(from_bag->intrinsics().cy, from_folder->intrinsics().cy);
  EXPECT_EQ(from_bag->intrinsics().width, from_folder->intrinsics().width);
  EXPECT_EQ(from_bag->depth_scale(), from_folder->depth_scale());
  for (std::size_t i = 0; i < from_bag->size(); i += 5) {
    const slamm::io::RgbdFrame fb = from_bag->load(i), ff = from_folder->load(i);
    EXPECT_EQ(fb.depth.pixels, ff.depth.pixels) << "frame " << i;
    EXPECT_EQ(fb.rgba.pixels, ff.rgba.pixels) << "frame " << i;
    EXPECT_NEAR(fb.timestamp, ff.timestamp + 1.0, 1e-6) << "the bag's clock starts at 1 s";
  }

  // And `slamm fuse` reads the bag (it has no ground truth: the run starts at the identity) and
  // follows the camera's true motion.
  const fs::path out = dir.path() / "fused";
  const auto fused = run_slamm("fuse --dataset '" + bag.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(fused.status, 0) << fused.err;
  const auto poses = read_poses(out / "trajectory.txt");
  ASSERT_EQ(poses.size(), 12u);
  const Eigen::Isometry3d first = slamm::test::read_pose_matrix(folder / "frame-000000.pose.txt");
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d truth = first.inverse() * slamm::test::read_pose_matrix(folder / fmt_frame(i));
    EXPECT_LT((truth.translation() - poses[i].translation()).norm(), 0.003) << "frame " << i;
  }
}

TEST(RosBag, AWriterThatIsNotClosedLeavesNoBag) {
  const slamm::test::TempDir dir;
  const fs::path bag = dir.path() / "cut.bag";
  {
    slamm::ros1::RgbdBagWriter writer(bag);
    std::vector<std::uint32_t> rgba(16, 0xFF00FF00u);
    std::vector<std::uint16_t> depth(16, 1000);
    slamm::ros1::RgbdFrameView f;
    f.width = f.height = 4;
    f.rgba = rgba.data();
    f.depth_mm = depth.data();
    f.fx = f.fy = 5;
    f.stamp = 1.0;
    writer.write_frame(f);
  }
  EXPECT_TRUE(fs::is_empty(dir.path())) << "a bag that was never closed is gone, temporary and all";
}

// A bag with colour, depth (in `depth_encoding`) and CameraInfo, or without the depth topic.
void write_bag(const fs::path& path, const std::string& depth_encoding, bool with_depth = true) {
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  for (int i = 0; i < 3; ++i) {
    const ros::Time t(1.0 + 0.05 * i);
    sensor_msgs::Image rgb;
    rgb.header.stamp = t;
    rgb.width = rgb.height = 4;
    rgb.encoding = "rgb8";
    rgb.step = 12;
    rgb.data.assign(48, 100);
    sensor_msgs::Image depth = rgb;
    depth.encoding = depth_encoding;
    depth.step = depth_encoding == "mono8" ? 4 : 8;
    depth.data.assign(depth.step * 4, 7);
    sensor_msgs::CameraInfo info;
    info.header.stamp = t;
    info.width = info.height = 4;
    info.K = {5, 0, 1.5, 0, 5, 1.5, 0, 0, 1};
    bag.write("/camera/rgb/image_color", t, rgb);
    if (with_depth) bag.write("/camera/depth_registered/image_raw", t, depth);
    bag.write("/camera/rgb/camera_info", t, info);
  }
  bag.close();
}

TEST(RosBag, ADepthEncodingSlammDoesNotTakeIsAOneLineError) {
  const slamm::test::TempDir dir;
  const fs::path bag = dir.path() / "mono8.bag";
  write_bag(bag, "mono8");
  const auto r = run_slamm("fuse --dataset '" + bag.string() + "' --out '" + (dir.path() / "o").string() + "'");
  expect_one_line_error(r, "mono8.bag: /camera/depth_registered/image_raw: depth encoding 'mono8' is not 16UC1 (mm) or 32FC1 (m)");
  EXPECT_FALSE(fs::exists(dir.path() / "o" / "scene.glb"));
}

TEST(RosBag, AMissingTopicIsAOneLineErrorListingTheBagsTopics) {
  const slamm::test::TempDir dir;
  const fs::path bag = dir.path() / "nodepth.bag";
  write_bag(bag, "16UC1", /*with_depth=*/false);
  const auto r = run_slamm("fuse --dataset '" + bag.string() + "' --out '" + (dir.path() / "o").string() + "'");
  expect_one_line_error(r, "nodepth.bag: no messages on /camera/depth_registered/image_raw (the bag has: "
                           "/camera/rgb/camera_info, /camera/rgb/image_color)");
}

TEST(RosBag, AFileThatIsNoBagIsAOneLineError) {
  const slamm::test::TempDir dir;
  const fs::path bag = dir.write("notes.bag", "not a bag at all\n");
  const auto r = run_slamm("fuse --dataset '" + bag.string() + "' --out '" + (dir.path() / "o").string() + "'");
  expect_one_line_error(r, "notes.bag: not a readable bag");
}

}  // namespace
