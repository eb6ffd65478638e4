#pragma once
// What the HTML report shows of one episode, step by step (web/FORMAT.md, "An episode"): the belief
// and the covered objects as deltas per state, and per decision the candidates with the policy's
// scores, the six metrics and the learner's features. Recorded by watching a replay of the episode
// (EpisodeObserver), so the record is of the episode that explore eval ran.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "explore/episode/episode.h"
#include "explore/eval/episodes.h"
#include "explore/experiment/experiment.h"
#include "explore/gain/info_gain.h"

namespace explore {

/// Features are recorded for this many best-scored candidates per decision (and the chosen one): all
/// 300 candidates' features at 30 decisions would be most of an episode's size.
constexpr std::size_t kTracedFeatureCandidates = 16;

/// A belief level as the report draws it: round(20 · p), 0..20.
inline std::uint8_t belief_level(float p) { return static_cast<std::uint8_t>(p * 20.0f + 0.5f); }

class EpisodeTrace : public EpisodeObserver {
 public:
  EpisodeTrace(const ProblemInstance& instance, const ExperimentConfig& config);
  void on_state(const Episode& episode) override;
  void on_decision(const Episode& episode, const std::vector<int>& feasible, const Policy& policy, int chosen) override;

  /// The episode document, with ids from `record` and rewards and costs from the replayed `result`.
  nlohmann::json to_json(const EpisodeRecord& record, const EpisodeResult& result, std::size_t id,
                         std::size_t world_id) const;

 private:
  const ProblemInstance& instance_;
  const ExperimentConfig& config_;
  std::vector<std::uint8_t> level_;    ///< per cell: the level last recorded, kUnmeasured before
  std::vector<std::uint8_t> covered_;  ///< per object id
  std::vector<GainVector> metrics_;    ///< per node: the metrics last recorded
  std::vector<std::uint8_t> has_metrics_;
  std::vector<nlohmann::json> states_, decisions_;
  std::string score_name_;
};

/// The world document (web/FORMAT.md, "A world"): geometry and the run-length coded cells.
nlohmann::json world_trace_json(const World& world, std::size_t world_id);

}  // namespace explore
