// The `explore` command line: bad input ends with exit status 2 and an "error: ..." first line on
// stderr naming the field or file; a small successful run writes results.json (the scripting
// contract), the pictures and the report; --set overrides reach the resolved config; the thread count
// does not change the results.
#include <gtest/gtest.h>

#include <cmath>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "explore/policy/policy.h"
#include "explore/io/tum_sequence.h"
#include "explore/world/generator.h"
#include "test_util.h"

namespace {

using explore_test::read_jsonl;
using explore_test::read_text;
using explore_test::TempDir;
using explore_test::write_text;

struct CliResult {
  int status = -1;
  std::string out, err;
  std::string first_err_line() const { return err.substr(0, err.find('\n')); }
};

/// Runs `explore <args>` with stdout and stderr captured to files in `dir`.
CliResult run_cli(const TempDir& dir, const std::string& args) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  const std::string cmd = std::string("'") + EXPLORE_BINARY + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int rc = std::system(cmd.c_str());
  CliResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

/// A small valid generator experiment (runs in well under a second).
const char* kBaseConfig = R"(seed: 3
budget: 100
horizon: 5
nodes: 30
world:
  generator: block_world
  width: 60
  height: 60
eval:
  worlds: 1
  node_sets: 2
  snapshot_steps: [1, 5]
)";

/// A valid experiment on one map file, plus `extra` top-level keys.
std::string map_config(const std::string& map_path, const std::string& extra = "") {
  return "seed: 3\nbudget: 100\nhorizon: 5\nnodes: 30\nworld:\n  maps: ['" + map_path +
         "']\n  resolution: 1.0\neval:\n  node_sets: 1\n  snapshot_steps: [1]\n" + extra;
}

/// A 20 x 20 map (1 m cells) that is free except for an occupied block covering x, y ∈ [5, 10).
std::vector<std::vector<int>> block_map() {
  std::vector<std::vector<int>> rows(20, std::vector<int>(20, 254));
  for (int row = 0; row < 20; ++row)
    for (int col = 0; col < 20; ++col) {
      const int cy = 19 - row;  // image row 0 is the top of the map
      if (col >= 5 && col < 10 && cy >= 5 && cy < 10) rows[row][col] = 0;
    }
  return rows;
}

/// Exit status 2, stderr's first line starts with "error:", and the error line names every needle.
void expect_input_error(const CliResult& r, const std::vector<std::string>& needles) {
  EXPECT_EQ(r.status, 2) << "stderr: " << r.err;
  EXPECT_EQ(r.first_err_line().rfind("error:", 0), 0u)
      << "the first stderr line must be the 'error: ...' line; stderr was:\n"
      << r.err;
  // The needles are looked up in the error line wherever it is, so a misplaced line is reported once.
  std::string line;
  const auto at = r.err.rfind("error:", 0) == 0 ? 0 : r.err.find("\nerror:");
  if (at != std::string::npos) {
    const auto begin = at == 0 ? 0 : at + 1;
    line = r.err.substr(begin, r.err.find('\n', begin) - begin);
  }
  ASSERT_FALSE(line.empty()) << "no 'error:' line on stderr:\n" << r.err;
  for (const auto& n : needles)
    EXPECT_NE(line.find(n), std::string::npos) << "the error line should name '" << n << "': " << line;
}

class CliErrors : public ::testing::Test {
 protected:
  TempDir dir{"cli"};
  std::string config(const std::string& text, const std::string& name = "config.yaml") {
    const std::string path = dir.file(name);
    write_text(path, text);
    return path;
  }
  CliResult eval(const std::string& config_path, const std::string& extra = "") {
    return run_cli(dir, "eval --config '" + config_path + "' --out '" + dir.file("out") + "' " + extra);
  }
};

TEST_F(CliErrors, MissingConfigFile) {
  expect_input_error(eval(dir.file("no_such_config.yaml")), {"no_such_config.yaml"});
}

TEST_F(CliErrors, MalformedYaml) {
  expect_input_error(eval(config("seed: [1, 2\nbudget: 3\n", "broken.yaml")), {"broken.yaml", "malformed"});
}

TEST_F(CliErrors, UnknownKey) {
  expect_input_error(eval(config(std::string(kBaseConfig) + "budgte: 100\n")), {"budgte"});
  expect_input_error(eval(config(kBaseConfig), "--set sensor.rangee=5"), {"sensor.rangee"});
}

TEST_F(CliErrors, UnknownGeneratorName) {
  expect_input_error(eval(config(kBaseConfig), "--set world.generator=spiral"), {"world.generator", "spiral"});
}

TEST_F(CliErrors, UnknownPolicyName) {
  expect_input_error(eval(config(kBaseConfig), "--set policies=[greedy,bogus_policy]"), {"policies", "bogus_policy"});
}

TEST_F(CliErrors, NonPositiveBudget) {
  expect_input_error(eval(config(kBaseConfig), "--set budget=0"), {"budget"});
  expect_input_error(eval(config(kBaseConfig), "--set budget=-5"), {"budget"});
  std::string text = kBaseConfig;
  text.replace(text.find("budget: 100"), 11, "budget: -5");
  expect_input_error(eval(config(text)), {"budget"});
}

TEST_F(CliErrors, ZeroHorizon) { expect_input_error(eval(config(kBaseConfig), "--set horizon=0"), {"horizon"}); }

TEST_F(CliErrors, ZeroSensorRange) {
  expect_input_error(eval(config(kBaseConfig), "--set sensor.range=0"), {"sensor.range"});
}

TEST_F(CliErrors, ZeroNodes) { expect_input_error(eval(config(kBaseConfig), "--set nodes=0"), {"nodes"}); }

TEST_F(CliErrors, BadSetSyntax) { expect_input_error(eval(config(kBaseConfig), "--set budget"), {"--set", "budget"}); }

TEST_F(CliErrors, WorldWithoutObjectCells) {
  const std::string pgm = dir.file("all_free.pgm");
  explore_test::write_pgm_p2(pgm, std::vector<std::vector<int>>(8, std::vector<int>(8, 254)));
  expect_input_error(eval(config(map_config(pgm))), {"all_free.pgm", "object"});
}

TEST_F(CliErrors, StartInsideObstacle) {
  const std::string pgm = dir.file("block.pgm");
  explore_test::write_pgm_p2(pgm, block_map());
  expect_input_error(eval(config(map_config(pgm, "start: [7.5, 7.5, 0]\n"))), {"start"});
}

TEST_F(CliErrors, StartOutsideMap) {
  const std::string pgm = dir.file("block.pgm");
  explore_test::write_pgm_p2(pgm, block_map());
  expect_input_error(eval(config(map_config(pgm, "start: [-3, 4, 0]\n"))), {"start"});
  expect_input_error(eval(config(map_config(pgm, "start: [15, 25, 0]\n"))), {"start"});
}

