#include "robot/ros/rgbd_subscriber.h"

#include <fmt/format.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>

#include "robot/ros/rgbd_pairing.h"

namespace slamm::ros1 {

struct RgbdSubscriber::Wire {
  explicit Wire(const RgbdTopics& t, double tolerance) : pairer(t, tolerance) {}

  RgbdPairer pairer;  // under `m`
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  ros::Subscriber rgb_sub, depth_sub, info_sub;
  std::unique_ptr<ros::AsyncSpinner> spinner;

  std::mutex m;
  std::condition_variable arrived;
  std::optional<RgbdFrameData> ready;  // the newest frame nobody has taken yet
  std::optional<RgbdTopicError> error;

  // Runs `add` (one of the pairer's) under `m` and keeps what it completes.
  template <class Add>
  void take(Add add) {
    std::lock_guard lock(m);
    if (error) return;
    try {
      if (auto f = add()) {
        ready = std::move(f);
        arrived.notify_all();
      }
    } catch (const RgbdTopicError& e) {
      error = e;
      arrived.notify_all();
    }
  }
};

RgbdSubscriber::RgbdSubscriber(const RgbdTopics& topics, double tolerance_s)
    : wire_(std::make_unique<Wire>(topics, tolerance_s)) {
  if (!ros::isInitialized()) throw std::runtime_error("RgbdSubscriber: join_ros_graph() was not called");
  Wire& w = *wire_;
  w.nh.setCallbackQueue(&w.queue);
  // Queues of 2: a live camera's frames are dropped, not piled up, when slamm is slower.
  w.rgb_sub = w.nh.subscribe<sensor_msgs::Image>(topics.rgb, 2, [&w](const sensor_msgs::ImageConstPtr& m) {
    w.take([&] { return w.pairer.add_colour(m); });
  });
  w.depth_sub = w.nh.subscribe<sensor_msgs::Image>(topics.depth, 2, [&w](const sensor_msgs::ImageConstPtr& m) {
    w.take([&] { return w.pairer.add_depth(m); });
  });
  w.info_sub = w.nh.subscribe<sensor_msgs::CameraInfo>(topics.info, 2, [&w](const sensor_msgs::CameraInfoConstPtr& m) {
    w.take([&] { return w.pairer.add_info(m); });
  });
  w.spinner = std::make_unique<ros::AsyncSpinner>(1, &w.queue);
  w.spinner->start();
}

RgbdSubscriber::~RgbdSubscriber() { wire_->spinner->stop(); }

const RgbdTopics& RgbdSubscriber::topics() const { return wire_->pairer.topics(); }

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
