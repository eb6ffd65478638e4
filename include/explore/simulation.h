#pragma once
// A simulated robot for examples and tests: the ground truth of a configuration's world, and the scans
// its sensor takes there (explore::simulate_laser_scan, explore::render_depth_image). A real robot
// replaces both with its own sensor driver.
#include <cstddef>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/sensors.h"
#include "explore/grid.h"
#include "explore/views.h"

namespace explore {

/// World `index` of a configuration file, built as `explore eval` builds it (a map or scene file, or a
/// generated world of the dev split); `overrides` as --set KEY=VALUE. Throws InputError naming the
/// file or field.
World load_world(const std::string& config_path, std::size_t index = 0, const std::vector<std::string>& overrides = {});

}  // namespace explore
