// 3D export (io/export3d.h): voxel PLY read back with Open3D (points and colours), the belief as an
// OctoMap read back with liboctomap (.bt: occupied / free per voxel; .ot: the log-odds), errors.
#include "explore/io/export3d.h"

#include <gtest/gtest.h>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/io/PointCloudIO.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "explore/belief.h"
#include "explore/error.h"
#include "test_util.h"

namespace {

using explore::BeliefConfig;
using explore::EvidenceGrid;
using explore::GridGeometry;
using explore::InputError;
using explore_test::TempDir;

GridGeometry voxel_grid() {
  GridGeometry g;
  g.width = 9;
  g.height = 7;
  g.depth = 5;
  g.resolution = 0.05;
  g.origin_x = -0.213;  // generic: not a multiple of the resolution
  g.origin_y = 1.37;
  g.origin_z = 0.011;
  g.dims = 3;
  return g;
}

TEST(Export3dPly, VoxelCentresAndColoursReadBackWithOpen3D) {
  TempDir dir("export_ply");
  const GridGeometry g = voxel_grid();
  const std::vector<std::uint32_t> cells = {g.index(0, 0, 0), g.index(8, 6, 4), g.index(3, 2, 1), g.index(5, 0, 4)};
  const std::vector<std::array<std::uint8_t, 3>> colours = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {40, 170, 60}};
  const std::string path = dir.file("voxels.ply");
  explore::save_voxels_ply(g, cells, colours, path);
  const std::string text = explore_test::read_text(path);
  EXPECT_EQ(text.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(text.find("element vertex 4\n"), std::string::npos);

  open3d::geometry::PointCloud cloud;
  ASSERT_TRUE(open3d::io::ReadPointCloud(path, cloud));
  ASSERT_EQ(cloud.points_.size(), cells.size());
  ASSERT_TRUE(cloud.HasColors());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    int cx, cy, cz;
    g.coords(cells[k], cx, cy, cz);
    EXPECT_NEAR(cloud.points_[k].x(), g.cell_center_x(cx), 1e-6);
    EXPECT_NEAR(cloud.points_[k].y(), g.cell_center_y(cy), 1e-6);
    EXPECT_NEAR(cloud.points_[k].z(), g.cell_center_z(cz), 1e-6);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(std::lround(cloud.colors_[k][c] * 255.0), colours[k][c]);
  }

