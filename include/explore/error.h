#pragma once
// explore::InputError: what every public function throws for input a user can fix (a malformed file, a
// wrong or missing value, an impossible problem), with a one-line message that names the file or field.
// Anything else thrown is a bug. Catch it by type:
//
//   try { planner = explore::Planner::from_config_file(path); }
//   catch (const explore::InputError& e) { std::fprintf(stderr, "%s\n", e.what()); return 2; }
#include <stdexcept>
#include <string>

namespace explore {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace explore
