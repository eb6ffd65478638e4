// TUM RGB-D sequences: writing a rendered sequence, reading it back (association, poses, fusion,
// recorded views), frame conventions and malformed input.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "explore/error.h"
#include "explore/io/tum_sequence.h"
#include "explore/sensor/camera.h"
#include "test_util.h"

namespace {

using namespace explore;
using explore_test::read_text;
using explore_test::TempDir;
using explore_test::write_text;
namespace fs = std::filesystem;

constexpr double kRes = 0.04;

/// A 2 m cube of free voxels at 4 cm (50³) holding a floor slab and three solid boxes.
World box_scene() {
  World w;
  auto& g = w.geometry;
  g.dims = 3;
  g.width = g.height = g.depth = 50;
  g.resolution = kRes;
  w.cells.assign(g.size(), CellState::Free);
  w.source = "tum test boxes";
  auto box = [&](int x0, int x1, int y0, int y1, int z0, int z1) {
    for (int z = z0; z < z1; ++z)
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) w.cells[g.index(x, y, z)] = CellState::Occupied;
  };
  box(10, 40, 10, 40, 0, 3);   // floor slab
  box(18, 26, 18, 26, 3, 15);  // tall box
  box(28, 36, 20, 30, 3, 9);   // low box
  box(20, 24, 30, 36, 3, 22);  // thin tower
  return w;
}

/// A small Freiburg-1-like camera (160 × 120, intrinsics scaled by 1/4) for speed.
CameraConfig small_camera() {
  CameraConfig c = freiburg1_camera();
  c.width = 160;
  c.height = 120;
  c.fx /= 4;
  c.fy /= 4;
  c.cx /= 4;
  c.cy /= 4;
  c.min_range = 0.3;
  c.max_range = 4.0;
  c.stride = 4;
  return c;
}

/// Six poses around the scene centre (1, 1, 0.3), looking at it, with some roll.
std::vector<Pose> ring_poses() {
  std::vector<Pose> poses;
  const double cx = 1.0, cy = 1.0, cz = 0.3;
  for (int k = 0; k < 6; ++k) {
    const double ang = 2.0 * M_PI * k / 6.0 + 0.3;
    Pose p;
    p.x = cx + 0.85 * std::cos(ang);
    p.y = cy + 0.85 * std::sin(ang);
    p.z = 0.9 + 0.1 * (k % 3);
    p.heading = std::atan2(cy - p.y, cx - p.x);
    p.pitch = std::atan2(p.z - cz, 0.85);
    p.roll = 0.1 * (k - 2.5);
    poses.push_back(p);
  }
  return poses;
}

TumConfig test_config() {
  TumConfig c;
  c.camera = small_camera();
  c.resolution = kRes;
  c.margin = 0.2;
  return c;
}

std::array<double, 9> rot(const Pose& p) { return pose_rotation(p); }

double rot_diff(const Pose& a, const Pose& b) {
  const auto ra = rot(a), rb = rot(b);
  double d = 0;
  for (int k = 0; k < 9; ++k) d = std::max(d, std::abs(ra[k] - rb[k]));
  return d;
}

/// Rotation matrix of a unit quaternion (x, y, z, w), row-major.
std::array<double, 9> quat_matrix(double x, double y, double z, double w) {
  return {1 - 2 * (y * y + z * z), 2 * (x * y - z * w),     2 * (x * z + y * w),
          2 * (x * y + z * w),     1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
          2 * (x * z - y * w),     2 * (y * z + x * w),     1 - 2 * (x * x + y * y)};
}

/// A written 6-frame sequence shared by the tests (rendering is the slow part).
class TumSequence : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("tum");
    write_tum_sequence(dir_->path().string(), box_scene(), ring_poses(), small_camera());
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }
  /// A fresh copy of the written sequence, to edit.
  static std::unique_ptr<TempDir> copy() {
    auto d = std::make_unique<TempDir>("tum_copy");
    fs::copy(dir_->path(), d->path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return d;
  }
  static std::string dir() { return dir_->path().string(); }
  static TempDir* dir_;
};
TempDir* TumSequence::dir_ = nullptr;

std::vector<std::string> data_lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(read_text(path));
  std::string l;
  while (std::getline(in, l))
    if (!l.empty() && l[0] != '#') out.push_back(l);
  return out;
}

