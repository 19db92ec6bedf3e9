#include "engine/timeline.h"

#include "engine/context.h"
#include "engine/error.h"

namespace slamm::engine {

TimelineSemaphore::TimelineSemaphore(Context& context, std::uint64_t initial)
    : device_(context.device()) {
  VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
  type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
  type.initialValue = initial;
  VkSemaphoreCreateInfo create{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO, &type};
  SLAMM_VK(vkCreateSemaphore(device_, &create, nullptr, semaphore_.receive(device_)), "timeline");
}

std::uint64_t TimelineSemaphore::value() const {
  std::uint64_t v = 0;
  SLAMM_VK(vkGetSemaphoreCounterValue(device_, semaphore_.get(), &v), "timeline");
  return v;
}

bool TimelineSemaphore::wait(std::uint64_t value, std::uint64_t timeout_ns) const {
  const VkSemaphore semaphore = semaphore_.get();
  VkSemaphoreWaitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
  info.semaphoreCount = 1;
  info.pSemaphores = &semaphore;
  info.pValues = &value;
  const VkResult r = vkWaitSemaphores(device_, &info, timeout_ns);
  if (r == VK_TIMEOUT) return false;
  SLAMM_VK(r, "timeline");
  return true;
}

}  // namespace slamm::engine
