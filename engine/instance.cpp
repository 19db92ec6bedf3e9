#include "engine/instance.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstring>
#include <string>

#include "engine/error.h"
#include "engine/library_pinning.h"

namespace slamm::engine {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDriverHint =
    "install a Vulkan driver, e.g. lavapipe (software Vulkan): apt-get install "
    "mesa-vulkan-drivers libvulkan1";

bool layer_available(const char* name) {
  std::uint32_t count = 0;
  if (vkEnumerateInstanceLayerProperties(&count, nullptr) != VK_SUCCESS) return false;
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& l : layers) {
    if (std::strcmp(l.layerName, name) == 0) return true;
  }
  return false;
}

// Extensions can come from a layer (the validation layer provides VK_EXT_debug_utils even when
// the ICD does not), so look in both places.
bool extension_available(const char* name, const char* layer) {
  for (const char* source : {static_cast<const char*>(nullptr), layer}) {
    std::uint32_t count = 0;
    if (vkEnumerateInstanceExtensionProperties(source, &count, nullptr) != VK_SUCCESS) continue;
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateInstanceExtensionProperties(source, &count, exts.data());
    for (const auto& e : exts) {
      if (std::strcmp(e.extensionName, name) == 0) return true;
    }
  }
  return false;
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  const char* text = data && data->pMessage ? data->pMessage : "(no message)";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
    static_cast<ValidationSink*>(user)->report_error(text);
  } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
    spdlog::warn("vulkan validation: {}", text);
  }
  return VK_FALSE;  // never abort the call: the engine throws afterwards
}

}  // namespace

Instance::Instance(ValidationMode mode) {
  std::uint32_t loader_version = 0;
  if (vkEnumerateInstanceVersion(&loader_version) != VK_SUCCESS ||
      loader_version < VK_API_VERSION_1_2) {
    throw NoDeviceError(fmt::format("Vulkan 1.2 loader not found; {}", kNoDriverHint));
  }

  std::vector<const char*> layers;
  const bool want_layer = mode != ValidationMode::Off;
  if (want_layer) {
    if (layer_available(kValidationLayer)) {
      layers.push_back(kValidationLayer);
    } else if (mode == ValidationMode::Required) {
      throw Error(fmt::format("{} is required (SLAMM_VALIDATION=require) but not installed; "
                              "apt-get install vulkan-validationlayers",
                              kValidationLayer));
    }
  }
  // Attach the messenger whenever debug_utils exists: the layer may also be forced on through
  // VK_INSTANCE_LAYERS, and its errors must still be caught.
  std::vector<const char*> extensions;
  const bool debug_utils =
      extension_available(VK_EXT_DEBUG_UTILS_EXTENSION_NAME, kValidationLayer);
  if (debug_utils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "slamm";
  app.pEngineName = "slamm-engine";
  app.apiVersion = VK_API_VERSION_1_2;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{
      VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                   VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = on_debug_message;
  messenger_info.pUserData = sink_.get();

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  // Chained so that errors during instance creation itself are reported too.
  if (debug_utils) info.pNext = &messenger_info;

  const VkResult r = vkCreateInstance(&info, nullptr, &instance_);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED) {
    throw NoDeviceError(fmt::format("no Vulkan driver (ICD) found ({}); {}", result_name(r),
                                    kNoDriverHint));
  }
  SLAMM_VK(r, "instance creation");
  pin_loaded_libraries_for_leak_checking();  // the ICD and layers are loaded by now

  if (debug_utils) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
    if (create != nullptr) {
      SLAMM_VK(create(instance_, &messenger_info, nullptr, &messenger_), "validation hook");
    }
  }
}

Instance::~Instance() {
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroy != nullptr) destroy(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

std::vector<VkPhysicalDevice> Instance::physical_devices() const {
  std::uint32_t count = 0;
  SLAMM_VK(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "device enumeration");
  std::vector<VkPhysicalDevice> devices(count);
  SLAMM_VK(vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "device enumeration");
  devices.resize(count);
  return devices;
}

}  // namespace slamm::engine
