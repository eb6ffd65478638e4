// The HTML report's data (eval/episode_trace.h, eval/html_report.h, web/FORMAT.md): the encodings, a
// trace whose deltas rebuild the episode's belief and coverage exactly, and the files explore eval
// writes beside report.html. The page itself is tested in a browser (web/test/e2e.mjs, ctest Web.*).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "explore/core/encode.h"
#include "explore/error.h"
#include "explore/episode/episode.h"
#include "explore/eval/episode_trace.h"
#include "explore/eval/html_report.h"
#include "explore/eval/report_page.h"
#include "explore/evaluation.h"
#include "explore/policy/policy.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace explore {
namespace {

using explore_test::read_text;
using explore_test::TempDir;
using explore_test::write_text;

/// Undoes FORMAT.md's delta code: absolute ascending indices.
std::vector<long long> undelta(const nlohmann::json& coded) {
  std::vector<long long> out;
  long long v = 0;
  for (std::size_t i = 0; i < coded.size(); ++i) {
    v = i == 0 ? coded[i].get<long long>() : v + coded[i].get<long long>();
    if (i > 0) {
      EXPECT_GE(coded[i].get<long long>(), 1) << "delta-coded lists ascend";
    }
    out.push_back(v);
  }
  return out;
}

/// The document of one data file: exploreLoad("kind", id, "base64 of gzip of JSON");
nlohmann::json decode_data_file(const std::string& path, const std::string& kind, std::size_t id) {
  const std::string text = read_text(path);
  const std::string head = "exploreLoad(\"" + kind + "\", " + std::to_string(id) + ", \"";
  EXPECT_EQ(text.rfind(head, 0), 0u) << path;
  const std::size_t end = text.rfind("\");");
  return nlohmann::json::parse(gzip_decompress(base64_decode(text.substr(head.size(), end - head.size()))));
}

TEST(Encode, Base64MatchesRfc4648AndGzipRoundTrips) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    EXPECT_EQ(base64_encode(plain), coded);
    EXPECT_EQ(base64_decode(coded), plain);
  }
  std::mt19937 rng(7);
  std::string bytes(100000, '\0');
  for (char& c : bytes) c = static_cast<char>(rng() % 7);  // compressible, every byte value path exercised below
  bytes[5] = '\xff';
  const std::string gz = gzip_compress(bytes);
  ASSERT_GE(gz.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f) << "gzip magic, which DecompressionStream(\"gzip\") expects";
  EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
  EXPECT_LT(gz.size(), bytes.size() / 2);
  EXPECT_EQ(gzip_decompress(gz), bytes);
  EXPECT_EQ(base64_decode(base64_encode(gz)), gz);
  EXPECT_THROW(gzip_decompress(gz.substr(0, gz.size() / 2)), InputError);
  EXPECT_THROW(gzip_decompress("not gzip at all"), InputError);
  EXPECT_THROW(base64_decode("Zm9"), InputError);
  EXPECT_THROW(base64_decode("Zm9*"), InputError);
}