/// Replaces data line `k` (0-based, comments not counted) of an index file; erase if `text` is empty.
void edit_data_line(const std::string& path, int k, const std::string& text) {
  std::istringstream in(read_text(path));
  std::string l, out;
  int n = 0;
  while (std::getline(in, l)) {
    if (!l.empty() && l[0] != '#' && n++ == k) {
      if (!text.empty()) out += text + "\n";
      continue;
    }
    out += l + "\n";
  }
  write_text(path, out);
}

std::string error_of(const std::string& dir, const TumConfig& cfg) {
  try {
    load_tum_sequence(dir, cfg);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// ---------------------------------------------------------------------------------------------

TEST(TumConventions, EulerQuaternionRoundTripOnRandomRotations) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 500; ++trial) {
    double q[4] = {n01(rng), n01(rng), n01(rng), n01(rng)};
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (double& v : q) v /= norm;
    TumPose t{0.1 * trial, -0.2, 1.5, q[0], q[1], q[2], q[3]};
    const Pose p = pose_from_tum(t);
    // R_world_body = R_world_optical · R_optical_body (body x = optical z, y = −x, z = −y).
    const auto Rwo = quat_matrix(q[0], q[1], q[2], q[3]);
    const auto Rwb = pose_rotation(p);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(Rwb[3 * r + 0], Rwo[3 * r + 2], 1e-9);   // body x = optical z
      EXPECT_NEAR(Rwb[3 * r + 1], -Rwo[3 * r + 0], 1e-9);  // body y = −optical x
      EXPECT_NEAR(Rwb[3 * r + 2], -Rwo[3 * r + 1], 1e-9);  // body z = −optical y
    }
    EXPECT_DOUBLE_EQ(p.x, t.tx);
    EXPECT_EQ(p.frame, -1);
    const TumPose back = tum_from_pose(p);
    const double dot = back.qx * q[0] + back.qy * q[1] + back.qz * q[2] + back.qw * q[3];
    EXPECT_NEAR(std::abs(dot), 1.0, 1e-9);
    EXPECT_GE(back.qw, 0.0);
    EXPECT_LT(rot_diff(pose_from_tum(back), p), 1e-9);
  }
  // Random Euler poses, including straight down / up (gimbal lock).
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), half(-M_PI / 2, M_PI / 2);
  for (int trial = 0; trial < 500; ++trial) {
    Pose p;
    p.heading = ang(rng);
    p.pitch = trial % 50 == 0 ? (trial % 100 == 0 ? M_PI / 2 : -M_PI / 2) : half(rng);
    p.roll = ang(rng);
    const Pose back = pose_from_tum(tum_from_pose(p));
    EXPECT_LT(rot_diff(back, p), 1e-9) << "trial " << trial;
  }
}

TEST(TumConventions, LevelCameraLooksAlongBodyX) {
  // Level camera looking along world +x: optical z = world x, optical x = world −y, optical y = world −z.
  Pose p;
  const TumPose t = tum_from_pose(p);
  const auto R = quat_matrix(t.qx, t.qy, t.qz, t.qw);
  EXPECT_NEAR(R[0 * 3 + 2], 1.0, 1e-12);   // optical z → world x
  EXPECT_NEAR(R[1 * 3 + 0], -1.0, 1e-12);  // optical x → world −y
  EXPECT_NEAR(R[2 * 3 + 1], -1.0, 1e-12);  // optical y → world −z
  // The Freiburg 1 default intrinsics.
  const CameraConfig c = freiburg1_camera();
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  EXPECT_DOUBLE_EQ(c.fx, 517.3);
  EXPECT_DOUBLE_EQ(c.fy, 516.5);
  EXPECT_DOUBLE_EQ(c.cx, 318.6);
  EXPECT_DOUBLE_EQ(c.cy, 255.3);
}

TEST_F(TumSequence, WritesTumLayout) {
  const auto depth = data_lines(dir_->file("depth.txt"));
  const auto rgb = data_lines(dir_->file("rgb.txt"));
  const auto gt = data_lines(dir_->file("groundtruth.txt"));
  ASSERT_EQ(depth.size(), 6u);
  ASSERT_EQ(rgb.size(), 6u);
  ASSERT_EQ(gt.size(), 6u);
  EXPECT_EQ(depth[1], "1305031102.033333 depth/1305031102.033333.png");
  EXPECT_EQ(rgb[1], "1305031102.034333 rgb/1305031102.034333.png");
  EXPECT_EQ(gt[1].substr(0, 18), "1305031102.036333 ");
  EXPECT_TRUE(fs::exists(dir_->file("depth/1305031102.033333.png")));
  EXPECT_TRUE(fs::exists(dir_->file("rgb/1305031102.034333.png")));
  EXPECT_NE(read_text(dir_->file("groundtruth.txt")).find("# timestamp tx ty tz qx qy qz qw"), std::string::npos);
}

