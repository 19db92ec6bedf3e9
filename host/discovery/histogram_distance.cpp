#include "host/discovery/histogram_distance.h"

#include <stdexcept>

namespace slamm::discovery {

double chi_squared_distance(std::span<const float> a, std::span<const float> b) {
  if (a.size() != b.size()) throw std::invalid_argument("chi-squared distance of histograms of different sizes");
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double s = double{a[i]} + double{b[i]};
    if (s <= 0) continue;
    const double d = double{a[i]} - double{b[i]};
    sum += d * d / s;
  }
  return 0.5 * sum;
}

void normalise_histogram(std::span<float> h) {
  double sum = 0;
  for (float v : h) sum += double{v};
  if (sum <= 0) return;
  for (float& v : h) v = static_cast<float>(double{v} / sum);
}

}  // namespace slamm::discovery
