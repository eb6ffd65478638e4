// Regression tests for the inputs the libFuzzer targets found (fuzz/, docs/FUZZING.md): each one
// crashed, wrote out of bounds, allocated without bound or escaped as another exception type before its
// fix, and must now end in one InputError that names the file (or the config key). The inputs are the
// fuzzers' reproducers cut down by hand to what triggers the fault. Tests marked "review" cover faults
// found while writing the targets (reading the third-party readers), which the fuzzers then could not
// reach any more.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <functional>
#include <string>

#include "explore/core/checked_file.h"
#include "explore/error.h"
#include "explore/eval/episodes.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/q_model.h"
#include "explore/learn/regressor.h"
#include "explore/learn/trainer.h"
#include "explore/io/map_import.h"
#include "explore/io/scene_import.h"
#include "explore/experiment/standard_policies.h"
#include "test_util.h"

namespace {

using explore::BoostConfig;
using explore::InputError;
using explore_test::TempDir;
using explore_test::write_text;

/// Runs `f`; it must throw an InputError whose message starts with `prefix` and contains `part`.
void expect_input_error(const std::function<void()>& f, const std::string& prefix, const std::string& part = "") {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(prefix, 0), 0u) << m;
    EXPECT_NE(m.find(part), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

/// What fuzz/fuzz_config.cpp does with a config text (and `explore eval` before it runs anything).
void read_config(const std::string& text) {
  explore::ConfigTree tree = explore::ConfigTree::from_string(text, "fuzz.yaml");
  explore::read_experiment(tree, explore::standard_policies());
  explore::read_train_config(tree);
  tree.check_unknown_keys();
  (void)tree.resolved().dump(2);
}

/// load_scene with the settings of the scene fuzz targets.
void load_scene_file(const std::string& path, const std::string& up = "+z") {
  explore::SceneImportConfig config;
  config.resolution = 0.05;
  config.margin = 0.1;
  config.max_voxels = 200000;
  config.up = up;
  explore::load_scene(path, config);
}

// ---------------------------------------------------------------------------------------------------
// Configuration (fuzz_config)

// A file name that is not UTF-8 was recorded in the resolved configuration, whose JSON dump (results.json,
// config.json) then threw nlohmann::json::type_error: "error: internal" instead of a config error.
TEST(FuzzRegression, ConfigStringThatIsNotUtf8IsAnInputErrorNamingTheKey) {
  expect_input_error([] { read_config("world:\n  maps: [\"a\xff.pgm\"]\n"); }, "fuzz.yaml: key 'world.maps'", "UTF-8");
  expect_input_error([] { read_config("policies: [\"gr\xc3\"]\n"); }, "fuzz.yaml: key 'policies'", "UTF-8");
  EXPECT_NO_THROW(read_config("world:\n  maps: [\"caf\xc3\xa9.pgm\"]\n"));  // valid UTF-8 is fine
}

// A world.maps / world.scenes entry longer than the file system allows made std::filesystem::exists
// throw filesystem_error (std::terminate in the fuzzer, "error: internal" in the tool).
TEST(FuzzRegression, OverlongFileNameInTheConfigIsNotAnInternalError) {
  const std::string name(300, 'a');
  EXPECT_NO_THROW(read_config("world:\n  scenes: [" + name + ".ply]\n"));
  EXPECT_NO_THROW(read_config("world:\n  maps: [" + name + ".pgm]\n  resolution: 0.05\n"));
  expect_input_error([&] { explore::load_pgm_map(name + ".pgm", 0.05); }, name + ".pgm: ");
}

// eval.worlds x eval.node_sets was multiplied in int (ExperimentConfig::instance_count): 100000 x 100000
// overflowed (UBSan: signed integer overflow), found by running a hand-written config through
// fuzz_config. The product is now bounded, naming the keys.
TEST(FuzzRegression, InstanceCountThatOverflowsIntIsRefused) {
  expect_input_error([] { read_config("eval:\n  worlds: 100000\n  node_sets: 100000\n"); },
                     "fuzz.yaml: key 'eval.node_sets'", "instances");
  EXPECT_NO_THROW(read_config("eval:\n  worlds: 1000\n  node_sets: 1000\n"));
}

// Review: the origin was prefixed twice to errors of keys read inside the world source ("fuzz.yaml:
// fuzz.yaml: key 'world.max_voxels' ...").
TEST(FuzzRegression, ConfigErrorsNameTheFileOnce) {
  try {
    read_config("world:\n  scenes: [a.ply]\n  max_voxels: -3\n");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("fuzz.yaml: key 'world.max_voxels'", 0), 0u) << e.what();
  }
}

// ---------------------------------------------------------------------------------------------------
// Scenes (fuzz_ply, fuzz_obj, fuzz_pcd, fuzz_octomap_bt, fuzz_octomap_ot)

const std::string kPlyTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

// A polygon (more than 3 corners) with an index past the vertices: Open3D's ear clipping read
// vertices_[index] (SEGV inside libOpen3D). Now refused before Open3D sees the file.
// Assimp's STL importer leaked its meshes on ASCII files it could not read to the end (found by
// fuzz_stl): now refused by check_stl_file before Assimp sees them; a well-formed file still loads.
TEST(FuzzRegression, StlThatAssimpCannotFinishIsRefusedFirst) {
  TempDir dir("fuzz_stl");
  auto facet = [](const std::string& second_vertex) {
    return "  facet normal 0 0 1\n    outer loop\n      vertex 0.1 0.1 0.1\n" + second_vertex +
           "      vertex 0.1 0.4 0.1\n    endloop\n  endfacet\n";
  };
  const std::string good =
      "solid t\n" + facet("      vertex 0.4 0.1 0.1\n") + facet("      vertex 0.4 0.2 0.3\n") + "endsolid t\n";
  write_text(dir.file("good.stl"), good);
  EXPECT_NO_THROW(load_scene_file(dir.file("good.stl")));
  const std::pair<const char*, const char*> bad[] = {
      {"      vertex \n0.4 0.1 0.1\n", "expected 3 numbers"},
      {"      vertex 0.4 \r0.1 0.1\n", "expected 3 numbers"},
      {"      vertex 0.4 0x4 0.1\n", "'0x4' is not a decimal number"},
      {"      vertex 0.4 inf 0.1\n", "'inf' is not a decimal number"},
      {"      vertex 0.4 0.1 0.1\v\n", "not printable ASCII"},
  };
  for (const auto& [vertex, why] : bad) {
    const std::string path = dir.file("bad.stl");
    write_text(path, "solid t\n" + facet(vertex) + "endsolid t\n");
    expect_input_error([&] { load_scene_file(path); }, path + ": not a valid STL (line ", why);
  }
  write_text(dir.file("open.stl"), "solid t\n" + facet("      vertex 0.4 0.1 0.1\n"));
  expect_input_error([&] { load_scene_file(dir.file("open.stl")); }, dir.file("open.stl") + ": ",
                     "ends inside a solid");
}

TEST(FuzzRegression, PlyPolygonWithAnIndexPastTheVerticesIsRefused) {
  TempDir dir("fuzz_ply_index");
  const std::string path = dir.file("quad.ply");
  write_text(path, kPlyTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n4 0 1 2 100000000\n");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "refers to vertex");
  write_text(path, kPlyTriangleHeader + "0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "refers to vertex");
}

// Review: a header count far beyond the file made Open3D allocate it (points_.resize(count)).
TEST(FuzzRegression, PlyCountsBeyondTheFileAreRefused) {
  TempDir dir("fuzz_ply_count");
  const std::string path = dir.file("cloud.ply");
  write_text(path,
             "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
             "property float y\nproperty float z\nend_header\n");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "truncated");
}

// Finite coordinates near 1e308 overflowed in the rotation to world.up; the non-finite bounds gave a
// grid of -inf voxels, converted to int (UBSan: "-inf is outside the range of representable values").
TEST(FuzzRegression, PlyCoordinatesThatOverflowTheRotationAreRefused) {
  TempDir dir("fuzz_ply_huge");
  const std::string path = dir.file("huge.ply");
  std::string header = kPlyTriangleHeader;
  for (std::size_t at; (at = header.find("float")) != std::string::npos;) header.replace(at, 5, "double");
  write_text(path, header + "1.5e308 -1.5e308 1.5e308\n-1.5e308 1.5e308 1.5e308\n1.5e308 1.5e308 -1.5e308\n3 0 1 2\n");
  expect_input_error([&] { load_scene_file(path, "0.3 -1 0.2"); }, path + ": ", "too large");
}

// An OBJ face naming a vertex past the end, in a file with normals: Open3D wrote vertex_normals_[index]
// out of bounds (heap corruption, "attempting free on address which was not malloc()-ed").
TEST(FuzzRegression, ObjFaceIndexPastTheVerticesIsRefused) {
  TempDir dir("fuzz_obj_index");
  const std::string path = dir.file("bad.obj");
  write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 9//1\n");
  expect_input_error([&] { load_scene_file(path); }, path + " line 5: ", "vertex index 9");
  write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n");
  expect_input_error([&] { load_scene_file(path); }, path + " line 5: ", "normal index 2");
  write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  expect_input_error([&] { load_scene_file(path); }, path + " line 4: ", "vertex index -4");
  write_text(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NO_THROW(load_scene_file(path));
}

// FIELDS with normal_x but not all three normals: Open3D sized no normals but wrote normal_x into them
// (SEGV on a null pointer inside libOpen3D).
TEST(FuzzRegression, PcdWithPartialNormalsIsRefused) {
  TempDir dir("fuzz_pcd_normals");
  const std::string path = dir.file("partial.pcd");
  write_text(path,
             "FIELDS x y z normal_x\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\n"
             "DATA ascii\n0 0 0 1\n");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "normal_x, normal_y and normal_z");
}

// Review: Open3D's PCD reader allocates POINTS points (and, for binary_compressed, the sizes in the
// data) before reading; a negative SIZE gave negative field offsets.
TEST(FuzzRegression, PcdHeadersThatDoNotFitTheFileAreRefused) {
  TempDir dir("fuzz_pcd_header");
  const std::string path = dir.file("bad.pcd");
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  write_text(path, fields + "WIDTH 100000000\nHEIGHT 1\nPOINTS 100000000\nDATA binary\n0000");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "truncated");
  write_text(path,
             "FIELDS x y z\nSIZE -4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0 0\n");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "SIZE");
  write_text(path, fields + "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA binary_compressed\n" +
                       std::string("\x04\0\0\0\xff\xff\xff\x7f", 8) + "abcd");
  expect_input_error([&] { load_scene_file(path); }, path + ": ", "uncompressed size");
}

