#include "explore/policy/hallucinating_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "explore/error.h"
#include "explore/core/parallel.h"
#include "explore/episode/episode.h"

namespace explore {

const char* posterior_name(Posterior posterior) { return posterior == Posterior::Composite ? "composite" : "reweight"; }

bool parse_posterior(const std::string& name, Posterior& out) {
  for (Posterior p : {Posterior::Reweight, Posterior::Composite})
    if (name == posterior_name(p)) return out = p, true;
  return false;
}

std::string HallucinatingOraclePolicy::about() const {
  nlohmann::json j{{"kind", "yardstick"},
                   {"what", "argmax of the oracle's Q averaged over a posterior of prior worlds"},
                   {"posterior", posterior_name(settings_.posterior)},
                   {"pool_size", settings_.pool_size},
                   {"top_k", settings_.top_k}};
  if (settings_.posterior == Posterior::Reweight) {
    j["epsilon"] = settings_.epsilon;
    j["likelihood"] = settings_.unique_cells ? "unique_cells" : "per_ray";
    j["temperature"] = settings_.temperature;
  }
  if (pool_)
    j["planner"] = {{"exponents", pool_->oracle.exponents},
                    {"local_search", local_search_name(pool_->oracle.local_search)},
                    {"replan", pool_->oracle.replan}};
  return j.dump();
}

const std::vector<std::shared_ptr<const World>>& HallucinationPool::worlds_for(const GridGeometry& g) const {
  for (const auto& group : groups)
    if (group.geometry.same_placement(g)) return group.worlds;
  throw std::logic_error("hallucinating_oracle: the prior pool has no worlds for this world's grid");
}

double ray_log_likelihood(const NodeView& view, const World& world, double epsilon) {
  const double agree = std::log1p(-epsilon), disagree = std::log(epsilon);
  std::size_t disagreements = 0, cells = 0;
  view.for_each_measured([&](std::uint32_t c) { disagreements += world.cells[c] == CellState::Occupied, ++cells; },
                         [&](std::uint32_t c) { disagreements += world.cells[c] != CellState::Occupied, ++cells; });
  return static_cast<double>(cells - disagreements) * agree + static_cast<double>(disagreements) * disagree;
}

double view_log_likelihood(const NodeView& view, const World& world, double epsilon) {
  const double agree = std::log1p(-epsilon), disagree = std::log(epsilon);
  const NodeView::MeasuredCells cells = view.measured_cells(world.cells.size());
  std::size_t disagreements = 0;
  for (std::uint32_t c : cells.free) disagreements += world.cells[c] == CellState::Occupied;
  for (std::uint32_t c : cells.hit) disagreements += world.cells[c] != CellState::Occupied;
  const std::size_t total = cells.free.size() + cells.hit.size();
  return static_cast<double>(total - disagreements) * agree + static_cast<double>(disagreements) * disagree;
}

std::vector<double> normalised_weights(const std::vector<double>& log_weights, double* ess) {
  double top = -std::numeric_limits<double>::infinity();
  for (double l : log_weights) top = std::max(top, l);
  std::vector<double> w(log_weights.size(), 0.0);
  double sum = 0;
  for (std::size_t k = 0; k < w.size(); ++k)
    if (std::isfinite(log_weights[k])) sum += w[k] = std::exp(log_weights[k] - top);
  double squares = 0;
  for (double& x : w) {
    x /= sum;
    squares += x * x;
  }
  if (ess) *ess = squares > 0 ? 1.0 / squares : 0.0;
  return w;
}

HallucinatingOraclePolicy::HallucinatingOraclePolicy(std::shared_ptr<const HallucinationPool> pool,
                                                     const HallucinationSettings& settings)
    : pool_(std::move(pool)), settings_(settings) {
  settings_.threads = resolve_threads(settings.threads);
  if (!pool_) throw std::logic_error("hallucinating_oracle: built without a prior pool");
}

std::shared_ptr<const World> HallucinatingOraclePolicy::sample(std::size_t k) const {
  if (worlds_.empty()) return nullptr;
  if (!composite_.empty()) return composite_[k];
  return worlds_[k] ? worlds_[k]->world : nullptr;
}

namespace {

/// The cells within `reach` metres of `pose`, as a box (what any ray of a sensor of that range can touch).
CellBox reach_box(const GridGeometry& g, const Pose& pose, double reach) {
  const int r = static_cast<int>(std::ceil(reach / g.resolution)) + 1, rz = g.volumetric() ? r : 0;
  const int cx = static_cast<int>(std::floor(g.to_grid_x(pose.x))),
            cy = static_cast<int>(std::floor(g.to_grid_y(pose.y)));
  const int cz = g.volumetric() ? static_cast<int>(std::floor(g.to_grid_z(pose.z))) : 0;
  CellBox box;
  box.lo[0] = cx - r, box.lo[1] = cy - r, box.lo[2] = cz - rz;
  box.hi[0] = cx + r, box.hi[1] = cy + r, box.hi[2] = cz + rz;
  return box;
}

}  // namespace

void HallucinatingOraclePolicy::lay_pool(const ProblemInstance& instance) {
  const auto& worlds = pool_->worlds_for(instance.world->geometry);
  const bool composite = settings_.posterior == Posterior::Composite;
  worlds_.resize(worlds.size());
  log_weights_.assign(worlds.size(), -std::numeric_limits<double>::infinity());
  if (composite) {
    composite_.resize(worlds.size());
    hit_cells_.assign(worlds.size(), {});
    const double reach =
        pool_->sensor.kind == SensorKind::Laser ? pool_->sensor.laser.range : pool_->sensor.camera.max_range;
    reach_boxes_.clear();
    for (const Pose& p : instance.nodes) reach_boxes_.push_back(reach_box(instance.world->geometry, p, reach));
  }
  parallel_for(worlds.size(), settings_.threads, [&](std::size_t k) {
    if (composite) {
      // A copy to complete; its instance keeps the same nodes and distances throughout the episode.
      composite_[k] = std::make_shared<World>(*worlds[k]);
      worlds_[k] = std::make_unique<ProblemInstance>();
      ProblemInstance& w = *worlds_[k];
      w.world = composite_[k], w.nodes = instance.nodes, w.label = worlds[k]->source, w.distances = instance.distances;
      for (const Pose& p : instance.nodes) hit_cells_[k].push_back(node_hit_cells(*composite_[k], p, pool_->sensor));
      try {
        recount_coverage(w, hit_cells_[k]);
        log_weights_[k] = 0.0;
      } catch (const InputError&) {
      }
      return;
    }
    try {
      // The same nodes, hence the same distances; only coverage is needed of a hallucinated world.
      worlds_[k] = std::make_unique<ProblemInstance>(
          build_coverage_instance(worlds[k], instance.nodes, pool_->sensor, worlds[k]->source, instance.distances));
      log_weights_[k] = 0.0;  // the prior: every pool world equally likely
    } catch (const InputError&) {
      worlds_[k] = nullptr;  // no node sees an object in this world: F(V) = 0 defines no reward
    }
  });
  covered_.assign(worlds.size(), {});
  for (std::size_t k = 0; k < worlds.size(); ++k)
    if (usable(k)) covered_[k].assign(worlds_[k]->object_count(), 0);
}

void HallucinatingOraclePolicy::complete_worlds(const Episode& ep) {
  const std::size_t first = absorbed_;
  absorbed_ = ep.path.size();
  if (first == absorbed_) return;
  const GridGeometry& g = ep.instance.world->geometry;
  parallel_for(composite_.size(), settings_.threads, [&](std::size_t k) {
    World& w = *composite_[k];
    CellBox changed;
    for (std::size_t i = first; i < ep.path.size(); ++i)
      ep.instance.views[static_cast<std::size_t>(ep.path[i])].for_each_measured(
          [&](std::uint32_t c) {
            if (w.cells[c] != CellState::Free) w.cells[c] = CellState::Free, changed.add(g, c);
          },
          [&](std::uint32_t c) {
            if (w.cells[c] != CellState::Occupied) w.cells[c] = CellState::Occupied, changed.add(g, c);
          });
    if (!changed.empty()) {
      // A view changes only where one of its rays touched a changed cell, all of which lie in reach.
      for (std::size_t n = 0; n < reach_boxes_.size(); ++n)
        if (reach_boxes_[n].overlaps(changed))
          hit_cells_[k][n] = node_hit_cells(w, ep.instance.nodes[n], pool_->sensor);
      try {
        recount_coverage(*worlds_[k], hit_cells_[k]);
        log_weights_[k] = 0.0;
      } catch (const InputError&) {
        log_weights_[k] = -std::numeric_limits<double>::infinity();
      }
    }
    // What the path has covered in the composite world (its object ids change with every recount).
    if (!usable(k)) return;
    covered_[k].assign(worlds_[k]->object_count(), 0);
    for (int node : ep.path)
      for (std::uint32_t id : worlds_[k]->object_hits[static_cast<std::size_t>(node)]) covered_[k][id] = 1;
  });
}

void HallucinatingOraclePolicy::absorb_measurements(const Episode& ep) {
  if (settings_.posterior == Posterior::Composite) return complete_worlds(ep);
  const auto& worlds = pool_->worlds_for(ep.instance.world->geometry);
  for (; absorbed_ < ep.path.size(); ++absorbed_) {
    const int node = ep.path[absorbed_];
    const NodeView& recorded = ep.instance.views[node];
    std::vector<double> delta(worlds.size(), 0.0);
    parallel_for(worlds.size(), settings_.threads, [&](std::size_t k) {
      if (!worlds_[k]) return;
      const double l = settings_.unique_cells ? view_log_likelihood(recorded, *worlds[k], settings_.epsilon)
                                              : ray_log_likelihood(recorded, *worlds[k], settings_.epsilon);
      delta[k] = settings_.temperature == 1.0 ? l : l / settings_.temperature;
    });
    for (std::size_t k = 0; k < worlds.size(); ++k) {
      if (!worlds_[k]) continue;
      log_weights_[k] += delta[k];
      for (std::uint32_t id : worlds_[k]->object_hits[node]) covered_[k][id] = 1;  // what the path covers in φ_k
    }
  }
}

void HallucinatingOraclePolicy::observe(const Episode& ep) {
  if (worlds_.empty()) lay_pool(ep.instance);
  absorb_measurements(ep);
}

int HallucinatingOraclePolicy::select(const Episode& ep, const std::vector<int>& feasible, Rng&) {
  observe(ep);
  if (std::none_of(log_weights_.begin(), log_weights_.end(), [](double l) { return std::isfinite(l); }))
    throw InputError(
        "hallucinating_oracle: no prior world (completed by the observations, with composite) has an "
        "object that these nodes see (" +
        ep.instance.label + ")");
  double ess = 0;
  weights_ = normalised_weights(log_weights_, &ess);
  // The worlds to average over: all, or the top_k by weight (ties to the lower pool index), renormalised.
  // A world whose weight is exactly 0 in double precision (about 745 nats behind the best) would add
  // exactly 0 to every value: it is not rolled out, and the values are the same bit for bit.
  std::vector<std::size_t> chosen;
  for (std::size_t k = 0; k < worlds_.size(); ++k)
    if (usable(k) && weights_[k] > 0.0) chosen.push_back(k);
  if (settings_.top_k > 0 && chosen.size() > static_cast<std::size_t>(settings_.top_k)) {
    std::stable_sort(chosen.begin(), chosen.end(),
                     [&](std::size_t a, std::size_t b) { return weights_[a] > weights_[b]; });
    chosen.resize(static_cast<std::size_t>(settings_.top_k));
    std::sort(chosen.begin(), chosen.end());
  }
  double mass = 0;
  for (std::size_t k : chosen) mass += weights_[k];
  ess_.push_back(ess);
  worlds_valued_.push_back(static_cast<double>(chosen.size()));

  // Q^{π_OR}(s, φ_k, a) for every (chosen world, feasible action): independent roll-outs, each writing
  // its own slot, summed below in a fixed order (the same value on any thread count).
  const std::size_t na = feasible.size();
  std::vector<double> q(chosen.size() * na);
  const int steps_left = ep.config.horizon - ep.step;
  parallel_for(q.size(), settings_.threads, [&](std::size_t i) {
    const ProblemInstance& world = *worlds_[chosen[i / na]];
    const std::size_t gain = oracle_q_gain(world, covered_[chosen[i / na]], ep.visited, ep.current(), ep.config.budget,
                                           ep.cost, steps_left, feasible[i % na], pool_->oracle);
    q[i] = static_cast<double>(gain) / static_cast<double>(world.coverable);
  });
  values_.assign(na, 0.0);
  for (std::size_t c = 0; c < chosen.size(); ++c)
    for (std::size_t j = 0; j < na; ++j) values_[j] += weights_[chosen[c]] / mass * q[c * na + j];
  std::size_t best = 0;
  for (std::size_t j = 1; j < na; ++j)
    if (values_[j] > values_[best]) best = j;
  last_scores_ = values_;
  measure_posterior(ep, chosen, mass);
  return feasible[best];
}

void HallucinatingOraclePolicy::measure_posterior(const Episode& ep, const std::vector<std::size_t>& chosen,
                                                  double mass) {
  const World& truth = *ep.instance.world;
  observed_.resize(truth.cells.size(), 0);
  for (std::size_t i = measured_; i < ep.path.size(); ++i)
    ep.instance.views[static_cast<std::size_t>(ep.path[i])].for_each_measured(
        [&](std::uint32_t c) { observed_[c] = 1; }, [&](std::uint32_t c) { observed_[c] = 1; });
  measured_ = ep.path.size();
  std::vector<const World*> samples;
  std::vector<double> weights;
  for (std::size_t k : chosen) samples.push_back(sample(k).get()), weights.push_back(weights_[k] / mass);
  double loss = 0;
  std::size_t cells = 0, right = 0;
  for (std::size_t c = 0; c < truth.cells.size(); ++c) {
    if (observed_[c] || truth.cells[c] == CellState::Outside) continue;
    double p = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) p += weights[i] * (samples[i]->cells[c] == CellState::Occupied);
    const bool occupied = truth.cells[c] == CellState::Occupied;
    p = std::clamp(p, kMinPredicted, 1.0 - kMinPredicted);
    loss -= std::log(occupied ? p : 1.0 - p);
    right += (p > 0.5) == occupied;
    ++cells;
  }
  log_loss_.push_back(cells ? loss / static_cast<double>(cells) : 0.0);
  accuracy_.push_back(cells ? static_cast<double>(right) / static_cast<double>(cells) : 1.0);
}

std::vector<std::pair<std::string, std::vector<double>>> HallucinatingOraclePolicy::diagnostics() const {
  return {{"ess", ess_},
          {"worlds_valued", worlds_valued_},
          {"posterior_log_loss", log_loss_},
          {"posterior_accuracy", accuracy_}};
}

}  // namespace explore
