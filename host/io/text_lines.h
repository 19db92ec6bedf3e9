// Line-oriented text files of whitespace-separated fields with '#' comments - the TUM RGB-D
// lists (rgb.txt, depth.txt) and trajectories (groundtruth.txt, slamm's own output). Errors
// name the file and the line, so a bad line in a 3000-line list can be found.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace slamm::io {

struct TextLine {
  std::size_t number = 0;  // 1-based, as an editor shows it
  std::vector<std::string> fields;
};

// Every line that is neither blank nor a comment (first non-space character '#'). Throws
// InputError when the file is missing or unreadable.
std::vector<TextLine> read_text_lines(const std::filesystem::path& path);

// Throws InputError(path, "line N: expected <what> (F fields), found G") unless the line has
// exactly `count` fields.
void expect_fields(const std::filesystem::path& path, const TextLine& line, std::size_t count, const char* what);

// Field `field` of the line as a finite number, else InputError(path, "line N: ...").
double finite_field(const std::filesystem::path& path, const TextLine& line, std::size_t field);

}  // namespace slamm::io
