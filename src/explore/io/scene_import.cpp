#include "explore/io/scene_import.h"

#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>
#include <octomap/OcTreeStamped.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/io/PointCloudIO.h>
#include <open3d/io/TriangleMeshIO.h>
#include <open3d/utility/Logging.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include "explore/error.h"
#include "explore/geometry.h"
#include "explore/core/rng.h"
#include "explore/io/octomap_messages.h"
#include "explore/io/scene_file_checks.h"

namespace explore {
namespace {

/// A proper rotation (det +1) from the file's frame to the world frame (z up).
struct Rotation {
  double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Vec3 operator()(double x, double y, double z) const {
    return {m[0][0] * x + m[0][1] * y + m[0][2] * z, m[1][0] * x + m[1][1] * y + m[1][2] * z,
            m[2][0] * x + m[2][1] * y + m[2][2] * z};
  }
  Vec3 operator()(const Vec3& p) const { return (*this)(p[0], p[1], p[2]); }
};

/// world.up, parsed: a named axis (exact integer rotation), a vector, or "auto" (found from the data).
struct UpSpec {
  bool automatic = false;
  Vec3 vector{0, 0, 1};  ///< unit up direction in the file's frame (unset for auto)
  Rotation rotation;
};

/// Minimal rotation taking the unit vector u to +z (Rodrigues); u = −z: 180° about x. For the six
/// axes this gives exactly the table in scene_import.h.
Rotation rotation_to_z(const Vec3& u) {
  Rotation r;
  const double vx = u[1], vy = -u[0];  // v = u × ẑ = (u_y, −u_x, 0)
  const double s2 = vx * vx + vy * vy, c = u[2];
  if (s2 < 1e-24) {
    if (c < 0) r.m[1][1] = r.m[2][2] = -1;  // 180° about x
    return r;
  }
  const double k = (1 - c) / s2;
  // R = I + [v]× + k [v]×², with [v]× = [[0, 0, vy], [0, 0, −vx], [−vy, vx, 0]].
  r.m[0][0] = 1 - k * vy * vy;
  r.m[0][1] = k * vx * vy;
  r.m[0][2] = vy;
  r.m[1][0] = k * vx * vy;
  r.m[1][1] = 1 - k * vx * vx;
  r.m[1][2] = -vx;
  r.m[2][0] = -vy;
  r.m[2][1] = vx;
  r.m[2][2] = 1 - k * s2;
  return r;
}

Rotation matrix(const double (&rows)[3][3]) {
  Rotation r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.m[i][j] = rows[i][j];
  return r;
}

bool parse_up(const std::string& s, UpSpec& up) {
  struct Named {
    const char* name;
    Vec3 vector;
    double rows[3][3];
  };
  static const Named table[] = {
      {"+z", {0, 0, 1}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},  {"-z", {0, 0, -1}, {{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}},
      {"+y", {0, 1, 0}, {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}}, {"-y", {0, -1, 0}, {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}},
      {"+x", {1, 0, 0}, {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}}}, {"-x", {-1, 0, 0}, {{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}},
  };
  up = UpSpec{};
  for (const Named& n : table)
    if (s == n.name) {
      up.vector = n.vector;
      up.rotation = matrix(n.rows);
      return true;
    }
  if (s == "auto") {
    up.automatic = true;
    return true;
  }
  // "x y z" (commas allowed): any direction, normalised.
  std::string text = s;
  std::replace(text.begin(), text.end(), ',', ' ');
  std::istringstream in(text);
  double v[3];
  std::string rest;
  if (!(in >> v[0] >> v[1] >> v[2]) || (in >> rest)) return false;
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(norm > 1e-9) || !std::isfinite(norm)) return false;
  up.vector = {v[0] / norm, v[1] / norm, v[2] / norm};
  up.rotation = rotation_to_z(up.vector);
  return true;
}

bool finite(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Serialises Open3D reads and captures what Open3D would print (its warnings carry the reason a read
/// failed), so a failure becomes one InputError line instead of console noise plus an error.
class Open3DCapture {
 public:
  Open3DCapture() : lock_(mutex()) {
    auto& logger = open3d::utility::Logger::GetInstance();
    previous_level_ = logger.GetVerbosityLevel();
    previous_print_ = logger.GetPrintFunction();
    logger.SetVerbosityLevel(open3d::utility::VerbosityLevel::Warning);
    logger.SetPrintFunction([this](const std::string& msg) {
      std::lock_guard<std::mutex> guard(messages_mutex_);  // another thread may log meanwhile
      messages_.push_back(msg);
    });
  }
  ~Open3DCapture() {
    auto& logger = open3d::utility::Logger::GetInstance();
    logger.SetPrintFunction(previous_print_);
    logger.SetVerbosityLevel(previous_level_);
  }
  Open3DCapture(const Open3DCapture&) = delete;
  Open3DCapture& operator=(const Open3DCapture&) = delete;

  /// " (Open3D: <message>)" or "" when Open3D said nothing: the first message that says a read
  /// failed (later ones are often consequences, e.g. "appears to be a PointCloud"), else the last.
  std::string reason() const {
    std::lock_guard<std::mutex> guard(messages_mutex_);
    std::string last;
    for (const std::string& m : messages_) {
      const std::string clean = one_line(m);
      if (clean.find("failed") != std::string::npos || clean.find("Unable") != std::string::npos)
        return " (Open3D: " + clean + ")";
      if (!clean.empty()) last = clean;
    }
    return last.empty() ? "" : " (Open3D: " + last + ")";
  }

  /// Strips ANSI colour codes, the "[Open3D WARNING]" tag and line breaks.
  static std::string one_line(const std::string& msg) {
    std::string out;
    for (std::size_t i = 0; i < msg.size(); ++i) {
      if (msg[i] == '\x1b') {  // ESC [ ... letter
        while (i < msg.size() && !std::isalpha(static_cast<unsigned char>(msg[i]))) ++i;
        continue;
      }
      out.push_back(msg[i] == '\n' || msg[i] == '\r' ? ' ' : msg[i]);
    }
    for (const char* tag : {"[Open3D WARNING]", "[Open3D ERROR]", "[Open3D INFO]", "[Open3D DEBUG]"}) {
      const auto pos = out.find(tag);
      if (pos != std::string::npos) out.erase(pos, std::string(tag).size());
    }
    const auto b = out.find_first_not_of(' '), e = out.find_last_not_of(' ');
    return b == std::string::npos ? std::string() : out.substr(b, e - b + 1);
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  open3d::utility::VerbosityLevel previous_level_;
  std::function<void(const std::string&)> previous_print_;
  mutable std::mutex messages_mutex_;
  std::vector<std::string> messages_;
};

/// The objects' extent in the world frame. For points and meshes: the points themselves. For an
/// octree: the union of the occupied leaf cubes.
struct Bounds {
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity()};
  void add(const Vec3& p) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
};

/// The grid around `b`: `margin` (rounded up to whole voxels) on every side except below, where one
/// free voxel layer is added. `cell_aligned` (octrees): the bounds are cell boundaries, so voxel
/// boundaries are put on them; otherwise (points, meshes) the extreme points are put on voxel centres,
/// as Open3D's voxelisers do, so no point or axis-aligned face sits on a voxel boundary.
GridGeometry make_geometry(const std::string& path, const Bounds& b, const SceneImportConfig& cfg, bool cell_aligned) {
  const double r = cfg.resolution;
  for (int a = 0; a < 3; ++a)
    if (!(std::isfinite(b.lo[a]) && std::isfinite(b.hi[a]) && b.lo[a] <= b.hi[a]))
      throw InputError(path + ": the objects have no finite extent");
  const double mc = std::ceil(cfg.margin / r - 1e-9);  // margin in voxels
  const double shift = cell_aligned ? 0.0 : 0.5;
  double n[3];
  for (int a = 0; a < 3; ++a) {
    const double span = (b.hi[a] - b.lo[a]) / r;
    const double objects = cell_aligned ? std::max(1.0, std::ceil(span - 1e-9)) : std::floor(span + 0.5) + 1.0;
    n[a] = a < 2 ? objects + 2.0 * mc : 1.0 + objects + mc;
  }
  const double total = n[0] * n[1] * n[2];
  const double limit = std::min(static_cast<double>(cfg.max_voxels), 4294967295.0);
  if (!(total <= limit)) {
    std::ostringstream msg;
    msg << path << ": a grid of " << n[0] << " x " << n[1] << " x " << n[2] << " voxels (" << format_number(total / 1e6)
        << " million) at resolution " << r << " m with margin " << cfg.margin << " m exceeds the limit of "
        << cfg.max_voxels << " voxels (max_voxels); use a coarser world.resolution or a smaller world.margin";
    throw InputError(msg.str());
  }
  GridGeometry g;
  g.dims = 3;
  g.resolution = r;
  g.width = static_cast<int>(n[0]);
  g.height = static_cast<int>(n[1]);
  g.depth = static_cast<int>(n[2]);
  g.origin_x = b.lo[0] - (mc + shift) * r;
  g.origin_y = b.lo[1] - (mc + shift) * r;
  g.origin_z = b.lo[2] - (1.0 + shift) * r;
  return g;
}

/// Exact overlap of a triangle with the closed box [c − ½, c + ½]³ (grid units), by the separating
/// axis theorem (Akenine-Möller 2001): the 3 box axes, the triangle normal and the 9 cross products of
/// the triangle's edges with the box axes. Every axis test projects all three vertices, so an axis
/// only separates when it truly does: a degenerate triangle (a segment or a point, exactly or up to
/// rounding) gets a zero or rounding-noise normal, which then simply fails to separate, and the
/// remaining axes are the complete axis set of the segment or point, so the test stays exact. (Open3D's
/// tribox3 projects only one vertex on the normal and misses voxels of such triangles.)
bool triangle_box_overlap(const Vec3& c, const Vec3& a, const Vec3& b, const Vec3& d) {
  constexpr double h = 0.5;
  const Vec3 v[3] = {{a[0] - c[0], a[1] - c[1], a[2] - c[2]},
                     {b[0] - c[0], b[1] - c[1], b[2] - c[2]},
                     {d[0] - c[0], d[1] - c[1], d[2] - c[2]}};
  for (int k = 0; k < 3; ++k) {  // box axes
    const double mn = std::min({v[0][k], v[1][k], v[2][k]}), mx = std::max({v[0][k], v[1][k], v[2][k]});
    if (mn > h || mx < -h) return false;
  }
  const Vec3 e[3] = {{v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]},
                     {v[2][0] - v[1][0], v[2][1] - v[1][1], v[2][2] - v[1][2]},
                     {v[0][0] - v[2][0], v[0][1] - v[2][1], v[0][2] - v[2][2]}};
  auto separated = [&](double ax, double ay, double az) {
    const double p0 = ax * v[0][0] + ay * v[0][1] + az * v[0][2];
    const double p1 = ax * v[1][0] + ay * v[1][1] + az * v[1][2];
    const double p2 = ax * v[2][0] + ay * v[2][1] + az * v[2][2];
    const double rad = h * (std::abs(ax) + std::abs(ay) + std::abs(az));
    return std::min({p0, p1, p2}) > rad || std::max({p0, p1, p2}) < -rad;
  };
  for (const Vec3& ed : e) {  // edge × box axis: x̂ × e = (0, −e_z, e_y), ŷ × e = (e_z, 0, −e_x), ẑ × e = (−e_y, e_x, 0)
    if (separated(0.0, -ed[2], ed[1])) return false;
    if (separated(ed[2], 0.0, -ed[0])) return false;
    if (separated(-ed[1], ed[0], 0.0)) return false;
  }
  const double nx = e[0][1] * e[1][2] - e[0][2] * e[1][1];  // triangle normal e0 × e1
  const double ny = e[0][2] * e[1][0] - e[0][0] * e[1][2];
  const double nz = e[0][0] * e[1][1] - e[0][1] * e[1][0];
  return !separated(nx, ny, nz);
}

/// Calls mark(index) for every voxel of g a triangle touches (possibly more than once per voxel).
/// Only the voxels in each triangle's bounding box are tested.
template <typename Mark>
void for_each_touched_voxel(const GridGeometry& g, const Vec3& pa, const Vec3& pb, const Vec3& pc, Mark&& mark) {
  const double r = g.resolution;
  auto grid = [&](const Vec3& p) {
    return Vec3{(p[0] - g.origin_x) / r, (p[1] - g.origin_y) / r, (p[2] - g.origin_z) / r};
  };
  const Vec3 a = grid(pa), b = grid(pb), c = grid(pc);
  const int size[3] = {g.width, g.height, g.depth};
  int lo[3], hi[3];
  for (int k = 0; k < 3; ++k) {
    // Voxel i is [i, i + 1]; it meets [mn, mx] iff ceil(mn) − 1 <= i <= floor(mx).
    const double mn = std::min({a[k], b[k], c[k]}), mx = std::max({a[k], b[k], c[k]});
    const double first = std::max(0.0, std::ceil(mn) - 1.0), last = std::min(size[k] - 1.0, std::floor(mx));
    if (first > last) return;
    lo[k] = static_cast<int>(first);
    hi[k] = static_cast<int>(last);
  }
  for (int z = lo[2]; z <= hi[2]; ++z)
    for (int y = lo[1]; y <= hi[1]; ++y)
      for (int x = lo[0]; x <= hi[0]; ++x)
        if (triangle_box_overlap({x + 0.5, y + 0.5, z + 0.5}, a, b, c)) mark(g.index(x, y, z));
}

// ---------------------------------------------------------------------------------------------------
// Readers: geometry in the file's frame; load_scene rotates it.

struct MeshData {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
};

MeshData read_mesh(const std::string& path, SceneInfo& info) {
  open3d::geometry::TriangleMesh mesh;
  bool ok = false;
  std::string reason;
  {
    Open3DCapture capture;
    try {
      open3d::io::ReadTriangleMeshOptions options;
      options.enable_post_processing = false;
      options.print_progress = false;
      // OBJ: Open3D's own tinyobj reader, which triangulates polygons (the generic entry point goes
      // through Assimp here, which drops every face that is not a triangle). PLY (rply) and STL
      // (Assimp: ASCII and binary) through the generic entry point.
      ok = extension_of(path) == ".obj" ? open3d::io::ReadTriangleMeshFromOBJ(path, mesh, options)
                                        : open3d::io::ReadTriangleMesh(path, mesh, options);
    } catch (const std::exception& e) {
      ok = false;
      reason = " (Open3D: " + Open3DCapture::one_line(e.what()) + ")";
    }
    if (reason.empty()) reason = capture.reason();
  }
  if (!ok) throw InputError(path + ": cannot read mesh" + reason);
  MeshData m;
  m.vertices.reserve(mesh.vertices_.size());
  for (const auto& v : mesh.vertices_) m.vertices.push_back({v.x(), v.y(), v.z()});
  const long long nv = static_cast<long long>(m.vertices.size());
  m.triangles.reserve(mesh.triangles_.size());
  for (const auto& t : mesh.triangles_) {
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw InputError(path + ": a triangle references vertex " + std::to_string(t[k]) + " of " + std::to_string(nv));
    if (!finite(m.vertices[t[0]]) || !finite(m.vertices[t[1]]) || !finite(m.vertices[t[2]])) {
      ++info.dropped;
      continue;
    }
    m.triangles.push_back({t[0], t[1], t[2]});
  }
  if (m.triangles.empty())
    throw InputError(path +
                     (mesh.triangles_.empty() ? ": no triangles or points" : ": no triangle with finite vertices"));
  return m;
}

std::vector<Vec3> read_points(const std::string& path, SceneInfo& info) {
  open3d::geometry::PointCloud cloud;
  bool ok = false;
  std::string reason;
  {
    Open3DCapture capture;
    try {
      // NaNs (organised clouds: pixels without depth) are dropped below, counted in info.dropped.
      open3d::io::ReadPointCloudOption options("auto", false, false, false);
      ok = open3d::io::ReadPointCloud(path, cloud, options);
    } catch (const std::exception& e) {
      ok = false;
      reason = " (Open3D: " + Open3DCapture::one_line(e.what()) + ")";
    }
    if (reason.empty()) reason = capture.reason();
  }
  if (!ok) throw InputError(path + ": cannot read point cloud" + reason);
  std::vector<Vec3> points;
  points.reserve(cloud.points_.size());
  for (const auto& p : cloud.points_) {
    const Vec3 q{p.x(), p.y(), p.z()};
    if (finite(q))
      points.push_back(q);
    else
      ++info.dropped;
  }
  if (points.empty())
    throw InputError(path +
                     (cloud.points_.empty() ? ": no triangles or points" : ": no finite points (all NaN or infinite)"));
  return points;
}

/// An occupied leaf: centre (file frame) and edge length.
struct Leaf {
  Vec3 centre;
  double size;
};

template <typename Tree>
void collect_leaves(const Tree& tree, std::vector<Leaf>& leaves) {
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    leaves.push_back({{c.x(), c.y(), c.z()}, it.getSize()});
  }
}

std::vector<Leaf> read_octree(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::string first;
  std::getline(in, first);
  in.seekg(0);
  std::vector<Leaf> leaves;
  if (ext == ".bt") {
    if (first.rfind("# Octomap OcTree binary file", 0) != 0)
      throw InputError(path +
                       ": not an OctoMap binary file (expected '# Octomap OcTree binary file' on the first line)");
    check_octree_file(path, true);
    octomap::OcTree tree(0.1);
    bool ok;
    std::string reason;
    {
      OctoMapMessages capture;
      ok = tree.readBinary(in);
      reason = capture.reason();
    }
    if (!ok) throw InputError(path + ": cannot read OctoMap binary tree (truncated or corrupt)" + reason);
    collect_leaves(tree, leaves);
  } else {
    if (first.rfind("# Octomap OcTree file", 0) != 0)
      throw InputError(path + ": not an OctoMap file (expected '# Octomap OcTree file' on the first line)");
    check_octree_file(path, false);
    std::unique_ptr<octomap::AbstractOcTree> tree;
    std::string reason;
    {
      OctoMapMessages capture;
      tree.reset(octomap::AbstractOcTree::read(in));
      reason = capture.reason();
    }
    if (!tree) throw InputError(path + ": cannot read OctoMap tree (truncated, corrupt or unknown tree type)" + reason);
    if (auto* t = dynamic_cast<octomap::OcTree*>(tree.get()))
      collect_leaves(*t, leaves);
    else if (auto* ct = dynamic_cast<octomap::ColorOcTree*>(tree.get()))
      collect_leaves(*ct, leaves);
    else if (auto* st = dynamic_cast<octomap::OcTreeStamped*>(tree.get()))
      collect_leaves(*st, leaves);
    else
      throw InputError(path + ": OctoMap tree type '" + tree->getTreeType() +
                       "' is not supported (OcTree, ColorOcTree, OcTreeStamped are)");
  }
  if (leaves.empty()) throw InputError(path + ": the octree has no occupied voxels");
  return leaves;
}

/// The dominant plane of a scan, for up = "auto": deterministic RANSAC (fixed seed) on at most 50000
/// evenly strided points, then three least-squares refits on all points within `threshold`. The
/// normal is signed so that most points off the plane lie above it (objects stand on a table or floor).
struct Level {
  Vec3 up;
  double fraction;  ///< share of all points within `threshold` of the plane
};

Level find_level(const std::string& path, const std::vector<Vec3>& pts, double threshold) {
  if (pts.size() < 3) throw InputError(path + ": up: auto needs at least 3 points to find a plane");
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 50000);
  std::vector<Vec3> sample;
  for (std::size_t i = 0; i < pts.size(); i += stride) sample.push_back(pts[i]);
  auto dist = [](const Vec3& n, double d, const Vec3& p) { return n[0] * p[0] + n[1] * p[1] + n[2] * p[2] + d; };
  Rng rng(derive_seed(0, "scene_import.up_auto"));
  Vec3 best_n{0, 0, 1};
  double best_d = 0;
  std::size_t best = 0;
  for (int it = 0; it < 1000; ++it) {
    const Vec3& a = sample[rng.index(sample.size())];
    const Vec3& b = sample[rng.index(sample.size())];
    const Vec3& c = sample[rng.index(sample.size())];
    const Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(len > 1e-12)) continue;
    for (double& x : n) x /= len;
    const double d = -(n[0] * a[0] + n[1] * a[1] + n[2] * a[2]);
    std::size_t count = 0;
    for (const Vec3& p : sample) count += std::abs(dist(n, d, p)) < threshold;
    if (count > best) {
      best = count;
      best_n = n;
      best_d = d;
    }
  }
  if (best < 3) throw InputError(path + ": up: auto found no plane in the points (all collinear?)");
  std::size_t inliers = 0;
  for (int round = 0; round < 3; ++round) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    inliers = 0;
    for (const Vec3& p : pts)
      if (std::abs(dist(best_n, best_d, p)) < threshold) {
        const Eigen::Vector3d q(p[0], p[1], p[2]);
        mean += q;
        second += q * q.transpose();
        ++inliers;
      }
    if (inliers < 3) break;
    mean /= static_cast<double>(inliers);
    const Eigen::Matrix3d cov = second / static_cast<double>(inliers) - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d n = eig.eigenvectors().col(0);  // smallest eigenvalue: the plane's normal
    if (n.dot(Eigen::Vector3d(best_n[0], best_n[1], best_n[2])) < 0) n = -n;
    best_n = {n.x(), n.y(), n.z()};
    best_d = -n.dot(mean);
  }
  std::size_t above = 0, below = 0;
  for (const Vec3& p : pts) {
    const double s = dist(best_n, best_d, p);
    above += s > 2 * threshold;
    below += s < -2 * threshold;
  }
  if (below > above) best_n = {-best_n[0], -best_n[1], -best_n[2]};
  return {best_n, static_cast<double>(inliers) / static_cast<double>(pts.size())};
}

}  // namespace

