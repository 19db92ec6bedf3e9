#include "host/pipeline/summary_json.h"

#include "host/core/stats.h"

namespace slamm {

nlohmann::json summary_json(const std::vector<double>& values) {
  const Summary s = summarize(values);
  return {{"median", s.median}, {"mean", s.mean}, {"max", s.max}};
}

}  // namespace slamm
