#include "host/io/text_lines.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "host/core/input_error.h"

namespace slamm::io {

std::vector<TextLine> read_text_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "file not found or unreadable");
  std::vector<TextLine> lines;
  std::string text;
  for (std::size_t number = 1; std::getline(in, text); ++number) {
    // '\r' counts as whitespace here, so files written on Windows read the same.
    std::istringstream fields(text);
    TextLine line{number, {}};
    for (std::string field; fields >> field;) line.fields.push_back(field);
    if (line.fields.empty() || line.fields.front().front() == '#') continue;
    lines.push_back(std::move(line));
  }
  if (in.bad()) throw InputError(path, "read failed");
  return lines;
}

void expect_fields(const std::filesystem::path& path, const TextLine& line, std::size_t count, const char* what) {
  if (line.fields.size() != count) {
    throw InputError(path, fmt::format("line {}: expected {} ({} fields), found {}", line.number, what, count,
                                       line.fields.size()));
  }
}

double finite_field(const std::filesystem::path& path, const TextLine& line, std::size_t field) {
  const std::string& token = line.fields.at(field);
  double value = 0;
  try {
    std::size_t used = 0;
    value = std::stod(token, &used);
    if (used != token.size()) throw std::invalid_argument(token);
  } catch (const std::exception&) {
    throw InputError(path, fmt::format("line {}: '{}' is not a number", line.number, token));
  }
  if (!std::isfinite(value)) throw InputError(path, fmt::format("line {}: '{}' is not finite", line.number, token));
  return value;
}

}  // namespace slamm::io
