#include "explore/io/tum_sequence.h"

#include <Eigen/Geometry>
#include <open3d/geometry/Image.h>
#include <open3d/io/ImageIO.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "explore/error.h"
#include "explore/core/files.h"
#include "explore/core/parallel.h"

namespace explore {
namespace fs = std::filesystem;

CameraConfig freiburg1_camera() {
  CameraConfig c;
  c.width = 640;
  c.height = 480;
  c.fx = 517.3;
  c.fy = 516.5;
  c.cx = 318.6;
  c.cy = 255.3;
  return c;
}

void validate(const TumConfig& c, const std::string& prefix) {
  validate(c.camera, prefix + "camera.");
  if (!(c.depth_scale > 0 && std::isfinite(c.depth_scale)))
    throw InputError(prefix + "depth_scale: must be a positive number of PNG units per metre (TUM: 5000)");
  if (!(c.max_time_difference >= 0 && std::isfinite(c.max_time_difference)))
    throw InputError(prefix + "max_time_difference: must be >= 0 seconds");
  if (c.frame_step < 1) throw InputError(prefix + "frame_step: must be at least 1");
  if (!(c.resolution > 0 && std::isfinite(c.resolution)))
    throw InputError(prefix + "resolution: must be a positive number of metres per voxel");
  if (!(c.margin >= 0 && std::isfinite(c.margin))) throw InputError(prefix + "margin: must be >= 0 metres");
  if (c.max_voxels < 1 || c.max_voxels > std::numeric_limits<std::uint32_t>::max())
    throw InputError(prefix + "max_voxels: must be in [1, 2^32 - 1]");
  if (c.threads < 0) throw InputError(prefix + "threads: must be >= 0 (0 = all cores)");
}

// ------------------------------------------------------------------------------------------------
// Frame conventions

namespace {

/// Frames: W the world (TUM's ground-truth frame), B the camera body (x forward, y left, z up;
/// explore::Pose), C the optical frame (z forward, x right, y down; TUM's camera frame). R_A_B takes
/// directions in frame B to frame A.
///
/// R_C_B: body axes expressed in the optical frame: body x = optical z, body y = −optical x, body z =
/// −optical y.
Eigen::Matrix3d optical_from_body() {
  Eigen::Matrix3d m;
  m << 0, -1, 0,  //
      0, 0, -1,   //
      1, 0, 0;
  return m;
}

Eigen::Matrix3d to_matrix(const std::array<double, 9>& r) {
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return m;
}

/// ZYX Euler angles of R_W_B = Rz(heading) · Ry(pitch) · Rx(roll) into `pose`.
void set_euler(const Eigen::Matrix3d& R_W_B, Pose& pose) {
  const double sp = std::clamp(-R_W_B(2, 0), -1.0, 1.0);
  pose.pitch = std::asin(sp);
  if (std::hypot(R_W_B(0, 0), R_W_B(1, 0)) > 1e-9) {
    pose.heading = std::atan2(R_W_B(1, 0), R_W_B(0, 0));
    pose.roll = std::atan2(R_W_B(2, 1), R_W_B(2, 2));
  } else {  // looking straight up or down: only heading ± roll is defined; put it all in heading
    pose.heading = std::atan2(-R_W_B(0, 1), R_W_B(1, 1));
    pose.roll = 0.0;
  }
}

}  // namespace

Pose pose_from_tum(const TumPose& t) {
  Eigen::Quaterniond q(t.qw, t.qx, t.qy, t.qz);
  q.normalize();
  const Eigen::Matrix3d R_W_B = q.toRotationMatrix() * optical_from_body();  // R_W_C · R_C_B
  Pose p;
  p.x = t.tx;
  p.y = t.ty;
  p.z = t.tz;
  set_euler(R_W_B, p);
  return p;
}

TumPose tum_from_pose(const Pose& p) {
  const Eigen::Matrix3d R_W_C = to_matrix(pose_rotation(p)) * optical_from_body().transpose();  // R_W_B · R_B_C
  Eigen::Quaterniond q(R_W_C);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  TumPose t;
  t.tx = p.x;
  t.ty = p.y;
  t.tz = p.z;
  t.qx = q.x();
  t.qy = q.y();
  t.qz = q.z();
  t.qw = q.w();
  return t;
}

// ------------------------------------------------------------------------------------------------
// Index files

namespace {

struct IndexLine {
  int line = 0;
  std::vector<std::string> fields;
};

std::string where(const std::string& path, int line) { return path + " line " + std::to_string(line); }

/// Data lines of a TUM index file: '#' comments and blank lines skipped, fields split at whitespace or
/// commas (as associate.py does).
std::vector<IndexLine> read_index(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (a TUM RGB-D sequence has rgb.txt, depth.txt and groundtruth.txt)");
  std::vector<IndexLine> lines;
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream ss(text);
    IndexLine l;
    l.line = n;
    std::string f;
    while (ss >> f) l.fields.push_back(f);
    if (l.fields.empty() || l.fields[0][0] == '#') continue;
    lines.push_back(std::move(l));
  }
  if (in.bad()) throw InputError(path + ": read error");
  return lines;
}

double parse_number(const std::string& text, const std::string& path, int line, const char* what) {
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw InputError(where(path, line) + ": " + what + " '" + text + "' is not a finite number");
  return v;
}

struct Stamped {
  double t = 0.0;
  std::string file;  ///< rgb / depth image relative to the sequence
  int line = 0;
};

std::vector<Stamped> read_image_list(const std::string& path) {
  std::vector<Stamped> out;
  for (const auto& l : read_index(path)) {
    if (l.fields.size() != 2)
      throw InputError(where(path, l.line) + ": expected 'timestamp filename', found " +
                       std::to_string(l.fields.size()) + " fields");
    out.push_back({parse_number(l.fields[0], path, l.line, "timestamp"), l.fields[1], l.line});
  }
  std::stable_sort(out.begin(), out.end(), [](const Stamped& a, const Stamped& b) { return a.t < b.t; });
  return out;
}

struct GroundTruth {
  double t = 0.0;
  TumPose pose;
};

std::vector<GroundTruth> read_groundtruth(const std::string& path) {
  std::vector<GroundTruth> out;
  static const char* names[] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};
  for (const auto& l : read_index(path)) {
    if (l.fields.size() != 8)
      throw InputError(where(path, l.line) + ": expected 'timestamp tx ty tz qx qy qz qw', found " +
                       std::to_string(l.fields.size()) + " fields");
    double v[8];
    for (int k = 0; k < 8; ++k) v[k] = parse_number(l.fields[k], path, l.line, names[k]);
    const double norm = std::sqrt(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7]);
    if (!(std::abs(norm - 1.0) <= 1e-3))
      throw InputError(where(path, l.line) + ": quaternion (qx qy qz qw) has norm " + std::to_string(norm) + ", not 1");
    GroundTruth g;
    g.t = v[0];
    g.pose = {v[1], v[2], v[3], v[4] / norm, v[5] / norm, v[6] / norm, v[7] / norm};
    out.push_back(g);
  }
  std::stable_sort(out.begin(), out.end(), [](const GroundTruth& a, const GroundTruth& b) { return a.t < b.t; });
  return out;
}

