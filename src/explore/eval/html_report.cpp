#include "explore/eval/html_report.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "explore/core/encode.h"
#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/core/parallel.h"
#include "explore/eval/episode_trace.h"
#include "explore/eval/episodes.h"
#include "explore/eval/report_page.h"

namespace explore {

namespace {

constexpr std::string_view kDataPlaceholder = "@EXPLORE_DATA@";

std::string numbered(std::size_t n, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%0*zu", digits, n);
  return text;
}

/// One data file: a script statement the page runs when it adds the file (file:// allows no fetch).
std::string data_script(const char* kind, std::size_t id, const nlohmann::json& document) {
  return "exploreLoad(\"" + std::string(kind) + "\", " + std::to_string(id) + ", \"" +
         base64_encode(gzip_compress(document.dump())) + "\");\n";
}

/// JSON that can stand inside a <script> element: no "</script>" (or any '<') in it.
std::string script_safe(const nlohmann::json& j) {
  const std::string text = j.dump();
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": not found");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    throw InputError(path + ": not valid JSON");
  }
}

}  // namespace

HtmlReportOutcome write_html_report(const std::string& run_dir, std::shared_ptr<const PolicyRegistry> registry,
                                    bool with_episodes, int threads,
                                    const std::function<void(std::size_t, std::size_t)>& progress) {
  HtmlReportOutcome out;
  const std::string_view page = report_page_template();
  if (page.empty()) {
    out.skipped = std::string(report_page_missing_reason());
    return out;
  }
  const std::string results_path = run_dir + "/results.json";
  const ExperimentConfig config = read_results_config(results_path, std::move(registry));
  const nlohmann::json results = read_json_file(results_path);
  const std::string episodes_path = run_dir + "/episodes.jsonl";
  std::vector<EpisodeRecord> records;
  if (with_episodes) records = read_episodes_jsonl(episodes_path);  // not an older run's file left beside it

  // Episodes of one instance run together on one rebuilt instance; each world's file is written by
  // the first instance on it.
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [first, last) records
  for (std::size_t e = 0; e < records.size(); ++e) {
    if (e == 0 || records[e].world != records[e - 1].world || records[e].node_set != records[e - 1].node_set)
      groups.push_back({e, e});
    groups.back().second = e + 1;
  }
  std::map<std::size_t, std::size_t> world_ids;  // world index -> id in the report
  std::vector<bool> writes_world(groups.size(), false);
  for (std::size_t g = 0; g < groups.size(); ++g)
    if (world_ids.emplace(records[groups[g].first].world, world_ids.size()).second) writes_world[g] = true;

  const std::string data_dir = run_dir + "/report";
  std::filesystem::remove_all(data_dir);  // no episode of an earlier report stays behind
  ensure_directory(data_dir + "/episodes");
  ensure_directory(data_dir + "/worlds");
  std::vector<std::size_t> episode_bytes(records.size(), 0), world_bytes(world_ids.size(), 0);
  std::vector<int> world_dims(world_ids.size(), 2);
  parallel_for(
      groups.size(), resolve_threads(threads),
      [&](std::size_t g) {
        const auto [first, last] = groups[g];
        const auto instance = rebuild_instance(config, records[first]);
        const std::size_t world_id = world_ids.at(records[first].world);
        if (writes_world[g]) {
          const std::string text = data_script("world", world_id, world_trace_json(*instance->world, world_id));
          write_file_atomic(data_dir + "/worlds/" + numbered(world_id, 4) + ".js", text);
          world_bytes[world_id] = text.size();
          world_dims[world_id] = instance->world->geometry.volumetric() ? 3 : 2;
        }
        for (std::size_t e = first; e < last; ++e) {
          EpisodeTrace trace(*instance, config);
          const ReplayOutcome o = replay_episode(config, *instance, records[e], {}, &trace);
          if (!o.ok())
            throw InputError(episodes_path + ": episode " + std::to_string(e) + " (" + records[e].policy +
                             ", instance " + std::to_string(records[e].instance) +
                             ") does not reproduce its record: " + o.detail);
          const std::string text = data_script("episode", e, trace.to_json(records[e], o.result, e, world_id));
          write_file_atomic(data_dir + "/episodes/" + numbered(e, 6) + ".js", text);
          episode_bytes[e] = text.size();
        }
      },
      [&](std::size_t done) {
        if (progress) progress(done, groups.size());
      });

  nlohmann::json worlds = nlohmann::json::array(), episodes = nlohmann::json::array();
  for (const auto& [index, id] : world_ids) {
    (void)index;
    worlds.push_back({{"id", id},
                      {"file", "report/worlds/" + numbered(id, 4) + ".js"},
                      {"bytes", world_bytes[id]},
                      {"dims", world_dims[id]}});
  }
  for (std::size_t e = 0; e < records.size(); ++e) {
    const EpisodeRecord& r = records[e];
    episodes.push_back({{"id", e},
                        {"instance", r.instance},
                        {"world", world_ids.at(r.world)},
                        {"node_set", r.node_set},
                        {"policy", r.policy},
                        {"final", r.cumulative_reward.empty() ? 0.0 : r.cumulative_reward.back()},
                        {"file", "report/episodes/" + numbered(e, 6) + ".js"},
                        {"bytes", episode_bytes[e]}});
    out.largest_episode_bytes = std::max(out.largest_episode_bytes, episode_bytes[e]);
    out.episode_bytes += episode_bytes[e];
  }
  const std::string split = results.value("split", std::string("dev"));
  const nlohmann::json summary = {{"format", 1},
                                  {"title", "explore eval: " + run_dir + " (" + split + " split)"},
                                  {"generated_by", std::string("explore ") + EXPLORE_VERSION},
                                  {"results", results},
                                  {"worlds", std::move(worlds)},
                                  {"episodes", std::move(episodes)}};
  std::string html(page);
  const std::size_t at = html.find(kDataPlaceholder);
  if (at == std::string::npos || html.find(kDataPlaceholder, at + 1) != std::string::npos)
    throw std::logic_error("the embedded report page must hold exactly one data placeholder");
  html.replace(at, kDataPlaceholder.size(), script_safe(summary));
  write_file_atomic(run_dir + "/report.html", html);
  out.written = true;
  out.episodes = records.size();
  out.worlds = world_ids.size();
  out.page_bytes = html.size();
  return out;
}

}  // namespace explore
