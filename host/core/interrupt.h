// Ctrl-C for long jobs: catch_interrupts() makes SIGINT and SIGTERM set a flag instead of killing
// the process, and the job calls stop_if_interrupted() between steps (a frame, a file). The
// signal then never lands in the middle of a write, so every file the job has written is
// whole, and what it had not yet written is absent, not half there.
#pragma once

#include <stdexcept>
#include <string>

namespace slamm {

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void catch_interrupts();
bool interrupted() noexcept;
// Throws Interrupted ("interrupted by SIGINT <where>") once a signal came.
void stop_if_interrupted(const std::string& where);

}  // namespace slamm