/// Index of the entry with the stamp nearest to t (first on ties), or -1 if none lies within tol.
template <class T>
long nearest(const std::vector<T>& v, double t, double tol) {
  auto it = std::lower_bound(v.begin(), v.end(), t, [](const T& e, double x) { return e.t < x; });
  long best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  if (it != v.end()) {
    best = it - v.begin();
    best_d = it->t - t;
  }
  if (it != v.begin()) {
    const auto prev = std::prev(it);
    if (t - prev->t <= best_d) {
      best = prev - v.begin();
      best_d = t - prev->t;
    }
  }
  return best_d <= tol ? best : -1;
}

/// The ground-truth pose at depth stamp t: slerp between the stamps around t when both are within tol
/// (and interpolation is on), else the nearest within tol. False if there is none.
bool groundtruth_at(const std::vector<GroundTruth>& gt, double t, double tol, bool interpolate, TumPose& out,
                    bool& interpolated) {
  interpolated = false;
  if (interpolate) {
    auto hi = std::lower_bound(gt.begin(), gt.end(), t, [](const GroundTruth& e, double x) { return e.t < x; });
    if (hi != gt.end() && hi != gt.begin() && hi->t > t) {
      const auto lo = std::prev(hi);
      if (t - lo->t <= tol && hi->t - t <= tol && hi->t > lo->t) {
        const double s = (t - lo->t) / (hi->t - lo->t);
        const Eigen::Quaterniond qa(lo->pose.qw, lo->pose.qx, lo->pose.qy, lo->pose.qz);
        const Eigen::Quaterniond qb(hi->pose.qw, hi->pose.qx, hi->pose.qy, hi->pose.qz);
        const Eigen::Quaterniond q = qa.slerp(s, qb).normalized();
        out.tx = lo->pose.tx + s * (hi->pose.tx - lo->pose.tx);
        out.ty = lo->pose.ty + s * (hi->pose.ty - lo->pose.ty);
        out.tz = lo->pose.tz + s * (hi->pose.tz - lo->pose.tz);
        out.qx = q.x();
        out.qy = q.y();
        out.qz = q.z();
        out.qw = q.w();
        interpolated = true;
        return true;
      }
    }
  }
  const long k = nearest(gt, t, tol);
  if (k < 0) return false;
  out = gt[static_cast<std::size_t>(k)].pose;
  return true;
}

