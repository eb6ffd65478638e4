// explore::Planner on the core component alone (explore::core, libexplore_core.so): no configuration
// file, no map importer, no learned model, so the program loads none of Open3D, XGBoost, dlib, Cairo
// or MPI. A simulated robot in a hand-made floor (two rooms joined by a door) scans, samples candidate
// views in the space it knows to be free, and asks where to go next, planning its routes on its own
// map (travel_known = Belief). Usage: planner_core_only [--bad-lambda]
#include <explore/error.h>
#include <explore/planner.h>
#include <explore/sensors.h>
#include <explore/version.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <utility>

namespace {

/// 24 m × 12 m at 0.2 m: an outer wall, and a wall down the middle with a 2 m door.
explore::World two_rooms() {
  explore::World world;
  world.geometry.width = 120;
  world.geometry.height = 60;
  world.geometry.resolution = 0.2;
  world.cells.assign(world.geometry.size(), explore::CellState::Free);
  world.source = "two rooms (examples/planner_core_only.cpp)";
  for (int y = 0; y < world.geometry.height; ++y)
    for (int x = 0; x < world.geometry.width; ++x) {
      const bool outer = x == 0 || y == 0 || x == world.geometry.width - 1 || y == world.geometry.height - 1;
      const bool middle = x == 60 && !(y >= 25 && y < 35);
      if (outer || middle) world.cells[world.geometry.index(x, y)] = explore::CellState::Occupied;
    }
  return world;
}

}  // namespace

int main(int argc, char** argv) {
  std::printf("explore %s (headers %s), core only\n", explore::library_version(), EXPLORE_VERSION_STRING);
  try {
    const explore::World world = two_rooms();
    explore::PlannerConfig config;
    config.grid = world.geometry;
    config.sensor.kind = explore::SensorKind::Laser;
    config.sensor.laser.fov_deg = 270;
    config.sensor.laser.rays = 180;
    config.sensor.laser.range = 8;
    config.episode.budget = 80;
    config.episode.horizon = 8;
    config.episode.travel_known = explore::TravelKnown::Belief;
    config.policy = "unobserved_voxel";
    if (argc > 1 && std::strcmp(argv[1], "--bad-lambda") == 0) config.lambda = -1;  // refused by the Planner
    explore::Planner planner(config);

    explore::Pose pose;
    pose.x = 3, pose.y = 6;
    double travelled = 0;
    planner.integrate(explore::simulate_laser_scan(world, pose, config.sensor.laser), pose);
    for (int step = 0; step < config.episode.horizon; ++step) {
      planner.sample_candidates(100, 7 + step);
      const explore::ViewChoice next =
          planner.next_view(pose, config.episode.budget - travelled, config.episode.horizon - step, travelled);
      if (next.index < 0) break;  // nothing reachable within the budget left
      double route = 0;           // the belief route the budget was priced with
      for (std::size_t k = 1; k < next.route.size(); ++k) route += explore::distance(next.route[k - 1], next.route[k]);
      travelled += route;
      pose = next.pose;  // the robot drives there and scans
      planner.integrate(explore::simulate_laser_scan(world, pose, config.sensor.laser), pose);
      std::printf("step %d  %s -> (%5.2f, %5.2f)  route %5.2f m  travelled %5.2f m\n", step + 1, next.policy.c_str(),
                  pose.x, pose.y, route, travelled);
    }
    return 0;
  } catch (const explore::InputError& e) {  // a bad value: the user's to fix
    std::fprintf(stderr, "planner_core_only: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "planner_core_only: %s\n", e.what());
    return 1;
  }
}
