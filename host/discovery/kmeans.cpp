#include "host/discovery/kmeans.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>

namespace slamm::discovery {
namespace {

using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Nearest centre of every row, by |c|^2 - 2 c.x (|x|^2 is common to all centres) in blocks of
// rows, one matrix product each; the product is centres x rows so that each row's distances
// are contiguous for the arg-min.
std::vector<int> nearest_centres(const RowMatrix& x, const Eigen::MatrixXf& centres) {
  std::vector<int> labels(static_cast<std::size_t>(x.rows()));
  const Eigen::VectorXf c2 = centres.rowwise().squaredNorm();
  constexpr Eigen::Index block = 4096;
  Eigen::MatrixXf d;
  for (Eigen::Index start = 0; start < x.rows(); start += block) {
    const Eigen::Index n = std::min(block, x.rows() - start);
    d.noalias() = centres * x.middleRows(start, n).transpose();
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Index best = 0;
      (c2 - 2.0f * d.col(i)).minCoeff(&best);
      labels[static_cast<std::size_t>(start + i)] = static_cast<int>(best);
    }
  }
  return labels;
}

Eigen::MatrixXf kmeans_pp_seeds(const RowMatrix& x, int k, std::mt19937& rng) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXf centres(k, x.cols());
  std::uniform_int_distribution<Eigen::Index> first(0, n - 1);
  centres.row(0) = x.row(first(rng));
  // Distances by an explicit loop: GCC 12 at -O2 reports a false -Wuse-after-free inside Eigen
  // for the equivalent (x.rowwise() - c).rowwise().squaredNorm() expression (CI builds -Werror).
  const auto squared_distances = [&x](const Eigen::RowVectorXf& c) {
    Eigen::VectorXf d(x.rows());
    for (Eigen::Index i = 0; i < x.rows(); ++i) d(i) = (x.row(i) - c).squaredNorm();
    return d;
  };
  Eigen::VectorXf d2 = squared_distances(centres.row(0));
  for (int c = 1; c < k; ++c) {
    // Sampling proportional to the squared distance to the nearest chosen centre.
    const double total = static_cast<double>(d2.cast<double>().sum());
    Eigen::Index pick = 0;
    if (total > 0) {
      double r = std::uniform_real_distribution<double>(0, total)(rng);
      for (pick = 0; pick < n - 1; ++pick) {
        r -= static_cast<double>(d2(pick));
        if (r <= 0) break;
      }
    } else {
      pick = first(rng);
    }
    centres.row(c) = x.row(pick);
    d2 = d2.cwiseMin(squared_distances(centres.row(c)));
  }
  return centres;
}

}  // namespace

KMeansResult kmeans(const Eigen::MatrixXf& points, const KMeansParams& params) {
  const Eigen::Index n = points.rows();
  if (params.clusters < 1 || params.clusters > n)
    throw std::invalid_argument("k-means needs 1 <= clusters <= rows");
  std::mt19937 rng(params.seed);
  const RowMatrix all = points;
  RowMatrix fit = all;
  if (params.fit_sample > 0 && n > params.fit_sample && params.fit_sample >= params.clusters) {
    std::vector<Eigen::Index> idx(static_cast<std::size_t>(n));
    std::iota(idx.begin(), idx.end(), Eigen::Index{0});
    std::shuffle(idx.begin(), idx.end(), rng);
    fit.resize(params.fit_sample, points.cols());
    for (Eigen::Index i = 0; i < params.fit_sample; ++i) fit.row(i) = all.row(idx[static_cast<std::size_t>(i)]);
  }
  KMeansResult out;
  out.centres = kmeans_pp_seeds(fit, params.clusters, rng);
  std::vector<int> labels = nearest_centres(fit, out.centres);
  for (int it = 0; it < params.iterations; ++it) {
    Eigen::MatrixXf sum = Eigen::MatrixXf::Zero(params.clusters, points.cols());
    std::vector<int> count(static_cast<std::size_t>(params.clusters), 0);
    for (Eigen::Index i = 0; i < fit.rows(); ++i) {
      const int l = labels[static_cast<std::size_t>(i)];
      sum.row(l) += fit.row(i);
      ++count[static_cast<std::size_t>(l)];
    }
    for (int c = 0; c < params.clusters; ++c)
      if (count[static_cast<std::size_t>(c)] > 0)
        out.centres.row(c) = sum.row(c) / static_cast<float>(count[static_cast<std::size_t>(c)]);
    // An emptied cluster keeps its centre: with k-means++ seeds it is rare and harmless.
    std::vector<int> next = nearest_centres(fit, out.centres);
    const bool converged = next == labels;
    labels = std::move(next);
    if (converged) break;
  }
  out.labels = fit.rows() == n ? std::move(labels) : nearest_centres(all, out.centres);
  return out;
}

}  // namespace slamm::discovery