TEST_F(CliErrors, MissingMapFile) {
  expect_input_error(eval(config(map_config(dir.file("no_such_map.pgm")))), {"no_such_map.pgm"});
}

TEST_F(CliErrors, TruncatedPgm) {
  const std::string pgm = dir.file("truncated.pgm");
  std::string data = "P5\n10 10\n255\n" + std::string(50, static_cast<char>(254));  // 50 of 100 pixels
  write_text(pgm, data);
  expect_input_error(eval(config(map_config(pgm))), {"truncated.pgm"});
}

/// Valid but huge inputs (issue 6): each is refused before anything is allocated, naming its limit.
TEST_F(CliErrors, HugeInputsAreRefusedWithTheirLimit) {
  expect_input_error(eval(config(kBaseConfig), "--set world.width=50000 --set world.height=50000"),
                     {"world.width/height", "400 million"});
  const std::string pgm = dir.file("huge.pgm");
  write_text(pgm, "P5\n50000 50000\n255\n" + std::string(64, static_cast<char>(254)));  // the header alone
  expect_input_error(eval(config(map_config(pgm))), {"huge.pgm", "50000 x 50000", "400 million"});
  expect_input_error(eval(config(kBaseConfig), "--set nodes=1000000"), {"nodes", "200000"});
  expect_input_error(eval(config(kBaseConfig), "--set horizon=1000000"), {"horizon", "100000"});
  expect_input_error(eval(config(kBaseConfig), "--set sensor.rays=1000000"), {"rays", "100000"});
  const std::string train = "train --config '" + config(kBaseConfig) + "' --out '" + dir.file("huge_train") + "' ";
  expect_input_error(run_cli(dir, train + "--set train.worlds=2000000000 --set train.node_sets=2"),
                     {"train.node_sets", "1000000 instances"});
  expect_input_error(run_cli(dir, train + "--set train.points_per_iteration=2000000000"),
                     {"train.points_per_iteration", "10000000"});
  expect_input_error(eval(config(kBaseConfig),
                          "--set world.generator=office_desk --set world.width=4000 "
                          "--set world.height=4000 --set world.depth=4000"),
                     {"world.width/height/depth", "60 million"});
}

/// A run whose grids would not fit in memory is refused up front with what it needs and what to change
/// (EXPLORE_MEMORY_LIMIT stands in for a small machine), for eval and train alike.
TEST_F(CliErrors, RunsThatWouldNotFitInMemoryAreRefusedUpFront) {
  setenv("EXPLORE_MEMORY_LIMIT", "20000000", 1);  // 20 MB
  const std::string big = "--set world.width=1000 --set world.height=1000 --threads 2";
  const CliResult e = eval(config(kBaseConfig), big);
  const CliResult t =
      run_cli(dir, "train --config '" + config(kBaseConfig) + "' --out '" + dir.file("train") + "' " + big);
  // Training keeps every instance: their views are estimated from the first one.
  const CliResult views = run_cli(dir, "train --config '" + config(kBaseConfig) + "' --out '" +
                                           dir.file("train_views") + "' --set nodes=3000 --set sensor.rays=720");
  setenv("EXPLORE_MEMORY_LIMIT", "not-a-number", 1);
  const CliResult bad = eval(config(kBaseConfig));
  unsetenv("EXPLORE_MEMORY_LIMIT");
  expect_input_error(e, {"eval needs about", "GB", "2 episodes at a time", "available", "fewer threads"});
  expect_input_error(t, {"train needs about", "available"});
  expect_input_error(views, {"train needs about", "instances of about", "mostly their views", "fewer nodes"});
  expect_input_error(bad, {"EXPLORE_MEMORY_LIMIT"});
  EXPECT_EQ(eval(config(kBaseConfig)).status, 0) << "without the cap the small run fits";
}

