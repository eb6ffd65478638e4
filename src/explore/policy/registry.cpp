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

struct Entry {
  std::string name, kind, description;
  Factory make;
};

/// Every policy by name, with its kind (the `kind` of its about(), docs/CONFIG.md) and what it is: one
/// heuristic per registered metric (gain/metric_list.h), then the others.
const std::vector<Entry>& registry() {
  static const std::vector<Entry> r = [] {
    std::vector<Entry> v;
    for (int m = 0; m < kMetricCount; ++m)
      v.push_back({metric_name(m), "heuristic", std::string("information gain ") + metric_name(m) + " - λ · distance",
                   [m](const PolicySettings& s) {
                     return std::make_unique<HeuristicPolicy>(m, s.lambda_for(metric_name(m)));
                   }});
    v.push_back({"frontier_nearest", "baseline", "frontier exploration: the view nearest the closest frontier",
                 [](const PolicySettings& s) { return std::make_unique<FrontierNearestPolicy>(s.frontier); }});
    v.push_back({"frontier_cost", "baseline", "frontier exploration with explore_lite's cost (distance and size)",
                 [](const PolicySettings& s) { return std::make_unique<FrontierCostPolicy>(s.frontier); }});
    v.push_back({"random", "baseline", "a feasible node uniformly at random",
                 [](const PolicySettings&) { return std::make_unique<RandomPolicy>(); }});
    v.push_back({"greedy", "clairvoyant", "the node of highest true gain per step",
                 [](const PolicySettings&) { return std::make_unique<GreedyPolicy>(); }});
    v.push_back({"oracle", "clairvoyant", "the clairvoyant oracle, re-planning after each step",
                 [](const PolicySettings& s) { return std::make_unique<OraclePolicy>(true, s.oracle); }});
    v.push_back({"oracle_open_loop", "clairvoyant", "the clairvoyant oracle's first plan, followed",
                 [](const PolicySettings& s) { return std::make_unique<OraclePolicy>(false, s.oracle); }});
    v.push_back({"oracle_argmax_q", "clairvoyant", "argmax of the true Q of the oracle (a perfect posterior)",
                 [](const PolicySettings& s) { return std::make_unique<OracleArgmaxQPolicy>(s.oracle); }});
    v.push_back(
        {"hallucinating_oracle", "yardstick", "argmax of the oracle's Q averaged over a posterior of worlds",
         [](const PolicySettings& s) { return std::make_unique<HallucinatingOraclePolicy>(s.pool, s.hallucination); }});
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
  for (const Entry& e : registry()) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

}  // namespace

const std::vector<std::string>& builtin_policy_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Entry& e : registry())
      if (in_default_list(e.name)) v.push_back(e.name);
    return v;
  }();
  return names;
}

namespace {

struct Family {
  std::string prefix, argument, kind, description;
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
  for (const Family& f : families()) out += ", or " + f.prefix + f.argument + " for " + f.description;
  return out;
}

}  // namespace

std::vector<PolicyInfo> registered_policies() {
  std::vector<PolicyInfo> out;
  for (const Entry& e : registry()) out.push_back({e.name, e.kind, e.description, in_default_list(e.name)});
  std::lock_guard<std::mutex> lock(families_mutex);
  for (const Family& f : families()) out.push_back({f.prefix + f.argument, f.kind, f.description, false});
  return out;
}

void register_policy_family(const std::string& prefix, const std::string& argument, const std::string& kind,
                            const std::string& description, PolicyFamilyFactory make, PolicyFamilyCheck check) {
  std::lock_guard<std::mutex> lock(families_mutex);
  for (const Family& f : families())
    if (f.prefix == prefix) return;  // registered already
  families().push_back({prefix, argument, kind, description, std::move(make), std::move(check)});
}

void check_policy_name(const std::string& name) {
  Family family;
  if (find_family(name, family)) {
    family.check(name.substr(family.prefix.size()));
    return;
  }
  for (const Entry& e : registry())
    if (e.name == name) return;
  throw InputError("policies: unknown policy '" + name + "' (known: " + known_names() + family_names() + ")");
}

std::unique_ptr<Policy> make_policy(const std::string& name, const PolicySettings& settings) {
  Family family;
  if (find_family(name, family)) return family.make(name.substr(family.prefix.size()), name, settings);
  for (const Entry& e : registry())
    if (e.name == name) return e.make(settings);
  check_policy_name(name);
  return nullptr;  // unreachable: check_policy_name throws
}

}  // namespace explore
