#include "explore/gain/info_gain.h"

#include "explore/gain/fused_walk.h"

#include <stdexcept>
#include <string>

namespace explore {
namespace {

template <class... M>
constexpr std::array<const char*, sizeof...(M)> names_of(MetricList<M...>) {
  return {M::kName...};
}
template <class... M>
constexpr std::array<bool, sizeof...(M)> features_of(MetricList<M...>) {
  return {M::kFeature...};
}
template <class... M>
constexpr std::array<bool, sizeof...(M)> defaults_of(MetricList<M...>) {
  return {M::kDefaultPolicy...};
}
// Every walk is compiled twice: for the baseline x86-64 (SSE2) and for AVX2 with BMI1, chosen when the
// library is loaded by what the processor has. The AVX2 form uses three-operand instructions and
// and-not on integers, which leaves fewer instructions per cell (the walk is bound by how many it
// issues). No FMA: the target leaves it out, so every product and sum is rounded as in the baseline
// form, and the values are the same bit for bit (tests/info_gain_test.cpp compares the library's walk,
// whichever form it runs, with walks compiled in the test itself).
// A build with -DEXPLORE_AVX2_WALK=OFF (CMake) has the baseline form only.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(EXPLORE_NO_AVX2_WALK)
#define EXPLORE_GAIN_AVX2 1
#endif

template <class List>
auto walk_baseline(const EvidenceGrid& belief, const NodeView& view) {
  return fused_walk(belief, view, List{});
}
#ifdef EXPLORE_GAIN_AVX2
// flatten: the whole walk inlined into this form (without it GCC called one shared baseline copy).
template <class List>
__attribute__((target("avx2,bmi"), flatten)) auto walk_avx2(const EvidenceGrid& belief, const NodeView& view) {
  return fused_walk(belief, view, List{});
}
bool processor_has_avx2() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi");
}
const bool kUseAvx2 = processor_has_avx2();
#else
const bool kUseAvx2 = false;
#endif

template <class List>
auto walk(const EvidenceGrid& belief, const NodeView& view) {
#ifdef EXPLORE_GAIN_AVX2
  if (kUseAvx2) return walk_avx2<List>(belief, view);
#endif
  return walk_baseline<List>(belief, view);
}

/// One walk per metric, of that metric alone (fused_walk over a list of one).
using SingleWalk = double (*)(const EvidenceGrid&, const NodeView&);
template <class... M>
constexpr std::array<SingleWalk, sizeof...(M)> single_walks_of(MetricList<M...>) {
  return {[](const EvidenceGrid& belief, const NodeView& view) { return walk<MetricList<M>>(belief, view)[0]; }...};
}
constexpr auto kNames = names_of(RegisteredMetrics{});
constexpr auto kFeatures = features_of(RegisteredMetrics{});
constexpr auto kDefaults = defaults_of(RegisteredMetrics{});
constexpr auto kSingleWalks = single_walks_of(RegisteredMetrics{});

constexpr bool same(const char* a, const char* b) { return *a == *b && (*a == 0 || same(a + 1, b + 1)); }
static_assert(same(kNames[static_cast<int>(Metric::AverageEntropy)], "average_entropy") &&
                  same(kNames[static_cast<int>(Metric::OcclusionAware)], "occlusion_aware") &&
                  same(kNames[static_cast<int>(Metric::UnobservedVoxel)], "unobserved_voxel") &&
                  same(kNames[static_cast<int>(Metric::RearSideVoxel)], "rear_side_voxel") &&
                  same(kNames[static_cast<int>(Metric::RearSideEntropy)], "rear_side_entropy") &&
                  same(kNames[static_cast<int>(Metric::ProximityCount)], "proximity_count"),
              "gain/metric_list.h must list Isler et al.'s six first, in the order of explore::Metric");

}  // namespace

const char* metric_name(Metric m) { return kNames[static_cast<int>(m)]; }
const char* metric_name(int index) { return kNames[static_cast<std::size_t>(index)]; }
bool metric_is_feature(int index) { return kFeatures[static_cast<std::size_t>(index)]; }
bool metric_in_default_policies(int index) { return kDefaults[static_cast<std::size_t>(index)]; }

int feature_metric_index(int k) {
  for (int i = 0; i < kMetricCount; ++i)
    if (kFeatures[static_cast<std::size_t>(i)] && k-- == 0) return i;
  return -1;
}

bool parse_metric(const std::string& name, Metric& out) {
  for (int i = 0; i < kMetricCount; ++i)
    if (name == kNames[static_cast<std::size_t>(i)]) {
      out = static_cast<Metric>(i);
      return true;
    }
  return false;
}

GainVector evaluate_gain(const EvidenceGrid& belief, const NodeView& view) {
  return walk<RegisteredMetrics>(belief, view);
}

bool gain_walk_uses_avx2() { return kUseAvx2; }

double evaluate_metric(const EvidenceGrid& belief, const NodeView& view, int metric) {
  if (metric < 0 || metric >= kMetricCount)
    throw std::out_of_range("evaluate_metric: no metric " + std::to_string(metric));
  return kSingleWalks[static_cast<std::size_t>(metric)](belief, view);
}

}  // namespace explore
