// Unit tests of the building blocks of D and GBH: chi-squared distance, k-means, the
// Felzenszwalb-Huttenlocher merge, and the Nystrom eigenvectors against a dense
// eigen-decomposition. Inputs are fresh random draws (tests/support/seed.h).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "host/discovery/felzenszwalb_merge.h"
#include "host/discovery/histogram_distance.h"
#include "host/discovery/kmeans.h"
#include "host/discovery/nystrom.h"
#include "tests/support/seed.h"

namespace slamm::discovery {
namespace {

TEST(ChiSquared, HandValuesAndBounds) {
  const std::vector<float> a{0.5f, 0.5f, 0.0f}, b{0.0f, 0.5f, 0.5f}, c{0.0f, 0.0f, 1.0f}, d{1.0f, 0.0f, 0.0f};
  EXPECT_DOUBLE_EQ(chi_squared_distance(a, a), 0.0);
  // 0.5 * (0.25/0.5 + 0 + 0.25/0.5) = 0.5
  EXPECT_NEAR(chi_squared_distance(a, b), 0.5, 1e-7);
  EXPECT_NEAR(chi_squared_distance(c, d), 1.0, 1e-7);  // disjoint supports
  EXPECT_THROW(chi_squared_distance(a, std::vector<float>{1.0f}), std::invalid_argument);

  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<float> u(0, 1);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<float> x(24), y(24);
    for (auto& v : x) v = u(rng) < 0.3f ? 0.0f : u(rng);
    for (auto& v : y) v = u(rng) < 0.3f ? 0.0f : u(rng);
    normalise_histogram(x);
    normalise_histogram(y);
    const double dxy = chi_squared_distance(x, y);
    EXPECT_GE(dxy, 0.0);
    EXPECT_LE(dxy, 1.0 + 1e-6);
    EXPECT_DOUBLE_EQ(dxy, chi_squared_distance(y, x));
  }
}

TEST(KMeans, RecoversSeparableClusters) {
  std::mt19937 rng(test::fresh_seed());
  std::normal_distribution<float> noise(0, 0.05f);
  std::uniform_real_distribution<float> centre(-10, 10);
  const int k = 6, dims = 5, per = 300;
  // Centres at least 2 apart (40 noise sigmas): a correct clustering is unambiguous.
  std::vector<Eigen::VectorXf> centres;
  while (static_cast<int>(centres.size()) < k) {
    Eigen::VectorXf c(dims);
    for (int i = 0; i < dims; ++i) c(i) = centre(rng);
    bool far = true;
    for (const auto& o : centres) far = far && (o - c).norm() > 2;
    if (far) centres.push_back(c);
  }
  Eigen::MatrixXf points(k * per, dims);
  std::vector<int> truth;
  for (int i = 0; i < k * per; ++i) {
    const int c = i % k;
    for (int j = 0; j < dims; ++j) points(i, j) = centres[static_cast<std::size_t>(c)](j) + noise(rng);
    truth.push_back(c);
  }
  KMeansParams p;
  p.clusters = k;
  p.seed = static_cast<std::uint32_t>(rng());
  p.fit_sample = 500;  // the sampled fit path, then every row labelled
  const KMeansResult r = kmeans(points, p);
  // k-means++ can still seed two centres in one cluster; the clustering must then be off. With
  // 40-sigma separation that is rare but possible, so allow the one documented failure mode
  // only through a retry with another seed, never silently.
  auto pure = [&](const std::vector<int>& labels) {
    std::map<int, std::set<int>> of_truth;
    for (std::size_t i = 0; i < labels.size(); ++i) of_truth[truth[i]].insert(labels[i]);
    std::set<int> used;
    for (const auto& [t, s] : of_truth) {
      if (s.size() != 1) return false;
      used.insert(*s.begin());
    }
    return static_cast<int>(used.size()) == k;
  };
  if (!pure(r.labels)) {
    p.seed += 1;
    EXPECT_TRUE(pure(kmeans(points, p).labels)) << "two seeds of k-means++ both failed on separable data";
  }
  // Determinism: the same seed, the same labels.
  EXPECT_EQ(kmeans(points, p).labels, kmeans(points, p).labels);
  p.clusters = k * per + 1;
  EXPECT_THROW(kmeans(points, p), std::invalid_argument);
}

TEST(FelzenszwalbMerge, SeparatesTwoCliquesJoinedByAHeavyEdge) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> light(0.0, 0.1);
  std::vector<WeightedEdge> edges;
  for (int a = 0; a < 10; ++a)
    for (int b = a + 1; b < 10; ++b)
      if ((a < 5) == (b < 5)) edges.push_back({a, b, light(rng)});
  edges.push_back({4, 5, 5.0});
  int count = 0;
  const std::vector<int> id = felzenszwalb_merge(10, edges, std::vector<double>(10, 1.0), 0.5, 0, &count);
  EXPECT_EQ(count, 2);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(id[static_cast<std::size_t>(i)], i < 5 ? 0 : 1);
  // A minimum size above the cliques' forces the join.
  EXPECT_EQ(felzenszwalb_merge(10, edges, std::vector<double>(10, 1.0), 0.5, 6, &count), std::vector<int>(10, 0));
}