std::string format_stamp(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", t);
  return buf;
}

// ------------------------------------------------------------------------------------------------
// Fusion

constexpr std::int64_t kKeyBias = std::int64_t{1} << 20;  // voxel keys cover ±2^20 voxels per axis

std::int64_t pack_key(std::int64_t kx, std::int64_t ky, std::int64_t kz) {
  return ((kx + kKeyBias) << 42) | ((ky + kKeyBias) << 21) | (kz + kKeyBias);
}
void unpack_key(std::int64_t key, std::int64_t k[3]) {
  const std::int64_t mask = (std::int64_t{1} << 21) - 1;
  k[0] = ((key >> 42) & mask) - kKeyBias;
  k[1] = ((key >> 21) & mask) - kKeyBias;
  k[2] = (key & mask) - kKeyBias;
}

/// Integer voxel coordinates (floor(p / resolution)) of a point; false if beyond the key range.
bool voxel_key(double x, double y, double z, double inv_res, std::int64_t k[3]) {
  const double g[3] = {x * inv_res, y * inv_res, z * inv_res};
  for (int a = 0; a < 3; ++a) {
    if (!(std::abs(g[a]) < static_cast<double>(kKeyBias))) return false;
    k[a] = static_cast<std::int64_t>(g[a]);  // floor, without a libm call
    if (g[a] < static_cast<double>(k[a])) --k[a];
  }
  return true;
}

/// Per pixel of the camera: the unit ray in the body frame and the ray length per metre of z-depth,
/// computed as compute_recorded_view does.
struct PixelRays {
  std::vector<double> body;              ///< 3 per pixel, row-major pixels
  std::vector<double> length_per_depth;  ///< 1 per pixel

  explicit PixelRays(const CameraConfig& c) {
    const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
    body.resize(3 * n);
    length_per_depth.resize(n);
    for (int v = 0; v < c.height; ++v)
      for (int u = 0; u < c.width; ++u) {
        const std::size_t p = static_cast<std::size_t>(v) * c.width + u;
        const double a = (u - c.cx) / c.fx, b = (v - c.cy) / c.fy, len = std::sqrt(a * a + b * b + 1.0);
        length_per_depth[p] = len;
        body[3 * p] = 1.0 / len;
        body[3 * p + 1] = -a / len;
        body[3 * p + 2] = -b / len;
      }
  }
};