// Review: liboctomap recurses once per tree level without a limit and keeps reading past the end of
// the data (uninitialised child bits); deeper-than-16 or truncated node streams are refused first.
TEST(FuzzRegression, OctreeStreamsThatAreTooDeepOrTruncatedAreRefused) {
  TempDir dir("fuzz_octree");
  const std::string bt = dir.file("deep.bt");
  // Every node: child 0 has children (code 3 in bits 0-1), 17 levels.
  std::string data;
  for (int level = 0; level < 17; ++level) data += std::string("\x03\x00", 2);
  write_text(bt, "# Octomap OcTree binary file\nid OcTree\nsize 18\nres 0.1\ndata\n" + data);
  expect_input_error([&] { load_scene_file(bt); }, bt + ": ", "deeper than 16 levels");
  const std::string ot = dir.file("cut.ot");
  write_text(ot, "# Octomap OcTree file\nid OcTree\nsize 2\nres 0.1\ndata\n" + std::string("\0\0\0\0\x01", 5));
  expect_input_error([&] { load_scene_file(ot); }, ot + ": ", "truncated");
  write_text(ot, "# Octomap OcTree file\nid CountingOcTree\nsize 1\nres 0.1\ndata\n" + std::string("\0\0\0\0\0", 5));
  expect_input_error([&] { load_scene_file(ot); }, ot + ": ", "not supported");
}

