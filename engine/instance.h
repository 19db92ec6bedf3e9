// The Vulkan instance, with the validation layer and its debug messenger when requested.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "engine/validation.h"

namespace slamm::engine {

class Instance {
 public:
  // Throws NoDeviceError when there is no loader/ICD, Error when validation is Required but
  // the layer is not installed.
  explicit Instance(ValidationMode mode);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  VkInstance handle() const noexcept { return instance_; }
  // True when validation messages reach the sink (our layer, or one forced by the loader).
  bool validation_active() const noexcept { return messenger_ != VK_NULL_HANDLE; }
  ValidationSink& sink() noexcept { return *sink_; }
  std::vector<VkPhysicalDevice> physical_devices() const;

 private:
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  // Heap-allocated so its address, handed to the messenger callback, is stable.
  std::unique_ptr<ValidationSink> sink_ = std::make_unique<ValidationSink>();
};

}  // namespace slamm::engine
