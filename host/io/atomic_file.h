// Text outputs (JSON reports, trajectories) written under a temporary name and renamed into
// place, so that a crash never leaves a partial file that looks complete.
#pragma once

#include <filesystem>
#include <string_view>

namespace slamm::io {

// Throws InputError naming the file when it cannot be written.
void write_text_atomic(const std::filesystem::path& path, std::string_view text);

}  // namespace slamm::io
