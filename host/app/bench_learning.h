// The learning stage of `slamm bench` (issue 6): wall-clock ms per frame of what a run does for
// each watched frame - the scene's part (preprocessing the live frame, S_0's virtual view, Gamma
// with the robot's self-mask) and each object's (predict, mask, preprocess, track, fuse) - for
// 1, 2, 4 and 8 objects of the default scene at 640x480. Objects are learned one after
// another today (no pipelining yet), so each extra object costs about what the first did.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/context.h"

namespace slamm::app {

void bench_learning(engine::Context& context, int frames, nlohmann::json& report);

}  // namespace slamm::app