TEST_F(TumSequence, LoadsFramesAndPosesRoundTrip) {
  const World w = load_tum_sequence(dir(), test_config());
  ASSERT_TRUE(w.recording);
  const auto& seq = *w.recording;
  EXPECT_EQ(seq.association.depth_frames, 6u);
  EXPECT_EQ(seq.association.associated, 6u);
  EXPECT_EQ(seq.association.kept, 6u);
  EXPECT_EQ(seq.association.without_groundtruth, 0u);
  EXPECT_EQ(seq.association.interpolated, 0u);  // ground truth 3 ms off, neighbours 30 ms: nearest
  ASSERT_EQ(seq.frames.size(), 6u);
  EXPECT_EQ(seq.source, dir());
  EXPECT_NE(w.source.find("6 frames"), std::string::npos) << w.source;
  EXPECT_EQ(seq.camera.width, 160);
  EXPECT_EQ(seq.camera.stride, 4);
  EXPECT_TRUE(w.geometry.volumetric());
  EXPECT_EQ(w.count(CellState::Outside), 0u);
  const auto poses = ring_poses();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const auto& f = seq.frames[k];
    EXPECT_NEAR(f.timestamp, 1305031102.0 + k / 30.0, 1e-6);
    const Pose& pose = w.frame_poses[k];
    EXPECT_NEAR(pose.x, poses[k].x, 1e-6);
    EXPECT_NEAR(pose.y, poses[k].y, 1e-6);
    EXPECT_NEAR(pose.z, poses[k].z, 1e-6);
    EXPECT_LT(rot_diff(pose, poses[k]), 1e-6) << "frame " << k;
    EXPECT_EQ(f.ray_depth.size(), static_cast<std::size_t>(small_camera().ray_count()));
  }
  // The grid holds every camera position with the margin around the points.
  int cx, cy, cz;
  for (const auto& p : poses) EXPECT_TRUE(w.geometry.cell_of(p.x, p.y, p.z, cx, cy, cz));
}

TEST_F(TumSequence, FusedVoxelsLieOnTheTrueSurface) {
  const World truth = box_scene();
  const World w = load_tum_sequence(dir(), test_config());
  const auto &g = w.geometry, &tg = truth.geometry;
  EXPECT_GT(w.recording->fused_points, 10000u);
  // (b1) every fused voxel is within one voxel of a true object voxel.
  std::size_t fused = 0, near_truth = 0;
  std::set<std::uint32_t> fused_true_cells;
  for (std::uint32_t idx = 0; idx < g.size(); ++idx) {
    if (w.cells[idx] != CellState::Occupied) continue;
    ++fused;
    int x, y, z;
    g.coords(idx, x, y, z);
    int tx, ty, tz;
    bool ok = false;
    if (tg.cell_of(g.cell_center_x(x), g.cell_center_y(y), g.cell_center_z(z), tx, ty, tz)) {
      fused_true_cells.insert(tg.index(tx, ty, tz));
      for (int dz = -1; dz <= 1 && !ok; ++dz)
        for (int dy = -1; dy <= 1 && !ok; ++dy)
          for (int dx = -1; dx <= 1 && !ok; ++dx)
            ok = tg.contains(tx + dx, ty + dy, tz + dz) && truth.at(tx + dx, ty + dy, tz + dz) == CellState::Occupied;
    }
    if (ok) ++near_truth;
  }
  ASSERT_GT(fused, 200u);
  EXPECT_EQ(near_truth, fused);
  // (b2) most true voxels the poses see (every pixel) are themselves fused.
  CameraConfig every = small_camera();
  every.stride = 1;
  std::set<std::uint32_t> visible;
  for (const auto& p : ring_poses()) {
    const NodeView v = compute_camera_view(truth, p, every);
    visible.insert(v.hit_cells.begin(), v.hit_cells.end());
  }
  ASSERT_GT(visible.size(), 300u);
  std::size_t covered = 0;
  for (auto idx : visible) covered += fused_true_cells.count(idx);
  EXPECT_GE(static_cast<double>(covered), 0.85 * visible.size()) << covered << " of " << visible.size();
}

