// Top eigenvectors of the normalised affinity L = D^-1/2 W D^-1/2 of a large sparse graph from
// a random sample of its nodes (Nystrom; Fowlkes, Belongie, Chung, Malik, PAMI 2004), as D
// (Ghafarianzadeh et al., BMVC 2014) needs for millions of spatio-temporal pixels.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace slamm::discovery {

struct AffinityEdge {
  int a = 0, b = 0;  // a != b; each unordered pair once (W is symmetric)
  double w = 0;      // affinity in (0, 1]
};

struct AffinityGraph {
  int nodes = 0;
  std::vector<AffinityEdge> edges;
  double self_affinity = 1.0;  // W_ii: a Gaussian kernel's value at distance 0
};

struct NystromParams {
  int eigenvectors = 40;      // k
  double sample_ratio = 0.3;  // m = ratio * nodes sampled uniformly; the BMVC paper: 30-50 % suffice
  std::uint32_t seed = 1;     // of the sample
  double tolerance = 1e-6;    // Lanczos (Spectra) convergence of the sampled block's eigenpairs
  int dense_limit = 500;      // up to this m the block is solved densely (Eigen, O(m^3)), beyond by Lanczos
};

struct SpectralEmbedding {
  Eigen::MatrixXd vectors;  // nodes x k', orthonormal columns, rows in node order
  Eigen::VectorXd values;   // k' eigenvalues of the approximated L, descending
};

// Samples m nodes S (the rest R), so that W = [A B; B^T C] with A = W_SS, B = W_SR. The degrees
// D are estimated from the sampled columns [A; B^T] alone (each node's affinity to the sample),
// as Fowlkes et al. estimate them from the known columns; A and B are normalised by them. So A
// is the normalised affinity of the sampled subgraph (rows of exact degrees would sum to the
// random share of sampled neighbours, and a local graph's top eigenvectors would go to the
// random clumps of the sample; nystrom.cpp). The top k eigenpairs U, Lambda of the normalised A
// give the Nystrom approximation L ~ G G^T with G = [U Lambda^1/2; B^T U Lambda^-1/2] (L's
// columns through the sample); Fowlkes' one-shot step orthogonalises it: G^T G = Q Sigma Q^T,
// V = G Q Sigma^-1/2 are orthonormal eigenvectors of G G^T with eigenvalues Sigma. Eigenpairs of
// A with Lambda <= 1e-9 are dropped (k' <= k). A node with no sampled neighbour has a zero row.
// With sample_ratio = 1 the result is L's exact top k. Lanczos runs in single precision when
// tolerance >= 1e-4.
// Throws std::invalid_argument for bad parameters and std::runtime_error when Lanczos fails.
SpectralEmbedding nystrom_eigenvectors(const AffinityGraph& graph, const NystromParams& params);

}  // namespace slamm::discovery
