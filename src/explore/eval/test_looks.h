#pragma once
// The record of test-split evaluations: every `explore eval --split test` appends one line, so that
// how often a config's test split was looked at is known, not remembered (docs/CONFIG.md, "Splits").
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace explore {

/// The commit this build was made from ("unknown" outside a git checkout; "+dirty" with local edits).
const char* build_commit();

/// The hash of a resolved configuration that names its test split: everything but `policies`,
/// `threads` and `split` (which choose what runs on the instances, not the instances), as 16 hex digits.
std::string test_split_hash(const nlohmann::json& resolved);

struct TestLook {
  std::string log;  ///< the log file
  int looks = 0;    ///< entries with this config hash, this one included
};

/// The entries of `log` with the hash of `resolved` (0 when the log does not exist). A malformed line is
/// an InputError naming the log and the line; the evaluation checks this before it runs.
int count_test_looks(const std::string& log, const nlohmann::json& resolved);

/// Appends {time, commit, config_hash, config_path, out, policies} as one JSON line to `log` (created
/// with its folder when missing) and counts this hash's entries, this one included.
TestLook record_test_look(const std::string& log, const nlohmann::json& resolved, const std::string& config_path,
                          const std::string& out_dir, const std::vector<std::string>& policies);

/// Where the log goes by default: test_looks.jsonl in the output directory's parent (out/ for
/// out/pb-test), so that every run under one folder shares it.
std::string default_test_log(const std::string& out_dir);

}  // namespace explore