TEST_F(TumSequence, RecordedViewsMatchRayCasts) {
  const World truth = box_scene();
  const World w = load_tum_sequence(dir(), test_config());
  const auto poses = ring_poses();
  const CameraConfig cam = w.recording->camera;
  std::size_t rays = 0, agree = 0, hits = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Pose node = w.frame_poses[k];
    node.frame = static_cast<int>(k);
    const NodeView rec = compute_recorded_view(w, node, cam, w.recording->frames[k].ray_depth);
    const NodeView cast = compute_camera_view(truth, poses[k], cam);
    ASSERT_EQ(rec.ray_count(), cast.ray_count());
    for (std::size_t r = 0; r < rec.ray_count(); ++r) {
      ++rays;
      if (rec.ray_has_hit(r) != cast.ray_has_hit(r)) continue;
      if (!rec.ray_has_hit(r)) {
        ++agree;
        continue;
      }
      ++hits;
      int ax, ay, az, bx, by, bz;
      w.geometry.coords(rec.cells.at(rec.ray_hit[r]), ax, ay, az);
      truth.geometry.coords(cast.cells.at(cast.ray_hit[r]), bx, by, bz);
      const double d = std::max({std::abs(w.geometry.cell_center_x(ax) - truth.geometry.cell_center_x(bx)),
                                 std::abs(w.geometry.cell_center_y(ay) - truth.geometry.cell_center_y(by)),
                                 std::abs(w.geometry.cell_center_z(az) - truth.geometry.cell_center_z(bz))});
      if (d <= kRes * 1.01) ++agree;  // the same voxel, or the free one in front of its face
    }
  }
  EXPECT_GT(hits, rays / 3);
  EXPECT_GE(static_cast<double>(agree), 0.95 * rays) << agree << " of " << rays;
}

TEST_F(TumSequence, FrameStepThinsFusionAndNodes) {
  TumConfig cfg = test_config();
  cfg.frame_step = 2;
  const World w = load_tum_sequence(dir(), cfg);
  EXPECT_EQ(w.recording->association.associated, 6u);
  ASSERT_EQ(w.recording->frames.size(), 3u);
  EXPECT_NEAR(w.recording->frames[1].timestamp, 1305031102.0 + 2 / 30.0, 1e-6);
  const World all = load_tum_sequence(dir(), test_config());
  EXPECT_LT(w.recording->fused_points, all.recording->fused_points);
}

TEST_F(TumSequence, DropsDepthFramesWithoutGroundTruthOrRgb) {
  auto d = copy();
  edit_data_line(d->file("groundtruth.txt"), 2, "");  // frame 2 loses its pose
  edit_data_line(d->file("rgb.txt"), 4, "");          // frame 4 loses its colour image
  const World w = load_tum_sequence(d->path().string(), test_config());
  const auto& a = w.recording->association;
  EXPECT_EQ(a.depth_frames, 6u);
  EXPECT_EQ(a.without_groundtruth, 1u);
  EXPECT_EQ(a.without_rgb, 1u);
  EXPECT_EQ(a.associated, 4u);
  ASSERT_EQ(w.recording->frames.size(), 4u);
  const auto poses = ring_poses();
  const int expect[] = {0, 1, 3, 5};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(w.recording->frames[k].timestamp, 1305031102.0 + expect[k] / 30.0, 1e-6);
    EXPECT_NEAR(w.frame_poses[k].x, poses[expect[k]].x, 1e-6);
  }
  EXPECT_NE(w.source.find("2 of 6 depth frames dropped"), std::string::npos) << w.source;
  // A tighter tolerance than the 3 ms ground-truth offset drops everything.
  TumConfig tight = test_config();
  tight.max_time_difference = 0.002;
  const std::string e = error_of(d->path().string(), tight);
  EXPECT_NE(e.find("depth.txt"), std::string::npos) << e;
  EXPECT_NE(e.find("max_time_difference"), std::string::npos) << e;
}

