// The validation hook: the Khronos validation layer's messages arrive through a
// VK_EXT_debug_utils messenger and are collected here. Errors are never thrown from inside the
// callback (that would unwind through the driver); the engine calls throw_if_errors() after
// creating objects and after every submit, which turns them into a ValidationError.
#pragma once

#include <mutex>
#include <string>
#include <vector>

namespace slamm::engine {

enum class ValidationMode {
  Off,          // never load the layer (it may still be forced by VK_INSTANCE_LAYERS)
  IfAvailable,  // load it when installed
  Required,     // fail when it is not installed (what the tests use)
};

// SLAMM_VALIDATION=off|on|require; unset means Off. Unknown values are an error.
ValidationMode validation_mode_from_environment();

class ValidationSink {
 public:
  void report_error(std::string message);
  // Throws ValidationError with the first messages (and how many there were), then clears.
  void throw_if_errors();
  std::size_t error_count() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> errors_;
  std::size_t total_ = 0;
};

}  // namespace slamm::engine
