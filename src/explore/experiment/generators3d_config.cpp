// Reading of the 3D world generators' parameters (world.surface_only, world.office_desk.*,
// world.ladder.*, world.construction_site.*); see docs/WORLDS3D-GENERATORS.md.
#include "explore/experiment/generators3d_config.h"

#include "explore/core/error.h"
#include "explore/experiment/config_tree.h"
#include "explore/world/generators3d.h"

namespace explore {

void read_generator_3d_params(ConfigTree& t, Generator3DParams& params) {
  params.surface_only = t.get_bool("world.surface_only", params.surface_only);

  auto& o = params.office_desk;
  const std::string op = "world.office_desk.";
  auto od = [&](const char* name, double& v) { v = t.get_double(op + name, v); };
  auto oi = [&](const char* name, int& v) { v = t.get_int(op + name, v); };
  od("desk_width_min", o.desk_width_min);
  od("desk_width_max", o.desk_width_max);
  od("desk_depth_min", o.desk_depth_min);
  od("desk_depth_max", o.desk_depth_max);
  od("desk_height_min", o.desk_height_min);
  od("desk_height_max", o.desk_height_max);
  od("monitor_width_min", o.monitor_width_min);
  od("monitor_width_max", o.monitor_width_max);
  od("monitor_height_min", o.monitor_height_min);
  od("monitor_height_max", o.monitor_height_max);
  od("dual_monitor_probability", o.dual_monitor_probability);
  od("lamp_probability", o.lamp_probability);
  od("chair_probability", o.chair_probability);
  oi("clutter_min", o.clutter_min);
  oi("clutter_max", o.clutter_max);
  oi("floor_clutter_min", o.floor_clutter_min);
  oi("floor_clutter_max", o.floor_clutter_max);
  od("offset_max", o.offset_max);

  auto& l = params.ladder;
  const std::string lp = "world.ladder.";
  auto ld = [&](const char* name, double& v) { v = t.get_double(lp + name, v); };
  auto li = [&](const char* name, int& v) { v = t.get_int(lp + name, v); };
  ld("height_min", l.height_min);
  ld("height_max", l.height_max);
  ld("width_min", l.width_min);
  ld("width_max", l.width_max);
  ld("taper_max", l.taper_max);
  li("rungs_min", l.rungs_min);
  li("rungs_max", l.rungs_max);
  ld("tilt_min_deg", l.tilt_min_deg);
  ld("tilt_max_deg", l.tilt_max_deg);
  ld("a_frame_probability", l.a_frame_probability);
  ld("spread_min_deg", l.spread_min_deg);
  ld("spread_max_deg", l.spread_max_deg);
  ld("extension_probability", l.extension_probability);
  ld("flat_step_probability", l.flat_step_probability);
  ld("rail_depth_min", l.rail_depth_min);
  ld("rail_depth_max", l.rail_depth_max);
  ld("offset_max", l.offset_max);

  auto& c = params.construction_site;
  const std::string cp = "world.construction_site.";
  auto cd = [&](const char* name, double& v) { v = t.get_double(cp + name, v); };
  auto ci = [&](const char* name, int& v) { v = t.get_int(cp + name, v); };
  ci("objects_min", c.objects_min);
  ci("objects_max", c.objects_max);
  cd("wall_probability", c.wall_probability);
  cd("margin", c.margin);
  cd("spacing", c.spacing);
  ci("pallet_stack_max", c.pallet_stack_max);
  cd("pipe_radius_min", c.pipe_radius_min);
  cd("pipe_radius_max", c.pipe_radius_max);
  cd("pipe_length_min", c.pipe_length_min);
  cd("pipe_length_max", c.pipe_length_max);
  cd("wall_length_min", c.wall_length_min);
  cd("wall_length_max", c.wall_length_max);
  cd("wall_height_min", c.wall_height_min);
  cd("wall_height_max", c.wall_height_max);

  try {
    validate(params, "world.");
  } catch (const InputError& e) {
    throw InputError(t.origin() + ": " + e.what());
  }
}

}  // namespace explore
