// world.generator: office_room. A furnished office at room scale: several workstations (office_desk's
// desk, monitors, clutter and chair), bookshelves against the walls, free-standing partition screens
// and stacks of cartons, with aisles between them. The furniture hides itself and each other from most
// viewpoints, so which views a robot picks matters (docs/WORLDS3D-GENERATORS.md). Beyond the walls is
// Outside: rays stop there, and the walls are not objects to see.
#include <algorithm>
#include <cmath>

#include "explore/world/generator.h"
#include "explore/world/generators/office_desk.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/scene3d.h"

namespace explore {
namespace {

using namespace scene3d;
using namespace param_checks;

struct OfficeRoomParams : GeneratorParamsBase<OfficeRoomParams> {
  double room_width_min = 5.0, room_width_max = 8.0;  ///< metres along x, inside the walls
  double room_depth_min = 4.0, room_depth_max = 6.5;  ///< metres along y, inside the walls
  int desks_min = 2, desks_max = 4;                   ///< workstations (desk, monitors, clutter, chair)
  int shelves_min = 1, shelves_max = 3;               ///< bookshelves, backs against a wall
  double shelf_height_min = 1.2, shelf_height_max = 2.0;
  int partitions_min = 0, partitions_max = 2;        ///< free-standing screens between workstations
  int carton_stacks_min = 1, carton_stacks_max = 4;  ///< stacks of 1-3 cartons on the floor
  double aisle = 0.6;  ///< metres kept free between two pieces of furniture (walls excepted), where views can stand

  void visit(ParamVisitor& v) override {
    v("room_width_min", room_width_min);
    v("room_width_max", room_width_max);
    v("room_depth_min", room_depth_min);
    v("room_depth_max", room_depth_max);
    v("desks_min", desks_min);
    v("desks_max", desks_max);
    v("shelves_min", shelves_min);
    v("shelves_max", shelves_max);
    v("shelf_height_min", shelf_height_min);
    v("shelf_height_max", shelf_height_max);
    v("partitions_min", partitions_min);
    v("partitions_max", partitions_max);
    v("carton_stacks_min", carton_stacks_min);
    v("carton_stacks_max", carton_stacks_max);
    v("aisle", aisle);
  }

  void validate(const GridGeometry& g, const std::string& prefix) const override {
    require_range(room_width_min, room_width_max, prefix, "room_width");
    require_range(room_depth_min, room_depth_max, prefix, "room_depth");
    require(room_width_min >= 2.5 && room_depth_min >= 2.5, prefix + "room_width_min/room_depth_min",
            "must be >= 2.5 (room for a workstation and an aisle)");
    require_counts(desks_min, desks_max, 0, 12, prefix, "desks");
    require_counts(shelves_min, shelves_max, 0, 8, prefix, "shelves");
    require_range(shelf_height_min, shelf_height_max, prefix, "shelf_height");
    require(shelf_height_min >= 0.6, prefix + "shelf_height_min", "must be >= 0.6 (two shelf levels)");
    require_counts(partitions_min, partitions_max, 0, 8, prefix, "partitions");
    require_counts(carton_stacks_min, carton_stacks_max, 0, 20, prefix, "carton_stacks");
    require(desks_max + shelves_max + partitions_max + carton_stacks_max >= 1, prefix + "desks_max",
            "the room needs at least one piece of furniture (desks, shelves, partitions or carton_stacks)");
    require_non_negative(aisle, prefix + "aisle");
    const double res = g.resolution;
    require(room_width_max + 2 * res <= g.extent_x() + 1e-9 && room_depth_max + 2 * res <= g.extent_y() + 1e-9,
            "world.width/height",
            "a " + metres(g.extent_x()) + " x " + metres(g.extent_y()) + " m grid is too small for a room of up to " +
                metres(room_width_max) + " x " + metres(room_depth_max) + " m (" + prefix +
                "room_width_max/room_depth_max) plus a voxel of wall on each side");
    require(std::max(shelf_height_max, 1.8) + 2 * res <= g.extent_z() + 1e-9, "world.depth",
            "a grid " + metres(g.extent_z()) + " m tall is too low for shelves of up to " + metres(shelf_height_max) +
                " m and partitions of 1.7 m plus the floor");
  }

  void draw(World& world, Rng& rng) const override;
};

/// The room's floor plan: where furniture stands (footprints grown by half an aisle, so that two pieces
/// keep a whole aisle apart); its bounds reach half an aisle beyond the walls, so a piece may touch one.
class Floor {
 public:
  Floor(double w, double d, double aisle)
      : w_(w),
        d_(d),
        grow_(0.5 * aisle),
        mask_(-grow_ - 1e-6, w + grow_ + 1e-6, -grow_ - 1e-6, d + grow_ + 1e-6, 0.05) {}

