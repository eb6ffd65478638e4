// One data point of ExpLOre (Algorithm 1): a mixture roll-in to a sampled time step, exploratory
// actions, and their Q labels from the oracle's (or the learner's) roll-out.
#include <algorithm>
#include <cmath>

#include "explore/core/rng.h"
#include "explore/learn/learned_policy.h"
#include "explore/learn/trainer.h"
#include "explore/policy/heuristic.h"
#include "explore/policy/oracle_policy.h"

namespace explore {

double mixture_beta(const TrainConfig& train, int iteration) { return std::pow(1.0 - train.alpha, iteration - 1); }

double oracle_q_label(const Episode& ep, int a, const OracleConfig& oracle) {
  if (ep.config.travel_known == TravelKnown::Belief) {
    // The step to `a` is priced as the robot would spend it: driven on its belief, with the detours at
    // walls it has not seen, or nothing at all if it is stranded on the way. The clairvoyant teacher
    // then plans the rest from where the robot really is, with what is really left of the budget.
    Episode next(ep);
    const double reward = next.apply(a);
    if (next.stranded || next.step >= next.config.horizon) return reward;
    const std::size_t rest =
        oracle_rollout_gain(ep.instance, next.coverage.covered(), next.visited, next.current(), next.config.budget,
                            next.cost, next.config.horizon - next.step, oracle);
    return reward + static_cast<double>(rest) / static_cast<double>(ep.instance.coverable);
  }
  const std::size_t gain = oracle_q_gain(ep.instance, ep.coverage.covered(), ep.visited, ep.current(), ep.config.budget,
                                         ep.cost, ep.config.horizon - ep.step, a, oracle);
  return static_cast<double>(gain) / static_cast<double>(ep.instance.coverable);
}

double policy_q_label(const Episode& ep, int a, Policy& policy, std::uint64_t seed) {
  // Replay the state into a fresh episode (cheap next to the roll-out), then continue with the policy.
  Episode replay(ep.instance, ep.config);
  for (std::size_t k = 1; k < ep.path.size(); ++k) replay.apply(ep.path[k]);
  double total = replay.apply(a);
  Rng rng(seed);
  while (replay.step < ep.config.horizon) {
    const auto feasible = replay.feasible_actions();
    if (feasible.empty()) break;
    total += replay.apply(policy.select(replay, feasible, rng));
  }
  return total;
}

std::vector<DataPoint> collect_data_point(const TrainContext& ctx, int iteration, int index,
                                          const std::shared_ptr<const QModel>& learner) {
  const TrainContext& e = ctx;
  Rng rng(derive_seed(e.seed, "datapoint", {static_cast<std::uint64_t>(iteration), static_cast<std::uint64_t>(index)}));
  const int T = e.episode.horizon;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const ProblemInstance& inst = ctx.train_instances[rng.index(ctx.train_instances.size())];
    const int t = static_cast<int>(rng.integer(1, T));
    const bool oracle_rollin = rng.uniform() < mixture_beta(ctx.train, iteration);
    std::unique_ptr<Policy> rollin;
    if (oracle_rollin)
      rollin = std::make_unique<OraclePolicy>(ctx.train.oracle.replan);
    else if (learner)
      rollin = std::make_unique<LearnedPolicy>(learner, "learner");
    else
      rollin = std::make_unique<RandomPolicy>();
    Episode ep(inst, e.episode);
    bool stuck = false;
    while (ep.step < t - 1) {
      const auto feasible = ep.feasible_actions();
      if (feasible.empty()) {
        stuck = true;
        break;
      }
      ep.apply(rollin->select(ep, feasible, rng));
    }
    const auto feasible = stuck ? std::vector<int>{} : ep.feasible_actions();
    if (feasible.empty()) continue;  // this draw reached no decision; draw again (deterministically)
    const std::vector<FeatureVector> features = compute_features(ep, feasible, ctx.train.features);
    std::vector<std::size_t> chosen;
    if (ctx.train.query_all_actions) {
      for (std::size_t i = 0; i < feasible.size(); ++i) chosen.push_back(i);
    } else {
      // k distinct actions by a partial Fisher-Yates shuffle (k = 1: one uniformly random action).
      std::vector<std::size_t> order(feasible.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(ctx.train.actions_per_state), order.size());
      for (std::size_t i = 0; i < k; ++i) {
        std::swap(order[i], order[i + rng.index(order.size() - i)]);
        chosen.push_back(order[i]);
      }
    }
    const std::string& who = ctx.train.rollout;
    const bool learner_rollout =
        learner && (who == "learner" || (who == "mixture" && rng.uniform() >= mixture_beta(ctx.train, iteration)));
    std::vector<DataPoint> out;
    for (std::size_t i : chosen) {
      const int a = feasible[i];
      DataPoint d;
      d.features = features[i];
      if (learner_rollout) {
        LearnedPolicy rollout(learner, "learner");
        d.q = static_cast<float>(policy_q_label(ep, a, rollout, rng.next()));
      } else {
        d.q = static_cast<float>(oracle_q_label(ep, a, ctx.train.oracle));
      }
      d.iteration = static_cast<std::uint32_t>(iteration);
      d.state = static_cast<std::uint32_t>(index);
      out.push_back(d);
    }
    if (ctx.train.label == "advantage") {
      double mean = 0;
      for (const auto& d : out) mean += d.q;
      mean /= static_cast<double>(out.size());
      for (auto& d : out) d.q = static_cast<float>(d.q - mean);
    }
    return out;
  }
  return {};
}

}  // namespace explore
