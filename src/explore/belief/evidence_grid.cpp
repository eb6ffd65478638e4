#include "explore/belief.h"
#include "explore/sensor/node_view.h"

#include <stdexcept>

#include <algorithm>

#include "explore/error.h"

namespace explore {

namespace {

/// What a cell of probability p caches: p and its entropy, as floats.
CellBelief cell_belief(double p) { return CellBelief{static_cast<float>(p), static_cast<float>(binary_entropy(p))}; }

}  // namespace

void validate(const BeliefConfig& c, const std::string& prefix) {
  auto open01 = [&](double v, const char* name) {
    if (!(v > 0 && v < 1)) throw InputError(prefix + name + ": must be in (0, 1)");
  };
  open01(c.prior, "prior");
  open01(c.hit, "hit");
  open01(c.miss, "miss");
  open01(c.clamp_min, "clamp_min");
  open01(c.clamp_max, "clamp_max");
  if (c.hit <= 0.5) throw InputError(prefix + "hit: must be above 0.5 (a hit is evidence of occupancy)");
  if (c.miss >= 0.5) throw InputError(prefix + "miss: must be below 0.5 (a pass-through is evidence of free space)");
  if (!(c.clamp_min < c.prior && c.prior < c.clamp_max))
    throw InputError(prefix + "clamp_min/clamp_max: need clamp_min < prior < clamp_max");
  if (!(c.free_below > 0 && c.free_below <= c.occupied_above && c.occupied_above < 1))
    throw InputError(prefix + "free_below/occupied_above: need 0 < free_below <= occupied_above < 1");
  if (c.proximity_depth < 0 || c.proximity_depth > 254)
    throw InputError(prefix + "proximity_depth: must be in [0, 254]");
}

EvidenceGrid::EvidenceGrid(const GridGeometry& geometry, const BeliefConfig& config)
    : geometry_(geometry),
      config_(config),
      l_hit_(static_cast<float>(logit(config.hit))),
      l_miss_(static_cast<float>(logit(config.miss))),
      l_min_(static_cast<float>(logit(config.clamp_min))),
      l_max_(static_cast<float>(logit(config.clamp_max))),
      free_below_(static_cast<float>(config.free_below)),
      occupied_above_(static_cast<float>(config.occupied_above)),
      log_odds_(geometry.size(), static_cast<float>(logit(config.prior))),
      cache_(geometry.size(), cell_belief(config.prior)),
      proximity_(geometry.size(), 0) {}

void EvidenceGrid::update(std::uint32_t cell, float delta) {
  const float l = std::clamp(log_odds_[cell] + delta, l_min_, l_max_);
  log_odds_[cell] = l;
  const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(l)));
  cache_[cell] = cell_belief(p);
}

void EvidenceGrid::set_probability(std::uint32_t cell, double p) {
  ++revision_;
  log_odds_[cell] = static_cast<float>(logit(p));
  cache_[cell] = cell_belief(p);
}

void EvidenceGrid::assign_levels(const std::vector<std::int8_t>& levels, const std::string& what) {
  if (levels.size() != cache_.size())
    throw InputError(what + ": " + std::to_string(levels.size()) + " cells for a grid of " +
                     std::to_string(cache_.size()));
  for (std::size_t i = 0; i < levels.size(); ++i)
    if (levels[i] < -1 || levels[i] > 100)
      throw InputError(what + ": cell " + std::to_string(i) + " is " + std::to_string(levels[i]) + ", not -1 or 0-100");
  // Per level what set_probability stores (index 0: unknown, the prior as the constructor sets it).
  float log_odds[102];
  CellBelief belief[102];
  log_odds[0] = static_cast<float>(logit(config_.prior));
  belief[0] = cell_belief(config_.prior);
  for (int v = 0; v <= 100; ++v) {
    const double p = std::clamp(v / 100.0, config_.clamp_min, config_.clamp_max);
    log_odds[v + 1] = static_cast<float>(logit(p));
    belief[v + 1] = cell_belief(p);
  }
  ++revision_;
  for (std::size_t i = 0; i < levels.size(); ++i) {
    const int k = levels[i] + 1;
    log_odds_[i] = log_odds[k];
    cache_[i] = belief[k];
  }
  std::fill(proximity_.begin(), proximity_.end(), std::uint8_t{0});
}

void EvidenceGrid::assign_contents(const EvidenceGrid& other) {
  if (other.cache_.size() != cache_.size()) throw std::logic_error("EvidenceGrid::assign_contents: another grid size");
  ++revision_;
  std::copy(other.log_odds_.begin(), other.log_odds_.end(), log_odds_.begin());
  std::copy(other.cache_.begin(), other.cache_.end(), cache_.begin());
  std::copy(other.proximity_.begin(), other.proximity_.end(), proximity_.begin());
}

void EvidenceGrid::integrate(const NodeView& view) {
  ++revision_;
  const bool per_ray = config_.per_ray_updates;
  if (!per_ray) {
    const NodeView::MeasuredCells measured = view.measured_cells(cache_.size());
    for (std::uint32_t c : measured.free) update(c, l_miss_);
    for (std::uint32_t c : measured.hit) update(c, l_hit_);
  }
  // One pass along each ray: its updates (per ray), then the proximity weights of the cells behind its
  // hit. A weight is a maximum over rays and an update does not read it, so interleaving the two
  // leaves every value as two separate passes would.
  const int depth = config_.proximity_depth;
  view.cells.visit([&](const auto& rays) {
    for (std::size_t r = 0; r < view.ray_count(); ++r) {
      std::uint32_t c = rays.first(r), i = view.ray_begin(r);
      if (per_ray)
        for (; i < view.free_end(r); c = rays.next(c, ++i)) update(c, l_miss_);
      if (!view.ray_has_hit(r) || (!per_ray && depth == 0)) continue;
      while (i < view.ray_hit[r]) c = rays.next(c, ++i);
      if (per_ray) update(c, l_hit_);
      for (int k = 1; k <= depth && i + 1 < view.ray_end(r); ++k) {
        c = rays.next(c, ++i);
        proximity_[c] = std::max<std::uint8_t>(proximity_[c], static_cast<std::uint8_t>(depth + 1 - k));
      }
    }
  });
}

}  // namespace explore
