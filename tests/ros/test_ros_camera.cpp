// The camera backend (robot/ros/rgbd_subscriber.h, and its host side host/io/ros_camera.h):
// frames from `slamm sim --ros`'s head camera over a master this test starts, and the decoding
// of every encoding it accepts or refuses, from messages this test publishes. C++17, like everything that includes ROS.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "host/core/input_error.h"
#include "host/io/ros_camera.h"
#include "robot/ros/rgbd_subscriber.h"
#include "robot/ros/ros_node.h"
#include "robot/sim/scene_parser.h"
#include "tests/ros/ros_test_graph.h"

namespace {

using slamm::ros1::RgbdFrameData;
using slamm::ros1::RgbdSubscriber;
using slamm::ros1::RgbdTopicError;
using slamm::ros1::RgbdTopics;

const auto* const kGraph = ::testing::AddGlobalTestEnvironment(new slamm::test::RosGraph("slamm_test_ros_camera"));

RgbdTopics test_topics_for_host() { return {"/nohost/rgb", "/nohost/depth", "/nohost/info"}; }

TEST(RosCamera, TheSimulatedHeadCameraArrivesAsFramesWithItsIntrinsics) {
  slamm::test::SimRobotProcess sim({}, /*camera=*/true);
  RgbdSubscriber camera;
  const slamm::sim::Camera truth = slamm::sim::default_scene().camera;
  double last_stamp = 0;
  for (int i = 0; i < 3; ++i) {
    const auto f = camera.next(120);  // the renderer starts on lavapipe, beside other tests
    ASSERT_TRUE(f) << "no frame " << i << "; slamm sim --ros said:\n" << sim.log();
    ASSERT_EQ(f->width, truth.width);
    ASSERT_EQ(f->height, truth.height);
    EXPECT_DOUBLE_EQ(f->fx, truth.fx);
    EXPECT_DOUBLE_EQ(f->cy, truth.cy);
    std::size_t valid = 0;
    for (std::uint16_t d : f->depth_mm) valid += d > 0 ? 1u : 0u;
    EXPECT_GT(valid, f->depth_mm.size() / 2) << "the table fills most of the view";
    std::size_t colours_differ = 0;
    for (std::uint32_t c : f->rgba) colours_differ += c != f->rgba[0] ? 1u : 0u;
    EXPECT_GT(colours_differ, f->rgba.size() / 10);
    EXPECT_GT(f->stamp, last_stamp);
    last_stamp = f->stamp;
  }
}

// The host side: the same camera as the frames a data set gives (io::RgbdFrame, millimetres).
TEST(RosCamera, TheHostSideGivesFramesAsADataSetDoes) {
  slamm::test::SimRobotProcess sim({}, /*camera=*/true);
  slamm::io::RosCamera camera({}, 120);
  const slamm::sim::Camera truth = slamm::sim::default_scene().camera;
  EXPECT_EQ(camera.intrinsics().width, truth.width);
  EXPECT_FLOAT_EQ(camera.intrinsics().fx, static_cast<float>(truth.fx));
  EXPECT_EQ(camera.depth_scale(), 0.001);
  for (const char* id : {"000000", "000001"}) {
    const auto f = camera.next(60);
    ASSERT_TRUE(f) << "slamm sim --ros said:\n" << sim.log();
    EXPECT_EQ(f->id, id);
    EXPECT_EQ(f->depth.width, truth.width);
    EXPECT_EQ(f->rgba.pixels.size(), f->depth.pixels.size());
    EXPECT_FALSE(f->ground_truth);
  }
}

TEST(RosCamera, TheHostSideWithoutACameraIsAnErrorNamingTheTopic) {
  try {
    slamm::io::RosCamera camera(test_topics_for_host(), 0.3);
    FAIL() << "a camera that is not there";
  } catch (const slamm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nohost/rgb: no frame"), std::string::npos) << e.what();
  }
}

// Publishes one colour + depth + info triple on `topics` until the subscriber has its answer.
class Publisher {
 public:
  explicit Publisher(const RgbdTopics& t)
      : rgb_(nh_.advertise<sensor_msgs::Image>(t.rgb, 2)),
        depth_(nh_.advertise<sensor_msgs::Image>(t.depth, 2)),
        info_(nh_.advertise<sensor_msgs::CameraInfo>(t.info, 2)) {}

  // Keeps publishing (subscriptions connect asynchronously) until next() answers.
  std::optional<RgbdFrameData> exchange(RgbdSubscriber& s, const sensor_msgs::Image& c,
                                        const sensor_msgs::Image& d, const sensor_msgs::CameraInfo& i) {
    for (int k = 0; k < 50; ++k) {
      info_.publish(i);
      rgb_.publish(c);
      depth_.publish(d);
      if (auto f = s.next(0.1)) return f;
    }
    return std::nullopt;
  }

