// Policy registry: a name maps to a factory. Adding a policy is one class plus one line here.
#include <functional>
#include <map>

#include "explore/core/error.h"
#include "explore/policy/hallucinating_oracle.h"
#include "explore/policy/heuristic.h"
#include "explore/policy/learned_policy.h"
#include "explore/policy/oracle_policy.h"
#include "explore/policy/policy.h"

namespace explore {
namespace {

using Factory = std::function<std::unique_ptr<Policy>(const PolicySettings&)>;

std::unique_ptr<Policy> heuristic(Metric m, const PolicySettings& s) {
  return std::make_unique<HeuristicPolicy>(m, s.lambda);
}

const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> r = {
      {"average_entropy", [](const PolicySettings& s) { return heuristic(Metric::AverageEntropy, s); }},
      {"occlusion_aware", [](const PolicySettings& s) { return heuristic(Metric::OcclusionAware, s); }},
      {"unobserved_voxel", [](const PolicySettings& s) { return heuristic(Metric::UnobservedVoxel, s); }},
      {"rear_side_voxel", [](const PolicySettings& s) { return heuristic(Metric::RearSideVoxel, s); }},
      {"rear_side_entropy", [](const PolicySettings& s) { return heuristic(Metric::RearSideEntropy, s); }},
      {"proximity_count", [](const PolicySettings& s) { return heuristic(Metric::ProximityCount, s); }},
      {"random", [](const PolicySettings&) { return std::make_unique<RandomPolicy>(); }},
      {"greedy", [](const PolicySettings&) { return std::make_unique<GreedyPolicy>(); }},
      {"oracle", [](const PolicySettings&) { return std::make_unique<OraclePolicy>(true); }},
      {"oracle_open_loop", [](const PolicySettings&) { return std::make_unique<OraclePolicy>(false); }},
      {"hallucinating_oracle",
       [](const PolicySettings& s) { return std::make_unique<HallucinatingOraclePolicy>(s.pool, s.hallucination); }},
  };
  return r;
}

/// Registered, but left out of the default `policies` list: K × |A| oracle roll-outs per decision.
bool costly(const std::string& name) { return name == "hallucinating_oracle"; }

std::string known_names() {
  std::string out;
  for (const auto& [n, f] : registry()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

const std::vector<std::string>& builtin_policy_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& [n, f] : registry())
      if (!costly(n)) v.push_back(n);
    return v;
  }();
  return names;
}

constexpr const char* kLearnedPrefix = "explore:";

bool is_learned(const std::string& name) { return name.rfind(kLearnedPrefix, 0) == 0; }

void check_policy_name(const std::string& name) {
  if (is_learned(name)) {
    if (name.size() == std::string(kLearnedPrefix).size())
      throw InputError("policies: 'explore:' must be followed by a model file path");
    QModel::load_shared(name.substr(std::string(kLearnedPrefix).size()));  // throws InputError if unusable
    return;
  }
  for (const auto& [n, f] : registry())
    if (n == name) return;
  throw InputError("policies: unknown policy '" + name + "' (known: " + known_names() +
                   ", or explore:MODEL_FILE for a learned policy)");
}

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicySettings& settings) {
  if (is_learned(name))
    return std::make_unique<LearnedPolicy>(QModel::load_shared(name.substr(std::string(kLearnedPrefix).size())), name);
  for (const auto& [n, f] : registry())
    if (n == name) return f(settings);
  check_policy_name(name);
  return nullptr;  // unreachable: check_policy_name throws
}

}  // namespace explore
