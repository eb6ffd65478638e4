// Writes the binary seed files of the fuzz corpora with the project's own writers and liboctomap /
// Open3D (docs/FUZZING.md): model files (dlib forest, XGBoost), data sets and iteration checkpoints,
// OctoMap .bt and .ot trees, a binary_compressed PCD and a resolved results.json. The text seeds
// (configs, PGM, map YAML, PLY, OBJ, ASCII / binary PCD, TUM index files, episodes) are in the
// repository as they are. Usage: explore_fuzz_seeds CORPUS_DIR (normally fuzz/corpus); run it again
// after a file format changes. Built with -DEXPLORE_BUILD_FUZZERS=ON.
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "explore/core/checked_file.h"
#include "explore/experiment/config_tree.h"
#include "explore/experiment/experiment.h"
#include "explore/learn/q_model.h"
#include "explore/learn/trainer.h"
#include "explore/experiment/standard_policies.h"

namespace fs = std::filesystem;

namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
  std::cout << path << " (" << bytes.size() << " bytes)\n";
}

/// The payload of a checked container (skips magic, kind, version, size, checksum).
std::string payload_of(const std::string& file) {
  std::uint32_t kind_len = 0;
  std::memcpy(&kind_len, file.data() + 8, 4);
  return file.substr(8 + 4 + kind_len + 4 + 8 + 8);
}

/// The library bytes of a (version 3) model payload: skips u32 kind length, kind, u32 feature count
/// and each feature's u32 name length and name.
std::string library_bytes_of(const std::string& payload) {
  std::uint32_t kind_len = 0, features = 0, len = 0;
  std::memcpy(&kind_len, payload.data(), 4);
  std::size_t at = 4 + kind_len;
  std::memcpy(&features, payload.data() + at, 4);
  at += 4;
  for (std::uint32_t i = 0; i < features; ++i) {
    std::memcpy(&len, payload.data() + at, 4);
    at += 4 + len + 1;  // the name and its seen flag (model format 4)
  }
  return payload.substr(at);
}

void models(const std::string& dir) {
  std::vector<explore::FeatureVector> x;
  std::vector<float> y;
  for (int i = 0; i < 40; ++i) {
    explore::FeatureVector f{};
    for (int k = 0; k < explore::kFeatureCount; ++k) f[k] = static_cast<float>((i * (k + 3)) % 17) / 17.0f;
    x.push_back(f);
    y.push_back(static_cast<float>(i % 7) / 7.0f);
  }
  explore::RegressorConfig forest;
  forest.kind = "random_forest";
  forest.params<explore::ForestConfig>().trees = 2;
  forest.params<explore::ForestConfig>().min_samples_per_leaf = 10;
  explore::RegressorConfig xgb_forest;
  xgb_forest.kind = "xgboost_forest";
  xgb_forest.params<explore::ForestConfig>().trees = 2;
  xgb_forest.params<explore::ForestConfig>().max_depth = 2;
  explore::RegressorConfig boosted;
  boosted.kind = "xgboost_boosted";
  boosted.params<explore::BoostConfig>().rounds = 2;
  boosted.params<explore::BoostConfig>().max_depth = 2;
  const std::string tmp = dir + "/.tmp_model";
  const struct {
    const char* name;
    const explore::RegressorConfig& config;
    char mode;  // fuzz_model: 2 = dlib payload, 3 = xgboost payload
  } kinds[] = {{"forest", forest, 2}, {"boosted", boosted, 3}, {"xgb_forest", xgb_forest, 3}};
  for (const auto& k : kinds) {
    explore::QModel::train(x, y, k.config, 7, 1).save(tmp);
    const std::string file = read_all(tmp);
    const std::string payload = payload_of(file);
    write_all(dir + "/file_" + k.name, std::string(1, '\0') + file);
    write_all(dir + "/payload_" + k.name, std::string(1, '\1') + payload);
    write_all(dir + "/library_" + k.name, std::string(1, k.mode) + library_bytes_of(payload));
  }
  fs::remove(tmp);
}

