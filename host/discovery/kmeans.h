// k-means with k-means++ seeding (Arthur & Vassilvitskii 2007) on the rows of a matrix: the
// clustering step of D's spectral embedding. Our own rather than cv::kmeans so that the result
// depends on a seed passed in, not on OpenCV's thread-local global RNG.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace slamm::discovery {

struct KMeansParams {
  int clusters = 8;
  int iterations = 20;       // Lloyd iterations at most (stops earlier when no label changes)
  int fit_sample = 30000;    // rows (drawn at random) the centres are fitted on; every row is then
                             // labelled by its nearest centre. Clusters of a spectral embedding are
                             // large, so the sample loses nothing and saves most of the time.
  std::uint32_t seed = 1;
};

struct KMeansResult {
  std::vector<int> labels;  // per row, in [0, clusters)
  Eigen::MatrixXf centres;  // clusters x dims
};

// Throws std::invalid_argument unless 1 <= clusters <= rows.
KMeansResult kmeans(const Eigen::MatrixXf& points, const KMeansParams& params);

}  // namespace slamm::discovery
