// The files training writes besides the models: the aggregated data set and one checkpoint per
// iteration, in checked containers (core/checked_file.h).
#include "explore/learn/training_files.h"

#include <cstring>

#include "explore/core/bytes.h"
#include "explore/core/checked_file.h"
#include "explore/error.h"

namespace explore {

namespace {
// Version 4: records of 24 features, q, iteration and state (version 3 had 20 features, version 2 no
// state, version 1 16 features; such files are refused by their version).
constexpr std::uint32_t kDatasetVersion = 4;
constexpr std::uint32_t kCheckpointVersion = 4;
}  // namespace

void save_dataset(const std::vector<DataPoint>& data, const std::string& path) {
  // Little-endian raw records: kFeatureCount floats, q, iteration, state.
  std::string payload;
  const std::uint64_t n = data.size();
  payload.append(reinterpret_cast<const char*>(&n), sizeof n);
  for (const auto& d : data) {
    payload.append(reinterpret_cast<const char*>(d.features.data()), sizeof(float) * kFeatureCount);
    payload.append(reinterpret_cast<const char*>(&d.q), sizeof d.q);
    payload.append(reinterpret_cast<const char*>(&d.iteration), sizeof d.iteration);
    payload.append(reinterpret_cast<const char*>(&d.state), sizeof d.state);
  }
  write_checked_file(path, "dataset", kDatasetVersion, payload);
}

std::vector<DataPoint> load_dataset(const std::string& path) {
  const std::string payload = read_checked_file(path, "dataset", kDatasetVersion);
  constexpr std::size_t kRecord = sizeof(float) * kFeatureCount + sizeof(float) + 2 * sizeof(std::uint32_t);
  std::uint64_t n = 0;
  if (payload.size() < sizeof n) throw InputError(path + ": truncated dataset");
  std::memcpy(&n, payload.data(), sizeof n);
  // Divide, not multiply: a fuzzed count times the record size can wrap around and match (fuzz_checkpoint).
  const std::size_t body = payload.size() - sizeof n;
  if (n > body / kRecord || body != n * kRecord)
    throw InputError(path + ": dataset size does not match its record count");
  std::vector<DataPoint> data(n);
  const char* p = payload.data() + sizeof n;
  for (auto& d : data) {
    std::memcpy(d.features.data(), p, sizeof(float) * kFeatureCount);
    p += sizeof(float) * kFeatureCount;
    std::memcpy(&d.q, p, sizeof d.q);
    p += sizeof d.q;
    std::memcpy(&d.iteration, p, sizeof d.iteration);
    p += sizeof d.iteration;
    std::memcpy(&d.state, p, sizeof d.state);
    p += sizeof d.state;
  }
  return data;
}

void save_iteration_checkpoint(const IterationCheckpoint& c, const std::string& path) {
  ByteWriter w;
  const IterationRecord& r = c.record;
  w.put<std::int32_t>(r.iteration);
  w.put<double>(r.beta);
  w.put<std::uint64_t>(r.data_points);
  w.put<double>(r.validation.mean), w.put<double>(r.validation.low), w.put<double>(r.validation.high);
  w.put<std::int32_t>(r.validation.n);
  w.put<double>(r.collect_seconds), w.put<double>(r.train_seconds), w.put<double>(r.validate_seconds);
  w.put<double>(r.wall_seconds);
  w.put_vector(c.data);
  write_checked_file(path, "checkpoint", kCheckpointVersion, w.take());
}

IterationCheckpoint load_iteration_checkpoint(const std::string& path) {
  const std::string payload = read_checked_file(path, "checkpoint", kCheckpointVersion);
  IterationCheckpoint c;
  IterationRecord& r = c.record;
  try {
    ByteReader in(payload);
    r.iteration = in.get<std::int32_t>();
    r.beta = in.get<double>();
    r.data_points = in.get<std::uint64_t>();
    r.validation.mean = in.get<double>(), r.validation.low = in.get<double>(), r.validation.high = in.get<double>();
    r.validation.n = in.get<std::int32_t>();
    r.collect_seconds = in.get<double>(), r.train_seconds = in.get<double>(), r.validate_seconds = in.get<double>();
    r.wall_seconds = in.get<double>();
    c.data = in.get_vector<DataPoint>();
    if (!in.done()) throw InputError(path + ": checkpoint has trailing bytes");
  } catch (const std::logic_error&) {
    throw InputError(path + ": truncated checkpoint");
  }
  if (r.iteration < 1 || r.data_points < c.data.size())
    throw InputError(path + ": checkpoint record is inconsistent (iteration " + std::to_string(r.iteration) + ")");
  for (const auto& d : c.data)
    if (d.iteration != static_cast<std::uint32_t>(r.iteration))
      throw InputError(path + ": checkpoint holds a data point of another iteration");
  return c;
}

}  // namespace explore
