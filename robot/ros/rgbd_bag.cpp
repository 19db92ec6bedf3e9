#include "robot/ros/rgbd_bag.h"

#include <fmt/format.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

#include "robot/ros/baxter_wire.h"
#include "robot/ros/joint_messages.h"
#include "robot/ros/rgbd_messages.h"
#include "robot/ros/rgbd_pairing.h"

namespace slamm::ros1 {
namespace {

std::string joined(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

// --- writing ---------------------------------------------------------------------------------

struct RgbdBagWriter::Wire {
  std::filesystem::path path, temporary;
  RgbdTopics topics;
  rosbag::Bag bag;
  bool open = false;
};

RgbdBagWriter::RgbdBagWriter(std::filesystem::path path, RgbdTopics topics) : wire_(std::make_unique<Wire>()) {
  Wire& w = *wire_;
  w.path = std::move(path);
  w.topics = std::move(topics);
  w.temporary = w.path;
  w.temporary += fmt::format(".partial-{}", getpid());
  try {
    w.bag.open(w.temporary.string(), rosbag::bagmode::Write);
    // LZ4: rendered images compress several times over, at a small cost per frame.
    w.bag.setCompression(rosbag::compression::LZ4);
  } catch (const rosbag::BagException& e) {
    throw RgbdBagError(w.path, std::string("cannot write the bag: ") + e.what());
  }
  w.open = true;
}

RgbdBagWriter::~RgbdBagWriter() {
  if (!wire_->open) return;
  try {
    wire_->bag.close();
  } catch (...) {
  }
  std::error_code ec;
  std::filesystem::remove(wire_->temporary, ec);
}

void RgbdBagWriter::write_frame(const RgbdFrameView& f) {
  if (!(f.stamp > 0)) throw RgbdBagError(wire_->path, "a frame without a stamp > 0");
  std_msgs::Header header;
  header.stamp = ros::Time(f.stamp);
  header.frame_id = kCameraFrameId;
  Wire& w = *wire_;
  w.bag.write(w.topics.info, header.stamp, encode_camera_info(f, header));
  w.bag.write(w.topics.rgb, header.stamp, encode_colour(f, header));
  w.bag.write(w.topics.depth, header.stamp, encode_depth(f, header));
}

void RgbdBagWriter::write_joint_state(const robot::RobotModel& model, const hardware::JointState& state, double stamp) {
  if (!(stamp > 0)) throw RgbdBagError(wire_->path, "a joint state without a stamp > 0");
  const ros::Time t(stamp);
  wire_->bag.write(kJointStatesTopic, t, joint_state_to_ros(model, state, t));
}

void RgbdBagWriter::close() {
  Wire& w = *wire_;
  if (!w.open) return;
  w.bag.close();
  w.open = false;
  std::error_code ec;
  std::filesystem::rename(w.temporary, w.path, ec);
  if (ec) {
    std::filesystem::remove(w.temporary, ec);
    throw RgbdBagError(w.path, "cannot move the finished bag into place");
  }
}

// --- reading ---------------------------------------------------------------------------------

struct RgbdBagReader::Index {
  std::filesystem::path path;
  RgbdTopics topics;
  double tolerance = 0.02;
  rosbag::Bag bag;
  sensor_msgs::CameraInfoConstPtr info;  // the first; a camera's intrinsics do not change
  struct Frame {
    ros::Time colour_time, depth_time;    // where they are in the bag
    ros::Time colour_stamp, depth_stamp;  // their headers' stamps
  };
  std::vector<Frame> frames;
  std::mutex m;  // rosbag reads are not thread-safe
};

RgbdBagReader::RgbdBagReader(std::filesystem::path path, RgbdTopics topics, double tolerance_s)
    : index_(std::make_unique<Index>()) {
  Index& x = *index_;
  x.path = std::move(path);
  x.topics = std::move(topics);
  x.tolerance = tolerance_s;
  try {
    x.bag.open(x.path.string(), rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw RgbdBagError(x.path, std::string("not a readable bag (") + e.what() + ")");
  }

  // Which topics the bag has, and of which types: the message of a wrong or missing one names them.
  std::set<std::string> present;
  rosbag::View all(x.bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) {
    present.insert(c->topic);
    const bool image_topic = c->topic == x.topics.rgb || c->topic == x.topics.depth;
    const char* want = image_topic ? "sensor_msgs/Image" : c->topic == x.topics.info ? "sensor_msgs/CameraInfo" : nullptr;
    if (want && c->datatype != want)
      throw RgbdBagError(x.path, fmt::format("{} holds {}, not {}", c->topic, c->datatype, want));
  }
  for (const std::string* t : {&x.topics.rgb, &x.topics.depth, &x.topics.info}) {
    if (!present.count(*t)) throw RgbdBagError(x.path, fmt::format("no messages on {} (the bag has: {})", *t, joined(present)));
  }

  struct Seen {
    ros::Time time, stamp;
  };
  std::vector<Seen> colour, depth;
  rosbag::View view(x.bag, rosbag::TopicQuery({x.topics.rgb, x.topics.depth, x.topics.info}));
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() == x.topics.info) {
      if (!x.info) x.info = m.instantiate<sensor_msgs::CameraInfo>();
      continue;
    }
    const auto image = m.instantiate<sensor_msgs::Image>();
    (m.getTopic() == x.topics.rgb ? colour : depth).push_back({m.getTime(), image->header.stamp});
  }
  // Each depth image with the colour image nearest in stamp, if within the tolerance.
  for (const Seen& d : depth) {
    const Seen* best = nullptr;
    double best_dt = x.tolerance;
    for (const Seen& c : colour) {
      const double dt = std::abs((d.stamp - c.stamp).toSec());
      if (dt <= best_dt) best_dt = dt, best = &c;
    }
    if (best) x.frames.push_back({best->time, d.time, best->stamp, d.stamp});
  }
  if (x.frames.empty()) {
    throw RgbdBagError(x.path, fmt::format("no image on {} is within {:g} s of one on {}", x.topics.rgb,
                                           x.tolerance, x.topics.depth));
  }
}

RgbdBagReader::~RgbdBagReader() = default;

std::size_t RgbdBagReader::size() const { return index_->frames.size(); }

const std::filesystem::path& RgbdBagReader::path() const { return index_->path; }

RgbdFrameData RgbdBagReader::load(std::size_t i) const {
  Index& x = *index_;
  const Index::Frame& f = x.frames.at(i);
  std::lock_guard lock(x.m);
  RgbdPairer pairer(x.topics, x.tolerance);
  pairer.add_info(x.info);
  sensor_msgs::ImageConstPtr colour, depth;
  rosbag::View view(x.bag, rosbag::TopicQuery({x.topics.rgb, x.topics.depth}),
                          std::min(f.colour_time, f.depth_time), std::max(f.colour_time, f.depth_time));
  for (const rosbag::MessageInstance& m : view) {
    const auto image = m.instantiate<sensor_msgs::Image>();
    if (m.getTopic() == x.topics.rgb && image->header.stamp == f.colour_stamp) colour = image;
    if (m.getTopic() == x.topics.depth && image->header.stamp == f.depth_stamp) depth = image;
  }
  if (!colour || !depth) throw RgbdBagError(x.path, fmt::format("frame {} cannot be read back", i));
  try {
    pairer.add_colour(colour);
    if (auto frame = pairer.add_depth(depth)) return std::move(*frame);
  } catch (const RgbdTopicError& e) {
    throw RgbdBagError(x.path, e.what());
  }
  throw RgbdBagError(x.path, fmt::format("frame {}'s images do not pair", i));
}

}  // namespace slamm::ros1