struct FrameJob {
  const Stamped* depth = nullptr;
  Pose pose;
  bool interpolated = false;
  // results
  std::vector<std::int64_t> keys;  ///< sorted, unique voxel keys of the frame's points
  std::vector<float> ray_depth;
  std::size_t points = 0;
  std::string error;
};

/// Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian), without decoding the image;
/// false if the file is not a PNG with that header.
bool png_size(const std::string& file, int& width, int& height) {
  std::ifstream in(file, std::ios::binary);
  unsigned char h[24];
  if (!in.read(reinterpret_cast<char*>(h), sizeof h)) return false;
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (std::memcmp(h, signature, 8) != 0 || std::memcmp(h + 12, "IHDR", 4) != 0) return false;
  auto be32 = [&](int at) {
    return (std::uint32_t{h[at]} << 24) | (std::uint32_t{h[at + 1]} << 16) | (std::uint32_t{h[at + 2]} << 8) |
           h[at + 3];
  };
  const std::uint32_t w = be32(16), hh = be32(20);
  if (w > 1000000 || hh > 1000000) return false;
  width = static_cast<int>(w), height = static_cast<int>(hh);
  return true;
}

void fuse_frame(const std::string& dir, const TumConfig& cfg, const PixelRays& rays, FrameJob& job) {
  const CameraConfig& c = cfg.camera;
  const std::string file = (fs::path(dir) / job.depth->file).string();
  const std::string at = file + " (depth.txt line " + std::to_string(job.depth->line) + ")";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError(at + ": depth image does not exist");
  open3d::geometry::Image img;
  if (!open3d::io::ReadImage(file, img) || img.IsEmpty()) throw InputError(at + ": cannot read the depth image");
  if (img.num_of_channels_ != 1 || img.bytes_per_channel_ != 2)
    throw InputError(at + ": depth image must be a 16-bit single-channel PNG, found " +
                     std::to_string(img.num_of_channels_) + " channel(s) of " +
                     std::to_string(8 * img.bytes_per_channel_) + " bits");
  if (img.width_ != c.width || img.height_ != c.height)
    throw InputError(at + ": depth image is " + std::to_string(img.width_) + " x " + std::to_string(img.height_) +
                     ", the camera (world.camera.width / height) is " + std::to_string(c.width) + " x " +
                     std::to_string(c.height));
  const std::size_t n = static_cast<std::size_t>(c.width) * c.height;
  std::vector<std::uint16_t> raw(n);
  std::memcpy(raw.data(), img.data_.data(), n * sizeof(std::uint16_t));
  const double inv_scale = 1.0 / cfg.depth_scale;

  job.ray_depth.resize(static_cast<std::size_t>(c.ray_count()));
  std::size_t r = 0;
  for (int j = 0; j < c.rays_y(); ++j)
    for (int i = 0; i < c.rays_x(); ++i, ++r)
      job.ray_depth[r] =
          static_cast<float>(raw[static_cast<std::size_t>(c.pixel_v(j)) * c.width + c.pixel_u(i)] * inv_scale);

  const auto R_W_B = pose_rotation(job.pose);
  const double inv_res = 1.0 / cfg.resolution;
  // A small direct-mapped cache of recent voxel keys drops most repeats before the sort.
  constexpr std::size_t kCache = 4096;
  std::vector<std::int64_t> cache(kCache, -1);
  job.keys.clear();
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint16_t value = raw[p];
    if (value == 0) continue;
    // Same arithmetic as compute_recorded_view: the float depth, its ray length, the point.
    const double z = static_cast<float>(value * inv_scale);
    const double length = z * rays.length_per_depth[p];
    if (length < c.min_range || length > c.max_range) continue;
    const double* ob = &rays.body[3 * p];  // body-frame unit ray of the pixel
    const double d[3] = {R_W_B[0] * ob[0] + R_W_B[1] * ob[1] + R_W_B[2] * ob[2],
                         R_W_B[3] * ob[0] + R_W_B[4] * ob[1] + R_W_B[5] * ob[2],
                         R_W_B[6] * ob[0] + R_W_B[7] * ob[1] + R_W_B[8] * ob[2]};
    std::int64_t k[3];
    if (!voxel_key(job.pose.x + length * d[0], job.pose.y + length * d[1], job.pose.z + length * d[2], inv_res, k))
      throw InputError(at + ": a depth point lies implausibly far from the origin (check groundtruth.txt)");
    const std::int64_t key = pack_key(k[0], k[1], k[2]);
    ++job.points;
    std::int64_t& slot =
        cache[static_cast<std::size_t>((k[0] * 73856093) ^ (k[1] * 19349663) ^ (k[2] * 83492791)) % kCache];
    if (slot != key) {
      slot = key;
      job.keys.push_back(key);
    }
  }
  std::sort(job.keys.begin(), job.keys.end());
  job.keys.erase(std::unique(job.keys.begin(), job.keys.end()), job.keys.end());
}