// ---------------------------------------------------------------------------------------------------

void validate(const SceneImportConfig& c, const std::string& prefix) {
  if (!(c.resolution > 0 && std::isfinite(c.resolution)))
    throw InputError(prefix + "resolution: must be a positive number of metres per voxel, got " +
                     format_number(c.resolution));
  UpSpec up;
  if (!parse_up(c.up, up))
    throw InputError(prefix + "up: must be +x, -x, +y, -y, +z, -z, auto or a direction 'x y z', got '" + c.up + "'");
  if (!(c.margin >= 0 && std::isfinite(c.margin)))
    throw InputError(prefix + "margin: must be a non-negative number of metres, got " + format_number(c.margin));
  if (c.max_voxels == 0) throw InputError(prefix + "max_voxels: must be positive");
  if (!(c.scale > 0 && std::isfinite(c.scale)))
    throw InputError(prefix + "scale: must be a positive number of metres per file unit, got " +
                     format_number(c.scale));
}

double parse_scene_scale(const std::string& text, const std::string& field) {
  if (text == "m") return 1.0;
  if (text == "cm") return 0.01;
  if (text == "mm") return 0.001;
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v > 0) || !std::isfinite(v))
    throw InputError(field + " must be mm, cm, m or a positive number of metres per file unit, got '" + text + "'");
  return v;
}