TEST_F(TumSequence, InterpolatesGroundTruthBetweenStamps) {
  auto d = copy();
  // Frame 0 at t0: ground truth 10 ms before (pose A) and 10 ms after (pose B) instead of 3 ms after.
  Pose a, b;
  a.x = 0.2, a.y = 0.1, a.z = 1.0, a.heading = 0.2, a.pitch = 0.3;
  b.x = 0.4, b.y = 0.3, b.z = 1.2, b.heading = 0.6, b.pitch = 0.3;
  auto line = [](double t, const Pose& p) {
    const TumPose q = tum_from_pose(p);
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f", t, q.tx, q.ty, q.tz, q.qx, q.qy, q.qz,
                  q.qw);
    return std::string(buf);
  };
  const double t0 = 1305031102.0;
  edit_data_line(d->file("groundtruth.txt"), 0, line(t0 - 0.010, a) + "\n" + line(t0 + 0.010, b));
  TumConfig cfg = test_config();
  const World w = load_tum_sequence(d->path().string(), cfg);
  const auto& f = w.recording->frames.at(0);
  EXPECT_TRUE(f.interpolated);
  EXPECT_EQ(w.recording->association.interpolated, 1u);
  EXPECT_NEAR(w.frame_poses.at(0).x, 0.3, 1e-6);
  EXPECT_NEAR(w.frame_poses[0].z, 1.1, 1e-6);
  EXPECT_NEAR(w.frame_poses[0].heading, 0.4, 1e-6);  // same pitch, no roll: slerp halves the heading change
  EXPECT_NEAR(w.frame_poses[0].pitch, 0.3, 1e-6);
  // Without interpolation: the nearest stamp (A, on the tie the earlier one).
  cfg.interpolate = false;
  const World n = load_tum_sequence(d->path().string(), cfg);
  EXPECT_FALSE(n.recording->frames.at(0).interpolated);
  EXPECT_NEAR(n.frame_poses.at(0).x, 0.2, 1e-6);
}

TEST_F(TumSequence, MalformedInputNamesFileAndLine) {
  const TumConfig cfg = test_config();
  {
    auto d = copy();
    edit_data_line(d->file("depth.txt"), 2, "13050311x2.0667 depth/foo.png");
    const std::string e = error_of(d->path().string(), cfg);
    EXPECT_NE(e.find("depth.txt line 6"), std::string::npos) << e;  // three header lines
    EXPECT_NE(e.find("13050311x2.0667"), std::string::npos) << e;
  }
  {
    auto d = copy();
    edit_data_line(d->file("groundtruth.txt"), 1, "1305031102.036333 1 2 3 0 0 0");
    const std::string e = error_of(d->path().string(), cfg);
    EXPECT_NE(e.find("groundtruth.txt line 5"), std::string::npos) << e;
    EXPECT_NE(e.find("7 fields"), std::string::npos) << e;
  }
  {
    auto d = copy();
    edit_data_line(d->file("groundtruth.txt"), 3, "1305031102.103 1 2 3 0 0.5 0 1");
    const std::string e = error_of(d->path().string(), cfg);
    EXPECT_NE(e.find("groundtruth.txt line 7"), std::string::npos) << e;
    EXPECT_NE(e.find("norm"), std::string::npos) << e;
  }
  {  // a quaternion off unit by less than 1e-3 is normalised
    auto d = copy();
    const auto gt = data_lines(d->file("groundtruth.txt"));
    std::istringstream ss(gt[0]);
    double v[8];
    for (double& x : v) ss >> x;
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.6f %.9f %.9f %.9f %.9f %.9f %.9f %.9f", v[0], v[1], v[2], v[3], v[4] * 1.0004,
                  v[5] * 1.0004, v[6] * 1.0004, v[7] * 1.0004);
    edit_data_line(d->file("groundtruth.txt"), 0, buf);
    const World w = load_tum_sequence(d->path().string(), cfg);
    EXPECT_LT(rot_diff(w.frame_poses[0], ring_poses()[0]), 1e-6);
  }
  {
    auto d = copy();
    fs::remove(d->file("rgb.txt"));
    const std::string e = error_of(d->path().string(), cfg);
    EXPECT_NE(e.find("rgb.txt"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
  }
  {
    auto d = copy();
    fs::remove(d->file("depth/1305031102.066667.png"));
    const std::string e = error_of(d->path().string(), cfg);
    EXPECT_NE(e.find("1305031102.066667.png (depth.txt line 6)"), std::string::npos) << e;
    EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  }
  {  // an 8-bit colour image where a 16-bit depth image belongs
    auto d = copy();
    fs::copy_file(d->file("rgb/1305031102.001000.png"), d->file("depth/1305031102.000000.png"),
                  fs::copy_options::overwrite_existing);
    const std::string e = error_of(d->path().string(), cfg);
    EXPECT_NE(e.find("depth/1305031102.000000.png (depth.txt line 4)"), std::string::npos) << e;
    EXPECT_NE(e.find("16-bit single-channel"), std::string::npos) << e;
  }
  {  // image size differs from the camera
    TumConfig wide = cfg;
    wide.camera.width = 200;
    const std::string e = error_of(dir(), wide);
    EXPECT_NE(e.find("depth.txt line 4"), std::string::npos) << e;
    EXPECT_NE(e.find("160 x 120"), std::string::npos) << e;
  }
  {  // a camera of 10000 x 10000 pixels: refused from the first image's PNG header, before 3.2 GB of
     // per-pixel rays would be built (the check after decoding words its message differently)
    TumConfig huge = cfg;
    huge.camera.width = huge.camera.height = 10000;
    huge.camera.cx = huge.camera.cy = 5000;
    const std::string e = error_of(dir(), huge);
    EXPECT_NE(e.find("depth.txt line 4): the first depth image is 160 x 120 pixels but world.camera.width / height say "
                     "10000 x 10000"),
              std::string::npos)
        << e;
  }
  {
    const std::string e = error_of(dir_->file("no_such_dir"), cfg);
    EXPECT_NE(e.find("no_such_dir"), std::string::npos) << e;
  }
  {  // memory guard
    TumConfig tiny = cfg;
    tiny.max_voxels = 1000;
    const std::string e = error_of(dir(), tiny);
    EXPECT_NE(e.find(dir()), std::string::npos) << e;
    EXPECT_NE(e.find("world.resolution"), std::string::npos) << e;
  }
  {
    TumConfig bad = cfg;
    bad.frame_step = 0;
    EXPECT_NE(error_of(dir(), bad).find("world.frame_step"), std::string::npos);
  }
}

// A depth PNG as OpenCV / the TUM tools write it (16-bit grey, big-endian, no gAMA chunk), built by hand
// here so the reader's decoding (no gamma conversion, byte order) is checked independently of Open3D's
// writer.
std::uint32_t crc32(const std::string& s) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char ch : s) {
    c ^= ch;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}
