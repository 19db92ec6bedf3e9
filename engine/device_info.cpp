#include "engine/device_info.h"

#include <fmt/format.h>

#include <cstring>

namespace slamm::engine {
namespace {

DeviceType to_type(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return DeviceType::Discrete;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return DeviceType::Integrated;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return DeviceType::Virtual;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return DeviceType::Cpu;
    default: return DeviceType::Other;
  }
}

bool has_extension(VkPhysicalDevice physical, const char* name) {
  std::uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> exts(count);
  vkEnumerateDeviceExtensionProperties(physical, nullptr, &count, exts.data());
  for (const auto& e : exts) {
    if (std::strcmp(e.extensionName, name) == 0) return true;
  }
  return false;
}

}  // namespace

std::string DeviceInfo::api_version_string() const {
  return fmt::format("{}.{}.{}", VK_API_VERSION_MAJOR(api_version),
                     VK_API_VERSION_MINOR(api_version), VK_API_VERSION_PATCH(api_version));
}

DeviceInfo query_device_info(VkPhysicalDevice physical) {
  VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceMaintenance3Properties maint3{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES, &subgroup};
  VkPhysicalDeviceMaintenance4Properties maint4{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES, &maint3};
  VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &maint4};
  vkGetPhysicalDeviceProperties2(physical, &props);

  VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &f12};
  vkGetPhysicalDeviceFeatures2(physical, &features);

  VkPhysicalDeviceMemoryProperties mem{};
  vkGetPhysicalDeviceMemoryProperties(physical, &mem);

  const auto& p = props.properties;
  DeviceInfo info;
  info.name = p.deviceName;
  info.type = to_type(p.deviceType);
  info.api_version = p.apiVersion;
  info.driver_version = p.driverVersion;
  info.max_storage_buffer_range = p.limits.maxStorageBufferRange;
  info.max_memory_allocation_size = maint3.maxMemoryAllocationSize;
  info.max_texel_buffer_elements = p.limits.maxTexelBufferElements;
  info.min_texel_buffer_offset_alignment = p.limits.minTexelBufferOffsetAlignment;
  info.max_buffer_size = p.apiVersion >= VK_API_VERSION_1_3 ? maint4.maxBufferSize : 0;
  for (int i = 0; i < 3; ++i) {
    info.max_workgroup_count[static_cast<std::size_t>(i)] = p.limits.maxComputeWorkGroupCount[i];
    info.max_workgroup_size[static_cast<std::size_t>(i)] = p.limits.maxComputeWorkGroupSize[i];
  }
  info.max_workgroup_invocations = p.limits.maxComputeWorkGroupInvocations;
  info.max_shared_memory = p.limits.maxComputeSharedMemorySize;
  info.max_push_constants = p.limits.maxPushConstantsSize;
  info.subgroup_size = subgroup.subgroupSize;
  info.timestamp_period_ns = p.limits.timestampPeriod;
  info.buffer_device_address = f12.bufferDeviceAddress == VK_TRUE;
  info.timeline_semaphore = f12.timelineSemaphore == VK_TRUE;
  info.push_descriptor = has_extension(physical, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME);
  info.subgroup_ballot = (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0 &&
                         (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BASIC_BIT) != 0 &&
                         (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_BALLOT_BIT) != 0;
  info.subgroup_arithmetic = (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) != 0 &&
                             (subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT) != 0;
  for (std::uint32_t i = 0; i < mem.memoryHeapCount; ++i) {
    info.heaps.push_back(
        {mem.memoryHeaps[i].size, (mem.memoryHeaps[i].flags & VK_MEMORY_HEAP_DEVICE_LOCAL_BIT) != 0});
  }
  return info;
}

}  // namespace slamm::engine