TEST_F(CliErrors, MapYamlMissingField) {
  explore_test::write_pgm_p2(dir.file("block.pgm"), block_map());
  const std::string yaml = dir.file("no_resolution.yaml");
  write_text(yaml, "image: block.pgm\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expect_input_error(eval(config(map_config(yaml))), {"no_resolution.yaml", "resolution"});
}

TEST_F(CliErrors, ValidMapConfigRuns) {
  // The map-based configuration used above is valid without its defect: the errors come from the defect.
  const std::string pgm = dir.file("block.pgm");
  explore_test::write_pgm_p2(pgm, block_map());
  const CliResult r = eval(config(map_config(pgm, "start: [15.5, 15.5, 0]\n")));
  EXPECT_EQ(r.status, 0) << r.err;
}

/// results.json holds no sentinel numbers (an unbounded interval end is null with a note).
void expect_no_sentinel_numbers(const nlohmann::json& j, const std::string& where) {
  if (j.is_number()) {
    EXPECT_LT(std::fabs(j.get<double>()), 1e9) << where;
  } else if (j.is_structured()) {
    for (const auto& [key, value] : j.items()) expect_no_sentinel_numbers(value, where + "/" + key);
  }
}

nlohmann::json load_results(const std::string& dir) { return nlohmann::json::parse(read_text(dir + "/results.json")); }

bool is_png(const std::string& path) {
  const std::string head = read_text(path).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

TEST(Cli, SmallRunWritesResultsPicturesAndReport) {
  TempDir dir("cli_run");
  write_text(dir.file("config.yaml"), kBaseConfig);
  const std::string out1 = dir.file("out1"), out2 = dir.file("out2");
  const std::string common = "eval --config '" + dir.file("config.yaml") + "' --set budget=77.5 ";
  const CliResult r1 = run_cli(dir, common + "--threads 1 --out '" + out1 + "'");
  ASSERT_EQ(r1.status, 0) << r1.err;
  const CliResult r2 = run_cli(dir, common + "--threads 2 --out '" + out2 + "'");
  ASSERT_EQ(r2.status, 0) << r2.err;

  const nlohmann::json j = load_results(out1);
  ASSERT_TRUE(j.contains("config"));
  ASSERT_TRUE(j["config"].is_object());
  EXPECT_EQ(j["config"]["budget"].get<double>(), 77.5);  // the --set override, not the file's 100
  EXPECT_EQ(j["config"]["horizon"].get<int>(), 5);
  EXPECT_EQ(j["config"]["nodes"].get<int>(), 30);
  ASSERT_TRUE(j.contains("policies"));
  std::set<std::string> names;
  for (const auto& [name, p] : j["policies"].items()) {
    names.insert(name);
    ASSERT_TRUE(p.contains("final")) << name;
    const auto& f = p["final"];
    ASSERT_TRUE(f["mean"].is_number()) << name;
    ASSERT_TRUE(f["ci95"].is_array()) << name;
    ASSERT_EQ(f["ci95"].size(), 2u) << name;
    const double mean = f["mean"].get<double>(), lo = f["ci95"][0].get<double>(), hi = f["ci95"][1].get<double>();
    EXPECT_LE(lo, mean) << name;
    EXPECT_GE(hi, mean) << name;
    EXPECT_GE(mean, 0.0) << name;
    EXPECT_LE(mean, 1.0) << name;
    ASSERT_TRUE(p["per_step"].is_array()) << name;
    ASSERT_EQ(p["per_step"].size(), 5u) << name;
    double prev = 0;
    for (const auto& v : p["per_step"]) {
      EXPECT_GE(v.get<double>(), prev - 1e-12) << name << ": mean cumulative reward must not decrease";
      prev = v.get<double>();
    }
    EXPECT_DOUBLE_EQ(p["per_step"].back().get<double>(), mean) << name;
    EXPECT_TRUE(is_png(out1 + "/snapshots_" + name + ".png")) << name;
  }
  const auto& builtin = explore::PolicyRegistry::default_names();
  EXPECT_EQ(names, std::set<std::string>(builtin.begin(), builtin.end())) << "default: every built-in policy";
  EXPECT_TRUE(is_png(out1 + "/curves.png"));
  EXPECT_TRUE(explore_test::fs::exists(out1 + "/report.md"));

  // Same seed, 1 vs 2 threads: identical per-policy results.
  const nlohmann::json j2 = load_results(out2);
  EXPECT_EQ(j["policies"], j2["policies"]);
  EXPECT_EQ(j2["config"]["budget"].get<double>(), 77.5);

  // A different seed changes the results (so the comparison above is not vacuous).
  const std::string out3 = dir.file("out3");
  const CliResult r3 = run_cli(dir, common + "--set seed=4 --threads 1 --out '" + out3 + "'");
  ASSERT_EQ(r3.status, 0) << r3.err;
  EXPECT_NE(j["policies"], load_results(out3)["policies"]);
}

TEST(Cli, PoliciesListsTheRegistryForScripts) {
  TempDir dir("cli_policies");
  const CliResult h = run_cli(dir, "policies --kind heuristic --comma");
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_EQ(h.out,
            "average_entropy,occlusion_aware,unobserved_voxel,rear_side_voxel,rear_side_entropy,proximity_count\n");
  const CliResult all = run_cli(dir, "policies --kind heuristic --all");
  EXPECT_NE(all.out.find("\nunknown_count\n"), std::string::npos) << all.out;
  const CliResult table = run_cli(dir, "policies");
  EXPECT_NE(table.out.find("explore:MODEL_FILE"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("hallucinating_oracle   yardstick"), std::string::npos) << table.out;
  const CliResult bad = run_cli(dir, "policies --kind nothing");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no registered policy is of kind 'nothing'"), std::string::npos) << bad.err;
}

TEST(Cli, DefaultSnapshotStepsAcceptAShortHorizon) {
  // eval.snapshot_steps is not set: its default ([7, 15, 30]) must not make a valid horizon of 5 an error.
  TempDir dir("cli_snap");
  write_text(dir.file("config.yaml"),
             "seed: 3\nbudget: 100\nhorizon: 5\nnodes: 30\nworld:\n  generator: block_world\n  width: 60\n"
             "  height: 60\neval:\n  worlds: 1\n  node_sets: 2\n");
  const CliResult r = run_cli(dir, "eval --config '" + dir.file("config.yaml") + "' --out '" + dir.file("out") + "'");
  EXPECT_EQ(r.status, 0) << r.err;
}

// --- 3D ---------------------------------------------------------------------------------------

/// A small office desk experiment: a coarse grid and a small camera so the run takes about a second.
const char* kDeskConfig = R"(seed: 2
budget: 6
horizon: 3
nodes: 12
world:
  generator: office_desk
  resolution: 0.08
  width: 60
  height: 60
  depth: 30
sensor:
  camera:
    width: 160
    height: 120
    fx: 131
    fy: 131
    cx: 79.5
    cy: 59.5
    stride: 4
eval:
  worlds: 1
  node_sets: 2
  snapshot_steps: [1, 3]
)";

TEST_F(CliErrors, SensorTypeMustFitTheWorld) {
  expect_input_error(eval(config(kBaseConfig), "--set sensor.type=depth_camera"), {"sensor.type", "2D"});
  expect_input_error(eval(config(kDeskConfig), "--set sensor.type=laser"), {"sensor.type", "3D"});
  expect_input_error(eval(config(kDeskConfig), "--set sensor.type=sonar"), {"sensor.type"});
}

TEST_F(CliErrors, LaserKeysInA3dWorldAndViewKeysInA2dWorld) {
  expect_input_error(eval(config(kDeskConfig), "--set sensor.range=5"), {"sensor.range"});
  expect_input_error(eval(config(kBaseConfig), "--set views.radius_min=1"), {"views.radius_min", "3D"});
}

TEST_F(CliErrors, Bad3dValuesNameTheirField) {
  expect_input_error(eval(config(kDeskConfig), "--set sensor.camera.stride=0"), {"sensor.camera.stride"});
  expect_input_error(eval(config(kDeskConfig), "--set sensor.camera.max_range=0.1"), {"sensor.camera.max_range"});
  expect_input_error(eval(config(kDeskConfig), "--set views.radius_min=3 --set views.radius_max=2"),
                     {"views.radius_min"});
  expect_input_error(eval(config(kDeskConfig), "--set start=[1,1,0]"), {"start", "pitch_deg"});
  expect_input_error(
      eval(config(kDeskConfig), "--set world.office_desk.clutter_min=20 --set world.office_desk.clutter_max=5"),
      {"world.office_desk.clutter_min"});
  expect_input_error(eval(config(kDeskConfig), "--set world.depth=2"), {"world.depth"});
  // Views that cannot be placed: a band entirely outside the grid.
  expect_input_error(eval(config(kDeskConfig), "--set views.radius_min=9 --set views.radius_max=10"),
                     {"views.radius_min"});
}

TEST_F(CliErrors, TumSourceRefusesStartViewsAndMissingDirectories) {
  const std::string tum = "seed: 1\nnodes: 5\nworld:\n  tum: ['" + dir.file("no_such_sequence") + "']\n";
  expect_input_error(eval(config(tum), "--set start=[0,0,1,0,0]"), {"start", "world.tum"});
  expect_input_error(eval(config(tum), "--set views.radius_min=1"), {"views.radius_min", "world.tum"});
  expect_input_error(eval(config(tum), "--set sensor.camera.fx=500"), {"sensor.camera.fx", "world.camera"});
  expect_input_error(eval(config(tum)), {"no_such_sequence"});
  expect_input_error(eval(config("world:\n  scenes: ['" + dir.file("missing.ply") + "']\n")), {"missing.ply"});
  expect_input_error(eval(config("world:\n  scenes: []\n")), {"world.scenes"});
}

TEST(Cli, Small3dRunWritesResultsRendersAndExportsAndIsThreadIndependent) {
  TempDir dir("cli_3d");
  write_text(dir.file("config.yaml"), kDeskConfig);
  const std::string out1 = dir.file("out1"), out2 = dir.file("out2");
  const std::string common =
      "eval --config '" + dir.file("config.yaml") + "' --set policies=[occlusion_aware,random,oracle] ";
  const CliResult r1 = run_cli(dir, common + "--threads 1 --out '" + out1 + "'");
  ASSERT_EQ(r1.status, 0) << r1.err;
  const CliResult r2 = run_cli(dir, common + "--threads 2 --out '" + out2 + "'");
  ASSERT_EQ(r2.status, 0) << r2.err;
  const nlohmann::json j = load_results(out1);
  EXPECT_EQ(j["policies"], load_results(out2)["policies"]);
  EXPECT_EQ(j["config"]["sensor"]["type"].get<std::string>(), "depth_camera");
  for (const char* name : {"occlusion_aware", "random", "oracle"}) {
    const auto& p = j["policies"][name];
    ASSERT_EQ(p["per_step"].size(), 3u) << name;
    EXPECT_GT(p["final"]["mean"].get<double>(), 0.0) << name;
    EXPECT_LE(p["mean_path_length"].get<double>(), 6.0 + 1e-9) << name << ": the budget binds the path";
    EXPECT_NEAR(p["mean_budget_share"].get<double>(), p["mean_path_length"].get<double>() / 6.0, 1e-12) << name;
    EXPECT_EQ(p["stranded"].get<int>(), 0) << name << ": straight-line travel on the truth never strands";
    EXPECT_TRUE(is_png(out1 + "/snapshots_" + std::string(name) + ".png")) << name;
    EXPECT_GT(explore_test::fs::file_size(out1 + "/" + name + "_belief.bt"), 100u) << name;
    EXPECT_GT(explore_test::fs::file_size(out1 + "/" + name + "_covered.ply"), 100u) << name;
  }
  EXPECT_GE(j["policies"]["oracle"]["final"]["mean"].get<double>(),
            j["policies"]["random"]["final"]["mean"].get<double>());
  // world export writes the ground truth's object voxels.
  const CliResult w =
      run_cli(dir, "world export --config '" + dir.file("config.yaml") + "' --out '" + dir.file("desk.ply") + "'");
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_EQ(read_text(dir.file("desk.ply")).rfind("ply\n", 0), 0u);
  expect_input_error(
      run_cli(dir, "world export --config '" + dir.file("config.yaml") + "' --out '" + dir.file("desk.yaml") + "'"),
      {"--out", ".ply"});
}

TEST(Cli, WorldDrawDrawsTwoDimensionalWorldsAndRefusesBadRequests) {
  TempDir dir("cli_world_draw");
  const CliResult ok =
      run_cli(dir,
              "world draw --set world.generator=floor_plan --set world.width=400 --set world.height=300 "
              "--count 2 --out '" +
                  dir.file("plans.png") + "'");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(is_png(dir.file("plans.png")));
  EXPECT_NE(ok.out.find("2 worlds"), std::string::npos) << ok.out;
  expect_input_error(run_cli(dir, "world draw --set world.generator=ladder --out '" + dir.file("l.png") + "'"), {"3D"});
  expect_input_error(run_cli(dir, "world draw --set eval.worlds=2 --first 2 --out '" + dir.file("f.png") + "'"),
                     {"--first"});
  expect_input_error(run_cli(dir, "world draw --count 0 --out '" + dir.file("c.png") + "'"), {"--count"});
  // Another generator's keys do not apply to the chosen one: an unknown key, not silently ignored.
  expect_input_error(run_cli(dir, "world draw --set world.block_world.count_min=3 --out '" + dir.file("k.png") + "'"),
                     {"world.block_world.count_min"});
}

// --- episodes.jsonl, explore replay and an independent coverage check -----------------------------

TEST(Replay, EpisodesAreRecordedReplayedExactlyAndCheckedIndependently) {
  TempDir dir("cli_replay");
  write_text(dir.file("config.yaml"), kBaseConfig);
  const std::string run = dir.file("run");
  const CliResult r = run_cli(dir, "eval --config '" + dir.file("config.yaml") + "' --episodes --out '" + run +
                                       "' --set policies=[average_entropy,rear_side_voxel,random,greedy,oracle]");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto episodes = read_jsonl(run + "/episodes.jsonl");
  ASSERT_EQ(episodes.size(), 2u * 5u) << "instances x policies";
  const nlohmann::json results = load_results(run);
  for (const auto& e : episodes) {
    ASSERT_EQ(e["nodes"].size(), 30u);
    ASSERT_EQ(e["cumulative_reward"].size(), 5u);
    ASSERT_EQ(e["path_poses"].size(), e["path"].size());
    EXPECT_EQ(e["world"]["generator"].get<std::string>(), "block_world");
    double sum = 0;
    for (const auto& x : e["step_reward"]) sum += x.get<double>();
    EXPECT_DOUBLE_EQ(sum, e["final"].get<double>());
  }
  // Every episode replays bit for bit.
  const CliResult all = run_cli(dir, "replay --run '" + run + "'");
  ASSERT_EQ(all.status, 0) << all.out << all.err;
  EXPECT_NE(all.out.find("10 of 10 episodes reproduced exactly"), std::string::npos) << all.out;
  // A run of the builds before the generator registry recorded every 2D generator's parameters in its
  // config; those keys had no effect, and the run still replays.
  {
    const std::string results_text = read_text(run + "/results.json");
    nlohmann::json old = results;
    old["config"]["world"]["parallel_lines"] = {{"gap_min_frac", 0.04}, {"thickness", 1.0}};
    write_text(run + "/results.json", old.dump());
    const CliResult legacy = run_cli(dir, "replay --run '" + run + "'");
    EXPECT_EQ(legacy.status, 0) << legacy.out << legacy.err;
    old["config"]["world"]["parallel_lines"]["spiral"] = 3;  // not a parameter of any generator
    write_text(run + "/results.json", old.dump());
    expect_input_error(run_cli(dir, "replay --run '" + run + "'"), {"world.parallel_lines.spiral"});
    write_text(run + "/results.json", results_text);
  }
  // One episode with its snapshots.
  const CliResult one = run_cli(dir, "replay --run '" + run + "' --episode 7 --out '" + dir.file("snaps") + "'");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_TRUE(is_png(dir.file("snaps") + "/episode_7.png"));
  expect_input_error(run_cli(dir, "replay --run '" + run + "' --episode 99"), {"--episode"});

  // A doctored record is caught (exit 1, not an input error).
  std::string text = read_text(run + "/episodes.jsonl");
  auto doctored = episodes;
  doctored[3]["cumulative_reward"][4] = doctored[3]["cumulative_reward"][4].get<double>() + 1e-12;
  std::string lines;
  for (const auto& e : doctored) lines += e.dump() + "\n";
  write_text(run + "/episodes.jsonl", lines);
  const CliResult bad = run_cli(dir, "replay --run '" + run + "'");
  EXPECT_EQ(bad.status, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("MISMATCH"), std::string::npos) << bad.out;
  EXPECT_NE(bad.err.find("1 of 10 episodes did not reproduce"), std::string::npos) << bad.err;
  write_text(run + "/episodes.jsonl", text);

  // The exported world and a small independent script (its own ray casting and coverage, no explore
  // code) give the same coverage: every episode exactly, and the per-policy means of results.json.
  if (!explore_test::fs::exists("/usr/bin/python3"))
    GTEST_SKIP() << "/usr/bin/python3 is absent: independent check skipped";
  const CliResult w = run_cli(
      dir, "world export --config '" + dir.file("config.yaml") + "' --index 0 --out '" + dir.file("world0.yaml") + "'");
  ASSERT_EQ(w.status, 0) << w.err;
  const std::string script = std::string(EXPLORE_SOURCE_DIR) + "/scripts/check_coverage.py";
  const CliResult check = [&] {
    CliResult c;
    const std::string cmd = "/usr/bin/python3 '" + script + "' --world '" + dir.file("world0.yaml") + "' --results '" +
                            run + "/results.json' --episodes '" + run + "/episodes.jsonl' --summary '" +
                            dir.file("summary.json") + "' >'" + dir.file("check.txt") + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    c.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    c.out = read_text(dir.file("check.txt"));
    return c;
  }();
  ASSERT_EQ(check.status, 0) << check.out;
  EXPECT_NE(check.out.find("10 of 10 episodes on world 0 match exactly"), std::string::npos) << check.out;
  const auto summary = nlohmann::json::parse(read_text(dir.file("summary.json")));
  for (const auto& [name, mean] : summary["mean_final"].items())
    EXPECT_NEAR(mean.get<double>(), results["policies"][name]["final"]["mean"].get<double>(), 1e-12) << name;
}

TEST(Cli, AScanInMillimetresWithWorldScaleEvaluatesAsTheSameScanInMetres) {
  // A generated desk's object voxels as a point cloud, written once in metres and once in millimetres.
  TempDir dir("cli_scale");
  explore::GeneratorConfig g("office_desk");
  g.width = g.height = 60, g.depth = 30, g.resolution = 0.08;
  const explore::World desk = explore::generate_world(g, 5);
  std::string metres, millimetres;
  std::size_t points = 0;
  char line[160];
  for (std::uint32_t i = 0; i < desk.cells.size(); ++i) {
    if (desk.cells[i] != explore::CellState::Occupied) continue;
    int x, y, z;
    desk.geometry.coords(i, x, y, z);
    const double p[3] = {desk.geometry.cell_center_x(x), desk.geometry.cell_center_y(y),
                         desk.geometry.cell_center_z(z)};
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    metres += line;
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p[0] * 1000, p[1] * 1000, p[2] * 1000);
    millimetres += line;
    ++points;
  }
  const std::string header = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(points) +
                             "\nproperty float64 x\nproperty float64 y\nproperty float64 z\nend_header\n";
  write_text(dir.file("desk_m.ply"), header + metres);
  write_text(dir.file("desk_mm.ply"), header + millimetres);
  auto run = [&](const std::string& file, const std::string& scale) {
    write_text(dir.file("c.yaml"),
               "seed: 2\nbudget: 8\nhorizon: 4\nnodes: 20\nworld:\n  scenes: ['" + dir.file(file) +
                   "']\n  resolution: 0.08\n  margin: 0.6\n" + scale +
                   "sensor:\n  camera: {stride: 16}\neval:\n  node_sets: 2\n  snapshot_steps: []\n");
    const CliResult r = run_cli(dir, "eval --config '" + dir.file("c.yaml") + "' --out '" + dir.file("run_" + file) +
                                         "' --set policies=[average_entropy,random,oracle]");
    EXPECT_EQ(r.status, 0) << r.err;
    return load_results(dir.file("run_" + file));
  };
  const nlohmann::json m = run("desk_m.ply", ""), mm = run("desk_mm.ply", "  scale: mm\n");
  for (const char* name : {"average_entropy", "random", "oracle"}) {
    EXPECT_EQ(m["policies"][name]["final_per_instance"], mm["policies"][name]["final_per_instance"]) << name;
    EXPECT_NEAR(m["policies"][name]["mean_path_length"].get<double>(),
                mm["policies"][name]["mean_path_length"].get<double>(), 1e-9)
        << name;
  }
  EXPECT_EQ(mm["config"]["world"]["scale"].get<std::string>(), "mm");
  expect_input_error(
      run_cli(dir, "eval --config '" + dir.file("c.yaml") + "' --out '" + dir.file("bad") + "' --set world.scale=inch"),
      {"world.scale", "inch"});
}

TEST(Replay, AMixtureOfGeneratorsAndResolutionsReplaysExactly) {
  TempDir dir("cli_mixture");
  write_text(dir.file("config.yaml"), R"(seed: 3
budget: 100
horizon: 5
nodes: 30
world:
  generators: [block_world, periphery_blocks]
  generator_weights: [1, 1]
  resolutions: [1.0, 0.5]
  width: 60
  height: 60
eval:
  worlds: 4
  node_sets: 1
  snapshot_steps: [5]
)");
  const std::string run = dir.file("run");
  const CliResult r = run_cli(dir, "eval --config '" + dir.file("config.yaml") + "' --episodes --out '" + run +
                                       "' --set policies=[average_entropy,random]");
  ASSERT_EQ(r.status, 0) << r.err;
  std::set<std::string> generators;
  for (const auto& e : read_jsonl(run + "/episodes.jsonl"))
    generators.insert(e["world"]["generator"].get<std::string>());
  EXPECT_GE(generators.size(), 1u);
  for (const auto& g : generators) EXPECT_TRUE(g == "block_world" || g == "periphery_blocks") << g;
  const CliResult replay = run_cli(dir, "replay --run '" + run + "'");
  ASSERT_EQ(replay.status, 0) << replay.out << replay.err;
  EXPECT_NE(replay.out.find("8 of 8 episodes reproduced exactly"), std::string::npos) << replay.out;
}

TEST(Replay, A3dRunReplaysExactly) {
  TempDir dir("cli_replay3d");
  write_text(dir.file("config.yaml"), kDeskConfig);
  const std::string run = dir.file("run");
  const CliResult r = run_cli(dir, "eval --config '" + dir.file("config.yaml") + "' --episodes --out '" + run +
                                       "' --set policies=[average_entropy,random]");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto episodes = read_jsonl(run + "/episodes.jsonl");
  ASSERT_EQ(episodes.size(), 4u);
  EXPECT_EQ(episodes[0]["dims"].get<int>(), 3);
  EXPECT_EQ(episodes[0]["nodes"][0].size(), 6u);
  const CliResult all = run_cli(dir, "replay --run '" + run + "' --episode 1");
  ASSERT_EQ(all.status, 0) << all.out << all.err;
  EXPECT_TRUE(is_png(run + "/replay/episode_1.png"));
}

TEST(Cli, TumSequenceRunsEndToEndAndReplays) {
  // A recording written in TUM format (rendered from a generated desk), then evaluated through
  // world.tum: nodes are its frames, measurements its depth images. Replay must reproduce it.
  TempDir dir("cli_tum");
  explore::GeneratorConfig g("office_desk");
  g.width = 60, g.height = 60, g.depth = 30, g.resolution = 0.08;
  const explore::World desk = explore::generate_world(g, 4);
  explore::CameraConfig camera = explore::freiburg1_camera();
  camera.width = 160, camera.height = 120, camera.fx /= 4, camera.fy /= 4, camera.cx /= 4, camera.cy /= 4;
  explore::ViewSamplingConfig views;
  const auto poses = explore::sample_nodes(desk, 24, 3, std::nullopt, views);
  explore::write_tum_sequence(dir.file("seq"), desk, poses, camera);
  write_text(dir.file("tum.yaml"),
             "seed: 1\nbudget: 6\nhorizon: 4\nnodes: 12\nworld:\n  tum: ['" + dir.file("seq") +
                 "']\n  resolution: 0.08\n  camera: {width: 160, height: 120, fx: " + std::to_string(camera.fx) +
                 ", fy: " + std::to_string(camera.fy) + ", cx: " + std::to_string(camera.cx) +
                 ", cy: " + std::to_string(camera.cy) +
                 "}\nsensor:\n  camera: {stride: 4}\neval:\n  node_sets: 2\n  snapshot_steps: [4]\n");
  const std::string run = dir.file("run");
  const CliResult r = run_cli(dir, "eval --config '" + dir.file("tum.yaml") + "' --episodes --out '" + run +
                                       "' --set policies=[average_entropy,random,oracle]");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = load_results(run);
  EXPECT_GT(j["policies"]["oracle"]["final"]["mean"].get<double>(), 0.0);
  const auto episodes = read_jsonl(run + "/episodes.jsonl");
  ASSERT_EQ(episodes.size(), 6u);
  ASSERT_EQ(episodes[0]["frames"].size(), 12u) << "each node is a recorded frame";
  for (const auto& f : episodes[0]["frames"]) EXPECT_GE(f.get<int>(), 0);
  const CliResult replayed = run_cli(dir, "replay --run '" + run + "'");
  EXPECT_EQ(replayed.status, 0) << replayed.out << replayed.err;
}

}  // namespace

