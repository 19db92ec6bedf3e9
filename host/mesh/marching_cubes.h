// Surface extraction from a TSDF volume (Lorensen & Cline's marching cubes) on the CPU.
#pragma once

#include "host/core/tsdf_grid.h"
#include "host/mesh/mesh.h"

namespace slamm {

// The iso-surface tsdf = iso of `grid`, in world coordinates (grid.world_from_volume applied).
//
// Cubes join the centres of 2x2x2 neighbouring voxels; a cube with any corner whose weight is
// <= min_weight (never observed, or not trusted yet) or whose tsdf is not finite yields nothing,
// so unknown space - stored as tsdf 1 - never produces spurious walls. Vertices lie on voxel
// edges at the linear zero crossing, carry the colour interpolated the same way, and are shared
// by every triangle that uses the edge: the mesh is indexed, and a closed, fully observed
// surface comes out closed (each edge in exactly two triangles). Triangles are wound
// counter-clockwise seen from free space, so normals point from negative tsdf (inside, behind
// the surface) to positive (free space). Colours are empty when grid.rgba is.
//
// Works slice by slice with O(n^2) scratch memory besides the output, so n = 512 is fine.
// Throws std::invalid_argument when the grid's arrays do not hold n^3 values.
Mesh marching_cubes(const TsdfGrid& grid, float iso = 0.0f, float min_weight = 0.0f);

}  // namespace slamm
