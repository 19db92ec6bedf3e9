// Summary statistics of timing samples (benchmarks, per-stage metrics).
#pragma once

#include <span>

namespace slamm {

struct Summary {
  double median = 0, mean = 0, min = 0, max = 0;
  std::size_t count = 0;
};

// Empty input gives a zero Summary with count 0.
Summary summarize(std::span<const double> samples);

}  // namespace slamm