namespace {

TEST(CliProtocol, TheSplitIsChosenOnTheCommandLineOnly) {
  TempDir dir("cli_split");
  write_text(dir.file("c.yaml"), kBaseConfig);
  write_text(dir.file("with_split.yaml"), std::string(kBaseConfig) + "split: test\n");
  const std::string base = "eval --config '" + dir.file("c.yaml") + "' --set policies=[average_entropy,random] ";
  const CliResult in_file =
      run_cli(dir, "eval --config '" + dir.file("with_split.yaml") + "' --out '" + dir.file("a") + "'");
  EXPECT_EQ(in_file.status, 2);
  EXPECT_NE(in_file.first_err_line().find("--split"), std::string::npos) << in_file.err;
  const CliResult by_set = run_cli(dir, base + "--set split=test --out '" + dir.file("b") + "'");
  EXPECT_EQ(by_set.status, 2) << by_set.err;
  const CliResult bad = run_cli(dir, base + "--split train --out '" + dir.file("c") + "'");
  EXPECT_NE(bad.status, 0);

  ASSERT_EQ(run_cli(dir, base + "--out '" + dir.file("dev") + "'").status, 0);
  ASSERT_EQ(run_cli(dir, base + "--split test --out '" + dir.file("test") + "'").status, 0);
  const auto dev = load_results(dir.file("dev")), test = load_results(dir.file("test"));
  EXPECT_EQ(dev["split"], "dev");
  EXPECT_EQ(test["split"], "test");
  EXPECT_EQ(test["config"]["split"], "test");  // replay rebuilds the test instances
  EXPECT_EQ(test["streams"]["test"]["world"], "world");
  EXPECT_NE(dev["policies"]["random"]["final_per_instance"], test["policies"]["random"]["final_per_instance"]);
}

TEST(CliProtocol, EveryTestEvaluationIsLoggedAndCounted) {
  TempDir dir("cli_looks");
  write_text(dir.file("c.yaml"), kBaseConfig);
  const std::string eval = "eval --config '" + dir.file("c.yaml") + "' --no-html --set \"policies=[random]\" ";
  ASSERT_EQ(run_cli(dir, eval + "--out '" + dir.file("d") + "'").status, 0);  // dev: not a test look
  EXPECT_FALSE(load_results(dir.file("d")).contains("test_looks"));
  const CliResult first = run_cli(dir, eval + "--split test --out '" + dir.file("t1") + "'");
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.out.find("evaluated 1 time"), std::string::npos) << first.out;
  // Other policies on the same test split count as another look; another config does not.
  ASSERT_EQ(run_cli(dir, "eval --config '" + dir.file("c.yaml") +
                             "' --no-html --set \"policies=[greedy]\" --split test --out '" + dir.file("t2") + "'")
                .status,
            0);
  const auto second = load_results(dir.file("t2"));
  EXPECT_EQ(second["test_looks"]["count"], 2);
  EXPECT_EQ(second["test_looks"]["config_hash"], load_results(dir.file("t1"))["test_looks"]["config_hash"]);
  EXPECT_NE(read_text(dir.file("t2") + "/report.md").find("evaluated 2 times"), std::string::npos);
  ASSERT_EQ(run_cli(dir, eval + "--set budget=90 --split test --out '" + dir.file("t3") + "'").status, 0);
  EXPECT_EQ(load_results(dir.file("t3"))["test_looks"]["count"], 1);
  const auto lines = read_jsonl(dir.file("test_looks.jsonl"));
  ASSERT_EQ(lines.size(), 3u);
  for (const auto& l : lines) {
    EXPECT_FALSE(l["commit"].get<std::string>().empty());
    EXPECT_TRUE(l.contains("time") && l.contains("policies") && l.contains("out"));
  }
  // A damaged log is refused with its line named, not overwritten.
  write_text(dir.file("test_looks.jsonl"), "not json\n");
  const CliResult bad = run_cli(dir, eval + "--split test --out '" + dir.file("t4") + "'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.first_err_line().find("test_looks.jsonl: line 1"), std::string::npos) << bad.err;
}

TEST(CliProtocol, ResultsCarryPairedDifferencesAndGapShares) {
  TempDir dir("cli_paired");
  write_text(dir.file("c.yaml"), kBaseConfig);
  const std::string train =
      "train --config '" + dir.file("c.yaml") +
      "' --set train.iterations=2 --set train.points_per_iteration=20 --set train.worlds=2 "
      "--set train.node_sets=2 --set train.validation_worlds=1 --set train.validation_node_sets=2 ";
  ASSERT_EQ(run_cli(dir, train + "--out '" + dir.file("t") + "'").status, 0);
  const std::string model = "explore:" + dir.file("t") + "/model.bin";
  const CliResult r =
      run_cli(dir, "eval --config '" + dir.file("c.yaml") +
                       "' --episodes --set eval.worlds=3 --set "
                       "\"policies=[average_entropy,proximity_count,hallucinating_oracle,oracle," +
                       model + "]\" --set hallucinating_oracle.pool_size=4 --out '" + dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = load_results(dir.file("e"));
  const auto& pair = j["policies"]["hallucinating_oracle"]["paired"]["average_entropy"];
  EXPECT_EQ(pair["unit"], "world");
  EXPECT_EQ(pair["units"], 3);
  const auto a = j["policies"]["hallucinating_oracle"]["final_per_instance"],
             b = j["policies"]["average_entropy"]["final_per_instance"];
  double diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff += a[i].get<double>() - b[i].get<double>();
  EXPECT_NEAR(pair["mean"].get<double>(), diff / a.size(), 1e-12);
  EXPECT_LE(pair["ci95"][0].get<double>(), pair["mean"].get<double>());
  const auto& share = j["gap_shares"][model];
  EXPECT_TRUE(share["best_heuristic"] == "average_entropy" || share["best_heuristic"] == "proximity_count");
  EXPECT_TRUE(share.contains("vs_hallucinating_oracle"));
  EXPECT_TRUE(share.contains("vs_oracle"));
  // Three worlds are too few for a bootstrap: the shares are marked not defined, with the reason.
  for (const char* ref : {"vs_hallucinating_oracle", "vs_oracle"}) {
    EXPECT_FALSE(share[ref]["defined"].get<bool>()) << ref;
    EXPECT_TRUE(share[ref]["share"].is_null()) << ref;
    EXPECT_NE(share[ref]["why"].get<std::string>().find("fewer than 10 worlds (3)"), std::string::npos) << share[ref];
  }
  EXPECT_NE(read_text(dir.file("e") + "/report.md").find("n/a (fewer than 10 worlds"), std::string::npos);
  expect_no_sentinel_numbers(j, "results.json");
  // Every policy says what it is; a learned one, how its labels were made (from the model file).
  const auto& about = j["policies"][model]["about"];
  EXPECT_EQ(about["kind"], "learned");
  EXPECT_EQ(about["algorithm"], "ExpLOre");
  EXPECT_EQ(about["label_source"], "oracle");
  EXPECT_EQ(about["label"], "advantage");
  EXPECT_EQ(about["actions_per_state"], "all");
  EXPECT_EQ(about["regressor"], "xgboost_boosted");
  EXPECT_EQ(about["validation_stream"], "validation");
  EXPECT_EQ(j["policies"]["average_entropy"]["about"]["kind"], "heuristic");
  EXPECT_EQ(j["policies"]["average_entropy"]["about"]["lambda"], 0.1);
  EXPECT_EQ(j["policies"]["oracle"]["about"]["planner"]["local_search"], "best");
  EXPECT_EQ(j["policies"]["hallucinating_oracle"]["about"]["kind"], "yardstick");
  EXPECT_EQ(j["policies"]["average_entropy"]["final"]["unit"], "instance");
  EXPECT_NE(read_text(dir.file("e") + "/report.md").find("ExpLOre: labels from oracle roll-outs"), std::string::npos);
  const auto training = nlohmann::json::parse(read_text(dir.file("t") + "/training.json"));
  EXPECT_EQ(training["validation_stream"]["name"], "validation");
  EXPECT_EQ(training["validation_stream"]["world"], "holdout_world");
  // Every hallucinating-oracle episode records its effective sample size per decision.
  std::istringstream lines(read_text(dir.file("e") + "/episodes.jsonl"));
  int seen = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto e = nlohmann::json::parse(line);
    if (e["policy"] != "hallucinating_oracle") continue;
    ++seen;
    ASSERT_TRUE(e["diagnostics"]["ess"].is_array());
    for (const auto& x : e["diagnostics"]["ess"]) {
      EXPECT_GE(x.get<double>(), 1.0 - 1e-9);
      EXPECT_LE(x.get<double>(), 4.0 + 1e-9);
    }
    // ... and how well its posterior predicts the cells it has not observed.
    ASSERT_EQ(e["diagnostics"]["posterior_log_loss"].size(), e["diagnostics"]["ess"].size());
    for (const auto& x : e["diagnostics"]["posterior_accuracy"]) {
      EXPECT_GE(x.get<double>(), 0.0);
      EXPECT_LE(x.get<double>(), 1.0);
    }
  }
  EXPECT_EQ(seen, 6);
  EXPECT_NE(read_text(dir.file("e") + "/report.md").find("The posterior of hallucinating_oracle"), std::string::npos);
  const CliResult replay = run_cli(dir, "replay --run '" + dir.file("e") + "'");
  EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
}

TEST(CliProtocol, TheCompositePosteriorIsRecordedAndItsEpisodesReplayBitForBit) {
  TempDir dir("cli_composite");
  write_text(dir.file("c.yaml"), kBaseConfig);
  const CliResult r =
      run_cli(dir, "eval --config '" + dir.file("c.yaml") +
                       "' --episodes --no-html --set eval.worlds=2 --set eval.node_sets=1 "
                       "--set \"policies=[hallucinating_oracle]\" --set hallucinating_oracle.pool_size=3 "
                       "--set hallucinating_oracle.posterior=composite --out '" +
                       dir.file("e") + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto about = load_results(dir.file("e"))["policies"]["hallucinating_oracle"]["about"];
  EXPECT_EQ(about["posterior"], "composite");
  EXPECT_FALSE(about.contains("epsilon")) << "ε is reweight's alone";
  // The posterior's measure per decision, summarised over the instances.
  const auto posterior = load_results(dir.file("e"))["policies"]["hallucinating_oracle"]["posterior"];
  ASSERT_TRUE(posterior.is_object());
  ASSERT_FALSE(posterior["log_loss"].empty());
  EXPECT_EQ(posterior["log_loss"].size(), posterior["accuracy"].size());
  EXPECT_EQ(posterior["ess"][0], 3.0);
  EXPECT_EQ(posterior["instances"][0], 2);
  EXPECT_GT(posterior["log_loss"][0].get<double>(), 0.0);
  EXPECT_NE(read_text(dir.file("e") + "/report.md").find("posterior composite, K = 3"), std::string::npos);
  for (const auto& e : read_jsonl(dir.file("e") + "/episodes.jsonl"))
    for (const auto& x : e["diagnostics"]["ess"]) EXPECT_EQ(x.get<double>(), 3.0) << "equally weighted samples";
  const CliResult replay = run_cli(dir, "replay --run '" + dir.file("e") + "'");
  EXPECT_EQ(replay.status, 0) << replay.out << replay.err;
  for (const char* wrong : {"posterior=smc", "likelihood=per_cell", "temperature=0"}) {
    const CliResult bad = run_cli(dir, "eval --config '" + dir.file("c.yaml") + "' --set hallucinating_oracle." +
                                           wrong + " --out '" + dir.file("bad") + "'");
    EXPECT_EQ(bad.status, 2) << wrong;
    const std::string key =
        std::string("hallucinating_oracle.") + std::string(wrong).substr(0, std::string(wrong).find('='));
    EXPECT_NE(bad.err.find(key), std::string::npos) << bad.err;
  }
}

TEST(Cli, OracleGapMeasuresTheOracleAgainstTheExactOptimumOnAnyThreadCount) {
  TempDir dir("cli_gap");
  write_text(dir.file("c.yaml"), kBaseConfig);
  const std::string base = "oracle-gap --config '" + dir.file("c.yaml") +
                           "' --set nodes=14 --set horizon=4 --set budget=60 --set \"eval.snapshot_steps=[4]\" "
                           "--set eval.worlds=3 --set eval.node_sets=4 ";
  const CliResult one = run_cli(dir, base + "--threads 1 --out '" + dir.file("g1") + "'");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_NE(one.out.find("oracle-gap: 12 instances"), std::string::npos) << one.out;
  const CliResult two = run_cli(dir, base + "--threads 2 --out '" + dir.file("g2") + "'");
  ASSERT_EQ(two.status, 0) << two.err;
  const auto a = nlohmann::json::parse(read_text(dir.file("g1") + "/oracle_gap.json"));
  const auto b = nlohmann::json::parse(read_text(dir.file("g2") + "/oracle_gap.json"));
  ASSERT_EQ(a["instances"].size(), 12u);
  for (std::size_t i = 0; i < a["instances"].size(); ++i) {
    const auto &x = a["instances"][i], &y = b["instances"][i];
    if (x.contains("skipped")) continue;
    EXPECT_TRUE(x["exact"]["proven_optimal"].get<bool>());
    for (const char* k : {"exact", "gcb", "oracle"}) EXPECT_EQ(x[k]["gain"], y[k]["gain"]) << k << " instance " << i;
    EXPECT_EQ(x["members"], y["members"]);
    EXPECT_LE(x["oracle"]["gain"].get<int>(), x["exact"]["gain"].get<int>()) << "no plan beats the optimum";
    EXPECT_GE(x["oracle"]["gain"].get<int>(), x["gcb"]["gain"].get<int>()) << "the family holds GCB alone";
  }
  EXPECT_EQ(a["summary"], b["summary"]);
  // Bad input: a clear one-line error, exit status 2.
  const CliResult bad = run_cli(dir, base + "--time-limit -1 --out '" + dir.file("g3") + "'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.first_err_line().find("--time-limit"), std::string::npos) << bad.err;
  const CliResult big = run_cli(dir, "oracle-gap --config '" + dir.file("c.yaml") +
                                         "' --set nodes=200 --set budget=1000 --out '" + dir.file("g4") + "'");
  EXPECT_EQ(big.status, 2);
  EXPECT_NE(big.first_err_line().find("set nodes smaller"), std::string::npos) << big.err;
}

TEST(CliProtocol, TheHallucinatingOracleOnMapsNeedsAPrior) {
  TempDir dir("cli_prior");
  explore_test::write_pgm_p5(dir.file("m.pgm"), block_map());
  write_text(dir.file("c.yaml"),
             map_config(dir.file("m.pgm"), "policies: [hallucinating_oracle]\ntravel: {known: truth}\n"));
  const CliResult r = run_cli(dir, "eval --config '" + dir.file("c.yaml") + "' --out '" + dir.file("o") + "'");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.first_err_line().find("hallucinating_oracle.prior"), std::string::npos) << r.err;
}

}  // namespace

namespace {

TEST(CliProtocol, APriorPoolThatWouldNotFitIsRefusedUpFront) {
  TempDir dir("cli_pool_memory");
  write_text(dir.file("c.yaml"), kBaseConfig);
  const std::string cmd = "eval --config '" + dir.file("c.yaml") +
                          "' --set policies=[hallucinating_oracle] --set "
                          "hallucinating_oracle.pool_size=400 --out '" +
                          dir.file("o") + "'";
  const CliResult r = run_cli(dir, cmd + " --threads 1");
  ASSERT_EQ(r.status, 0) << r.err;  // 400 small worlds fit without a limit
  const std::string limited = std::string("EXPLORE_MEMORY_LIMIT=1000000 '") + EXPLORE_BINARY + "' " + cmd + " 2>'" +
                              dir.file("err.txt") + "' >/dev/null";
  const int rc = std::system(limited.c_str());
  EXPECT_EQ(WEXITSTATUS(rc), 2);
  EXPECT_NE(read_text(dir.file("err.txt")).find("hallucinating_oracle.pool_size"), std::string::npos);
}

}  // namespace