// ---------------------------------------------------------------------------------------------------
// Model files (fuzz_model)

void expect_bad_model(const std::string& kind, const std::string& library_bytes, const std::string& part) {
  TempDir dir("fuzz_model");
  const std::string path = dir.file("model.bin");
  explore::write_checked_file(path, "model", explore::QModel::kFormatVersion,
                              explore::QModel::payload_header(kind) + library_bytes);
  expect_input_error([&] { explore::QModel::load(path).predict(explore::FeatureVector{}); }, path + ": ", part);
}

// An XGBoost UBJSON typed array whose count says 2^40 floats: XGBoost's UBJReader::ParseArray resized a
// vector to it (ASan: requested allocation size exceeds the maximum). Now decoded and bounded first.
TEST(FuzzRegression, XGBoostPayloadWithAHugeArrayCountIsRefused) {
  const std::string ubj = std::string("{L\0\0\0\0\0\0\0\x07learner[$d#L\0\0\x01\x74\0\0\0\0", 30);
  expect_bad_model("xgboost_boosted", ubj, "exceeds the bytes left");
}

// XGBoost rebuilt each node's parent from the "parents" array unchecked: a parent index past the nodes
// crashed RegTree::LoadModel (SEGV inside libxgboost). The model here is a freshly trained one with
// node 1's parent changed from 0 to 2^20, as in the fuzzer's reproducer.
TEST(FuzzRegression, XGBoostTreeWithAParentPastTheNodesIsRefused) {
  std::vector<explore::FeatureVector> x(60);
  std::vector<float> y(60);
  for (int i = 0; i < 60; ++i) {
    for (int k = 0; k < explore::kFeatureCount; ++k) x[i][k] = static_cast<float>((i * (k + 1)) % 13);
    y[i] = static_cast<float>(i % 5);
  }
  explore::RegressorConfig config;
  config.kind = "xgboost_boosted";
  config.params<BoostConfig>().rounds = 2;
  config.params<BoostConfig>().max_depth = 2;
  std::string bytes = explore::train_xgboost(x, y, config, 1, 1)->serialize();
  EXPECT_NO_THROW(explore::load_xgboost(bytes, "model.bin"));
  const std::string key = "parents[$l#L";
  const std::size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const std::size_t second = at + key.size() + 8 + 4;  // past the count and the root's entry
  ASSERT_LT(second + 4, bytes.size());
  bytes.replace(second, 4, std::string("\x00\x10\x00\x00", 4));  // big endian 2^20
  expect_input_error([&] { explore::load_xgboost(bytes, "model.bin"); }, "model.bin: ", "parent");
}

