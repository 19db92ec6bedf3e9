#include "engine/error.h"

#include <fmt/format.h>

namespace slamm::engine {
namespace {

std::string format_vulkan_error(std::string_view call, VkResult result, std::string_view op) {
  // Keep only the function name: the macro passes the whole call expression.
  const auto paren = call.find('(');
  const auto name = call.substr(0, paren);
  if (op.empty()) return fmt::format("{} failed: {}", name, result_name(result));
  return fmt::format("{} failed in {}: {}", name, op, result_name(result));
}

}  // namespace

VulkanError::VulkanError(std::string_view call, VkResult result, std::string_view op)
    : Error(format_vulkan_error(call, result, op)), result_(result) {}

const char* result_name(VkResult result) noexcept {
  switch (result) {
#define SLAMM_CASE(x) \
  case x:             \
    return #x;
    SLAMM_CASE(VK_SUCCESS)
    SLAMM_CASE(VK_NOT_READY)
    SLAMM_CASE(VK_TIMEOUT)
    SLAMM_CASE(VK_EVENT_SET)
    SLAMM_CASE(VK_EVENT_RESET)
    SLAMM_CASE(VK_INCOMPLETE)
    SLAMM_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    SLAMM_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SLAMM_CASE(VK_ERROR_INITIALIZATION_FAILED)
    SLAMM_CASE(VK_ERROR_DEVICE_LOST)
    SLAMM_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    SLAMM_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    SLAMM_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    SLAMM_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    SLAMM_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    SLAMM_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    SLAMM_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SLAMM_CASE(VK_ERROR_FRAGMENTED_POOL)
    SLAMM_CASE(VK_ERROR_UNKNOWN)
    SLAMM_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    SLAMM_CASE(VK_ERROR_INVALID_EXTERNAL_HANDLE)
    SLAMM_CASE(VK_ERROR_FRAGMENTATION)
    SLAMM_CASE(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
    SLAMM_CASE(VK_PIPELINE_COMPILE_REQUIRED)
#undef SLAMM_CASE
    default:
      return "VkResult(unknown)";
  }
}

void check(VkResult result, std::string_view call, std::string_view op) {
  if (result < 0) throw VulkanError(call, result, op);
}

}  // namespace slamm::engine
