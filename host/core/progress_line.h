// The progress display of long jobs: one line saying what the job is doing now (its state, the
// current object, counts, times). On a terminal it is rewritten in place; in a log (stdout not
// a terminal) every `every`-th update is printed as a line, so logs stay readable. Lines that
// must stay (a stage's result) go through note(), which never lands in the middle of the
// progress line.
#pragma once

#include <string>

namespace slamm {

class ProgressLine {
 public:
  explicit ProgressLine(int every = 20);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Replaces the progress line with `text`; `force` prints it in a log too.
  void update(const std::string& text, bool force = false);
  // A line that stays, printed above the progress line.
  void note(const std::string& text);

 private:
  void clear();

  bool tty_;
  int every_, updates_ = 0;
  bool shown_ = false;  // a progress line is on the terminal now
};

}  // namespace slamm
