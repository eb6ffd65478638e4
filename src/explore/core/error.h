#pragma once
// Errors the user can fix (bad config, bad file, impossible problem). The CLI prints them as a single
// "error: ..." line and exits with status 2; everything else is a bug and exits with status 1.
#include <stdexcept>
#include <string>

namespace explore {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace explore
