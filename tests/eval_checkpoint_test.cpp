// explore eval keeps each finished instance (eval/eval_checkpoint.h), so that an interrupted evaluation
// resumes where it stopped: its results equal an uninterrupted run's, bit for bit, and instances made
// with another configuration are run again rather than reused.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "explore/evaluation.h"
#include "test_util.h"

namespace explore {
namespace {

using explore_test::read_text;
using explore_test::TempDir;
using explore_test::write_text;

constexpr const char* kConfig = R"(seed: 3
budget: 120
horizon: 6
nodes: 30
world:
  generator: block_world
  width: 60
  height: 60
eval:
  worlds: 3
  node_sets: 2
  snapshot_steps: [3, 6]
  snapshot_instance: 1
policies: [average_entropy, random, oracle]
)";

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted") {}
};

/// results.json without what may differ between two runs of the same evaluation.
nlohmann::json comparable(const std::string& results_json) {
  nlohmann::json j = nlohmann::json::parse(results_json);
  j.erase("wall_seconds");
  j.erase("threads");
  j["config"].erase("threads");
  return j;
}

EvaluationOptions options_for(const TempDir& dir, const std::string& out, int threads) {
  EvaluationOptions o;
  o.config_path = dir.file("config.yaml");
  o.out_dir = dir.file(out);
  o.threads = threads;
  o.html = false;
  return o;
}

TEST(EvalCheckpoint, AnInterruptedEvaluationResumesToTheResultsOfAnUninterruptedOne) {
  TempDir dir("eval_checkpoint");
  write_text(dir.file("config.yaml"), kConfig);
  const EvaluationOutcome whole = run_evaluation(options_for(dir, "whole", 1));
  EXPECT_FALSE(std::filesystem::exists(dir.file("whole/eval_checkpoint"))) << "removed once the results are written";

  // Stop after the third instance, as a kill would: three instances are kept, no results are written.
  EvaluationOptions first = options_for(dir, "resumed", 1);
  first.progress = [](std::size_t done, std::size_t) {
    if (done == 3) throw Interrupted();
  };
  EXPECT_THROW(run_evaluation(first), Interrupted);
  EXPECT_FALSE(std::filesystem::exists(dir.file("resumed/results.json")));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.file("resumed/eval_checkpoint")),
                          std::filesystem::directory_iterator()),
            3);

  // Resumed on another thread count: it says so, runs the other three and ends with the same results.
  EvaluationOptions second = options_for(dir, "resumed", 2);
  std::string start;
  std::size_t last_done = 0;
  second.on_start = [&](const std::string& line) { start = line; };
  second.progress = [&](std::size_t done, std::size_t) { last_done = done; };
  const EvaluationOutcome resumed = run_evaluation(second);
  EXPECT_NE(start.find("resuming: 3 finished earlier"), std::string::npos) << start;
  EXPECT_EQ(last_done, 6u);
  EXPECT_EQ(comparable(resumed.results_json), comparable(whole.results_json));
  const auto tables = [](const std::string& report) { return report.substr(report.find("Cumulative reward")); };
  EXPECT_EQ(tables(read_text(dir.file("resumed/report.md"))), tables(read_text(dir.file("whole/report.md"))))
      << "the report's tables and snapshots list (its first lines name the threads and the time)";
  EXPECT_FALSE(std::filesystem::exists(dir.file("resumed/eval_checkpoint")));
}

TEST(EvalCheckpoint, InstancesKeptByAnotherConfigurationRunAgain) {
  TempDir dir("eval_checkpoint_other");
  write_text(dir.file("config.yaml"), kConfig);
  EvaluationOptions first = options_for(dir, "run", 1);
  first.overrides = {"budget=60"};
  first.progress = [](std::size_t done, std::size_t) {
    if (done == 2) throw Interrupted();
  };
  EXPECT_THROW(run_evaluation(first), Interrupted);

  EvaluationOptions second = options_for(dir, "run", 1);
  std::string start;
  second.on_start = [&](const std::string& line) { start = line; };
  const EvaluationOutcome rerun = run_evaluation(second);
  EXPECT_EQ(start.find("resuming"), std::string::npos) << "a budget of 60 is another problem: " << start;
  const EvaluationOutcome fresh = run_evaluation(options_for(dir, "fresh", 1));
  EXPECT_EQ(comparable(rerun.results_json), comparable(fresh.results_json));
}

TEST(EvalCheckpoint, ADamagedInstanceFileRunsThatInstanceAgain) {
  TempDir dir("eval_checkpoint_damaged");
  write_text(dir.file("config.yaml"), kConfig);
  EvaluationOptions first = options_for(dir, "run", 1);
  first.progress = [](std::size_t done, std::size_t) {
    if (done == 2) throw Interrupted();
  };
  EXPECT_THROW(run_evaluation(first), Interrupted);
  const std::string kept = dir.file("run/eval_checkpoint/instance_000000.bin");
  ASSERT_TRUE(std::filesystem::exists(kept));
  std::string bytes = read_text(kept);
  bytes[bytes.size() / 2] ^= 0x5a;  // a flipped byte: the checksum no longer matches
  write_text(kept, bytes);

  EvaluationOptions second = options_for(dir, "run", 1);
  std::string start;
  second.on_start = [&](const std::string& line) { start = line; };
  const EvaluationOutcome resumed = run_evaluation(second);
  EXPECT_NE(start.find("resuming: 1 finished earlier"), std::string::npos) << start;
  const EvaluationOutcome fresh = run_evaluation(options_for(dir, "fresh", 1));
  EXPECT_EQ(comparable(resumed.results_json), comparable(fresh.results_json));
}

}  // namespace
}  // namespace explore
