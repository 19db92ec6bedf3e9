// Connected components of an indexed mesh (triangles that share vertices). A model fused from
// noisy frames comes out of marching cubes with speckle around it - table pixels just above
// the height threshold, fused a few times, make crumbs of surface a few centimetres from the
// object - and a real object is one body (or a few sizeable parts, like a figure's arms).
#pragma once

#include "host/mesh/mesh.h"

namespace slamm {

// The mesh with only the components of at least `min_share` of the largest one's triangles;
// vertices no kept triangle uses are dropped (the order of those kept is unchanged).
Mesh keep_large_components(const Mesh& mesh, double min_share);

// How closed the surface is: edges that only one triangle uses, against all edges. A model
// seen from every side has none; one never seen from below is open along its bottom's rim.
struct EdgeCount {
  std::size_t open = 0, total = 0;
  double open_share() const { return total ? static_cast<double>(open) / static_cast<double>(total) : 0.0; }
};
EdgeCount count_edges(const Mesh& mesh);

}  // namespace slamm
