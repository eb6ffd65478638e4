#pragma once
// ExpLOre (Algorithm 1 of Choudhury et al. 2017): imitation of the clairvoyant oracle by aggregating
// Q-value data under a mixture roll-in, training a regressor Q̂ per iteration. Today's defaults
// (docs/LEARNING.md, "Choosing the defaults"): every feasible action of a sampled state labelled with
// the open-loop oracle's Q, regressed as a per-state advantage by XGBoost boosted trees (100 rounds).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "explore/core/stats.h"
#include "explore/episode/episode.h"
#include "explore/episode/instance.h"
#include "explore/learn/features.h"
#include "explore/learn/q_model.h"
#include "explore/learn/training_files.h"
#include "explore/oracle/oracle.h"

namespace explore {

struct TrainConfig {
  int iterations = 100;            ///< N
  int points_per_iteration = 100;  ///< m
  double alpha = 0.3;              ///< β_i = (1 − α)^{i−1}: probability that an episode rolls in with the oracle
  int worlds = 10;                 ///< training worlds (seeds distinct from evaluation worlds)
  int node_sets = 10;              ///< random node sets per training world
  int validation_worlds = 6;       ///< held-out worlds for choosing the best π̂_i
  int validation_node_sets = 5;
  /// Label every feasible action at each sampled state (the paper's remark; the default because it
  /// was the variant that beat the heuristics, docs/LEARNING.md) instead of actions_per_state of them.
  bool query_all_actions = true;
  int actions_per_state = 1;  ///< otherwise: distinct random feasible actions labelled per sampled state
  /// Regression target: "q" (Q^{π_OR} itself, the paper's) or "advantage" (Q minus the mean Q of the
  /// actions labelled at the same state; needs several actions per state). The argmax is the same for a
  /// perfect regressor; centring removes the state-dependent part that dominates the variance of Q.
  std::string label = "advantage";
  bool online = false;  ///< train π̂_{i+1} on the newest iteration's data only (no aggregation)
  /// If > 0 and the training set is larger, each iteration fits Q̂ on a seeded uniform subsample of this
  /// many points of the aggregate (all iterations stay equally likely), bounding the fit time.
  int max_train_points = 50000;
  /// What max_train_points subsamples: "rows" (a seeded uniform subsample of the rows) or "states"
  /// (whole states in a seeded random order until the cap is reached, each with all its labelled
  /// actions: a state then keeps every comparison that a ranking objective learns from).
  std::string subsample = "rows";
  /// The returned model (model.bin) is the iteration whose validation mean, averaged with the
  /// selection_window − 1 iterations before it, is the highest: 1 takes the single best validation mean,
  /// larger windows trade a little recency for less of the selection noise of one validation set.
  int selection_window = 1;
  RegressorConfig regressor;  ///< the learner of Q̂ (train.regressor, train.forest.*, train.boost.*)
  /// The features Q̂ sees (train.features, by name; learn/features.h). The others are held at 0.
  FeatureMask features = FeatureMask::legacy16();
  /// How roll-outs for Q labels run: following the first GCB plan (replan = false, the default: one
  /// plan per label, and what a clairvoyant oracle that executes its plan collects) or re-planning.
  OracleConfig oracle = open_loop_oracle();
  /// Who rolls out after the exploratory action to form the label: "oracle" (the paper: Q^{π_OR}),
  /// "learner" (the current π̂_i: approximate policy iteration, LOLS's learned roll-out; the label then
  /// values what the robot itself will make of the information), or "mixture" (oracle with probability
  /// β_i per data point, else the learner). Without a learner yet (iteration 1) the oracle rolls out.
  std::string rollout = "oracle";
};

/// Everything a worker needs, read-only: configuration, seed and the instances. A data point is a pure
/// function of (context, iteration, index, roll-in learner), so units can run on any thread or machine.
/// Built from an experiment configuration by make_train_context (experiment/instances.h).
struct TrainContext {
  std::uint64_t seed = 1;  ///< the master seed (data points, subsamples, regressor fits, validation episodes)
  EpisodeConfig episode;   ///< budget, horizon, belief
  int threads = 0;         ///< 0 = all cores
  TrainConfig train;
  std::vector<ProblemInstance> train_instances;
  std::vector<ProblemInstance> validation_instances;
};

/// β_i for 1-based iteration i.
double mixture_beta(const TrainConfig& train, int iteration);

/// Q^{π_OR}_{T−t+1}(s, φ, a) for the episode's current state s and feasible action a: the reward of a
/// plus what the oracle's roll-out from s ∪ a to the horizon covers, normalised by F(V). With
/// travel.known: belief the step to a is driven on the belief (Episode::apply on a copy of the state:
/// its detours cost budget, and a robot stranded on the way gets 0) and the oracle's roll-out starts from
/// where that drive ended, with the budget it left. Cost: one roll-out, plus the drive with belief travel.
double oracle_q_label(const Episode& episode, int action, const OracleConfig& oracle);

/// What a model trained with `train` is, as a JSON object's text (QModel::about): `algorithm` (the
/// name tables show: "ExpLOre" for oracle roll-outs, the paper's; "ExpLOre-API" for the learner's own
/// roll-outs, approximate policy iteration, to which the paper's bound against the oracle does not
/// apply; "ExpLOre-mixture"), `label_source` (oracle / learner / mixture), `label` (advantage / q),
/// `actions_per_state` ("all" or a count), `regressor` (and its objective), `oracle` (exponents,
/// local_search, replan: the planner behind oracle labels), `online`, `validation_stream`. Nothing that
/// differs between a run and the same run resumed with more iterations (so their models are the same).
std::string describe_training(const TrainConfig& train);

/// Q of action a at the episode's state when `policy` rolls out after it: R(a) plus the rewards the
/// policy collects to the horizon (executed as an episode, belief updates included).
double policy_q_label(const Episode& episode, int action, Policy& policy, std::uint64_t seed);

/// Collects the data of unit (iteration, index): sample an instance and t ∈ 1..T, roll in with the
/// mixture (oracle with probability β_i, else `learner`, or a random policy when `learner` is null),
/// take an exploratory feasible action uniformly at random, and label it with the oracle's roll-out.
std::vector<DataPoint> collect_data_point(const TrainContext& ctx, int iteration, int index,
                                          const std::shared_ptr<const QModel>& learner);

/// Mean final cumulative reward of the learned policy on the validation instances.
MeanCI validate_model(const TrainContext& ctx, const std::shared_ptr<const QModel>& model, int threads);

/// The mean validation of records[k] and the window − 1 records before it (fewer at the start).
double selection_score(const std::vector<IterationRecord>& records, std::size_t k, int window);
/// The index of the record with the best selection score (the first of equals): model.bin's iteration
/// (train.selection_window). A score depends only on its iteration and earlier ones, so the best
/// changes only to the newest iteration.
std::size_t select_iteration(const std::vector<IterationRecord>& records, int window);

/// The rows of `data` that fit Q̂ this iteration: all of them, or max_train_points of them as a
/// seeded subsample of rows or of whole states (train.subsample). In data order, so that the rows of
/// each state stay contiguous.
std::vector<std::size_t> training_rows(const std::vector<DataPoint>& data, const TrainConfig& train,
                                       std::uint64_t seed);
/// The row count of each run of consecutive chosen rows from one state (iteration, state): the groups
/// of a ranking objective (regressor.h).
StateGroups state_groups(const std::vector<DataPoint>& data, const std::vector<std::size_t>& rows);

/// Runs (or resumes) training into `dir`: after each iteration it writes models/iter_NNN.model, then
/// data/iter_NNN.bin (the iteration's checkpoint, the commit point), then model.bin (the best model on
/// validation so far) and training.json (a summary for people and scripts); at the end it writes
/// dataset.bin, the whole aggregated data set. With `resume`, it keeps iterations 1..k whose model and
/// checkpoint both load and verify; the first missing or damaged one (a warning names it) and all
/// after it are redone.
std::vector<IterationRecord> run_training(const TrainContext& ctx, const std::string& dir,
                                          const std::string& config_json, bool resume,
                                          const std::function<void(const IterationRecord&)>& on_iteration);

}  // namespace explore