  // No colours: grey. No voxels: a valid empty file. No temporary file left behind.
  explore::save_voxels_ply(g, cells, {}, path);
  cloud.Clear();
  ASSERT_TRUE(open3d::io::ReadPointCloud(path, cloud));
  ASSERT_EQ(cloud.colors_.size(), cells.size());
  EXPECT_EQ(std::lround(cloud.colors_[2][0] * 255.0), std::lround(cloud.colors_[2][2] * 255.0));
  explore::save_voxels_ply(g, {}, {}, dir.file("empty.ply"));
  EXPECT_NE(explore_test::read_text(dir.file("empty.ply")).find("element vertex 0\n"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  EXPECT_THROW(explore::save_voxels_ply(g, cells, {{1, 2, 3}}, path), std::invalid_argument);
  EXPECT_THROW(explore::save_voxels_ply(g, {static_cast<std::uint32_t>(g.size())}, {}, path), std::invalid_argument);
  EXPECT_THROW(explore::save_voxels_ply(g, cells, {}, dir.file("no/such/dir/v.ply")), InputError);
}

TEST(Export3dOctomap, BeliefClassesSurviveTheBinaryTree) {
  TempDir dir("export_bt");
  const GridGeometry g = voxel_grid();
  BeliefConfig cfg;
  EvidenceGrid belief(g, cfg);
  const std::vector<std::uint32_t> occ = {g.index(1, 1, 1), g.index(8, 6, 4), g.index(2, 5, 0)};
  const std::vector<std::uint32_t> fre = {g.index(0, 0, 0), g.index(4, 3, 2), g.index(7, 1, 3), g.index(1, 1, 2)};
  for (std::uint32_t c : occ) belief.set_probability(c, 0.9);
  for (std::uint32_t c : fre) belief.set_probability(c, 0.15);
  belief.set_probability(g.index(5, 5, 1), 0.6);   // "unknown" class but above 0.5: occupied in a binary tree
  belief.set_probability(g.index(6, 5, 1), 0.45);  // below 0.5: free
  const std::string path = dir.file("belief.bt");
  explore::save_belief_octomap(belief, path);

  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(path));
  EXPECT_DOUBLE_EQ(tree.getResolution(), g.resolution);
  auto node_at = [&](std::uint32_t cell) {
    int cx, cy, cz;
    g.coords(cell, cx, cy, cz);
    return tree.search(g.cell_center_x(cx), g.cell_center_y(cy), g.cell_center_z(cz));
  };
  for (std::uint32_t c : occ) {
    const auto* n = node_at(c);
    ASSERT_NE(n, nullptr) << c;
    EXPECT_TRUE(tree.isNodeOccupied(n)) << c;
  }
  for (std::uint32_t c : fre) {
    const auto* n = node_at(c);
    ASSERT_NE(n, nullptr) << c;
    EXPECT_FALSE(tree.isNodeOccupied(n)) << c;
  }
  ASSERT_NE(node_at(g.index(5, 5, 1)), nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(node_at(g.index(5, 5, 1))));
  EXPECT_FALSE(tree.isNodeOccupied(node_at(g.index(6, 5, 1))));
  // Voxels at the prior were never measured: no node.
  EXPECT_EQ(node_at(g.index(3, 3, 3)), nullptr);
  EXPECT_EQ(node_at(g.index(8, 0, 0)), nullptr);
  std::size_t leaves = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) ++leaves;
  EXPECT_EQ(leaves, occ.size() + fre.size() + 2) << "one leaf per measured voxel (none are siblings)";
}

TEST(Export3dOctomap, FullTreeKeepsLogOddsAndErrorsAreInputErrors) {
  TempDir dir("export_ot");
  const GridGeometry g = voxel_grid();
  EvidenceGrid belief(g, BeliefConfig{});
  belief.set_probability(g.index(2, 2, 2), 0.9);
  belief.set_probability(g.index(3, 2, 2), 0.2);
  const std::string path = dir.file("belief.ot");
  explore::save_belief_octomap(belief, path);
  std::unique_ptr<octomap::AbstractOcTree> read(octomap::AbstractOcTree::read(path));
  ASSERT_NE(read, nullptr);
  auto* tree = dynamic_cast<octomap::OcTree*>(read.get());
  ASSERT_NE(tree, nullptr);
  auto value = [&](int cx, int cy, int cz) {
    const auto* n = tree->search(g.cell_center_x(cx), g.cell_center_y(cy), g.cell_center_z(cz));
    return n ? n->getOccupancy() : -1.0;
  };
  EXPECT_NEAR(value(2, 2, 2), 0.9, 1e-5);
  EXPECT_NEAR(value(3, 2, 2), 0.2, 1e-5);
  EXPECT_EQ(value(4, 2, 2), -1.0);

  // A 2D belief, a bad extension and an unwritable path are InputErrors naming the path.
  GridGeometry flat;
  flat.width = flat.height = 4;
  EvidenceGrid belief2d(flat, BeliefConfig{});
  EXPECT_THROW(explore::save_belief_octomap(belief2d, dir.file("flat.bt")), InputError);
  EXPECT_THROW(explore::save_belief_octomap(belief, dir.file("belief.txt")), InputError);
  try {
    explore::save_belief_octomap(belief, dir.file("no/such/dir/b.bt"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir.file("no/such/dir/b.bt"), 0), 0u) << e.what();
  }
}

}  // namespace
