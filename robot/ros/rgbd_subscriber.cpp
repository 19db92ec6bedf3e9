#include "robot/ros/rgbd_subscriber.h"

#include <fmt/format.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>

#include "robot/ros/rgbd_decoding.h"

namespace slamm::ros1 {
namespace {

constexpr std::size_t kKept = 5;  // unpaired messages kept per image topic

}  // namespace

struct RgbdSubscriber::Wire {
  RgbdTopics topics;
  double tolerance = 0.02;
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  ros::Subscriber rgb_sub, depth_sub, info_sub;
  std::unique_ptr<ros::AsyncSpinner> spinner;

  std::mutex m;
  std::condition_variable arrived;
  std::deque<sensor_msgs::ImageConstPtr> colour, depth;
  sensor_msgs::CameraInfoConstPtr info;
  std::optional<RgbdFrameData> ready;
  std::optional<RgbdTopicError> error;

  // Under `m`: pairs the newest depth image with the colour image nearest to it in time.
  void pair() {
    if (!info || error) return;
    for (auto d = depth.rbegin(); d != depth.rend(); ++d) {
      const sensor_msgs::ImageConstPtr* best = nullptr;
      double best_dt = tolerance;
      for (const auto& c : colour) {
        const double dt = std::abs(((*d)->header.stamp - c->header.stamp).toSec());
        if (dt <= best_dt) best_dt = dt, best = &c;
      }
      if (!best) continue;
      try {
        ready = make_frame(**best, **d);
      } catch (const RgbdTopicError& e) {
        error = e;
      }
      colour.clear();
      depth.clear();
      arrived.notify_all();
      return;
    }
  }

  RgbdFrameData make_frame(const sensor_msgs::Image& c, const sensor_msgs::Image& d) const {
    RgbdFrameData f;
    f.rgba = decode_colour(c, topics.rgb);
    f.depth_mm = decode_depth_mm(d, topics.depth);
    if (c.width != d.width || c.height != d.height)
      throw RgbdTopicError(topics.depth, fmt::format("depth is {}x{} but colour ({}) is {}x{}", d.width,
                                                     d.height, topics.rgb, c.width, c.height));
    f.width = static_cast<int>(d.width);
    f.height = static_cast<int>(d.height);
    f.stamp = d.header.stamp.toSec();
    decode_camera_info(*info, topics.info, f);
    return f;
  }

  void keep(std::deque<sensor_msgs::ImageConstPtr>& q, const sensor_msgs::ImageConstPtr& msg) {
    std::lock_guard lock(m);
    q.push_back(msg);
    if (q.size() > kKept) q.pop_front();
    pair();
  }
};

RgbdSubscriber::RgbdSubscriber(const RgbdTopics& topics, double tolerance_s) : wire_(std::make_unique<Wire>()) {
  if (!ros::isInitialized()) throw std::runtime_error("RgbdSubscriber: join_ros_graph() was not called");
  Wire& w = *wire_;
  w.topics = topics;
  w.tolerance = tolerance_s;
  w.nh.setCallbackQueue(&w.queue);
  // Queues of 2: a live camera's frames are dropped, not piled up, when slamm is slower.
  w.rgb_sub = w.nh.subscribe<sensor_msgs::Image>(
      topics.rgb, 2, [&w](const sensor_msgs::ImageConstPtr& m) { w.keep(w.colour, m); });
  w.depth_sub = w.nh.subscribe<sensor_msgs::Image>(
      topics.depth, 2, [&w](const sensor_msgs::ImageConstPtr& m) { w.keep(w.depth, m); });
  w.info_sub = w.nh.subscribe<sensor_msgs::CameraInfo>(topics.info, 2, [&w](const sensor_msgs::CameraInfoConstPtr& m) {
    std::lock_guard lock(w.m);
    w.info = m;
    w.pair();
  });
  w.spinner = std::make_unique<ros::AsyncSpinner>(1, &w.queue);
  w.spinner->start();
}

RgbdSubscriber::~RgbdSubscriber() { wire_->spinner->stop(); }

const RgbdTopics& RgbdSubscriber::topics() const { return wire_->topics; }

std::optional<RgbdFrameData> RgbdSubscriber::next(double timeout_s) {
  Wire& w = *wire_;
  std::unique_lock lock(w.m);
  w.arrived.wait_for(lock, std::chrono::duration<double>(timeout_s > 0 ? timeout_s : 0),
                     [&] { return w.ready || w.error; });
  if (w.error) throw *w.error;
  std::optional<RgbdFrameData> out = std::move(w.ready);
  w.ready.reset();
  return out;
}

}  // namespace slamm::ros1
