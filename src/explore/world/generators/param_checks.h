#pragma once
// The parameter checks that the generators share; each throws InputError "<field>: <what>".
#include <cmath>
#include <string>

#include "explore/error.h"

namespace explore::param_checks {

inline void require(bool ok, const std::string& field, const std::string& what) {
  if (!ok) throw InputError(field + ": " + what);
}
inline void require_positive(double v, const std::string& field) {
  require(v > 0 && std::isfinite(v), field, "must be positive");
}
inline void require_non_negative(double v, const std::string& field) {
  require(v >= 0 && std::isfinite(v), field, "must be >= 0");
}
/// prefix + name + "_min" and "_max": both positive, min <= max.
inline void require_range(double lo, double hi, const std::string& prefix, const std::string& name) {
  require_positive(lo, prefix + name + "_min");
  require_positive(hi, prefix + name + "_max");
  require(lo <= hi, prefix + name + "_min", "must be <= " + name + "_max");
}
inline void require_probability(double v, const std::string& field) {
  require(v >= 0 && v <= 1, field, "must be in [0, 1]");
}
/// Whole counts in [min_allowed, max_allowed] with min <= max.
inline void require_counts(int lo, int hi, int min_allowed, int max_allowed, const std::string& prefix,
                           const std::string& name) {
  require(lo >= min_allowed, prefix + name + "_min", "must be >= " + std::to_string(min_allowed));
  require(hi <= max_allowed, prefix + name + "_max", "must be <= " + std::to_string(max_allowed));
  require(lo <= hi, prefix + name + "_min", "must be <= " + name + "_max");
}

}  // namespace explore::param_checks
