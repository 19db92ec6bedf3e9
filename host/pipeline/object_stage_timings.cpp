#include "host/pipeline/object_stage_timings.h"

#include "host/pipeline/summary_json.h"

namespace slamm {

void ObjectStageTimings::add(const objects::ObjectFrameReport& r) {
  raycast_.push_back(r.gpu.raycast);
  preprocess_.push_back(r.gpu.preprocess);
  track_.push_back(r.gpu.track);
  integrate_.push_back(r.gpu.integrate);
  host_.push_back(r.host_ms);
}

nlohmann::json ObjectStageTimings::json() const {
  return {{"raycast", summary_json(raycast_)},     {"preprocess", summary_json(preprocess_)},
          {"track", summary_json(track_)},         {"integrate", summary_json(integrate_)},
          {"host", summary_json(host_)}};
}

}  // namespace slamm
