#include "host/core/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace slamm {

ProgressLine::ProgressLine(int every) : tty_(isatty(fileno(stdout)) != 0), every_(every > 0 ? every : 1) {}

ProgressLine::~ProgressLine() {
  if (shown_) std::fputc('\n', stdout);
  std::fflush(stdout);
}

void ProgressLine::clear() {
  if (shown_) std::fputs("\r\033[K", stdout);
  shown_ = false;
}

void ProgressLine::update(const std::string& text, bool force) {
  if (tty_) {
    clear();
    std::fputs(text.c_str(), stdout);
    shown_ = true;
  } else if (force || updates_ % every_ == 0) {
    std::fputs(text.c_str(), stdout);
    std::fputc('\n', stdout);
  }
  ++updates_;
  std::fflush(stdout);
}

void ProgressLine::note(const std::string& text) {
  clear();
  std::fputs(text.c_str(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

}  // namespace slamm
