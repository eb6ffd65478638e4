#pragma once
// The finished instances of an evaluation kept on disk, so that `explore eval` interrupted after hours
// (a test look with the hallucinating oracle) resumes where it stopped and loses nothing it had done.
// One checked file per instance holds that instance's encoded episodes and the fingerprint of what made
// them (configuration, build, model files); a resumed run reads the instances whose fingerprint matches
// and runs the rest, so its results are those of an uninterrupted run, bit for bit.
#include <cstddef>
#include <optional>
#include <string>

namespace explore {

class EvalCheckpoint {
 public:
  EvalCheckpoint() = default;  ///< keeps nothing
  /// Instances are kept in `dir` (created on the first store); only those made with `fingerprint` count.
  EvalCheckpoint(std::string dir, std::string fingerprint);

  bool active() const { return !dir_.empty(); }
  const std::string& dir() const { return dir_; }
  /// Instance `unit`'s bytes, if kept with this fingerprint. A damaged file is reported on stderr and
  /// treated as missing (the instance runs again).
  std::optional<std::string> load(std::size_t unit) const;
  /// Keeps instance `unit`'s bytes (atomically: a kill mid-write leaves the previous state).
  void store(std::size_t unit, const std::string& bytes) const;
  /// How many of the instances 0 … n − 1 are kept with this fingerprint.
  std::size_t count(std::size_t n) const;
  /// Removes the folder and everything in it (after the results are written).
  void remove() const;

 private:
  std::string path(std::size_t unit) const;
  std::optional<std::string> read(std::size_t unit, bool report_damage) const;
  std::string dir_, fingerprint_;
};

}  // namespace explore