std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}
void write_plain_png16(const std::string& path, int w, int h, const std::vector<std::uint16_t>& px) {
  std::string raw;
  for (int y = 0; y < h; ++y) {
    raw.push_back('\0');  // filter: none
    for (int x = 0; x < w; ++x) {
      raw.push_back(static_cast<char>(px[y * w + x] >> 8));
      raw.push_back(static_cast<char>(px[y * w + x] & 0xFF));
    }
  }
  std::string z = "\x78\x01";  // zlib header, then stored deflate blocks
  for (std::size_t pos = 0; pos < raw.size();) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    z.push_back(last ? '\x01' : '\x00');
    z.push_back(static_cast<char>(n & 0xFF));
    z.push_back(static_cast<char>(n >> 8));
    z.push_back(static_cast<char>(~n & 0xFF));
    z.push_back(static_cast<char>((~n >> 8) & 0xFF));
    z += raw.substr(pos, n);
    pos += n;
  }
  std::uint32_t s1 = 1, s2 = 0;
  for (unsigned char ch : raw) {
    s1 = (s1 + ch) % 65521;
    s2 = (s2 + s1) % 65521;
  }
  z += be32((s2 << 16) | s1);
  const std::string ihdr = be32(w) + be32(h) + std::string("\x10\x00\x00\x00\x00", 5);  // 16-bit grey
  write_text(path, std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", ""));
}

TEST_F(TumSequence, ReadsPlainSixteenBitPngsExactly) {
  auto d = copy();
  const CameraConfig cam = small_camera();
  std::vector<std::uint16_t> px(static_cast<std::size_t>(cam.width) * cam.height, 0);
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) px[v * cam.width + u] = static_cast<std::uint16_t>(4000 + 37 * u + 91 * v);
  px[cam.pixel_v(0) * cam.width + cam.pixel_u(0)] = 0;       // no return
  px[cam.pixel_v(1) * cam.width + cam.pixel_u(2)] = 0x1234;  // distinguishes the byte orders
  write_plain_png16(d->file("depth/1305031102.000000.png"), cam.width, cam.height, px);
  const World w = load_tum_sequence(d->path().string(), test_config());
  const auto& f = w.recording->frames.at(0);
  for (int j = 0; j < cam.rays_y(); ++j)
    for (int i = 0; i < cam.rays_x(); ++i) {
      const float want = static_cast<float>(px[cam.pixel_v(j) * cam.width + cam.pixel_u(i)] / 5000.0);
      ASSERT_EQ(f.ray_depth[j * cam.rays_x() + i], want) << "ray " << i << ", " << j;
    }
}

}  // namespace
