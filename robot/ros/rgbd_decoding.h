// ROS image messages to plain RGB-D arrays: colour in rgb8, bgr8, rgba8 or bgra8 to RGBA8, depth
// in 16UC1 (millimetres) or 32FC1 (metres) to millimetres, CameraInfo to pinhole intrinsics.
// Every other encoding, a step shorter than a row, a size that disagrees or a camera matrix that
// is not a pinhole is an error naming the topic. Internal to robot/ros (includes ROS).
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cstdint>
#include <string>
#include <vector>

#include "robot/ros/rgbd_subscriber.h"

namespace slamm::ros1 {

// Throws RgbdTopicError (topic, problem).
std::vector<std::uint32_t> decode_colour(const sensor_msgs::Image& msg, const std::string& topic);
std::vector<std::uint16_t> decode_depth_mm(const sensor_msgs::Image& msg, const std::string& topic);
// fx, fy, cx, cy into `frame`, checked against the images' size.
void decode_camera_info(const sensor_msgs::CameraInfo& msg, const std::string& topic, RgbdFrameData& frame);

}  // namespace slamm::ros1
