#include "engine/context.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdlib>

#include "engine/device_choice.h"
#include "engine/error.h"

namespace slamm::engine {
namespace {

std::optional<std::string> selector_from_environment() {
  const char* value = std::getenv("SLAMM_DEVICE");
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

// The first family with compute; a compute-only family (async compute) is preferred on GPUs
// that have one, because graphics work elsewhere does not share it.
std::uint32_t pick_compute_family(VkPhysicalDevice physical, std::uint32_t* timestamp_bits) {
  std::uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  std::optional<std::uint32_t> any, compute_only;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
    if (!any) any = i;
    if (!(families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) && !compute_only) compute_only = i;
  }
  if (!any) throw UnsupportedError("the selected Vulkan device has no compute queue");
  const std::uint32_t chosen = compute_only.value_or(*any);
  *timestamp_bits = families[chosen].timestampValidBits;
  return chosen;
}

}  // namespace

Context::Context(const ContextOptions& options)
    : instance_(std::make_unique<Instance>(
          options.validation.value_or(validation_mode_from_environment()))) {
  const auto physicals = instance_->physical_devices();
  std::vector<DeviceInfo> infos;
  std::vector<DeviceSummary> summaries;
  for (auto* p : physicals) {
    infos.push_back(query_device_info(p));
    summaries.push_back(infos.back().summary());
  }
  const auto selector = options.device_selector ? options.device_selector : selector_from_environment();
  const std::size_t index = choose_device(summaries, selector);
  physical_ = physicals[index];
  info_ = infos[index];

  if (VK_API_VERSION_MINOR(info_.api_version) < 2 && VK_API_VERSION_MAJOR(info_.api_version) == 1) {
    throw UnsupportedError(fmt::format("{}: Vulkan {} is too old; slamm needs 1.2", info_.name,
                                       info_.api_version_string()));
  }
  if (!info_.timeline_semaphore) {
    throw UnsupportedError(fmt::format("{}: timeline semaphores are not supported", info_.name));
  }
  if (!info_.push_descriptor) {
    throw UnsupportedError(fmt::format("{}: {} is not supported", info_.name,
                                       VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME));
  }
  if (!info_.subgroup_ballot) {
    throw UnsupportedError(fmt::format("{}: compute shaders lack subgroup ballot operations", info_.name));
  }
  if (!info_.subgroup_arithmetic) {
    throw UnsupportedError(fmt::format("{}: compute shaders lack subgroup arithmetic operations", info_.name));
  }
  vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);

  queue_family_ = pick_compute_family(physical_, &timestamp_bits_);
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physical_, &supported);
  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  f12.timelineSemaphore = VK_TRUE;
  f12.bufferDeviceAddress = info_.buffer_device_address ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
  features.features.shaderInt64 = supported.shaderInt64;

  const char* extensions[] = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &features};
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  device_info.enabledExtensionCount = 1;
  device_info.ppEnabledExtensionNames = extensions;
  SLAMM_VK(vkCreateDevice(physical_, &device_info, nullptr, &device_), "device creation");
  vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
  spdlog::debug("vulkan device: {} ({}), queue family {}", info_.name, info_.api_version_string(),
                queue_family_);
  throw_if_validation_errors();
}

Context::~Context() {
  if (device_ != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
  }
  if (instance_ && instance_->sink().error_count() > 0) {
    spdlog::error("vulkan validation reported {} error(s) during this context's life",
                  instance_->sink().error_count());
  }
}

std::uint32_t Context::find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                        VkMemoryPropertyFlags preferred) const {
  std::optional<std::uint32_t> fallback;
  for (std::uint32_t i = 0; i < memory_.memoryTypeCount; ++i) {
    if (!(type_bits & (1u << i))) continue;
    const auto flags = memory_.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (!fallback) fallback = i;
  }
  if (!fallback) {
    throw UnsupportedError(fmt::format("{}: no memory type with flags 0x{:x}", info_.name,
                                       static_cast<unsigned>(required)));
  }
  return *fallback;
}

VkMemoryPropertyFlags Context::memory_type_flags(std::uint32_t type_index) const {
  return memory_.memoryTypes[type_index].propertyFlags;
}

std::vector<DeviceInfo> list_devices() {
  const Instance instance(ValidationMode::Off);
  std::vector<DeviceInfo> infos;
  for (auto* p : instance.physical_devices()) infos.push_back(query_device_info(p));
  return infos;
}

}  // namespace slamm::engine
