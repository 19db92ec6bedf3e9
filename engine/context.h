// The root of every engine object: instance, the chosen physical device, the logical device
// and its compute queue. Buffers, kernels and streams are created from a Context and must not
// outlive it. Not copyable or movable: those objects keep a reference to it.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "engine/device_info.h"
#include "engine/instance.h"
#include "engine/validation.h"

namespace slamm::engine {

struct ContextOptions {
  // Unset: SLAMM_VALIDATION decides (see validation.h).
  std::optional<ValidationMode> validation;
  // Unset: SLAMM_DEVICE decides; empty or absent means the best device (see device_choice.h).
  std::optional<std::string> device_selector;
};

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  VkDevice device() const noexcept { return device_; }
  VkPhysicalDevice physical_device() const noexcept { return physical_; }
  VkQueue queue() const noexcept { return queue_; }
  std::uint32_t queue_family() const noexcept { return queue_family_; }
  std::uint32_t timestamp_valid_bits() const noexcept { return timestamp_bits_; }
  const DeviceInfo& info() const noexcept { return info_; }

  // Vulkan requires external synchronisation of vkQueueSubmit; every stream takes this lock.
  std::mutex& queue_mutex() noexcept { return queue_mutex_; }

  bool validation_active() const noexcept { return instance_->validation_active(); }
  // Throws ValidationError if the layer reported errors since the last call.
  void throw_if_validation_errors() { instance_->sink().throw_if_errors(); }
  std::size_t validation_error_count() const { return instance_->sink().error_count(); }

  // A memory type index with all `required` flags, preferring one that also has `preferred`.
  std::uint32_t find_memory_type(std::uint32_t type_bits, VkMemoryPropertyFlags required,
                                 VkMemoryPropertyFlags preferred) const;
  VkMemoryPropertyFlags memory_type_flags(std::uint32_t type_index) const;

 private:
  std::unique_ptr<Instance> instance_;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  std::uint32_t timestamp_bits_ = 0;
  DeviceInfo info_;
  VkPhysicalDeviceMemoryProperties memory_{};
  std::mutex queue_mutex_;
};

// Every device the loader reports, with its limits, in loader order (what SLAMM_DEVICE indexes).
std::vector<DeviceInfo> list_devices();

}  // namespace slamm::engine