 private:
  ros::NodeHandle nh_;
  ros::Publisher rgb_, depth_, info_;
};

RgbdTopics test_topics(const std::string& name) {
  return {"/" + name + "/rgb", "/" + name + "/depth", "/" + name + "/info"};
}

sensor_msgs::Image image(int w, int h, const std::string& encoding, int bpp) {
  sensor_msgs::Image m;
  m.header.stamp = ros::Time(100.0);
  m.width = static_cast<std::uint32_t>(w);
  m.height = static_cast<std::uint32_t>(h);
  m.encoding = encoding;
  m.step = static_cast<std::uint32_t>(w * bpp + 4);  // padded rows: step is honoured
  m.data.assign(static_cast<std::size_t>(m.step) * m.height, 0);
  return m;
}

sensor_msgs::CameraInfo info(int w, int h) {
  sensor_msgs::CameraInfo i;
  i.width = static_cast<std::uint32_t>(w);
  i.height = static_cast<std::uint32_t>(h);
  i.K = {500, 0, 3.5, 0, 510, 2.5, 0, 0, 1};
  return i;
}

float depth_at(std::uint32_t x, std::uint32_t y) { return 0.5f + 0.1234f * static_cast<float>(x + y); }

TEST(RosCamera, Bgr8ColourAndMetresDepthDecode) {
  const RgbdTopics t = test_topics("decode");
  RgbdSubscriber camera(t);
  Publisher pub(t);
  const std::uint32_t w = 8, h = 6;
  sensor_msgs::Image c = image(8, 6, sensor_msgs::image_encodings::BGR8, 3);
  sensor_msgs::Image d = image(8, 6, sensor_msgs::image_encodings::TYPE_32FC1, 4);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      std::uint8_t* p = c.data.data() + y * c.step + 3 * x;
      p[0] = static_cast<std::uint8_t>(10 * x);  // blue
      p[1] = static_cast<std::uint8_t>(20 * y);  // green
      p[2] = 200;                                // red
      float metres = depth_at(x, y);
      if (x == 3 && y == 2) metres = std::numeric_limits<float>::quiet_NaN();
      std::memcpy(d.data.data() + y * d.step + 4 * x, &metres, 4);
    }
  }
  const auto f = pub.exchange(camera, c, d, info(static_cast<int>(w), static_cast<int>(h)));
  ASSERT_TRUE(f);
  EXPECT_DOUBLE_EQ(f->fx, 500);
  EXPECT_DOUBLE_EQ(f->cy, 2.5);
  for (std::uint32_t y = 0; y < h; ++y) {
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::uint32_t px = f->rgba[y * w + x];
      EXPECT_EQ(px & 0xFF, 200u);
      EXPECT_EQ((px >> 8) & 0xFF, 20 * y);
      EXPECT_EQ((px >> 16) & 0xFF, 10 * x);
      const std::uint16_t mm = f->depth_mm[y * w + x];
      if (x == 3 && y == 2) {
        EXPECT_EQ(mm, 0) << "NaN is no reading";
      } else {
        EXPECT_EQ(mm, static_cast<std::uint16_t>(std::lround(1000.0 * static_cast<double>(depth_at(x, y)))));
      }
    }
  }
}

// The error a bad stream ends with: one line, naming the topic and the problem.
std::string error_of(const RgbdTopics& t, const sensor_msgs::Image& c, const sensor_msgs::Image& d,
                     const sensor_msgs::CameraInfo& i) {
  RgbdSubscriber camera(t);
  Publisher pub(t);
  try {
    pub.exchange(camera, c, d, i);
  } catch (const RgbdTopicError& e) {
    return e.what();
  }
  return "";
}

TEST(RosCamera, AnotherDepthEncodingIsAnErrorNamingTheTopic) {
  const RgbdTopics t = test_topics("mono8");
  const std::string e = error_of(t, image(4, 4, "rgb8", 3), image(4, 4, "mono8", 1), info(4, 4));
  EXPECT_NE(e.find("/mono8/depth"), std::string::npos) << e;
  EXPECT_NE(e.find("'mono8' is not 16UC1 (mm) or 32FC1 (m)"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(RosCamera, AColourEncodingItCannotReadIsAnError) {
  const RgbdTopics t = test_topics("yuv");
  const std::string e = error_of(t, image(4, 4, "yuv422", 2), image(4, 4, "16UC1", 2), info(4, 4));
  EXPECT_NE(e.find("/yuv/rgb: colour encoding 'yuv422'"), std::string::npos) << e;
}

TEST(RosCamera, SizesThatDisagreeAreAnError) {
  const RgbdTopics t = test_topics("sizes");
  EXPECT_NE(error_of(t, image(4, 4, "rgb8", 3), image(4, 4, "16UC1", 2), info(5, 4)).find("/sizes/info: CameraInfo is 5x4"),
            std::string::npos);
  const RgbdTopics t2 = test_topics("sizes2");
  EXPECT_NE(error_of(t2, image(6, 4, "rgb8", 3), image(4, 4, "16UC1", 2), info(4, 4)).find("/sizes2/depth: depth is 4x4"),
            std::string::npos);
}

TEST(RosCamera, NoFramesOnTheTopicsIsNoFrameNotAnError) {
  RgbdSubscriber camera(test_topics("silent"));
  EXPECT_FALSE(camera.next(0.3));
}

}  // namespace
