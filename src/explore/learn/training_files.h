#pragma once
// What training keeps on disk besides the models: data points, the aggregated data set, and one
// record plus checkpoint per iteration (learn/training_files.cpp), so that an interrupted run resumes
// where it stopped.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "explore/core/stats.h"
#include "explore/learn/features.h"

namespace explore {

struct DataPoint {
  FeatureVector features;
  float q = 0.0f;  ///< the label: Q^{π_OR}_{T−t+1}(s_t, φ, a_t), or its per-state advantage (train.label)
  std::uint32_t iteration = 0;  ///< 1-based iteration that collected it
  std::uint32_t state =
      0;  ///< the sampled state (data point unit) of that iteration: (iteration, state) names the decision
};

/// Saves / loads the aggregated data set (checked container, kind "dataset").
void save_dataset(const std::vector<DataPoint>& data, const std::string& path);
std::vector<DataPoint> load_dataset(const std::string& path);

struct IterationRecord {
  int iteration = 0;
  double beta = 0.0;
  std::size_t data_points = 0;  ///< aggregated data set size after this iteration
  MeanCI validation;            ///< of π̂_{iteration+1}, trained after this iteration
  double collect_seconds = 0.0, train_seconds = 0.0, validate_seconds = 0.0, wall_seconds = 0.0;
};

/// One iteration's checkpoint: its record and the data points it collected (checked container, kind
/// "checkpoint"). Together with models/iter_NNN.model it is everything a resume needs of the iteration.
struct IterationCheckpoint {
  IterationRecord record;
  std::vector<DataPoint> data;
};
void save_iteration_checkpoint(const IterationCheckpoint& checkpoint, const std::string& path);
/// Throws InputError naming the file for a missing, truncated, corrupted or inconsistent checkpoint.
IterationCheckpoint load_iteration_checkpoint(const std::string& path);

}  // namespace explore