std::string plural(std::size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

}  // namespace

World load_tum_sequence(const std::string& dir, const TumConfig& config) {
  validate(config, "world.");
  const fs::path root(dir);
  std::error_code ec;
  if (!fs::is_directory(root, ec)) throw InputError(dir + ": not a directory (expected a TUM RGB-D sequence)");
  const std::string depth_path = (root / "depth.txt").string();
  const std::string rgb_path = (root / "rgb.txt").string();
  const std::string gt_path = (root / "groundtruth.txt").string();
  const std::vector<Stamped> depth = read_image_list(depth_path);
  const std::vector<Stamped> rgb = read_image_list(rgb_path);
  const std::vector<GroundTruth> gt = read_groundtruth(gt_path);
  if (depth.empty()) throw InputError(depth_path + ": lists no depth images");

  // Association: each depth stamp to ground truth (interpolated or nearest) and to its nearest rgb stamp.
  auto seq = std::make_shared<RecordedSequence>();
  seq->source = dir;
  seq->camera = config.camera;
  TumAssociation& assoc = seq->association;
  assoc.depth_frames = depth.size();
  std::vector<FrameJob> associated;
  const double tol = config.max_time_difference;
  for (const auto& d : depth) {
    TumPose tp;
    bool interpolated = false;
    if (!groundtruth_at(gt, d.t, tol, config.interpolate, tp, interpolated)) {
      ++assoc.without_groundtruth;
      continue;
    }
    if (nearest(rgb, d.t, tol) < 0) {
      ++assoc.without_rgb;
      continue;
    }
    FrameJob job;
    job.depth = &d;
    job.pose = pose_from_tum(tp);
    job.interpolated = interpolated;
    if (interpolated) ++assoc.interpolated;
    associated.push_back(std::move(job));
  }
  assoc.associated = associated.size();
  if (associated.empty())
    throw InputError(depth_path + ": none of its " + plural(depth.size(), "depth frame") +
                     " has a ground-truth pose in " + gt_path + " and an rgb image in " + rgb_path + " within " +
                     std::to_string(tol) + " s (world.max_time_difference; " +
                     std::to_string(assoc.without_groundtruth) + " without ground truth, " +
                     std::to_string(assoc.without_rgb) + " without rgb)");
  std::vector<FrameJob> jobs;
  for (std::size_t k = 0; k < associated.size(); k += static_cast<std::size_t>(config.frame_step))
    jobs.push_back(std::move(associated[k]));
  assoc.kept = jobs.size();

  // The first frame's size against world.camera before the per-pixel rays (32 bytes a pixel) are built:
  // a camera of up to 10000 x 10000 pixels would otherwise allocate gigabytes for images it cannot fit.
  {
    const std::string file = (fs::path(dir) / jobs.front().depth->file).string();
    int w = 0, h = 0;
    if (png_size(file, w, h) && (w != config.camera.width || h != config.camera.height))
      throw InputError(file + " (depth.txt line " + std::to_string(jobs.front().depth->line) +
                       "): the first depth image is " + std::to_string(w) + " x " + std::to_string(h) +
                       " pixels but world.camera.width / height say " + std::to_string(config.camera.width) + " x " +
                       std::to_string(config.camera.height));
  }
  // Decode and fuse every kept frame (in parallel; each job owns its results).
  const PixelRays rays(config.camera);
  parallel_for(jobs.size(), resolve_threads(config.threads), [&](std::size_t k) {
    try {
      fuse_frame(dir, config, rays, jobs[k]);
    } catch (const InputError& e) {
      jobs[k].error = e.what();
    }
  });
  for (const auto& job : jobs)
    if (!job.error.empty()) throw InputError(job.error);  // the first failing frame in recording order

  // Bounding box of the points' voxels and the camera positions, plus the margin.
  const double res = config.resolution;
  std::int64_t lo[3] = {INT64_MAX, INT64_MAX, INT64_MAX}, hi[3] = {INT64_MIN, INT64_MIN, INT64_MIN};
  auto extend = [&](const std::int64_t k[3]) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], k[a]);
      hi[a] = std::max(hi[a], k[a]);
    }
  };
  std::size_t points = 0;
  for (const auto& job : jobs) {
    points += job.points;
    std::int64_t k[3];
    if (!voxel_key(job.pose.x, job.pose.y, job.pose.z, 1.0 / res, k))
      throw InputError(gt_path + ": camera position of depth stamp " + format_stamp(job.depth->t) +
                       " lies implausibly far from the origin");
    extend(k);
    for (std::int64_t key : job.keys) {
      unpack_key(key, k);
      extend(k);
    }
  }
  seq->fused_points = points;
  const std::int64_t m = static_cast<std::int64_t>(std::ceil(config.margin / res - 1e-9));
  std::int64_t dims[3];
  double volume = 1.0;
  for (int a = 0; a < 3; ++a) {
    lo[a] -= m;
    dims[a] = hi[a] + m - lo[a] + 1;
    volume *= static_cast<double>(dims[a]);
  }
  if (volume > static_cast<double>(config.max_voxels))
    throw InputError(dir + ": the fused world would have " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                     " x " + std::to_string(dims[2]) + " voxels at " + std::to_string(res) + " m (limit " +
                     std::to_string(config.max_voxels) + "); use a coarser world.resolution or a smaller world.margin");

  World world;
  GridGeometry& g = world.geometry;
  g.dims = 3;
  g.width = static_cast<int>(dims[0]);
  g.height = static_cast<int>(dims[1]);
  g.depth = static_cast<int>(dims[2]);
  g.resolution = res;
  g.origin_x = static_cast<double>(lo[0]) * res;
  g.origin_y = static_cast<double>(lo[1]) * res;
  g.origin_z = static_cast<double>(lo[2]) * res;
  world.cells.assign(g.size(), CellState::Free);
  for (const auto& job : jobs)
    for (std::int64_t key : job.keys) {
      std::int64_t k[3];
      unpack_key(key, k);
      world.cells[g.index(static_cast<int>(k[0] - lo[0]), static_cast<int>(k[1] - lo[1]),
                          static_cast<int>(k[2] - lo[2]))] = CellState::Occupied;
    }

  seq->frames.reserve(jobs.size());
  world.frame_poses.reserve(jobs.size());
  for (auto& job : jobs) {
    RecordedFrame f;
    f.timestamp = job.depth->t;
    world.frame_poses.push_back(job.pose);
    f.ray_depth = std::move(job.ray_depth);
    f.depth_file = job.depth->file;
    f.interpolated = job.interpolated;
    seq->frames.push_back(std::move(f));
  }
  std::string src = dir + " (TUM RGB-D: " + plural(assoc.kept, "frame");
  if (config.frame_step > 1) src += " (every " + std::to_string(config.frame_step) + ")";
  src += " of " + std::to_string(assoc.associated) + " associated; " +
         std::to_string(assoc.depth_frames - assoc.associated) + " of " + plural(assoc.depth_frames, "depth frame") +
         " dropped)";
  world.source = src;
  world.recording = std::move(seq);
  world.validate();
  return world;
}

