// Side by side: the six information-gain metrics for 50 candidate views computed by our engine and by
// a reference written on liboctomap the standard way (the approach of Isler et al.'s reference code):
// per ray, OcTree::castRay to find the first occupied voxel (or the range end), computeRayKeys for the
// voxels before it, and a search() per voxel. Same belief (copied voxel by voxel into the OcTree as
// log-odds), same views, same camera, one process. Prints a Markdown table: times, their ratio, and
// how far the values agree. Usage: explore_bench_octomap_reference [geb079.bt]
// (default: Debian's /usr/share/doc/liboctomap-dev/examples/data/geb079.bt). What it showed: docs/PERFORMANCE.md.
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/gain/info_gain.h"
#include "explore/world/generator.h"
#include "explore/io/scene_import.h"

namespace {

using namespace explore;
using Clock = std::chrono::steady_clock;

/// The registered metrics (Isler et al.'s six and unknown_count) along one ray, as evaluate_gain() defines them, on
/// probabilities fed one voxel at a time (the reference's side of the comparison).
struct RayAccumulator {
  const EvidenceGrid& belief;
  double visibility = 1.0, unknown_run = 0.0;
  bool previous_unknown = false, stopped = false;
  double entropy_sum = 0, occlusion = 0, unobserved = 0, rear_entropy = 0, proximity_sum = 0;
  long cells = 0, rear_rays = 0, unknown_cells = 0;

  void reset() { visibility = 1.0, unknown_run = 0.0, previous_unknown = false, stopped = false; }
  void add(double p, std::uint8_t proximity) {
    if (stopped) return;
    const double h = binary_entropy(p), weighted = visibility * h;
    entropy_sum += h, ++cells, occlusion += weighted;
    if (p > belief.occupied_above()) {
      if (previous_unknown) ++rear_rays, rear_entropy += unknown_run + weighted;
      stopped = true;
      return;
    }
    if (p >= belief.free_below()) {
      unobserved += weighted, unknown_run += weighted, proximity_sum += proximity, previous_unknown = true;
      ++unknown_cells;
    } else {
      unknown_run = 0.0, previous_unknown = false;
    }
    visibility *= 1.0 - p;
  }
  GainVector result() const {
    static_assert(kMetricCount == 7, "the reference computes every registered metric");
    return {cells ? entropy_sum / cells : 0.0, occlusion,    unobserved,
            static_cast<double>(rear_rays),    rear_entropy, proximity_sum,
            static_cast<double>(unknown_cells)};
  }
};

/// The reference works in the grid's own frame (coordinates minus the grid origin), so that OctoMap's key
/// lattice, whose voxel boundaries lie at multiples of the resolution, is exactly our voxel grid.
struct Reference {
  octomap::OcTree tree;
  const EvidenceGrid& belief;
  double z_floor;  ///< rays end at the top of an Outside floor layer, as ours do
  Reference(const EvidenceGrid& b, double floor) : tree(b.geometry().resolution), belief(b), z_floor(floor) {
    tree.setOccupancyThres(b.occupied_above());
    const auto& g = b.geometry();
    const float prior = static_cast<float>(b.config().prior);
    for (std::uint32_t c = 0; c < g.size(); ++c) {
      const float p = static_cast<float>(b.probability(c));
      if (p == prior) continue;  // unknown: no node, as in a map that never saw the voxel
      int x, y, z;
      g.coords(c, x, y, z);
      tree.setNodeValue(
          octomap::point3d(static_cast<float>((x + 0.5) * g.resolution), static_cast<float>((y + 0.5) * g.resolution),
                           static_cast<float>((z + 0.5) * g.resolution)),
          static_cast<float>(logit(p)), true);
    }
    tree.updateInnerOccupancy();
  }

  /// Distance along the ray to where it leaves the grid box (above the floor), in the grid's frame.
  double exit_distance(const Vec3& o, const Vec3& d) const {
    const auto& g = belief.geometry();
    const double lo[3] = {0.0, 0.0, z_floor - g.origin_z};
    const double hi[3] = {g.extent_x(), g.extent_y(), g.extent_z()};
    double t = 1e30;
    for (int k = 0; k < 3; ++k)
      if (d[k] != 0) t = std::min(t, ((d[k] > 0 ? hi[k] : lo[k]) - o[k]) / d[k]);
    return std::max(0.0, t);
  }