std::array<double, 3> rotate_up(const std::string& up, const std::array<double, 3>& p) {
  UpSpec u;
  if (!parse_up(up, u)) throw InputError("up: must be +x, -x, +y, -y, +z, -z or a direction 'x y z', got '" + up + "'");
  if (u.automatic)
    throw InputError("up: auto depends on the data; use load_scene (SceneInfo::up is the direction found)");
  return u.rotation(p);
}

std::vector<std::uint32_t> voxelise_triangles(const GridGeometry& g, const std::vector<std::array<double, 3>>& vertices,
                                              const std::vector<std::array<int, 3>>& triangles) {
  std::vector<std::uint8_t> hit(g.size(), 0);
  const long long nv = static_cast<long long>(vertices.size());
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        throw InputError("voxelise_triangles: a triangle references vertex " + std::to_string(t[k]) + " of " +
                         std::to_string(nv));
    const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    if (!finite(a) || !finite(b) || !finite(c)) continue;
    for_each_touched_voxel(g, a, b, c, [&](std::uint32_t i) { hit[i] = 1; });
  }
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < hit.size(); ++i)
    if (hit[i]) out.push_back(static_cast<std::uint32_t>(i));
  return out;
}

World load_scene(const std::string& path, const SceneImportConfig& config) {
  SceneInfo info;
  return load_scene(path, config, info);
}

