#include "host/discovery/nystrom.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>
#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>

namespace slamm::discovery {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

struct Eigenpairs {
  Eigen::VectorXd values;  // descending
  Eigen::MatrixXd vectors;
};

// Top k eigenpairs of the sparse symmetric a (upper triangle) by Lanczos in precision Scalar.
template <typename Scalar>
void lanczos(const Eigen::SparseMatrix<Scalar, Eigen::RowMajor>& a, int k, double tolerance, Eigenpairs& out) {
  using Product = Spectra::SparseSymMatProd<Scalar, Eigen::Upper, Eigen::RowMajor>;
  const Eigen::Index m = a.rows();
  Product op(a);
  // A Krylov space of 3k (at least 20 more): the top of a local graph's spectrum is crowded
  // near 1, and a wider space needs far fewer restarts than Spectra's default of 2k.
  const Eigen::Index ncv = std::min<Eigen::Index>(m, std::max<Eigen::Index>(3 * k, k + 20));
  Spectra::SymEigsSolver<Product> solver(op, k, ncv);
  solver.init();
  solver.compute(Spectra::SortRule::LargestAlge, 1000, static_cast<Scalar>(tolerance), Spectra::SortRule::LargestAlge);
  if (solver.info() != Spectra::CompInfo::Successful)
    throw std::runtime_error("Nystrom: Lanczos did not converge for " + std::to_string(k) + " eigenvectors of a " +
                             std::to_string(m) + "-node sample");
  out.values = solver.eigenvalues().template cast<double>();
  out.vectors = solver.eigenvectors().template cast<double>();
}

// Top k eigenpairs of the symmetric block A: dense for small blocks (exact and robust), Lanczos
// otherwise (A is as sparse as the graph: a handful of entries per row).
Eigenpairs top_eigenpairs(const SparseMatrix& a, int k, const NystromParams& params) {
  const Eigen::Index m = a.rows();
  Eigenpairs out;
  if (m <= params.dense_limit || k + 1 >= m) {
    const Eigen::MatrixXd upper(a);
    const Eigen::MatrixXd full = upper.selfadjointView<Eigen::Upper>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(full, Eigen::ComputeEigenvectors);
    if (solver.info() != Eigen::Success) throw std::runtime_error("Nystrom: dense eigen-decomposition failed");
    const Eigen::Index kk = std::min<Eigen::Index>(k, m);
    out.values = solver.eigenvalues().tail(kk).reverse();
    out.vectors = solver.eigenvectors().rightCols(kk).rowwise().reverse();
    return out;
  }
  // Single precision when the tolerance asked for is well above float's rounding (D asks for
  // 1e-2): the Lanczos vectors' full re-orthogonalisation, most of the time, runs twice as fast.
  if (params.tolerance >= 1e-4) {
    lanczos<float>(a.cast<float>(), k, params.tolerance, out);
  } else {
    lanczos<double>(a, k, params.tolerance, out);
  }
  return out;
}

}  // namespace

