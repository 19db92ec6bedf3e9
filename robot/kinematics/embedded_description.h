// The bytes of assets/robot/baxter.json, compiled into the library (see CMakeLists.txt), so
// that slamm finds its robot without looking files up relative to its install location.
#pragma once

#include <string_view>

namespace slamm::robot {

std::string_view embedded_baxter_json();

}  // namespace slamm::robot