World load_scene(const std::string& path, const SceneImportConfig& config, SceneInfo& info) {
  validate(config, "world.");
  UpSpec up;
  parse_up(config.up, up);
  info = SceneInfo{};
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": file not found");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a scene file");
  if (std::filesystem::file_size(path, ec) == 0 && !ec) throw InputError(path + ": empty file");

  const std::string ext = extension_of(path);
  enum class Kind { Mesh, Points, Octree } kind;
  // Open3D's and liboctomap's readers trust the file's counts and indices: each file is checked first
  // (scene_file_checks.h).
  if (ext == ".ply")
    kind = check_ply_file(path) ? Kind::Mesh : Kind::Points;
  else if (ext == ".obj")
    check_obj_file(path), kind = Kind::Mesh;
  else if (ext == ".stl")
    check_stl_file(path), kind = Kind::Mesh;
  else if (ext == ".pcd")
    check_pcd_file(path), kind = Kind::Points;
  else if (ext == ".bt" || ext == ".ot")
    kind = Kind::Octree;
  else
    throw InputError(path + ": unknown scene format '" + ext + "' (expected .ply, .obj, .stl, .pcd, .bt or .ot)");

  // Read in the file's frame. `points` are the mesh vertices, the cloud, or the leaf centres.
  MeshData mesh;
  std::vector<Vec3> points;
  std::vector<Leaf> leaves;
  if (kind == Kind::Mesh) {
    mesh = read_mesh(path, info);
    points = mesh.vertices;
  } else if (kind == Kind::Points) {
    points = read_points(path, info);
  } else {
    leaves = read_octree(path, ext);
    points.reserve(leaves.size());
    for (const Leaf& l : leaves) points.push_back(l.centre);
  }
  if (config.scale != 1.0) {  // to metres, before anything measures in metres
    for (Vec3& p : points) {
      const bool was_finite = finite(p);
      for (double& v : p) v *= config.scale;
      if (was_finite && !finite(p))
        throw InputError(path + ": a coordinate times world.scale " + format_number(config.scale) +
                         " is too large to use");
    }
    for (Leaf& l : leaves) l.size *= config.scale;
  }
  if (up.automatic) {
    std::vector<Vec3> fit;
    if (kind == Kind::Mesh) {  // finite vertices only
      for (const Vec3& p : points)
        if (finite(p)) fit.push_back(p);
    }
    const Level level = find_level(path, kind == Kind::Mesh ? fit : points, std::max(0.5 * config.resolution, 1e-3));
    up.vector = level.up;
    up.rotation = rotation_to_z(level.up);
    info.plane_fraction = level.fraction;
  }
  info.up = up.vector;
  const Rotation& R = up.rotation;
  for (Vec3& p : points) {
    const bool was_finite = finite(p);  // a mesh may hold unused non-finite vertices (dropped triangles)
    p = R(p);
    // Coordinates near the limit of a double overflow in the rotation (found by fuzz/fuzz_ply.cpp).
    if (was_finite && !finite(p))
      throw InputError(path + ": a coordinate is too large to use (about 1e308; the rotation to world.up overflows)");
  }

  World world;
  world.source = path;
  Bounds bounds;
  if (kind == Kind::Mesh) {
    for (const auto& t : mesh.triangles)
      for (int k = 0; k < 3; ++k) bounds.add(points[t[k]]);
    world.geometry = make_geometry(path, bounds, config, false);
    world.cells.assign(world.geometry.size(), CellState::Free);
    for (const auto& t : mesh.triangles)
      for_each_touched_voxel(world.geometry, points[t[0]], points[t[1]], points[t[2]],
                             [&](std::uint32_t i) { world.cells[i] = CellState::Occupied; });
    info.kind = "mesh";
    info.elements = mesh.triangles.size();
  } else if (kind == Kind::Points) {
    for (const Vec3& p : points) bounds.add(p);
    world.geometry = make_geometry(path, bounds, config, false);
    world.cells.assign(world.geometry.size(), CellState::Free);
    const GridGeometry& g = world.geometry;
    const int size[3] = {g.width, g.height, g.depth};
    for (const Vec3& p : points) {
      int c[3];
      const double u[3] = {g.to_grid_x(p[0]), g.to_grid_y(p[1]), g.to_grid_z(p[2])};
      // Every point is at least half a voxel inside the grid; the clamp only guards rounding.
      for (int k = 0; k < 3; ++k) c[k] = std::clamp(static_cast<int>(std::floor(u[k])), 0, size[k] - 1);
      world.cells[g.index(c[0], c[1], c[2])] = CellState::Occupied;
    }
    info.kind = "points";
    info.elements = points.size();
  } else {
    // A leaf is a cube in the file's frame; after the rotation its world extent is the centre ± the
    // half size times the row sums of |R| (exactly the cube for the six axes).
    double spread[3];
    for (int k = 0; k < 3; ++k) spread[k] = 0.5 * (std::abs(R.m[k][0]) + std::abs(R.m[k][1]) + std::abs(R.m[k][2]));
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      const Vec3& c = points[i];
      const double s = leaves[i].size;
      bounds.add({c[0] - s * spread[0], c[1] - s * spread[1], c[2] - s * spread[2]});
      bounds.add({c[0] + s * spread[0], c[1] + s * spread[1], c[2] + s * spread[2]});
    }
    world.geometry = make_geometry(path, bounds, config, true);
    world.cells.assign(world.geometry.size(), CellState::Free);
    const GridGeometry& g = world.geometry;
    const double origin[3] = {g.origin_x, g.origin_y, g.origin_z};
    const int size[3] = {g.width, g.height, g.depth};
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      const Vec3& c = points[i];
      const double h = 0.5 * leaves[i].size;
      // Candidate voxels: centres origin + (j + ½)·r within the leaf's world extent [lo, hi).
      int lo[3], hi[3];
      bool none = false;
      for (int k = 0; k < 3; ++k) {
        const double a = (c[k] - 2 * h * spread[k] - origin[k]) / g.resolution - 0.5;
        const double b = (c[k] + 2 * h * spread[k] - origin[k]) / g.resolution - 0.5;
        lo[k] = std::max(0, static_cast<int>(std::ceil(a)));
        hi[k] = std::min(size[k] - 1, static_cast<int>(std::ceil(b)) - 1);
        none = none || lo[k] > hi[k];
      }
      if (none) continue;
      for (int z = lo[2]; z <= hi[2]; ++z)
        for (int y = lo[1]; y <= hi[1]; ++y)
          for (int x = lo[0]; x <= hi[0]; ++x) {
            // The voxel centre in the leaf's own frame (Rᵀ = R⁻¹) must lie in [−h, h)³.
            const double d[3] = {g.cell_center_x(x) - c[0], g.cell_center_y(y) - c[1], g.cell_center_z(z) - c[2]};
            bool inside = true;
            for (int k = 0; k < 3 && inside; ++k) {
              const double q = R.m[0][k] * d[0] + R.m[1][k] * d[1] + R.m[2][k] * d[2];
              inside = q >= -h && q < h;
            }
            if (inside) world.cells[g.index(x, y, z)] = CellState::Occupied;
          }
    }
    info.kind = "octree";
    info.elements = leaves.size();
  }
  info.min = bounds.lo;
  info.max = bounds.hi;
  info.occupied = static_cast<std::size_t>(std::count(world.cells.begin(), world.cells.end(), CellState::Occupied));
  if (info.occupied == 0)
    throw InputError(
        path + ": no voxel is occupied at resolution " + format_number(config.resolution) +
        " m (octree leaves smaller than a voxel may contain no voxel centre; use a finer world.resolution)");
  return world;
}

}  // namespace explore
