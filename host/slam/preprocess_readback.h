// Reads the GPU Preprocessor's outputs back into the same structure the CPU reference returns,
// for the CLI's PNGs and for the tests' comparisons.
#pragma once

#include "engine/context.h"
#include "host/slam/preprocess_reference.h"
#include "host/slam/preprocessor.h"

namespace slamm {

reference::Preprocessed read_back(engine::Context& context, const Preprocessor& pre);

}  // namespace slamm