/// UBJSON as XGBoost writes it: keys and strings with an 'L' (int64, big-endian) length.
std::string ubj_length(const std::string& s) {
  std::string out = "L";
  for (int i = 7; i >= 0; --i) out.push_back(static_cast<char>((s.size() >> (8 * i)) & 0xFF));
  return out + s;
}
std::string ubj_string(const std::string& s) { return "S" + ubj_length(s); }

// A booster name that is not UTF-8: the error message for the unsupported booster dumped it as JSON,
// which threw nlohmann::json::type_error 316 out of load_xgboost (std::terminate in the fuzzer).
TEST(FuzzRegression, XGBoostBoosterNameThatIsNotUtf8IsAnInputError) {
  const std::string ubj = "{" + ubj_length("learner") + "{" + ubj_length("learner_model_param") + "{" +
                          ubj_length("num_feature") + ubj_string(std::to_string(explore::kFeatureCount)) + "}" +
                          ubj_length("gradient_booster") + "{" + ubj_length("name") + ubj_string("g\xa8") + "}}}";
  expect_bad_model("xgboost_boosted", ubj, "is not supported");
}

/// dlib's serialisation of a string and of an unsigned integer below 2^8.
std::string dlib_string(const std::string& s) { return std::string("\x01", 1) + static_cast<char>(s.size()) + s; }
std::string dlib_small(unsigned v) { return std::string("\x01", 1) + static_cast<char>(v); }
const std::string kDlibFloatZero("\x01\x00\x01\x00", 4);  // float_details{mantissa 0, exponent 0}

std::string dlib_forest_header() {
  return dlib_string("random_forest_regression_function") + dlib_string("dense_feature_extractor") +
         dlib_small(explore::kFeatureCount);
}

// Review: a dlib container count of 2^40 made dlib's deserialize() resize a vector to it.
TEST(FuzzRegression, DlibPayloadWithAHugeCountIsRefused) {
  expect_bad_model("random_forest", dlib_forest_header() + std::string("\x06\0\0\0\0\0\x01", 7), "exceeds the payload");
}

