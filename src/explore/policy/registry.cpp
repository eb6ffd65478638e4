// Policy registry: a name maps to a factory. Adding a policy is one class plus one line here; each
// registered information-gain metric brings its heuristic; a family of policies named by a prefix
// (explore:MODEL) registers itself from its own layer.
#include <functional>
#include <map>
#include <mutex>

#include "explore/core/error.h"
#include "explore/policy/frontier.h"
#include "explore/policy/hallucinating_oracle.h"
#include "explore/policy/heuristic.h"
#include "explore/policy/oracle_policy.h"
#include "explore/policy/policy.h"

namespace explore {
namespace {

using Factory = std::function<std::unique_ptr<Policy>(const PolicySettings&)>;

/// Every policy by name: one heuristic per registered metric (gain/metric_list.h), then the others.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> r = [] {
    std::vector<std::pair<std::string, Factory>> v;
    for (int m = 0; m < kMetricCount; ++m)
      v.emplace_back(metric_name(m), [m](const PolicySettings& s) {
        return std::make_unique<HeuristicPolicy>(m, s.lambda_for(metric_name(m)));
      });
    v.emplace_back("frontier_nearest",
                   [](const PolicySettings& s) { return std::make_unique<FrontierNearestPolicy>(s.frontier); });
    v.emplace_back("frontier_cost",
                   [](const PolicySettings& s) { return std::make_unique<FrontierCostPolicy>(s.frontier); });
    v.emplace_back("random", [](const PolicySettings&) { return std::make_unique<RandomPolicy>(); });
    v.emplace_back("greedy", [](const PolicySettings&) { return std::make_unique<GreedyPolicy>(); });
    v.emplace_back("oracle", [](const PolicySettings& s) { return std::make_unique<OraclePolicy>(true, s.oracle); });
    v.emplace_back("oracle_open_loop",
                   [](const PolicySettings& s) { return std::make_unique<OraclePolicy>(false, s.oracle); });
    v.emplace_back("oracle_argmax_q",
                   [](const PolicySettings& s) { return std::make_unique<OracleArgmaxQPolicy>(s.oracle); });
    v.emplace_back("hallucinating_oracle", [](const PolicySettings& s) {
      return std::make_unique<HallucinatingOraclePolicy>(s.pool, s.hallucination);
    });
    return v;
  }();
  return r;
}

/// Registered, but left out of the default `policies` list: yardsticks that cost |A| (oracle_argmax_q)
/// or K × |A| (hallucinating_oracle) oracle roll-outs per decision, and the heuristics of metrics
/// registered with kDefaultPolicy = false.
bool in_default_list(const std::string& name) {
  if (name == "hallucinating_oracle" || name == "oracle_argmax_q") return false;
  Metric m;
  return !parse_metric(name, m) || metric_in_default_policies(static_cast<int>(m));
}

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
      if (in_default_list(n)) v.push_back(n);
    return v;
  }();
  return names;
}

namespace {

struct Family {
  std::string prefix, description;
  PolicyFamilyFactory make;
  PolicyFamilyCheck check;
};

std::mutex families_mutex;
std::vector<Family>& families() {
  static std::vector<Family> f;
  return f;
}

/// The family whose prefix starts `name`, if any (a copy: registration may run on another thread).
bool find_family(const std::string& name, Family& out) {
  std::lock_guard<std::mutex> lock(families_mutex);
  for (const Family& f : families())
    if (name.rfind(f.prefix, 0) == 0) return out = f, true;
  return false;
}

std::string family_names() {
  std::lock_guard<std::mutex> lock(families_mutex);
  std::string out;
  for (const Family& f : families()) out += ", or " + f.prefix + f.description;
  return out;
}

}  // namespace

void register_policy_family(const std::string& prefix, const std::string& description, PolicyFamilyFactory make,
                            PolicyFamilyCheck check) {
  std::lock_guard<std::mutex> lock(families_mutex);
  for (const Family& f : families())
    if (f.prefix == prefix) return;  // registered already
  families().push_back({prefix, description, std::move(make), std::move(check)});
}

void check_policy_name(const std::string& name) {
  Family family;
  if (find_family(name, family)) {
    family.check(name.substr(family.prefix.size()));
    return;
  }
  for (const auto& [n, f] : registry())
    if (n == name) return;
  throw InputError("policies: unknown policy '" + name + "' (known: " + known_names() + family_names() + ")");
}

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicySettings& settings) {
  Family family;
  if (find_family(name, family)) return family.make(name.substr(family.prefix.size()), name, settings);
  for (const auto& [n, f] : registry())
    if (n == name) return f(settings);
  check_policy_name(name);
  return nullptr;  // unreachable: check_policy_name throws
}

}  // namespace explore
