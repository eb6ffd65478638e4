#pragma once
// liboctomap as Debian builds it reports progress ("Reading binary octree type OcTree", " done.") and
// errors on std::cerr. While an OctoMapMessages object lives, std::cerr goes into a buffer, so a load
// or save prints nothing and a failure can quote OctoMap's reason. (Messages OctoMap prints with
// fprintf still reach stderr.) One at a time: std::cerr is process-wide.
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>

namespace explore {

class OctoMapMessages {
 public:
  OctoMapMessages() : lock_(mutex()), previous_(std::cerr.rdbuf(buffer_.rdbuf())) {}
  ~OctoMapMessages() { std::cerr.rdbuf(previous_); }
  OctoMapMessages(const OctoMapMessages&) = delete;
  OctoMapMessages& operator=(const OctoMapMessages&) = delete;
  /// " (OctoMap: <last ERROR line>)" or "".
  std::string reason() const {
    std::istringstream lines(buffer_.str());
    std::string line, last;
    while (std::getline(lines, line))
      if (line.rfind("ERROR: ", 0) == 0) last = line.substr(7);
    return last.empty() ? "" : " (OctoMap: " + last + ")";
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream buffer_;
  std::streambuf* previous_;
};

}  // namespace explore
