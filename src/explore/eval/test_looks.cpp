#include "explore/eval/test_looks.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/core/files.h"
#include "explore_git_commit.h"

namespace explore {

const char* build_commit() { return EXPLORE_GIT_COMMIT; }

std::string test_split_hash(const nlohmann::json& resolved) {
  nlohmann::json problem = resolved;
  for (const char* key : {"policies", "threads", "split"}) problem.erase(key);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(problem.dump())));
  return hex;
}

std::string default_test_log(const std::string& out_dir) {
  std::filesystem::path out(out_dir);
  if (out.filename().empty()) out = out.parent_path();  // "out/pb-test/"
  const std::filesystem::path parent = out.parent_path();
  return ((parent.empty() ? std::filesystem::path(".") : parent) / "test_looks.jsonl").string();
}

int count_test_looks(const std::string& log, const nlohmann::json& resolved) {
  const std::string hash = test_split_hash(resolved);
  int looks = 0;
  std::ifstream in(log);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("config_hash"))
      throw InputError(log + ": line " + std::to_string(n) + " is not a test-look record");
    looks += j["config_hash"] == hash;
  }
  return looks;
}

TestLook record_test_look(const std::string& log, const nlohmann::json& resolved, const std::string& config_path,
                          const std::string& out_dir, const std::vector<std::string>& policies) {
  TestLook out;
  out.log = log;
  const std::string hash = test_split_hash(resolved);
  const std::filesystem::path folder = std::filesystem::path(log).parent_path();
  if (!folder.empty()) ensure_directory(folder.string());
  out.looks = count_test_looks(log, resolved);
  char when[32];
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc);
  const nlohmann::json entry = {{"time", when},          {"commit", build_commit()}, {"config_hash", hash},
                                {"config", config_path}, {"out", out_dir},           {"policies", policies}};
  std::ofstream app(log, std::ios::app);
  app << entry.dump() << "\n";
  app.flush();
  if (!app) throw InputError(log + ": cannot append the test-look record");
  ++out.looks;
  return out;
}

}  // namespace explore
