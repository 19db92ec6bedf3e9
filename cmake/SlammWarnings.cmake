# Warnings for the project's own targets. Third-party headers are included as SYSTEM by their
# imported targets, so -Werror only ever fires on slamm's code.
add_library(slamm_warnings INTERFACE)
target_compile_options(slamm_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wconversion -Wsign-conversion
  -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  # Vulkan structs are initialised as {VK_STRUCTURE_TYPE_...}: the rest is zero on purpose.
  -Wno-missing-field-initializers)
if(SLAMM_WERROR)
  target_compile_options(slamm_warnings INTERFACE -Werror)
  # GCC 12 with AddressSanitizer at -O1 reports uninitialised members inside libstdc++'s own
  # <regex> and <functional> (GCC bug 105562): a warning there, not an error. The optimised
  # builds, without the sanitizers, still fail on it.
  if(SLAMM_SANITIZE)
    target_compile_options(slamm_warnings INTERFACE -Wno-error=maybe-uninitialized)
  endif()
endif()
