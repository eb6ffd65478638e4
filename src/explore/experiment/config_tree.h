#pragma once
// Strict reading of YAML configuration: every key read is recorded with its effective value (so the
// resolved configuration, defaults included, can be written out), command-line overrides are applied
// by dotted path, and any key the program never read is reported as an error (a typo never becomes a
// silent default).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "explore/error.h"

namespace explore {

class ConfigTree {
 public:
  /// Parses a YAML file; throws InputError naming the file for a missing or malformed file.
  static ConfigTree from_file(const std::string& path);
  /// from_file(path), or every default when `path` is empty, with `overrides` ("dotted.key=value", as
  /// --set) applied in order.
  static ConfigTree load(const std::string& path, const std::vector<std::string>& overrides);
  /// Parses YAML text (`origin` names it in messages).
  static ConfigTree from_string(const std::string& text, const std::string& origin);

  /// Applies "dotted.key=value"; value is parsed as YAML ("[a,b]" is a list, "12" a number).
  void apply_override(const std::string& assignment);

  bool has(const std::string& key) const;
  double get_double(const std::string& key, double fallback);
  int get_int(const std::string& key, int fallback);
  std::uint64_t get_uint64(const std::string& key, std::uint64_t fallback);
  bool get_bool(const std::string& key, bool fallback);
  std::string get_string(const std::string& key, const std::string& fallback);
  std::vector<std::string> get_strings(const std::string& key, const std::vector<std::string>& fallback);
  std::vector<int> get_ints(const std::string& key, const std::vector<int>& fallback);
  std::vector<double> get_doubles(const std::string& key, const std::vector<double>& fallback);
  /// Marks a key as read without recording it (for optional keys whose absence is meaningful).
  void mark_used(const std::string& key) { used_.insert(key); }

  /// Throws InputError for the first key present in the tree that was never read.
  void check_unknown_keys() const;

  /// Every key read, with its effective value (doubles that are infinite are written as "inf").
  const nlohmann::json& resolved() const { return resolved_; }
  const std::string& origin() const { return origin_; }

  /// "error prefix" for a key: "<origin>: key 'a.b'".
  std::string where(const std::string& key) const;

 private:
  YAML::Node find(const std::string& key) const;
  void record(const std::string& key, nlohmann::json value);
  template <class T>
  T scalar(const std::string& key, const char* kind) const;

  YAML::Node root_;
  std::string origin_;
  std::set<std::string> used_;
  nlohmann::json resolved_ = nlohmann::json::object();
};

/// Prefixes the config file to a message from a validate() ("world.width: ..."). The tree's own
/// messages (ConfigTree::where) already start with it and are kept as they are, so the file is named once.
InputError with_origin(const ConfigTree& tree, const InputError& error);

}  // namespace explore