  /// Finds a spot for a footprint of half sizes (hx, hy) at `yaw` in the rectangle [x0, x1] × [y0, y1]
  /// (centres), marks it and returns true; false after `tries` misses.
  bool place(double x0, double x1, double y0, double y1, double hx, double hy, double yaw, Rng& rng, double& x,
             double& y, int tries = 60) {
    if (x1 < x0 || y1 < y0) return false;
    return place_on(mask_, rng, x0, x1, y0, y1, hx + grow_, hy + grow_, yaw, x, y, tries);
  }
  double width() const { return w_; }
  double depth() const { return d_; }

 private:
  double w_, d_, grow_;
  Mask2D mask_;
};

/// A bookshelf in its own frame: origin on the floor under its centre, x along its width, the back at +y.
/// Books and boxes fill each level from the left with random gaps.
Scene build_shelf(double w, double d, double h, Rng& rng) {
  Scene s;
  const double t = 0.02;
  for (double sx : {-1.0, 1.0}) s.box_on(at(sx * (0.5 * w - 0.5 * t), 0, 0), 0.5 * t, 0.5 * d, 0.5 * h);
  s.box_on(at(0, 0.5 * d - 0.005, 0), 0.5 * w, 0.005, 0.5 * h);  // back panel
  const int levels = std::max(2, static_cast<int>(std::round(h / rng.uniform(0.3, 0.4))));
  const double step = (h - t) / levels;
  for (int k = 0; k <= levels; ++k) s.box_on(at(0, 0, k * step), 0.5 * w - t, 0.5 * d - 0.01, 0.5 * t);
  for (int k = 0; k < levels; ++k) {
    const double z = k * step + t, room = step - t - 0.03;
    double x = -0.5 * w + t + rng.uniform(0.0, 0.1);
    const double fill = rng.uniform(0.3, 0.95);  // share of the level's width in use
    while (x < 0.5 * w - t - 0.05) {
      if (!rng.bernoulli(fill)) {
        x += rng.uniform(0.05, 0.25);
        continue;
      }
      if (rng.bernoulli(0.2)) {  // a box or file holder
        const double bw = std::min(rng.uniform(0.15, 0.35), 0.5 * w - t - x), bh = room * rng.uniform(0.4, 0.9);
        if (bw < 0.05) break;
        s.box_on(at(x + 0.5 * bw, -0.01, z), 0.5 * bw, 0.5 * (d - 0.06) * rng.uniform(0.7, 1.0), 0.5 * bh);
        x += bw + rng.uniform(0.0, 0.04);
      } else {  // a run of books, upright or leaning a little
        const int books = static_cast<int>(rng.integer(3, 12));
        for (int b = 0; b < books && x < 0.5 * w - t - 0.05; ++b) {
          const double bt = rng.uniform(0.015, 0.05), bh = room * rng.uniform(0.55, 0.95),
                       bd = (d - 0.05) * rng.uniform(0.6, 0.95);
          s.box_on(at(V3{x + 0.5 * bt, 0.5 * d - 0.01 - 0.5 * bd, z}, rot_y(rng.uniform(-0.05, 0.05))), 0.5 * bt,
                   0.5 * bd, 0.5 * bh);
          x += bt + 0.002;
        }
        x += rng.uniform(0.02, 0.1);
      }
    }
  }
  return s;
}

/// A partition screen: a panel on two feet, in its frame with x along the panel.
Scene build_partition(double length, double height, Rng& rng) {
  Scene s;
  const double t = rng.uniform(0.03, 0.06);
  s.box_on(at(0, 0, 0.04), 0.5 * length, 0.5 * t, 0.5 * (height - 0.04));
  for (double sx : {-1.0, 1.0}) s.box_on(at(sx * (0.5 * length - 0.1), 0, 0), 0.03, 0.2, 0.02);
  return s;
}

/// A stack of one to three cartons, in its frame (the largest at the bottom).
Scene build_cartons(Rng& rng, double& hx, double& hy) {
  Scene s;
  hx = rng.uniform(0.18, 0.32), hy = rng.uniform(0.15, 0.25);
  const int n = static_cast<int>(rng.integer(1, 3));
  double z = 0, sx = hx, sy = hy;
  for (int i = 0; i < n; ++i) {
    const double hz = 0.5 * rng.uniform(0.2, 0.45);
    const double dx = rng.uniform(-0.03, 0.03), dy = rng.uniform(-0.03, 0.03), yaw = rng.uniform(-0.15, 0.15);
    s.box_on(at(V3{dx, dy, z}, rot_z(yaw)), sx, sy, hz);  // draws first: argument order is unspecified
    z += 2 * hz;
    sx *= rng.uniform(0.75, 1.0), sy *= rng.uniform(0.75, 1.0);
  }
  return s;
}

/// Half sizes of a scene's footprint around its bounding-box centre (cx, cy).
void footprint(const Scene& s, double& cx, double& cy, double& hx, double& hy) {
  const Box3 b = s.bounds();
  cx = 0.5 * (b.lo.x + b.hi.x), cy = 0.5 * (b.lo.y + b.hi.y);
  hx = 0.5 * (b.hi.x - b.lo.x), hy = 0.5 * (b.hi.y - b.lo.y);
}

void OfficeRoomParams::draw(World& world, Rng& rng) const {
  const GridGeometry& g = world.geometry;
  const double res = g.resolution;
  const double w = rng.uniform(room_width_min, room_width_max), d = rng.uniform(room_depth_min, room_depth_max);
  // The room at a random place in the grid, a voxel of wall to spare on each side.
  const double x0 = g.origin_x + res + rng.uniform(0.0, g.extent_x() - 2 * res - w);
  const double y0 = g.origin_y + res + rng.uniform(0.0, g.extent_y() - 2 * res - d);
  Floor floor(w, d, aisle);
  Scene room;  // in room coordinates: (0, 0) is the room's corner, z = 0 the floor's top

  // Shelves first, backs to a wall: the walls they need are free at the start.
  const int shelves = static_cast<int>(rng.integer(shelves_min, shelves_max));
  for (int i = 0; i < shelves; ++i) {
    const double sw = rng.uniform(0.8, 1.6), sd = rng.uniform(0.28, 0.4),
                 sh = rng.uniform(shelf_height_min, shelf_height_max);
    const int wall = static_cast<int>(rng.integer(0, 3));  // 0: y = 0, 1: x = w, 2: y = d, 3: x = 0
    const double yaw = wall == 0 ? kPi : wall == 1 ? -0.5 * kPi : wall == 2 ? 0.0 : 0.5 * kPi;  // back (+y) to the wall
    const bool along_x = wall % 2 == 0;
    const double hx = along_x ? 0.5 * sw : 0.5 * sd, hy = along_x ? 0.5 * sd : 0.5 * sw;
    double x = 0, y = 0;
    const bool ok =
        along_x ? floor.place(hx, w - hx, wall == 0 ? hy : d - hy, wall == 0 ? hy : d - hy, hx, hy, 0, rng, x, y)
                : floor.place(wall == 3 ? hx : w - hx, wall == 3 ? hx : w - hx, hy, d - hy, hx, hy, 0, rng, x, y);
    if (ok) room.append(build_shelf(sw, sd, sh, rng), at(V3{x, y, 0}, rot_z(yaw)));
  }
  const int desks = static_cast<int>(rng.integer(desks_min, desks_max));
  for (int i = 0; i < desks; ++i) {
    const Scene desk = office_desk_workstation(rng);
    double cx, cy, hx, hy, x, y;
    footprint(desk, cx, cy, hx, hy);
    if (floor.place(hx, w - hx, hy, d - hy, hx, hy, 0, rng, x, y)) room.append(desk, at(x - cx, y - cy, 0));
  }
  const int partitions = static_cast<int>(rng.integer(partitions_min, partitions_max));
  for (int i = 0; i < partitions; ++i) {
    const double length = rng.uniform(1.0, 1.8), height = rng.uniform(1.2, 1.7);
    const bool along_x = rng.bernoulli(0.5);
    const double hx = along_x ? 0.5 * length : 0.2, hy = along_x ? 0.2 : 0.5 * length;
    double x, y;
    if (floor.place(hx, w - hx, hy, d - hy, hx, hy, 0, rng, x, y))
      room.append(build_partition(length, height, rng), at(V3{x, y, 0}, rot_z(along_x ? 0.0 : 0.5 * kPi)));
  }
  const int stacks = static_cast<int>(rng.integer(carton_stacks_min, carton_stacks_max));
  for (int i = 0; i < stacks; ++i) {
    double hx, hy, x, y;
    const Scene cartons = build_cartons(rng, hx, hy);
    const double r = std::hypot(hx, hy) + 0.03;  // any turn of the stack fits in this square
    if (floor.place(r, w - r, r, d - r, r, r, 0, rng, x, y))
      room.append(cartons, at(V3{x, y, 0}, rot_z(rng.uniform(-kPi, kPi))));
  }

  room.transform(at(x0, y0, g.origin_z + res));
  rasterise(world, room);
  // Everything beyond the room's walls is Outside (the floor layer already is), also where a part
  // touching a wall reached into it.
  for (int cz = 1; cz < g.depth; ++cz)
    for (int cy = 0; cy < g.height; ++cy)
      for (int cx = 0; cx < g.width; ++cx) {
        const double px = g.cell_center_x(cx), py = g.cell_center_y(cy);
        if (px < x0 || px > x0 + w || py < y0 || py > y0 + d) world.cells[g.index(cx, cy, cz)] = CellState::Outside;
      }
}

}  // namespace

std::unique_ptr<GeneratorParams> make_office_room_params() { return std::make_unique<OfficeRoomParams>(); }

}  // namespace explore