void checkpoints(const std::string& dir) {
  std::vector<explore::DataPoint> data(3);
  for (std::size_t i = 0; i < data.size(); ++i) {
    for (int k = 0; k < explore::kFeatureCount; ++k) data[i].features[k] = static_cast<float>(i + k) / 10.0f;
    data[i].q = 0.25f * static_cast<float>(i);
    data[i].iteration = 2;
  }
  const std::string tmp = dir + "/.tmp_checkpoint";
  explore::save_dataset(data, tmp);
  std::string file = read_all(tmp);
  write_all(dir + "/dataset_file", std::string(1, '\0') + file);
  write_all(dir + "/dataset_payload", std::string(1, '\2') + payload_of(file));
  explore::IterationCheckpoint c;
  c.record.iteration = 2;
  c.record.beta = 0.7;
  c.record.data_points = 5;
  c.record.validation.mean = 0.5;
  c.record.validation.n = 4;
  c.data = data;
  explore::save_iteration_checkpoint(c, tmp);
  file = read_all(tmp);
  write_all(dir + "/checkpoint_file", std::string(1, '\1') + file);
  write_all(dir + "/checkpoint_payload", std::string(1, '\3') + payload_of(file));
  fs::remove(tmp);
}

void octrees(const std::string& bt_dir, const std::string& ot_dir) {
  octomap::OcTree tree(0.1);
  octomap::ColorOcTree color(0.1);
  octomap::OcTreeStamped stamped(0.1);
  for (int i = 0; i < 4; ++i) {
    const octomap::point3d p(0.1f * i, 0.05f, 0.2f - 0.1f * i);
    tree.updateNode(p, true);
    color.updateNode(p, true)->setColor(200, 10, 10);
    stamped.updateNode(p, true);
  }
  tree.updateNode(octomap::point3d(0.3f, 0.3f, 0.3f), false);  // a free leaf
  std::ostringstream bt, ot, ot_color, ot_stamped;
  tree.writeBinaryConst(bt);
  tree.write(ot);
  color.write(ot_color);
  stamped.write(ot_stamped);
  write_all(bt_dir + "/four_voxels.bt", bt.str());
  write_all(ot_dir + "/four_voxels.ot", ot.str());
  write_all(ot_dir + "/four_voxels_color.ot", ot_color.str());
  write_all(ot_dir + "/four_voxels_stamped.ot", ot_stamped.str());
}

void compressed_pcd(const std::string& dir) {
  open3d::geometry::PointCloud cloud;
  for (int i = 0; i < 6; ++i) cloud.points_.push_back({0.1 * i, 0.05 * (i % 2), 0.02 * i});
  const std::string path = dir + "/six_points_compressed.pcd";
  open3d::io::WritePointCloudOption options(false /*ascii*/, true /*compressed*/);
  if (!open3d::io::WritePointCloud(path, cloud, options)) throw std::runtime_error("cannot write " + path);
  std::cout << path << "\n";
}

void results(const std::string& dir, const std::string& configs) {
  for (const char* name : {"quickstart", "paper3d_office_desk"}) {
    explore::ConfigTree tree = explore::ConfigTree::from_file(configs + "/" + name + ".yaml");
    explore::read_experiment(tree, explore::standard_policies());
    explore::read_train_config(tree);
    tree.check_unknown_keys();
    nlohmann::json j;
    j["config"] = tree.resolved();
    write_all(dir + "/" + name + ".json", j.dump() + "\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: explore_fuzz_seeds CORPUS_DIR\n";
    return 2;
  }
  const std::string corpus = argv[1];
  for (const char* d : {"model", "checkpoint", "octomap_bt", "octomap_ot", "pcd", "results"})
    fs::create_directories(corpus + "/" + d);
  models(corpus + "/model");
  checkpoints(corpus + "/checkpoint");
  octrees(corpus + "/octomap_bt", corpus + "/octomap_ot");
  compressed_pcd(corpus + "/pcd");
  results(corpus + "/results", std::string(EXPLORE_SOURCE_DIR) + "/configs");
  return 0;
}
