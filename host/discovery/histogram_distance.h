// Chi-squared distance between histograms: the region dissimilarity of GBH (Grundmann et al.
// 2010) and of the superpixel merge of D. Histograms here are normalised to sum 1, which bounds
// the distance to [0, 1] so that colour and flow distances combine as probabilities.
#pragma once

#include <span>
#include <vector>

namespace slamm::discovery {

// 0.5 * sum (a_i - b_i)^2 / (a_i + b_i) over the bins where a_i + b_i > 0. For histograms that
// each sum to 1 the result lies in [0, 1]: 0 for equal histograms, 1 for disjoint supports.
// Throws std::invalid_argument when the sizes differ.
double chi_squared_distance(std::span<const float> a, std::span<const float> b);

// Scales h in place to sum 1 (left as is when it sums to 0: an empty region).
void normalise_histogram(std::span<float> h);

}  // namespace slamm::discovery
