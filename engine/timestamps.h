// GPU timestamps around named scopes of a command buffer, so every operator's device time is
// known. Scopes may repeat a name (e.g. one per pyramid level); read() returns them in order.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/device_handle.h"

namespace slamm::engine {

class Context;

struct GpuTiming {
  std::string name;
  double ms = 0.0;
};

class TimestampQueries {
 public:
  TimestampQueries(Context& context, std::uint32_t max_scopes);

  // False when the queue cannot write timestamps; then read() returns nothing.
  bool supported() const noexcept { return valid_bits_ != 0; }
  void reset(VkCommandBuffer cmd);
  void begin(VkCommandBuffer cmd, std::string name);
  void end(VkCommandBuffer cmd);
  bool open() const noexcept { return open_; }
  // Call only after the command buffer has completed.
  std::vector<GpuTiming> read() const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  QueryPoolHandle pool_;
  std::uint32_t capacity_ = 0;
  std::uint32_t valid_bits_ = 0;
  double period_ns_ = 1.0;
  std::vector<std::string> names_;
  bool open_ = false;
};

}  // namespace slamm::engine
