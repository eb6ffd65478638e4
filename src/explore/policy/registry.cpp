// The built-in policies: a name maps to a factory. Adding a policy is one class plus one line here;
// each registered information-gain metric brings its heuristic; a family of policies named by a prefix
// (explore:MODEL) is added to a PolicyRegistry by its own layer.
#include <functional>
#include <map>
#include <stdexcept>

#include "explore/error.h"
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

}  // namespace

const std::vector<std::string>& PolicyRegistry::default_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Entry& e : registry())
      if (in_default_list(e.name)) v.push_back(e.name);
    return v;
  }();
  return names;
}

void PolicyRegistry::add_family(PolicyFamily family) {
  for (const PolicyFamily& f : families_)
    if (f.prefix == family.prefix) throw std::logic_error("PolicyRegistry: family " + f.prefix + " added twice");
  families_.push_back(std::move(family));
}

const PolicyFamily* PolicyRegistry::family_of(const std::string& name) const {
  for (const PolicyFamily& f : families_)
    if (name.rfind(f.prefix, 0) == 0) return &f;
  return nullptr;
}

std::vector<PolicyInfo> PolicyRegistry::policies() const {
  std::vector<PolicyInfo> out;
  for (const Entry& e : registry()) out.push_back({e.name, e.kind, e.description, in_default_list(e.name)});
  for (const PolicyFamily& f : families_) out.push_back({f.prefix + f.argument, f.kind, f.description, false});
  return out;
}

void PolicyRegistry::check(const std::string& name) const {
  if (const PolicyFamily* family = family_of(name)) {
    family->check(name.substr(family->prefix.size()));
    return;
  }
  for (const Entry& e : registry())
    if (e.name == name) return;
  std::string known;
  for (const Entry& e : registry()) known += (known.empty() ? "" : ", ") + e.name;
  for (const PolicyFamily& f : families_) known += ", or " + f.prefix + f.argument + " for " + f.description;
  throw InputError("policies: unknown policy '" + name + "' (known: " + known + ")");
}

std::unique_ptr<Policy> PolicyRegistry::make(const std::string& name, const PolicySettings& settings) const {
  if (const PolicyFamily* family = family_of(name))
    return family->make(name.substr(family->prefix.size()), name, settings);
  for (const Entry& e : registry())
    if (e.name == name) return e.make(settings);
  check(name);
  return nullptr;  // unreachable: check throws
}

}  // namespace explore
