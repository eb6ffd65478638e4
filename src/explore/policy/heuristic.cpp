#include "explore/policy/heuristic.h"

#include <nlohmann/json.hpp>
#include <vector>

namespace explore {

std::string HeuristicPolicy::about() const {
  return nlohmann::json{{"kind", "heuristic"}, {"metric", metric_name(metric_)}, {"lambda", lambda_}}.dump();
}

int HeuristicPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  std::vector<double> gain(feasible.size()), dist(feasible.size());
  double gain_sum = 0, dist_sum = 0;
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    gain[i] = ep.gain(feasible[i], metric_);
    dist[i] = ep.travel_cost(feasible[i]);
    gain_sum += gain[i];
    dist_sum += dist[i];
  }
  std::size_t best = 0;
  double best_score = -1e300;
  last_scores_.resize(feasible.size());
  for (std::size_t i = 0; i < feasible.size(); ++i) {
    const double score =
        (gain_sum > 0 ? gain[i] / gain_sum : 0.0) - lambda_ * (dist_sum > 0 ? dist[i] / dist_sum : 0.0);
    last_scores_[i] = score;
    if (score > best_score) best_score = score, best = i;
  }
  return feasible[best];
}

int RandomPolicy::select(const Episode&, const std::vector<int>& feasible, Rng& rng) {
  return feasible[rng.index(feasible.size())];
}

int GreedyPolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  int best = feasible.front();
  std::size_t best_gain = 0;
  double best_dist = 1e300;
  for (int a : feasible) {
    const std::size_t g = ep.coverage.marginal(a);
    const double d = ep.travel_cost(a);
    if (g > best_gain || (g == best_gain && d < best_dist)) best = a, best_gain = g, best_dist = d;
  }
  return best;
}

}  // namespace explore
