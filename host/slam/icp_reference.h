// CPU reference of shaders/tracking/icp_reduce.comp: the same sums over the same maps.
#pragma once

#include <glm/vec4.hpp>

#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/icp_params.h"
#include "host/slam/icp_system.h"

namespace slamm::reference {

struct IcpMaps {
  const Image<glm::vec4>* vertex;
  const Image<glm::vec4>* normal;
  const Image<float>* intensity;
};

IcpSystem icp_reduce(const IcpMaps& live, const IcpMaps& ref, const Intrinsics& k, const IcpParams& params,
                     int level, const Pose& ref_from_live);

}  // namespace slamm::reference
