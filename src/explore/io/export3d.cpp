#include "explore/io/export3d.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/io/octomap_messages.h"

namespace explore {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void append_le(std::string& out, const void* data, std::size_t n) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  if (first == 1) {
    out.append(reinterpret_cast<const char*>(bytes), n);
  } else {  // big-endian host: PLY says little-endian
    for (std::size_t i = n; i-- > 0;) out.push_back(static_cast<char>(bytes[i]));
  }
}

}  // namespace

void save_belief_octomap(const EvidenceGrid& belief, const std::string& path) {
  const GridGeometry& g = belief.geometry();
  if (!g.volumetric()) throw InputError(path + ": an OctoMap export needs a 3D (voxel) belief, this one is a 2D grid");
  const std::string ext = lower_extension(path);
  if (ext != ".bt" && ext != ".ot")
    throw InputError(path + ": an OctoMap file must end in .bt (binary occupied/free) or .ot (full probabilities)");
  const BeliefConfig& cfg = belief.config();
  const double r = g.resolution;
  octomap::OcTree tree(r);
  tree.setClampingThresMin(cfg.clamp_min);  // setNodeValue clamps to these; keep the belief's values
  tree.setClampingThresMax(cfg.clamp_max);
  tree.setOccupancyThres(0.5);
  // OctoMap cells are aligned to multiples of r around 0. Voxel (cx, cy, cz) goes into the cell that
  // holds its centre, computed once per axis so that distinct voxels always get distinct cells.
  const double origin[3] = {g.origin_x, g.origin_y, g.origin_z};
  long long base[3];
  for (int a = 0; a < 3; ++a) base[a] = static_cast<long long>(std::floor(origin[a] / r + 0.5));
  const int size[3] = {g.width, g.height, g.depth};
  constexpr long long tree_max = 32768;  // OctoMap's 16-bit keys: key = floor(coordinate / r) + 32768
  for (int a = 0; a < 3; ++a)
    if (base[a] < -tree_max || base[a] + size[a] > tree_max)
      throw InputError(path + ": the grid lies beyond OctoMap's range of +-" + std::to_string(tree_max) +
                       " voxels around the origin");
  const float prior = static_cast<float>(cfg.prior);
  const std::vector<CellBelief>& cells = belief.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const float p = cells[i].p;
    if (std::abs(p - prior) <= 1e-6f) continue;  // never measured (or measured back to the prior)
    int c[3];
    g.coords(static_cast<std::uint32_t>(i), c[0], c[1], c[2]);
    octomap::OcTreeKey key;
    for (int a = 0; a < 3; ++a) key[a] = static_cast<octomap::key_type>(base[a] + c[a] + tree_max);
    tree.setNodeValue(key, static_cast<float>(logit(p)), true);
  }
  tree.updateInnerOccupancy();
  tree.prune();
  std::ostringstream out(std::ios::binary);
  bool ok;
  std::string reason;
  {
    OctoMapMessages capture;
    ok = ext == ".bt" ? tree.writeBinary(out) : tree.write(out);
    reason = capture.reason();
  }
  if (!ok || !out) throw InputError(path + ": OctoMap could not serialise the tree" + reason);
  write_file_atomic(path, out.str());
}

void save_voxels_ply(const GridGeometry& g, const std::vector<std::uint32_t>& cells,
                     const std::vector<std::array<std::uint8_t, 3>>& colours, const std::string& path) {
  if (!colours.empty() && colours.size() != cells.size())
    throw std::invalid_argument("save_voxels_ply: " + std::to_string(colours.size()) + " colours for " +
                                std::to_string(cells.size()) + " voxels");
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\n"
         << "comment explore voxel centres, resolution " << g.resolution << " m\n"
         << "element vertex " << cells.size() << "\n"
         << "property float x\nproperty float y\nproperty float z\n"
         << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  std::string out = header.str();
  out.reserve(out.size() + cells.size() * 15);
  const std::array<std::uint8_t, 3> grey = {160, 160, 160};
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (cells[k] >= g.size())
      throw std::invalid_argument("save_voxels_ply: voxel " + std::to_string(cells[k]) + " outside a grid of " +
                                  std::to_string(g.size()));
    int cx, cy, cz;
    g.coords(cells[k], cx, cy, cz);
    const float xyz[3] = {static_cast<float>(g.cell_center_x(cx)), static_cast<float>(g.cell_center_y(cy)),
                          static_cast<float>(g.volumetric() ? g.cell_center_z(cz) : 0.0)};
    for (float v : xyz) append_le(out, &v, sizeof v);
    const auto& rgb = colours.empty() ? grey : colours[k];
    out.append(reinterpret_cast<const char*>(rgb.data()), 3);
  }
  write_file_atomic(path, out);
}

}  // namespace explore
