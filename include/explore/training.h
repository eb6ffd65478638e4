#pragma once
// explore::train_model, the API behind `explore train`: ExpLOre (Algorithm 1) on a configuration's
// generator, writing model.bin, dataset.bin, training.json and a checkpoint per iteration into a run
// folder (docs/LEARNING.md). An interrupted run continues with `resume`. The CLI is a thin shell over
// it. Cost: train.iterations × (data collection + fitting + validation), spread over `threads`.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "explore/error.h"

namespace explore {

struct TrainingOptions {
  std::string config_path;             ///< a configuration file (a new run); empty = every default
  std::vector<std::string> overrides;  ///< KEY=VALUE, as --set (a new run)
  std::string out_dir;                 ///< the run folder of a new run (must not hold a run yet)
  /// Instead of out_dir: the folder of a run to continue, with its own config.json (config_path and
  /// overrides must then be empty). A finished run is kept as it is.
  std::string resume_dir;
  int threads = -1;  ///< −1: the configuration's `threads`; 0 = all cores; same model for any count
  std::function<void(const std::string&)> on_message;  ///< one-line progress messages (what the CLI prints)
};

/// One finished iteration.
struct TrainingIteration {
  int iteration = 0;
  double beta = 0.0;            ///< the oracle's share of the roll-in mixture
  std::size_t data_points = 0;  ///< aggregated data set size
  double validation = 0.0, validation_low = 0.0,
         validation_high = 0.0;  ///< mean reward and 95% CI on the validation instances
  double wall_seconds = 0.0;
};

struct TrainingOutcome {
  std::string run_dir;
  std::string model_path;  ///< run_dir/model.bin: the best iteration's model
  int best_iteration = 0;
  std::vector<TrainingIteration> iterations;  ///< empty when a finished run was resumed
  bool already_finished = false;              ///< resume_dir held a finished run: nothing was trained
};

/// Reads and checks the configuration with the CLI's rules, trains and writes the run folder. Throws
/// InputError naming the file or field (a folder that already holds a run, a run this build cannot read).
TrainingOutcome train_model(const TrainingOptions& options);

}  // namespace explore
