// Per-stage timings as the jobs' metrics.json holds them: {median, mean, max} of the samples
// (all zero for none).
#pragma once

#include <nlohmann/json.hpp>

#include <vector>

namespace slamm {

nlohmann::json summary_json(const std::vector<double>& values);

}  // namespace slamm