// A random graph of `clusters` groups: dense strong affinities inside, sparse weak ones across.
AffinityGraph clustered_graph(std::mt19937& rng, int clusters, std::vector<int>* group) {
  std::uniform_int_distribution<int> size(40, 100);
  std::uniform_real_distribution<double> u(0, 1);
  group->clear();
  for (int c = 0; c < clusters; ++c) group->insert(group->end(), static_cast<std::size_t>(size(rng)), c);
  AffinityGraph g;
  g.nodes = static_cast<int>(group->size());
  for (int a = 0; a < g.nodes; ++a)
    for (int b = a + 1; b < g.nodes; ++b) {
      const bool same = (*group)[static_cast<std::size_t>(a)] == (*group)[static_cast<std::size_t>(b)];
      if (same ? u(rng) < 0.3 : u(rng) < 0.01) g.edges.push_back({a, b, same ? 0.5 + 0.5 * u(rng) : 0.05 * u(rng)});
    }
  return g;
}

// Top k eigenvectors of L = D^-1/2 W D^-1/2, densely.
Eigen::MatrixXd exact_top(const AffinityGraph& g, int k) {
  Eigen::MatrixXd w = Eigen::MatrixXd::Identity(g.nodes, g.nodes) * g.self_affinity;
  for (const AffinityEdge& e : g.edges) w(e.a, e.b) = w(e.b, e.a) = e.w;
  const Eigen::VectorXd s = w.rowwise().sum().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd l = s.asDiagonal() * w * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(l);
  return solver.eigenvectors().rightCols(k);
}

// Cosines of the principal angles between two column spaces (orthonormal bases).
Eigen::VectorXd principal_cosines(const Eigen::MatrixXd& u, const Eigen::MatrixXd& v) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(u.transpose() * v).singularValues();
}

TEST(Nystrom, FullSampleIsTheExactEigenspace) {
  std::mt19937 rng(test::fresh_seed());
  std::vector<int> group;
  const int k = 5;
  const AffinityGraph g = clustered_graph(rng, k, &group);
  for (const int dense_limit : {100000, 0}) {  // the dense solver and Lanczos (Spectra)
    NystromParams p;
    p.eigenvectors = k;
    p.sample_ratio = 1.0;
    p.tolerance = 1e-10;
    p.dense_limit = dense_limit;
    const SpectralEmbedding e = nystrom_eigenvectors(g, p);
    ASSERT_EQ(e.vectors.cols(), k);
    EXPECT_NEAR(e.values(0), 1.0, 1e-8) << "L's top eigenvalue is 1";
    EXPECT_GT(principal_cosines(exact_top(g, k), e.vectors).minCoeff(), 1 - 1e-8) << "dense_limit " << dense_limit;
    EXPECT_TRUE((e.vectors.transpose() * e.vectors).isApprox(Eigen::MatrixXd::Identity(k, k), 1e-8));
  }
}

TEST(Nystrom, HalfSampleSpansTheExactEigenspace) {
  std::mt19937 rng(test::fresh_seed());
  std::vector<int> group;
  const int k = 4;
  const AffinityGraph g = clustered_graph(rng, k, &group);
  for (const int dense_limit : {100000, 0}) {
    NystromParams p;
    p.eigenvectors = k;
    p.sample_ratio = 0.5;
    p.seed = static_cast<std::uint32_t>(rng());
    p.dense_limit = dense_limit;
    const SpectralEmbedding e = nystrom_eigenvectors(g, p);
    ASSERT_EQ(e.vectors.cols(), k);
    EXPECT_TRUE((e.vectors.transpose() * e.vectors).isApprox(Eigen::MatrixXd::Identity(k, k), 1e-6));
    // Every principal angle below about 25 degrees (seen: cos 0.89 with groups of 25-60 nodes,
    // SLAMM_TEST_SEED=1292117460; larger groups give each unsampled node more sampled neighbours).
    EXPECT_GT(principal_cosines(exact_top(g, k), e.vectors).minCoeff(), 0.9) << "dense_limit " << dense_limit;
    // Same seed, same result.
    EXPECT_EQ(nystrom_eigenvectors(g, p).vectors, e.vectors);
  }
}

TEST(Nystrom, RejectsBadParameters) {
  AffinityGraph g;
  g.nodes = 10;
  g.edges.push_back({0, 1, 1.0});
  NystromParams p;
  p.eigenvectors = 10;
  EXPECT_THROW(nystrom_eigenvectors(g, p), std::invalid_argument);
  p.eigenvectors = 2;
  p.sample_ratio = 0;
  EXPECT_THROW(nystrom_eigenvectors(g, p), std::invalid_argument);
  p.sample_ratio = 0.5;
  g.edges.push_back({3, 3, 1.0});
  EXPECT_THROW(nystrom_eigenvectors(g, p), std::invalid_argument);
}

}  // namespace
}  // namespace slamm::discovery