TEST(EpisodeTrace, ItsDeltasRebuildTheBeliefAndTheCoverageOfEveryDecision) {
  const ProblemInstance instance = explore_test::laser_instance("block_world", 60, 11, 40, 32, 20.0);
  ExperimentConfig config;
  config.episode.budget = 200;
  config.episode.horizon = 8;
  config.sensor = LaserConfig{90, 32, 20.0};  // the instance's laser
  auto policy = explore::standard_policies()->make("average_entropy", config.policy);
  EpisodeTrace trace(instance, config);
  std::vector<int> every_step(config.episode.horizon + 1);
  for (int k = 0; k <= config.episode.horizon; ++k) every_step[k] = k;
  const EpisodeResult result = run_episode(instance, *policy, config.episode, 5, every_step, &trace);
  EpisodeRecord record;
  record.policy = "average_entropy";
  const nlohmann::json j = trace.to_json(record, result, 0, 0);

  const auto& states = j.at("states");
  const auto& decisions = j.at("decisions");
  const std::size_t actions = result.path.size() - 1;
  ASSERT_GE(actions, 3u);
  ASSERT_EQ(states.size(), actions + 1);
  ASSERT_EQ(decisions.size(), actions);
  ASSERT_EQ(j.at("routes").size(), actions);

  const float prior = static_cast<float>(config.episode.belief.prior);
  std::vector<int> level(instance.world->geometry.size(), -1);
  std::vector<char> covered(level.size(), 0);
  std::size_t covered_count = 0;
  for (std::size_t k = 0; k <= actions; ++k) {
    const auto cells = undelta(states[k]["belief"][0]);
    const auto& levels = states[k]["belief"][1];
    ASSERT_EQ(cells.size(), levels.size());
    for (std::size_t c = 0; c < cells.size(); ++c) level[static_cast<std::size_t>(cells[c])] = levels[c].get<int>();
    for (long long c : undelta(states[k]["covered"])) {
      EXPECT_FALSE(covered[static_cast<std::size_t>(c)]) << "a cell is covered once";
      EXPECT_EQ(instance.world->cells[static_cast<std::size_t>(c)], CellState::Occupied);
      covered[static_cast<std::size_t>(c)] = 1, ++covered_count;
    }
    // The snapshot after k actions is the belief the deltas must give.
    const auto& p = result.snapshots[k].probability;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (level[i] < 0)
        ASSERT_EQ(p[i], prior) << "cell " << i << " after " << k << " actions: never in a delta";
      else
        ASSERT_EQ(level[i], belief_level(p[i])) << "cell " << i << " after " << k << " actions";
    }
    if (k > 0) {
      EXPECT_NEAR(states[k]["cumulative"].get<double>(), result.cumulative_reward[k - 1], 1e-6)
          << "6 significant digits";
      EXPECT_EQ(static_cast<long long>(covered_count),
                std::llround(result.cumulative_reward[k - 1] * static_cast<double>(instance.coverable)));
    }
  }
  // Decisions: the chosen node is the next on the path, feasible, the best-scored, and has features.
  std::vector<char> has_metrics(instance.nodes.size(), 0);
  for (std::size_t k = 0; k < actions; ++k) {
    const auto& d = decisions[k];
    const int chosen = d["chosen"].get<int>();
    EXPECT_EQ(chosen, result.path[k + 1]);
    const auto feasible = undelta(d["feasible"]);
    const auto at = std::find(feasible.begin(), feasible.end(), chosen);
    ASSERT_NE(at, feasible.end());
    ASSERT_EQ(d["scores"].size(), feasible.size()) << "a heuristic scores every feasible node";
    const double best = d["scores"][static_cast<std::size_t>(at - feasible.begin())].get<double>();
    for (const auto& s : d["scores"]) EXPECT_LE(s.get<double>(), best);
    const auto metric_nodes = undelta(d["metrics"]["nodes"]);
    EXPECT_EQ(d["metrics"]["values"].size(), metric_nodes.size() * kMetricCount);
    for (long long n : metric_nodes) has_metrics[static_cast<std::size_t>(n)] = 1;
    for (long long n : feasible)
      EXPECT_TRUE(has_metrics[static_cast<std::size_t>(n)]) << "every feasible node's metrics are known";
    if (k == 0) {
      EXPECT_EQ(metric_nodes.size(), feasible.size());
    }
    const auto featured = undelta(d["features"]["nodes"]);
    EXPECT_NE(std::find(featured.begin(), featured.end(), chosen), featured.end());
    EXPECT_LE(featured.size(), kTracedFeatureCandidates + 1);
    EXPECT_EQ(d["features"]["values"].size(), featured.size() * kFeatureCount);
  }
}

TEST(EpisodeTrace, TheWorldIsRunLengthCodedInIndexOrder) {
  const ProblemInstance instance = explore_test::laser_instance("block_world", 40, 3, 10, 16, 10.0);
  const World& world = *instance.world;
  const nlohmann::json j = world_trace_json(world, 7);
  EXPECT_EQ(j["id"], 7);
  std::vector<CellState> cells;
  for (std::size_t i = 0; i < j["cells"].size(); i += 2)
    cells.insert(cells.end(), j["cells"][i + 1].get<std::size_t>(), static_cast<CellState>(j["cells"][i].get<int>()));
  EXPECT_EQ(cells, world.cells);
}

const char* kReportConfig = R"(seed: 3
budget: 100
horizon: 5
nodes: 30
world:
  generator: block_world
  width: 60
  height: 60
