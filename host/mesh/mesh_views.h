// Views of a mesh from around it, for figures: whether an object's model is closed shows at a
// glance when it is seen from four sides, which a single ray cast from the run's last camera
// pose cannot show. A small z-buffered rasteriser on the CPU (the meshes are a few thousand
// triangles), orthographic, so that the views of one mesh share a scale.
#pragma once

#include <opencv2/core/mat.hpp>

#include "host/mesh/mesh.h"

namespace slamm {

struct MeshViewOptions {
  int size = 240;              // pixels per view, square
  double elevation_deg = 25;   // the viewer above the mesh frame's x-y plane
  int views = 4;               // azimuths 0, 360/views, ... about the frame's z axis
};

// The views side by side (BGR, black background): the mesh seen from each azimuth about its
// frame's z axis (looking along -x of the frame first, then turning counter-clockwise),
// scaled so that its bounding sphere spans 90 % of a view. Each triangle is flat-shaded by
// how squarely it faces the viewer (either side: a model's open edges show its inside), in
// the mean of its vertices' colours (light gray without colours).
cv::Mat3b mesh_views(const Mesh& mesh, const MeshViewOptions& options = {});

}  // namespace slamm
