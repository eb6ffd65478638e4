// Fuzz target: model files (QModel::load; the checked container, then the dlib random-forest or
// XGBoost payload). A fuzzer cannot fix the container's checksum, so the first byte picks a mode:
//   0: the rest is the file as is (container header, kind, version, size and checksum checks);
//   1: the rest is the model payload, wrapped in a valid container of this version (kind length, kind,
//      feature count, feature names and flags);
//   2: the rest is a random_forest library payload (dlib), after this build's model header
//      (QModel::payload_header) in a valid container;
//   3: the rest is an xgboost_boosted library payload (UBJSON / JSON), likewise.
// A model that loads must also predict: a few feature vectors go through it.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/learn/q_model.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const std::string path = fuzz::scratch_path("model.bin");
  auto write = [&](const std::string& payload) {
    explore::write_checked_file(path, "model", explore::QModel::kFormatVersion, payload);
  };
  switch (data[0] % 4) {
    case 0:
      fuzz::write_file(path, rest);
      break;
    case 1:
      write(rest);
      break;
    case 2:
      write(explore::QModel::payload_header("random_forest") + rest);
      break;
    default:
      write(explore::QModel::payload_header("xgboost_boosted") + rest);
      break;
  }
  try {
    const explore::QModel model = explore::QModel::load(path);
    std::vector<explore::FeatureVector> rows(4);
    for (int i = 0; i < explore::kFeatureCount; ++i) {
      rows[0][i] = 0.0f;
      rows[1][i] = 1.0f;
      rows[2][i] = -1e30f;
      rows[3][i] = std::numeric_limits<float>::quiet_NaN();
    }
    (void)model.predict(rows);
    (void)model.predict(rows[1]);
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