eval:
  worlds: 2
  node_sets: 1
  snapshot_steps: [5]
policies: [average_entropy, random]
)";

TEST(HtmlReport, EvalWritesThePageAndOneDataFilePerEpisodeAndWorld) {
  if (report_page_template().empty()) GTEST_SKIP() << "this build has no report page: " << report_page_missing_reason();
  TempDir dir("html_report");
  write_text(dir.file("config.yaml"), kReportConfig);
  EvaluationOptions options;
  options.config_path = dir.file("config.yaml");
  options.out_dir = dir.file("run");
  options.episodes = true;
  options.threads = 1;
  const EvaluationOutcome outcome = run_evaluation(options);
  ASSERT_TRUE(outcome.html_written) << outcome.html_skipped;

  const std::string html = read_text(dir.file("run/report.html"));
  EXPECT_EQ(html.find("@EXPLORE_DATA@"), std::string::npos);
  const std::string open = "<script id=\"explore-data\" type=\"application/json\">";
  const std::size_t begin = html.find(open);
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = html.find("</script>", begin);
  const nlohmann::json summary = nlohmann::json::parse(html.substr(begin + open.size(), end - begin - open.size()));
  EXPECT_EQ(summary["results"], nlohmann::json::parse(read_text(dir.file("run/results.json"))));
  ASSERT_EQ(summary["episodes"].size(), 4u) << "2 instances x 2 policies";
  ASSERT_EQ(summary["worlds"].size(), 2u);
  for (const auto& w : summary["worlds"]) {
    const nlohmann::json world = decode_data_file(dir.file("run/" + w["file"].get<std::string>()), "world", w["id"]);
    EXPECT_EQ(world["format"], 1);
    EXPECT_EQ(world["width"].get<int>() * world["height"].get<int>(), 3600);
  }
  const auto episodes = explore_test::read_jsonl(dir.file("run/episodes.jsonl"));
  for (std::size_t e = 0; e < 4; ++e) {
    const auto& entry = summary["episodes"][e];
    const nlohmann::json ep = decode_data_file(dir.file("run/" + entry["file"].get<std::string>()), "episode", e);
    EXPECT_EQ(ep["format"], 1);
    EXPECT_EQ(ep["policy"], episodes[e]["policy"]);
    EXPECT_EQ(ep["path"], episodes[e]["path"]);
    EXPECT_EQ(entry["bytes"].get<std::size_t>(),
              std::filesystem::file_size(dir.file("run/" + entry["file"].get<std::string>())));
    EXPECT_EQ(ep["decisions"][0]["scores"].is_null(), ep["policy"] == "random") << "random does not score nodes";
  }

  // The same files for any thread count; `explore replay --html` writes them again from the run.
  const std::string one = read_text(dir.file("run/report/episodes/000003.js"));
  const HtmlReportOutcome again = write_html_report(dir.file("run"), explore::standard_policies(), true, 2);
  EXPECT_EQ(again.episodes, 4u);
  EXPECT_EQ(read_text(dir.file("run/report/episodes/000003.js")), one);
  EXPECT_EQ(read_text(dir.file("run/report.html")), html);

  // An episodes.jsonl that the run does not reproduce is refused, naming the file and the episode.
  std::string jsonl = read_text(dir.file("run/episodes.jsonl"));
  const std::size_t rewards = jsonl.find("\"step_reward\":[");
  jsonl.insert(rewards + 15, "1");  // the first step's reward, 0.x, becomes 10.x
  write_text(dir.file("run/episodes.jsonl"), jsonl);
  explore_test::expect_input_error([&] { write_html_report(dir.file("run"), explore::standard_policies(), true, 1); },
                                   "episodes.jsonl: episode 0 (average_entropy, instance 0) does not reproduce");
  explore_test::expect_input_error(
      [&] { write_html_report(dir.file("nowhere"), explore::standard_policies(), true, 1); }, "results.json");

  // An eval without --episodes into the same folder writes the table and curves only: the doctored
  // episodes.jsonl of the earlier run beside it is not read.
  options.episodes = false;
  const EvaluationOutcome plain = run_evaluation(options);
  EXPECT_TRUE(plain.html_written);
  EXPECT_FALSE(std::filesystem::exists(dir.file("run/report/episodes/000000.js")));
}

}  // namespace
}  // namespace explore
