#include "explore/experiment/config_tree.h"

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "explore/error.h"

namespace explore {
namespace {

std::vector<std::string> split_dots(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  std::string part;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  return parts;
}

double parse_double_text(const std::string& text, bool& ok) {
  ok = true;
  if (text == "inf" || text == ".inf" || text == "infinity" || text == ".Inf" || text == "Infinity")
    return std::numeric_limits<double>::infinity();
  try {
    std::size_t pos = 0;
    const double v = std::stod(text, &pos);
    if (pos == text.size() && std::isfinite(v)) return v;
  } catch (...) {
  }
  ok = false;
  return 0;
}

/// Whether `s` is well-formed UTF-8 (no overlong forms, surrogates or code points above U+10FFFF): the
/// resolved configuration is written as JSON (results.json, config.json), which must be UTF-8.
bool valid_utf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int n = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the first continuation byte
    if (c < 0x80)
      n = 0;
    else if (c >= 0xC2 && c <= 0xDF)
      n = 1;
    else if (c == 0xE0)
      n = 2, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEC)
      n = 2;
    else if (c == 0xED)
      n = 2, hi = 0x9F;
    else if (c >= 0xEE && c <= 0xEF)
      n = 2;
    else if (c == 0xF0)
      n = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3)
      n = 3;
    else if (c == 0xF4)
      n = 3, hi = 0x8F;
    else
      return false;
    if (s.size() - i <= static_cast<std::size_t>(n)) return false;  // truncated sequence
    for (int k = 1; k <= n; ++k) {
      const auto b = static_cast<unsigned char>(s[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return false;
    }
    i += static_cast<std::size_t>(n) + 1;
  }
  return true;
}

}  // namespace

ConfigTree ConfigTree::load(const std::string& path, const std::vector<std::string>& overrides) {
  ConfigTree tree = path.empty() ? from_string("{}", "(defaults)") : from_file(path);
  for (const std::string& o : overrides) tree.apply_override(o);
  return tree;
}

ConfigTree ConfigTree::from_file(const std::string& path) {
  ConfigTree t;
  t.origin_ = path;
  try {
    t.root_ = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open config file");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (t.root_.IsNull()) t.root_ = YAML::Node(YAML::NodeType::Map);
  if (!t.root_.IsMap()) throw InputError(path + ": config must be a YAML mapping of keys to values");
  return t;
}

ConfigTree ConfigTree::from_string(const std::string& text, const std::string& origin) {
  ConfigTree t;
  t.origin_ = origin;
  try {
    t.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(origin + ": malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (t.root_.IsNull()) t.root_ = YAML::Node(YAML::NodeType::Map);
  if (!t.root_.IsMap()) throw InputError(origin + ": config must be a YAML mapping of keys to values");
  return t;
}

void ConfigTree::apply_override(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment + "': expected key=value (e.g. --set budget=1000)");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError("--set " + key + ": value '" + text + "' is not valid YAML");
  }
  const auto parts = split_dots(key);
  YAML::Node cur = root_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i].empty()) throw InputError("--set '" + assignment + "': empty key component");
    YAML::Node next = cur[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = cur[parts[i]];
    } else if (!next.IsMap()) {
      throw InputError("--set " + key + ": '" + parts[i] + "' is not a section");
    }
    cur.reset(next);  // rebind (plain assignment would overwrite the node's value)
  }
  cur[parts.back()] = value;
}

YAML::Node ConfigTree::find(const std::string& key) const {
  YAML::Node cur;
  cur.reset(root_);
  for (const auto& part : split_dots(key)) {
    if (!cur.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node next = static_cast<const YAML::Node&>(cur)[part];
    if (!next.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    cur.reset(next);
  }
  return cur;
}

bool ConfigTree::has(const std::string& key) const {
  const YAML::Node n = find(key);
  return n.IsDefined() && !n.IsNull();
}

std::string ConfigTree::where(const std::string& key) const { return origin_ + ": key '" + key + "'"; }

void ConfigTree::record(const std::string& key, nlohmann::json value) {
  used_.insert(key);
  nlohmann::json* cur = &resolved_;
  const auto parts = split_dots(key);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) cur = &(*cur)[parts[i]];
  (*cur)[parts.back()] = std::move(value);
}

double ConfigTree::get_double(const std::string& key, double fallback) {
  double v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    bool ok = n.IsScalar();
    if (ok) v = parse_double_text(n.Scalar(), ok);
    if (!ok) throw InputError(where(key) + " must be a number");
  }
  record(key, std::isinf(v) ? nlohmann::json("inf") : nlohmann::json(v));
  return v;
}

