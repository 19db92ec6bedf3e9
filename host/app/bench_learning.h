// The learning stage of `slamm bench` (issue 6): wall-clock ms per frame of what a run does for
// each watched frame - the scene's part (preprocessing the live frame, S_0's virtual view, Gamma
// with the robot's self-mask) and each object's (predict, mask, preprocess, track, fuse) - for
// 1, 2, 4 and 8 objects of the default scene at 640x480, the objects' learners on a worker
// pool (each records and submits its own command buffers); and for the one object, its device
// time by stage and its host time besides.
#pragma once

#include <nlohmann/json.hpp>

#include "engine/context.h"

namespace slamm::app {

void bench_learning(engine::Context& context, int frames, nlohmann::json& report);

}  // namespace slamm::app
