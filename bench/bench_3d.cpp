// Benchmarks of the 3D hot paths on an office_desk world at the default camera (Kinect VGA, 4 m, every
// 8th pixel: 4800 rays) and |A| = 50 (the paper's 3D setting). Issue 4 asks for the time per depth
// image and per information-gain evaluation of 50 candidate views; the OctoMap cases measure the
// alternative belief (an OcTree instead of our dense voxel grid) on the same rays. Recorded in
// docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "explore/belief.h"
#include "explore/core/rng.h"
#include "explore/episode/instance.h"
#include "explore/gain/info_gain.h"
#include "explore/world/generator.h"

namespace {

using namespace explore;

struct Fixture3d {
  ProblemInstance instance;
  std::unique_ptr<EvidenceGrid> belief;  ///< after the views of 10 random nodes: partly explored
  std::size_t fan_cells = 0;
};

const Fixture3d& fixture() {
  static std::unique_ptr<Fixture3d> f;
  if (f) return *f;
  f = std::make_unique<Fixture3d>();
  GeneratorConfig g("office_desk");
  auto world = std::make_shared<const World>(generate_world(g, 7));
  f->instance = build_instance(world, sample_nodes(*world, 50, 11), CameraConfig{}, "bench");
  f->belief = std::make_unique<EvidenceGrid>(world->geometry, BeliefConfig{});
  Rng rng(3);
  for (int i = 0; i < 10; ++i) f->belief->integrate(f->instance.views[rng.index(50)]);
  for (const auto& v : f->instance.views) f->fan_cells += v.cells.size();
  return *f;
}

void BM_DepthImage(benchmark::State& state) {
  const Fixture3d& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto img = render_depth_image(*f.instance.world, f.instance.nodes[i++ % 50], CameraConfig{});
    benchmark::DoNotOptimize(img.depth.data());
  }
  state.counters["pixels"] = 640 * 480;
}
BENCHMARK(BM_DepthImage)->Unit(benchmark::kMillisecond);

void BM_CameraView(benchmark::State& state) {
  const Fixture3d& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto v = compute_camera_view(*f.instance.world, f.instance.nodes[i++ % 50], CameraConfig{});
    benchmark::DoNotOptimize(v);
  }
  state.counters["rays"] = CameraConfig{}.ray_count();
  // What a view holds (docs/PERFORMANCE.md, "3D training at the paper's scale"), averaged over the 50:
  // its cells, the unique cells it measures free and occupied, and its heap bytes.
  double cells = 0, free_cells = 0, hit_cells = 0, bytes = 0;
  for (const auto& v : f.instance.views) {
    cells += static_cast<double>(v.cells.size());
    free_cells += static_cast<double>(v.measured_cells(f.instance.world->geometry.size()).free.size());
    hit_cells += static_cast<double>(v.hit_cells.size());
    bytes += static_cast<double>(v.heap_bytes());
  }
  state.counters["cells"] = cells / 50;
  state.counters["free_cells"] = free_cells / 50;
  state.counters["hit_cells"] = hit_cells / 50;
  state.counters["bytes"] = bytes / 50;
}
BENCHMARK(BM_CameraView)->Unit(benchmark::kMillisecond);

/// The all-metrics walk for the 50 candidate views (what the learned policy's features need).
void BM_Gain3d50(benchmark::State& state) {
  const Fixture3d& f = fixture();
  for (auto _ : state) {
    double sum = 0;
    for (const auto& view : f.instance.views) {
      const GainVector g = evaluate_gain(*f.belief, view);
      sum += g[0] + g[1] + g[5];
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["fan_cells"] = static_cast<double>(f.fan_cells);
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(f.fan_cells), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Gain3d50)->Unit(benchmark::kMillisecond);

/// One 3D heuristic's decision as its policy makes it: its own metric for the 50 candidate views
/// (evaluate_metric). state.range(0) is the GainVector index.
void BM_OneGain3d50(benchmark::State& state) {
  const Fixture3d& f = fixture();
  const int metric = static_cast<int>(state.range(0));
  for (auto _ : state) {
    double sum = 0;
    for (const auto& view : f.instance.views) sum += evaluate_metric(*f.belief, view, metric);
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(metric_name(metric));
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(f.fan_cells), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_OneGain3d50)->ArgName("metric")->DenseRange(0, 5)->Unit(benchmark::kMillisecond);

void BM_BeliefIntegrate3dDense(benchmark::State& state) {
  const Fixture3d& f = fixture();
  EvidenceGrid belief(f.instance.world->geometry, BeliefConfig{});
  std::size_t i = 0;
  for (auto _ : state) belief.integrate(f.instance.views[i++ % 50]);
}
BENCHMARK(BM_BeliefIntegrate3dDense)->Unit(benchmark::kMillisecond);

/// The same scans into an OctoMap OcTree (insertPointCloud with the hit points and, for rays without a
/// return, their max-range end points, which OctoMap then marks free up to max range).
void BM_BeliefIntegrate3dOctoMap(benchmark::State& state) {
  const Fixture3d& f = fixture();
  const auto& g = f.instance.world->geometry;
  const CameraConfig cam;
  std::vector<octomap::Pointcloud> clouds(50);
  for (int n = 0; n < 50; ++n) {
    const auto& view = f.instance.views[n];
    const Pose& p = f.instance.nodes[n];
    std::size_t r = 0;
    for (int j = 0; j < cam.rays_y(); ++j)
      for (int i = 0; i < cam.rays_x(); ++i, ++r) {
        if (view.ray_has_hit(r)) {
          int cx, cy, cz;
          g.coords(view.cells.at(view.ray_hit[r]), cx, cy, cz);
          clouds[n].push_back(static_cast<float>(g.cell_center_x(cx)), static_cast<float>(g.cell_center_y(cy)),
                              static_cast<float>(g.cell_center_z(cz)));
        } else {
          const Vec3 d = pixel_direction(cam, p, cam.pixel_u(i), cam.pixel_v(j));
          clouds[n].push_back(static_cast<float>(p.x + d[0] * cam.max_range),
                              static_cast<float>(p.y + d[1] * cam.max_range),
                              static_cast<float>(p.z + d[2] * cam.max_range));
        }
      }
  }
  octomap::OcTree tree(g.resolution);
  std::size_t n = 0;
  for (auto _ : state) {
    const Pose& p = f.instance.nodes[n % 50];
    tree.insertPointCloud(clouds[n % 50],
                          octomap::point3d(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)),
                          cam.max_range);
    ++n;
  }
}
BENCHMARK(BM_BeliefIntegrate3dOctoMap)->Unit(benchmark::kMillisecond);

/// The hardware limit to compare the traversal with: one core summing a 256 MiB array (far beyond the
/// caches), in bytes per second. An information-gain step reads about 13 bytes (a 4-byte voxel index,
/// the voxel's 8-byte cached probability and entropy, its 1-byte proximity weight), so the counter
/// "steps_per_s_at_13B" is the voxel-step rate that pure streaming would allow.
void BM_MemoryStream(benchmark::State& state) {
  std::vector<std::uint64_t> data(256u << 17, 1);  // 256 MiB
  for (auto _ : state) {
    std::uint64_t sum = 0;
    for (std::uint64_t v : data) sum += v;
    benchmark::DoNotOptimize(sum);
  }
  const double bytes = static_cast<double>(data.size() * sizeof(std::uint64_t));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.counters["steps_per_s_at_13B"] =
      benchmark::Counter(bytes / 13.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_MemoryStream)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