int ConfigTree::get_int(const std::string& key, int fallback) {
  int v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    bool ok = n.IsScalar();
    if (ok) {
      try {
        std::size_t pos = 0;
        const long long x = std::stoll(n.Scalar(), &pos);
        ok = pos == n.Scalar().size() && x >= std::numeric_limits<int>::min() && x <= std::numeric_limits<int>::max();
        v = static_cast<int>(x);
      } catch (...) {
        ok = false;
      }
    }
    if (!ok) throw InputError(where(key) + " must be an integer");
  }
  record(key, v);
  return v;
}

std::uint64_t ConfigTree::get_uint64(const std::string& key, std::uint64_t fallback) {
  std::uint64_t v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    bool ok = n.IsScalar() && !n.Scalar().empty() && n.Scalar()[0] != '-';
    if (ok) {
      try {
        std::size_t pos = 0;
        v = std::stoull(n.Scalar(), &pos);
        ok = pos == n.Scalar().size();
      } catch (...) {
        ok = false;
      }
    }
    if (!ok) throw InputError(where(key) + " must be a non-negative integer");
  }
  record(key, v);
  return v;
}

bool ConfigTree::get_bool(const std::string& key, bool fallback) {
  bool v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    try {
      v = n.as<bool>();
    } catch (const YAML::Exception&) {
      throw InputError(where(key) + " must be true or false");
    }
  }
  record(key, v);
  return v;
}

std::string ConfigTree::get_string(const std::string& key, const std::string& fallback) {
  std::string v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsScalar()) throw InputError(where(key) + " must be a string");
    v = n.Scalar();
    if (!valid_utf8(v)) throw InputError(where(key) + " must be UTF-8 text");
  }
  record(key, v);
  return v;
}

std::vector<std::string> ConfigTree::get_strings(const std::string& key, const std::vector<std::string>& fallback) {
  std::vector<std::string> v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsSequence()) throw InputError(where(key) + " must be a list, e.g. [a, b]");
    v.clear();
    for (const auto& item : n) {
      if (!item.IsScalar()) throw InputError(where(key) + " must be a list of strings");
      if (!valid_utf8(item.Scalar())) throw InputError(where(key) + " must be a list of UTF-8 strings");
      v.push_back(item.Scalar());
    }
  }
  record(key, v);
  return v;
}

std::vector<double> ConfigTree::get_doubles(const std::string& key, const std::vector<double>& fallback) {
  std::vector<double> v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsSequence()) throw InputError(where(key) + " must be a list of numbers");
    v.clear();
    for (const auto& item : n) {
      bool ok = item.IsScalar();
      double x = 0;
      if (ok) x = parse_double_text(item.Scalar(), ok);
      if (!ok || std::isinf(x)) throw InputError(where(key) + " must be a list of finite numbers");
      v.push_back(x);
    }
  }
  record(key, v);
  return v;
}

std::vector<int> ConfigTree::get_ints(const std::string& key, const std::vector<int>& fallback) {
  std::vector<int> v = fallback;
  const YAML::Node n = find(key);
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsSequence()) throw InputError(where(key) + " must be a list of integers");
    v.clear();
    for (const auto& item : n) {
      try {
        v.push_back(item.as<int>());
      } catch (const YAML::Exception&) {
        throw InputError(where(key) + " must be a list of integers");
      }
    }
  }
  record(key, v);
  return v;
}

void ConfigTree::check_unknown_keys() const {
  std::function<void(const YAML::Node&, const std::string&)> walk = [&](const YAML::Node& node,
                                                                        const std::string& prefix) {
    for (const auto& kv : node) {
      const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
      if (used_.count(key)) continue;
      if (kv.second.IsMap()) {
        walk(kv.second, key);
        continue;
      }
      throw InputError(where(key) + " is not a known setting (see docs/CONFIG.md)");
    }
  };
  walk(root_, "");
}

InputError with_origin(const ConfigTree& t, const InputError& e) {
  const std::string message = e.what(), prefix = t.origin() + ": ";
  return InputError(message.rfind(prefix, 0) == 0 ? message : prefix + message);
}

}  // namespace explore
