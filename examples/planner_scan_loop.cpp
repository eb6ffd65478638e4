// A simulated robot driven by explore::Planner: at each step it scans, samples candidate views in the
// space it knows to be free, and asks the planner where to go next, until the budget or the horizon
// of the configuration runs out. Usage: planner_scan_loop CONFIG.yaml [POLICY]
#include <explore/error.h>
#include <explore/planner.h>
#include <explore/simulation.h>
#include <explore/version.h>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 2) return std::fprintf(stderr, "usage: %s CONFIG.yaml [POLICY]\n", argv[0]), 2;
  std::printf("explore %s (headers %s)\n", explore::library_version(), EXPLORE_VERSION_STRING);
  try {
    std::vector<std::string> overrides;
    if (argc > 2) overrides.push_back(std::string("planner.policy=") + argv[2]);
    explore::Planner planner = explore::Planner::from_config_file(argv[1], overrides);
    const explore::World world = explore::load_world(argv[1]);  // the ground truth the robot drives in
    const explore::PlannerConfig& config = planner.config();
    explore::Pose pose = explore::sample_nodes(world, 1, config.seed).front();
    double travelled = 0;
    planner.integrate(explore::simulate_laser_scan(world, pose, config.sensor.laser), pose);
    for (int step = 0; step < config.episode.horizon; ++step) {
      planner.sample_candidates(100, config.seed + step);
      const explore::ViewChoice next =
          planner.next_view(pose, config.episode.budget - travelled, config.episode.horizon - step, travelled);
      if (next.index < 0) break;  // nothing reachable within the budget left
      travelled += explore::distance(pose, next.pose);
      pose = next.pose;  // the robot drives there and scans
      planner.integrate(explore::simulate_laser_scan(world, pose, config.sensor.laser), pose);
      std::size_t known = 0;
      for (std::size_t c = 0; c < world.cells.size(); ++c)
        known += planner.belief().classify(static_cast<std::uint32_t>(c)) != explore::BeliefClass::Unknown;
      std::printf("step %2d  %s -> (%6.2f, %6.2f)  score %.3f  travelled %6.2f m  known %5.1f %%\n", step + 1,
                  next.policy.c_str(), pose.x, pose.y, next.scores[next.index], travelled,
                  100.0 * known / world.cells.size());
    }
    return 0;
  } catch (const explore::InputError& e) {  // a bad config or value: the user's to fix
    std::fprintf(stderr, "planner_scan_loop: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "planner_scan_loop: %s\n", e.what());
    return 1;
  }
}
