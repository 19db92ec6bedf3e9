#include "host/core/interrupt.h"

#include <csignal>

namespace slamm {
namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int signal) { g_signal = signal; }

}  // namespace

void catch_interrupts() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupted() noexcept { return g_signal != 0; }

void stop_if_interrupted(const std::string& where) {
  if (g_signal == 0) return;
  throw Interrupted(std::string("interrupted by ") + (g_signal == SIGTERM ? "SIGTERM" : "SIGINT") + " " + where);
}

}  // namespace slamm