SpectralEmbedding nystrom_eigenvectors(const AffinityGraph& graph, const NystromParams& params) {
  const int n = graph.nodes;
  if (n < 2) throw std::invalid_argument("Nystrom: the graph needs at least 2 nodes");
  if (params.eigenvectors < 1 || params.eigenvectors >= n)
    throw std::invalid_argument("Nystrom: eigenvectors must be in [1, nodes), got " + std::to_string(params.eigenvectors));
  if (!(params.sample_ratio > 0 && params.sample_ratio <= 1))
    throw std::invalid_argument("Nystrom: sample_ratio must be in (0, 1]");
  auto at = [](int i) { return static_cast<std::size_t>(i); };
  const int m = std::clamp(static_cast<int>(std::lround(params.sample_ratio * n)), std::min(n, params.eigenvectors + 1), n);
  const int k = params.eigenvectors;

  for (const AffinityEdge& e : graph.edges)
    if (e.a == e.b || e.a < 0 || e.b < 0 || e.a >= n || e.b >= n)
      throw std::invalid_argument("Nystrom: edge with a bad node id");

  // A uniform sample: the first m of a seeded permutation. slot[i] = index within S or R.
  std::vector<int> order(at(n));
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(params.seed);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<int> slot(at(n));
  std::vector<char> sampled(at(n), 0);
  for (int i = 0; i < n; ++i) {
    slot[at(order[at(i)])] = i < m ? i : i - m;
    sampled[at(order[at(i)])] = i < m ? 1 : 0;
  }

  // Degrees estimated from the sampled columns [A; B^T]: d_i = sum over j in S of W_ij (W_ii
  // for a sampled i), exact with a full sample. Normalising by W's exact degrees instead
  // leaves A's row sums at the share of each node's affinity that happens to fall on sampled
  // neighbours - a random quantity whose local fluctuations (a clump of nodes with many sampled
  // neighbours) are far larger than the gaps between the eigenvalues at the top of a local
  // graph's spectrum. A's top eigenvectors then sit on such random clumps, not on the image's
  // regions: on the simulator's table-top, 30 % samples gave superpixels that were scattered
  // speckle (pixel recall 0.63) where the full graph gave clean regions. With these degrees A is
  // the normalised affinity of the sampled subgraph, whose top eigenvalue is 1 on every
  // component, and each unsampled node's row of B^T averages its sampled neighbours.
  std::vector<double> degree(at(n), 0.0);
  for (const AffinityEdge& e : graph.edges) {
    if (sampled[at(e.b)] != 0) degree[at(e.a)] += e.w;
    if (sampled[at(e.a)] != 0) degree[at(e.b)] += e.w;
  }
  // W_ii counts only for a sampled node with a sampled neighbour. Alone, its self-affinity
  // would make it a component of A by itself, eigenvalue exactly 1 like a real region's, and
  // take one of the k eigenvectors from the regions (seen: one isolated node of 131 turned a
  // principal angle to 80 degrees, SLAMM_TEST_SEED=3673158317 in test_segmentation_units).
  for (int i = 0; i < m; ++i) {
    double& d = degree[at(order[at(i)])];
    if (d > 0) d += graph.self_affinity;
  }
  // D^-1/2; a node without any sampled neighbour gets a zero row (k-means puts it anywhere,
  // the connected-pieces step of the caller joins it to a neighbour).
  for (double& d : degree) d = d > 0 ? 1.0 / std::sqrt(d) : 0.0;

  // The normalised blocks: A (upper triangle only, as the Lanczos product reads it) and B.
  std::vector<Eigen::Triplet<double>> ta, tb;
  ta.reserve(at(m) * 8);
  tb.reserve(at(m) * 8);
  for (int i = 0; i < m; ++i) {
    const double s = degree[at(order[at(i)])];
    ta.emplace_back(i, i, graph.self_affinity * s * s);
  }
  for (const AffinityEdge& e : graph.edges) {
    const double w = e.w * degree[at(e.a)] * degree[at(e.b)];
    const bool sa = sampled[at(e.a)] != 0, sb = sampled[at(e.b)] != 0;
    if (sa && sb)
      ta.emplace_back(std::min(slot[at(e.a)], slot[at(e.b)]), std::max(slot[at(e.a)], slot[at(e.b)]), w);
    else if (sa)
      tb.emplace_back(slot[at(e.a)], slot[at(e.b)], w);
    else if (sb)
      tb.emplace_back(slot[at(e.b)], slot[at(e.a)], w);
  }
  SparseMatrix a(m, m), b(m, n - m);
  a.setFromTriplets(ta.begin(), ta.end());
  b.setFromTriplets(tb.begin(), tb.end());
  ta = {};
  tb = {};

  const Eigenpairs top = top_eigenpairs(a, k, params);
  Eigen::Index keep = 0;
  while (keep < top.values.size() && top.values(keep) > 1e-9) ++keep;
  if (keep == 0) throw std::runtime_error("Nystrom: the sampled block has no positive eigenvalue");
  const Eigen::VectorXd lambda = top.values.head(keep);
  const Eigen::MatrixXd u = top.vectors.leftCols(keep);

  // G = [U Lambda^1/2; B^T U Lambda^-1/2], then Fowlkes' one-shot orthogonalisation.
  Eigen::MatrixXd g(n, keep);
  g.topRows(m) = u * lambda.cwiseSqrt().asDiagonal();
  if (n > m) g.bottomRows(n - m) = (b.transpose() * u) * lambda.cwiseSqrt().cwiseInverse().asDiagonal();
  const Eigen::MatrixXd gram = g.transpose() * g;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> small(gram);
  if (small.info() != Eigen::Success) throw std::runtime_error("Nystrom: orthogonalisation failed");
  Eigen::Index positive = 0;
  const Eigen::VectorXd sigma_ascending = small.eigenvalues();
  while (positive < keep && sigma_ascending(keep - 1 - positive) > 1e-12 * sigma_ascending(keep - 1)) ++positive;
  const Eigen::VectorXd sigma = sigma_ascending.tail(positive).reverse();
  const Eigen::MatrixXd q = small.eigenvectors().rightCols(positive).rowwise().reverse();
  const Eigen::MatrixXd v = g * (q * sigma.cwiseSqrt().cwiseInverse().asDiagonal());

  SpectralEmbedding out;
  out.values = sigma;
  out.vectors.resize(n, positive);
  // Back to node order a column at a time (contiguous reads; row copies of a column-major
  // matrix are strided).
  for (Eigen::Index c = 0; c < positive; ++c) {
    const double* from = v.col(c).data();
    double* to = out.vectors.col(c).data();
    for (int i = 0; i < n; ++i) to[order[at(i)]] = from[i];
  }
  return out;
}

}  // namespace slamm::discovery
