#include "engine/validation.h"

#include <fmt/format.h>

#include <cstdlib>
#include <string_view>

#include "engine/error.h"

namespace slamm::engine {

ValidationMode validation_mode_from_environment() {
  const char* value = std::getenv("SLAMM_VALIDATION");
  if (value == nullptr) return ValidationMode::Off;
  const std::string_view v(value);
  if (v.empty() || v == "0" || v == "off") return ValidationMode::Off;
  if (v == "1" || v == "on") return ValidationMode::IfAvailable;
  if (v == "require" || v == "required") return ValidationMode::Required;
  throw Error(fmt::format("SLAMM_VALIDATION={}: expected off, on or require", v));
}

void ValidationSink::report_error(std::string message) {
  const std::lock_guard lock(mutex_);
  ++total_;
  // Keep the first few: a broken dispatch in a loop can report thousands of times.
  if (errors_.size() < 8) errors_.push_back(std::move(message));
}

void ValidationSink::throw_if_errors() {
  std::vector<std::string> errors;
  {
    const std::lock_guard lock(mutex_);
    if (errors_.empty()) return;
    errors.swap(errors_);
  }
  std::string text = fmt::format("Vulkan validation reported {} error(s): ", errors.size());
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (i) text += " | ";
    text += errors[i];
  }
  throw ValidationError(text);
}

std::size_t ValidationSink::error_count() const {
  const std::lock_guard lock(mutex_);
  return total_;
}

}  // namespace slamm::engine
