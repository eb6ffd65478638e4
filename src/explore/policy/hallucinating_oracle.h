#pragma once
// The hallucinating oracle π_OR^bel of the paper's analysis (Choudhury et al. 2017, Sec. IV):
// argmax_a E_{φ ~ P(φ | ψ)} Q^{π_OR}_{T−t+1}(s, φ, a). The posterior is approximated by a pool of K
// prior worlds, either reweighted by the likelihood of every ray recorded so far (importance-sampled
// QMDP) or completed: each prior world with the cells the robot observed set to what it observed
// (hallucinating_oracle.posterior). It never reads the true world: only the recorded measurements and
// the node geometry.
#include <limits>
#include <memory>
#include <vector>

#include "explore/oracle/oracle.h"
#include "explore/policy/policy.h"
#include "explore/sensor/sensor.h"
#include "explore/grid.h"

namespace explore {

/// The prior: K worlds per world geometry of an evaluation (a generator's worlds share one geometry;
/// each imported map has its own), drawn from the training distribution with seeds of their own.
/// Built once per evaluation (eval/prior_pool.h) and shared read-only by every episode.
struct HallucinationPool {
  SensorConfig sensor;  ///< what the pool worlds are seen with at an instance's nodes (the eval's sensor)
  OracleConfig oracle;  ///< the roll-out of Q^{π_OR}: the one the training labels use (train.oracle_replan)
  struct Group {
    GridGeometry geometry;
    std::vector<std::shared_ptr<const World>> worlds;  ///< φ_1 .. φ_K, in seed order
  };
  std::vector<Group> groups;

  /// The pool worlds laid in `geometry`'s frame; throws std::logic_error if the pool has none.
  const std::vector<std::shared_ptr<const World>>& worlds_for(const GridGeometry& geometry) const;
};

/// Log-likelihood of the rays a view recorded, under a world: every cell crossed before the ray's end
/// counts log(1 − ε) if the world has no object there and log ε if it has; the hit cell (when the ray
/// ended on an object) the other way round. A ray that ran to maximum range has no hit cell. Rays are
/// independent and cells crossed by several rays count once per ray. Cost: O(cells of the view).
double ray_log_likelihood(const NodeView& recorded, const World& world, double epsilon);

/// The same over the view's unique measured cells (NodeView::measured_cells): each cell counts once,
/// a cell both crossed and hit as hit. Cost: O(cells of the view) and one pass over its cell range.
double view_log_likelihood(const NodeView& recorded, const World& world, double epsilon);

/// Normalised weights from log-weights (softmax, largest first subtracted so nothing underflows to a
/// NaN) and their effective sample size 1 / Σ w².
std::vector<double> normalised_weights(const std::vector<double>& log_weights, double* effective_sample_size);

class HallucinatingOraclePolicy : public Policy {
 public:
  /// The clamp of the posterior's predicted occupancy in its log loss: a sample set that agrees on a
  /// cell says so with probability 1, and a wrong certainty costs −log(1e-3) ≈ 6.9 nats, not infinity.
  static constexpr double kMinPredicted = 1e-3;
  HallucinatingOraclePolicy(std::shared_ptr<const HallucinationPool> pool, const HallucinationSettings& settings);
  std::string name() const override { return "hallucinating_oracle"; }
  /// The first call lays the pool worlds on the instance's nodes (K instances' coverage, O(K · |A|)
  /// views). Each call adds the newly recorded views (reweight: their likelihoods; composite: their
  /// cells written into every composite world, then the views of the nodes within sensor range of a
  /// changed cell cast again there), then values every feasible action in every weighted world with one
  /// oracle roll-out: O(K · |A_feas|) roll-outs. Ties go to the lowest node index.
  int select(const Episode& episode, const std::vector<int>& feasible, Rng& rng) override;
  /// Per decision: "ess" (effective sample size of the posterior), "worlds_valued" (how many pool
  /// worlds the decision's value averaged over: those with a weight above 0 in double precision, at
  /// most top_k), and the posterior measured against the truth after the choice (it never feeds back):
  /// over the cells the path has not observed and the true world holds (not outside), the predicted
  /// occupancy p = Σ_k w_k [φ_k has an object there] scored by "posterior_log_loss" (mean −log of the
  /// probability given to the true state, p clamped to [kMinPredicted, 1 − kMinPredicted]) and
  /// "posterior_accuracy" (share of cells where p > 0.5 matches the truth).
  std::vector<std::pair<std::string, std::vector<double>>> diagnostics() const override;
  std::string about() const override;
  /// Brings the posterior up to date with the episode's path (laying the pool first if needed): what
  /// select does before valuing the actions; public so that its cost can be measured alone.
  void observe(const Episode& episode);

  /// Posterior weights of the pool worlds at the last decision (pool order; 0 for a pool world in
  /// which no node sees any object, which cannot define a reward). ε keeps every log-weight finite, but
  /// a world more than about 745 nats (log-likelihood) behind the best underflows to 0 in double. Equal
  /// with the composite posterior.
  const std::vector<double>& weights() const { return weights_; }
  /// Unnormalised log posterior of the pool worlds (−inf only for the unusable ones above).
  const std::vector<double>& log_weights() const { return log_weights_; }
  /// The weighted mean Q of each feasible action at the last decision, in `feasible` order.
  const std::vector<double>& values() const { return values_; }
  /// The world the policy plans in for pool world k: with the composite posterior the prior world
  /// completed by the observations so far, otherwise the prior world itself (null before the first
  /// decision).
  std::shared_ptr<const World> sample(std::size_t k) const;

 private:
  void lay_pool(const ProblemInstance& instance);
  /// Appends the posterior's log loss and accuracy on the cells not yet observed (diagnostics()).
  void measure_posterior(const Episode& episode, const std::vector<std::size_t>& chosen, double mass);
  void absorb_measurements(const Episode& episode);
  /// Composite posterior: writes the newly recorded views' cells into every composite world, casts the
  /// views that may have changed again and recounts each changed world's coverage.
  void complete_worlds(const Episode& episode);
  bool usable(std::size_t k) const { return worlds_[k] && log_weights_[k] > -std::numeric_limits<double>::infinity(); }

  std::shared_ptr<const HallucinationPool> pool_;
  HallucinationSettings settings_;
  /// Per pool world: its coverage at these nodes (reweight: null when unusable; composite: the
  /// coverage of the composite world, unusable while no node sees an object there).
  std::vector<std::unique_ptr<ProblemInstance>> worlds_;
  std::vector<std::vector<std::uint8_t>> covered_;  ///< per pool world: objects the path has covered
  // Composite posterior only: per pool world its completed copy, and per node the cells its view hits
  // there; per node the box of cells its sensor can reach (a changed cell outside it cannot change
  // the view).
  std::vector<std::shared_ptr<World>> composite_;
  std::vector<std::vector<std::vector<std::uint32_t>>> hit_cells_;
  std::vector<CellBox> reach_boxes_;
  std::vector<double> log_weights_, weights_, values_;
  std::size_t absorbed_ = 0;  ///< path nodes whose measurements are in the posterior
  std::size_t measured_ = 0;  ///< path nodes whose cells are in observed_
  std::vector<double> ess_, worlds_valued_, log_loss_, accuracy_;
  std::vector<std::uint8_t> observed_;  ///< per cell: measured by a view of the path
};

}  // namespace explore