// ------------------------------------------------------------------------------------------------
// Writer

void write_tum_sequence(const std::string& dir, const World& world, const std::vector<Pose>& poses,
                        const CameraConfig& camera, double depth_scale, double start_time) {
  validate(camera, "camera.");
  if (!(depth_scale > 0 && std::isfinite(depth_scale))) throw InputError("depth_scale: must be positive");
  if (!std::isfinite(start_time)) throw InputError("start_time: must be finite");
  if (!world.geometry.volumetric()) throw InputError(world.source + ": a TUM sequence needs a 3D world");
  const fs::path root(dir);
  ensure_directory((root / "depth").string());
  ensure_directory((root / "rgb").string());
  const std::string header_source = "# file: written by explore from " + world.source + "\n";
  std::string depth_txt = "# depth maps\n" + header_source + "# timestamp filename\n";
  std::string rgb_txt = "# color images\n" + header_source + "# timestamp filename\n";
  std::string gt_txt = "# ground truth trajectory\n" + header_source + "# timestamp tx ty tz qx qy qz qw\n";

  for (std::size_t i = 0; i < poses.size(); ++i) {
    const double t = start_time + static_cast<double>(i) / 30.0;
    const DepthImage depth = render_depth_image(world, poses[i], camera);
    open3d::geometry::Image dimg, cimg;
    dimg.Prepare(camera.width, camera.height, 1, 2);
    cimg.Prepare(camera.width, camera.height, 3, 1);
    auto* dp = reinterpret_cast<std::uint16_t*>(dimg.data_.data());
    std::uint8_t* cp = cimg.data_.data();
    for (std::size_t p = 0; p < depth.depth.size(); ++p) {
      const double value = std::round(static_cast<double>(depth.depth[p]) * depth_scale);
      const bool ok = depth.depth[p] > 0 && value >= 1 && value <= 65535;
      dp[p] = ok ? static_cast<std::uint16_t>(value) : 0;
      const double shade = ok ? 255.0 - 200.0 * std::min(1.0, depth.depth[p] / camera.max_range) : 0.0;
      cp[3 * p] = cp[3 * p + 1] = cp[3 * p + 2] = static_cast<std::uint8_t>(std::lround(shade));
    }
    const std::string dstamp = format_stamp(t), cstamp = format_stamp(t + 0.001);
    const std::string dname = "depth/" + dstamp + ".png", cname = "rgb/" + cstamp + ".png";
    if (!open3d::io::WriteImage((root / dname).string(), dimg))
      throw InputError((root / dname).string() + ": cannot write depth image");
    if (!open3d::io::WriteImage((root / cname).string(), cimg))
      throw InputError((root / cname).string() + ": cannot write rgb image");
    depth_txt += dstamp + " " + dname + "\n";
    rgb_txt += cstamp + " " + cname + "\n";
    const TumPose q = tum_from_pose(poses[i]);
    char line[256];
    std::snprintf(line, sizeof line, "%s %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", format_stamp(t + 0.003).c_str(), q.tx,
                  q.ty, q.tz, q.qx, q.qy, q.qz, q.qw);
    gt_txt += line;
  }
  write_file_atomic((root / "depth.txt").string(), depth_txt);
  write_file_atomic((root / "rgb.txt").string(), rgb_txt);
  write_file_atomic((root / "groundtruth.txt").string(), gt_txt);
}

}  // namespace explore
