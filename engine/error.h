// Engine errors. Every Vulkan failure becomes an exception that names the call, the VkResult
// and the operator it happened in; the CLI prints what() as its one-line error.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace slamm::engine {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A Vulkan call returned an error code.
class VulkanError : public Error {
 public:
  VulkanError(std::string_view call, VkResult result, std::string_view op);
  VkResult result() const noexcept { return result_; }

 private:
  VkResult result_;
};

// The Khronos validation layer reported one or more errors.
class ValidationError : public Error {
 public:
  using Error::Error;
};

// No usable Vulkan implementation (no loader, no ICD, or no device matching SLAMM_DEVICE).
class NoDeviceError : public Error {
 public:
  using Error::Error;
};

// A request the device cannot satisfy (a buffer beyond its limits, a missing feature).
class UnsupportedError : public Error {
 public:
  using Error::Error;
};

const char* result_name(VkResult result) noexcept;

// Throws VulkanError unless result is VK_SUCCESS (or another non-negative status code).
void check(VkResult result, std::string_view call, std::string_view op = {});

}  // namespace slamm::engine

// Checks a Vulkan call and names it in the error: SLAMM_VK(vkCreateBuffer(...), "tsdf volume").
#define SLAMM_VK(call, op) ::slamm::engine::check((call), #call, (op))