  GainVector evaluate(const Pose& pose, const CameraConfig& cam, octomap::KeyRay& keys) {
    RayAccumulator acc{belief};
    const auto& g = belief.geometry();
    const Vec3 o{pose.x - g.origin_x, pose.y - g.origin_y, pose.z - g.origin_z};
    const octomap::point3d origin(static_cast<float>(o[0]), static_cast<float>(o[1]), static_cast<float>(o[2]));
    for (int j = 0; j < cam.rays_y(); ++j)
      for (int i = 0; i < cam.rays_x(); ++i) {
        const Vec3 d = pixel_direction(cam, pose, cam.pixel_u(i), cam.pixel_v(j));
        const double range = std::min(cam.max_range, exit_distance(o, d));
        const octomap::point3d dir(static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2]));
        octomap::point3d end, stop;
        const bool hit = tree.castRay(origin, dir, end, /*ignoreUnknownCells=*/true, range);
        // Walk the voxels up to where the ray enters the hit voxel (getRayIntersection), not up to its
        // centre: a segment to the centre bends off the ray and can cross other voxels. Without a hit
        // the walk ends just inside the range (or the grid).
        if (hit && tree.getRayIntersection(origin, dir, end, stop))
          stop += dir * static_cast<float>(1e-3 *
                                           g.resolution);  // just inside the hit voxel, which computeRayKeys leaves out
        else
          stop = origin + dir * static_cast<float>(range - 1e-4);
        tree.computeRayKeys(origin, stop, keys);
        acc.reset();
        auto visit = [&](const octomap::OcTreeKey& key) {
          const octomap::point3d c = tree.keyToCoord(key);
          int cx, cy, cz;
          std::uint8_t prox = 0;
          if (g.cell_of(c.x() + g.origin_x, c.y() + g.origin_y, c.z() + g.origin_z, cx, cy, cz))
            prox = belief.proximity()[g.index(cx, cy, cz)];
          const octomap::OcTreeNode* node = tree.search(key);
          acc.add(node ? node->getOccupancy() : belief.config().prior, prox);
        };
        for (const auto& key : keys) visit(key);
        visit(hit ? tree.coordToKey(end) : tree.coordToKey(stop));
      }
    return acc.result();
  }
};

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <class F>
double median_time(int reps, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    f();
    t.push_back(seconds(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void run_scene(const std::string& name, std::shared_ptr<const World> world, double floor_z) {
  const CameraConfig cam;
  ViewSamplingConfig views;
  const auto inst = build_instance(world, sample_nodes(*world, 50, 11, std::nullopt, views), cam, name);
  EvidenceGrid belief(world->geometry, BeliefConfig{});
  Rng rng(3);
  for (int i = 0; i < 10; ++i) belief.integrate(inst.views[rng.index(50)]);
  Reference ref(belief, floor_z);
  std::vector<GainVector> ours(50), theirs(50);
  std::size_t ray_cells = 0;
  for (const auto& v : inst.views) ray_cells += v.cells.size();
  const double t_ours = median_time(5, [&] {
    for (std::size_t n = 0; n < 50; ++n) ours[n] = evaluate_gain(belief, inst.views[n]);
  });
  const double t_ours_cold = median_time(3, [&] {  // including the ray geometry, as a one-off decision would
    for (std::size_t n = 0; n < 50; ++n)
      ours[n] = evaluate_gain(belief, compute_camera_view(*world, inst.nodes[n], cam));
  });
  octomap::KeyRay keys;
  const double t_ref = median_time(3, [&] {
    for (std::size_t n = 0; n < 50; ++n) theirs[n] = ref.evaluate(inst.nodes[n], cam, keys);
  });
  // Agreement: relative difference per metric (median and largest over the 50 views), and whether the
  // heuristic built on each metric would pick the same view.
  std::printf("| %s | %.3f | %zu | %.1f | %.1f | %.0f | **%.0f×** (%.0f× cold) |", name.c_str(),
              world->geometry.resolution, world->geometry.size(), t_ours * 1e3, t_ours_cold * 1e3, t_ref * 1e3,
              t_ref / t_ours, t_ref / t_ours_cold);
  for (int m = 0; m < kMetricCount; ++m) {
    std::vector<double> rel;
    std::size_t best_ours = 0, best_theirs = 0;
    for (std::size_t n = 0; n < 50; ++n) {
      const double a = ours[n][m], b = theirs[n][m], s = std::max(std::abs(a), std::abs(b));
      rel.push_back(s > 0 ? std::abs(a - b) / s : 0.0);
      if (ours[n][m] > ours[best_ours][m]) best_ours = n;
      if (theirs[n][m] > theirs[best_theirs][m]) best_theirs = n;
    }
    std::sort(rel.begin(), rel.end());
    std::printf(" %.2f%% / %.2f%% %s |", 100 * rel[rel.size() / 2], 100 * rel.back(),
                best_ours == best_theirs ? "same" : "differs");
  }
  std::printf(" %.1f M |\n", ray_cells / 1e6);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string geb = argc > 1 ? argv[1] : "/usr/share/doc/liboctomap-dev/examples/data/geb079.bt";
  std::printf(
      "| scene | resolution (m) | voxels | ours (ms) | ours incl. ray geometry (ms) | OctoMap reference (ms) | "
      "speed-up |");
  for (int m = 0; m < kMetricCount; ++m)
    std::printf(" %s: median / max rel. diff, argmax |", metric_name(static_cast<Metric>(m)));
  std::printf(" ray voxels |\n|---|---|---|---|---|---|---|");
  for (int m = 0; m < kMetricCount; ++m) std::printf("---|");
  std::printf("---|\n");
  for (double res : {0.08, 0.04, 0.02}) {
    GeneratorConfig g("office_desk");
    const GridDefaults d = g.kind().grid;
    const double scale = d.resolution / res;
    g.width = static_cast<int>(d.width * scale), g.height = static_cast<int>(d.height * scale);
    g.depth = static_cast<int>(d.depth * scale), g.resolution = res;
    auto world = std::make_shared<const World>(generate_world(g, 7));
    run_scene("office_desk", world, res);  // layer 0 is the Outside floor
  }
  if (!std::filesystem::exists(geb)) {
    std::printf("\n(%s not found: install liboctomap-dev for the real map)\n", geb.c_str());
    return 0;
  }
  for (double res : {0.2, 0.1}) {
    SceneImportConfig sc;
    sc.resolution = res;
    sc.margin = 0.5;
    auto world = std::make_shared<const World>(load_scene(geb, sc));
    run_scene("geb079.bt", world, world->geometry.origin_z);
  }
  return 0;
}