// Review: a forest that loads but whose node points back at itself: dlib's predictor walked it forever
// (and an index past the leaves, or a split on feature 99, read out of bounds).
TEST(FuzzRegression, DlibForestsThatCannotBeWalkedAreRefused) {
  auto forest = [](unsigned left, unsigned right, unsigned feature) {
    const std::string node = dlib_small(left) + dlib_small(right) + kDlibFloatZero + dlib_small(feature);
    return dlib_forest_header() + dlib_small(1) + dlib_small(1) + node + dlib_small(1) + dlib_small(2) +
           kDlibFloatZero + kDlibFloatZero;
  };
  expect_bad_model("random_forest", forest(0, 1, 0), "has child 0");
  expect_bad_model("random_forest", forest(1, 7, 0), "has child 7");
  expect_bad_model("random_forest", forest(1, 2, 99), "feature 99");
  // The same forest with valid children and feature loads and predicts.
  TempDir dir("fuzz_model_ok");
  const std::string path = dir.file("model.bin");
  explore::write_checked_file(path, "model", explore::QModel::kFormatVersion,
                              explore::QModel::payload_header("random_forest") + forest(1, 2, 3));
  EXPECT_NO_THROW(explore::QModel::load(path).predict(explore::FeatureVector{}));
}

// ---------------------------------------------------------------------------------------------------
// Training files (fuzz_checkpoint)

// A data set whose record count n makes 8 + n * 72 wrap around to the payload size passed
// load_dataset's size check; std::vector<DataPoint>(n) then threw std::length_error ("error:
// internal"). Found by fuzz/fuzz_checkpoint.cpp: the 8-byte payload n = 2^62 in a valid container.
// Fixed by dividing the payload size instead of multiplying the count.
TEST(FuzzRegression, DatasetRecordCountThatOverflowsIsRefused) {
  TempDir dir("fuzz_dataset");
  const std::string path = dir.file("dataset.bin");
  explore::save_dataset({}, path);  // a valid container of the current kind and version, then its payload replaced
  const std::string file = explore_test::read_text(path);
  std::uint32_t kind_len = 0, version = 0;
  std::memcpy(&kind_len, file.data() + 8, 4);
  std::memcpy(&version, file.data() + 12 + kind_len, 4);
  explore::write_checked_file(path, file.substr(12, kind_len), version, std::string("\0\0\0\0\0\0\0\x40", 8));
  expect_input_error([&] { explore::load_dataset(path); }, path + ": ");
}

// ---------------------------------------------------------------------------------------------------
// Replay inputs (fuzz_episodes, fuzz_results)

// An integer field holding a number beyond int64 (parsed as a float): nlohmann's get<std::size_t>()
// converted it with undefined behaviour (UBSan: "-9.22337e+19 is outside the range of representable
// values of type 'unsigned long'").
TEST(FuzzRegression, EpisodeIntegersOutOfRangeAreInputErrors) {
  TempDir dir("fuzz_episodes");
  const std::string path = dir.file("episodes.jsonl");
  const std::string rest =
      "\"policy\": \"greedy\", \"seed\": 1, \"world\": {\"index\": 0}, \"node_set\": 0, \"nodes\": [[1, 2, 0]], "
      "\"path\": [0], \"step_reward\": [0.5], \"cumulative_reward\": [0.5], \"cumulative_cost\": [1], \"coverable\": "
      "4}";
  write_text(path, "{\"instance\": -92233720368547758090, " + rest + "\n");
  expect_input_error([&] { explore::read_episodes_jsonl(path); }, path + ":1: ", "instance");
  write_text(path, "{\"instance\": 0, " + rest.substr(0, rest.find("\"path\"")) + "\"path\": [1e300], " +
                       rest.substr(rest.find("\"step_reward\"")) + "\n");
  expect_input_error([&] { explore::read_episodes_jsonl(path); }, path + ":1: ", "path");
  write_text(path, "{\"instance\": 0, " + rest + "\n");
  EXPECT_EQ(explore::read_episodes_jsonl(path).size(), 1u);
}

}  // namespace
