#pragma once
// Information-gain heuristics used greedily (Isler et al. 2016) with a travel-distance penalty.
#include "explore/gain/info_gain.h"
#include "explore/policy/policy.h"

namespace explore {

/// argmax over feasible v of IG(v)/ΣIG − λ·d(v)/Σd, where IG is one metric evaluated on the belief and
/// d(v) the distance from the current node. If every IG is 0 the gain term is 0 (the nearest node wins);
/// ties go to the lowest node index.
class HeuristicPolicy : public Policy {
 public:
  /// `metric`: the GainVector index of a registered metric (gain/metric_list.h).
  HeuristicPolicy(int metric, double lambda) : metric_(metric), lambda_(lambda) {}
  HeuristicPolicy(Metric metric, double lambda) : HeuristicPolicy(static_cast<int>(metric), lambda) {}
  std::string name() const override { return metric_name(metric_); }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override;

 private:
  int metric_;
  double lambda_;
};

/// Uniformly random feasible node.
class RandomPolicy : public Policy {
 public:
  std::string name() const override { return "random"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override {
    return R"({"kind": "baseline", "what": "a feasible node uniformly at random"})";
  }
};

/// Clairvoyant one-step greedy: the node with the largest true marginal coverage (ties: nearest).
class GreedyPolicy : public Policy {
 public:
  std::string name() const override { return "greedy"; }
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  std::string about() const override {
    return R"({"kind": "clairvoyant", "what": "one-step greedy on the true marginal coverage"})";
  }
};

}  // namespace explore
