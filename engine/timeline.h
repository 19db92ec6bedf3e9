// A timeline semaphore: a 64-bit counter the GPU advances as submissions finish. Streams signal
// one value per submit; other streams (or the host) wait for a value to order work.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/device_handle.h"

namespace slamm::engine {

class Context;

class TimelineSemaphore {
 public:
  explicit TimelineSemaphore(Context& context, std::uint64_t initial = 0);

  VkSemaphore handle() const noexcept { return semaphore_.get(); }
  std::uint64_t value() const;  // the value the GPU has reached
  // Blocks until the counter reaches `value`; returns false on timeout.
  bool wait(std::uint64_t value, std::uint64_t timeout_ns = UINT64_MAX) const;

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  SemaphoreHandle semaphore_;
};

}  // namespace slamm::engine
