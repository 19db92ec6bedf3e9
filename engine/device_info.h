// What `slamm devices` prints and what the engine checks requests against: the limits of one
// physical device that matter for compute work.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/device_choice.h"

namespace slamm::engine {

struct MemoryHeap {
  std::uint64_t size = 0;
  bool device_local = false;
};

struct DeviceInfo {
  std::string name;
  DeviceType type = DeviceType::Other;
  std::uint32_t api_version = 0;
  std::uint32_t driver_version = 0;
  std::uint64_t max_storage_buffer_range = 0;
  std::uint64_t max_memory_allocation_size = 0;
  std::uint64_t max_buffer_size = 0;
  std::uint64_t max_texel_buffer_elements = 0;
  std::uint64_t min_texel_buffer_offset_alignment = 1;
  std::array<std::uint32_t, 3> max_workgroup_count{};
  std::array<std::uint32_t, 3> max_workgroup_size{};
  std::uint32_t max_workgroup_invocations = 0;
  std::uint32_t max_shared_memory = 0;
  std::uint32_t max_push_constants = 0;
  std::uint32_t subgroup_size = 0;
  float timestamp_period_ns = 0.0f;
  bool buffer_device_address = false;
  bool timeline_semaphore = false;
  bool push_descriptor = false;
  // Subgroup elect and broadcast in compute shaders: where all lanes read the same word, one
  // loads it and broadcasts it (integrate.comp, sim/render.comp).
  bool subgroup_ballot = false;
  // Subgroup reductions (subgroupAdd) in compute shaders: E's workgroup sums (icp_reduce.comp).
  bool subgroup_arithmetic = false;
  std::vector<MemoryHeap> heaps;

  std::string api_version_string() const;
  DeviceSummary summary() const { return {name, type}; }
};

DeviceInfo query_device_info(VkPhysicalDevice physical);

}  // namespace slamm::engine
