// Where an object's frames spend their time (issue 6: per-stage GPU and CPU times): the device
// time of each of ObjectLearner::observe's stages, and the host's time besides, over the frames
// a run or a bench learned.
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

#include "host/objects/object_model.h"

namespace slamm {

class ObjectStageTimings {
 public:
  void add(const objects::ObjectFrameReport& r);
  // {raycast, preprocess, track, integrate, host}, each {median, mean, max} in ms.
  nlohmann::json json() const;

 private:
  std::vector<double> raycast_, preprocess_, track_, integrate_, host_;
};

}  // namespace slamm
