// ROS image messages <-> plain RGB-D arrays. Decoding: colour in rgb8, bgr8, rgba8 or bgra8 to
// RGBA8, depth in 16UC1 (millimetres) or 32FC1 (metres) to millimetres, CameraInfo to pinhole
// intrinsics; every other encoding, a step shorter than a row, a size that disagrees or a camera
// matrix that is not a pinhole is an error naming the topic. Encoding, as a driver publishes: rgb8,
// 16UC1 and a plumb_bob CameraInfo without distortion. Internal to robot/ros (includes ROS).
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cstdint>
#include <string>
#include <vector>

#include "robot/ros/rgbd_publisher.h"
#include "robot/ros/rgbd_subscriber.h"

namespace slamm::ros1 {

// Throws RgbdTopicError (topic, problem).
std::vector<std::uint32_t> decode_colour(const sensor_msgs::Image& msg, const std::string& topic);
std::vector<std::uint16_t> decode_depth_mm(const sensor_msgs::Image& msg, const std::string& topic);
// fx, fy, cx, cy into `frame`, checked against the images' size.
void decode_camera_info(const sensor_msgs::CameraInfo& msg, const std::string& topic, RgbdFrameData& frame);

// The three messages of one frame, with `header` (stamp, frame id) on each.
sensor_msgs::Image encode_colour(const RgbdFrameView& frame, const std_msgs::Header& header);
sensor_msgs::Image encode_depth(const RgbdFrameView& frame, const std_msgs::Header& header);
sensor_msgs::CameraInfo encode_camera_info(const RgbdFrameView& frame, const std_msgs::Header& header);

}  // namespace slamm::ros1
