// Keeps the Vulkan loader from unmapping the driver and layer libraries, in sanitizer builds.
#pragma once

namespace slamm::engine {

// vkDestroyInstance dlcloses the ICD (lavapipe) and the layers. Memory they still hold through
// their own globals then has no visible owner, and LeakSanitizer reports it at exit as a leak
// "in <unknown module>" (mesa 22.3.6 leaves 128 bytes so in every process). Marking every
// library loaded so far RTLD_NODELETE keeps those globals mapped, so LeakSanitizer still finds
// the owners and any real leak stays reportable with a symbolised stack. Without AddressSanitizer
// this does nothing: a release build unloads the driver as the loader intends.
void pin_loaded_libraries_for_leak_checking();

}  // namespace slamm::engine
