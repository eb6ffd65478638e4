// world.generator: floor_plan. A building at SLAM-map scale: rows of rooms along parallel corridors,
// joined by cross corridors, with walls of real thickness, doors, furniture along the walls and tables
// in the rooms, and Outside (unknown, as in a real map) beyond the building's envelope, which may be
// L-shaped, and in the rooms a SLAM run would not have entered. Every room has a door onto a corridor and every
// corridor meets a cross corridor, so all free space is connected when furniture keeps clear of the doors. Lengths are
// in metres. Optionally (all off by default) the artefacts of a map made by SLAM: walls mapped only in part, rough
// wall surfaces, and laser streaks through the doors of unexplored rooms and through windows into the unknown.
#include <algorithm>
#include <cmath>
#include <vector>

#include "explore/world/generator.h"
#include "explore/world/generators/param_checks.h"
#include "explore/world/generators/raster2d.h"

namespace explore {
namespace {

using namespace param_checks;

/// An axis-aligned box in the plan's frame: u along the corridors, v across them.
struct Box {
  double u0, v0, u1, v1;
  double du() const { return u1 - u0; }
  double dv() const { return v1 - v0; }
};

struct Door {
  double u, v;  ///< centre
};

struct Room {
  Box box;
  bool corridor_above;  ///< its corridor side is v1 (else v0)
  std::vector<Door> doors;
};

struct PlanGrid;

struct FloorPlanParams : GeneratorParamsBase<FloorPlanParams> {
  double margin = 1.0;                                       ///< at least this much Outside around the building
  double building_min_frac = 0.75, building_max_frac = 1.0;  ///< building side / (grid side − 2 margin)
  double corridor_width_min = 1.4, corridor_width_max = 2.4;
  double room_depth_min = 3.0, room_depth_max = 7.0;          ///< a row of rooms, corridor to back wall
  double room_width_min = 2.5, room_width_max = 6.0;          ///< along the corridor
  int cross_corridors_min = 1, cross_corridors_max = 2;       ///< corridors across all rows, joining the others
  double wall_thickness_min = 0.1, wall_thickness_max = 0.2;  ///< inner walls (at least one cell)
  double exterior_wall_thickness = 0.3;
  double door_width_min = 0.8, door_width_max = 1.2;
  double connecting_door_probability = 0.3;  ///< a door between neighbouring rooms of a row
  double wing_cut_probability = 0.4;         ///< an L-shaped building: rooms at one end of the outer row removed
  int furniture_min = 0, furniture_max = 4;  ///< pieces along the walls of each room
  double furniture_depth_min = 0.4, furniture_depth_max = 0.8;
  double furniture_length_min = 0.6, furniture_length_max = 2.0;
  double table_probability = 0.5;  ///< a free-standing table or island in a room
  double door_clearance = 0.9;     ///< furniture keeps this far from every door's centre
  /// A room is Outside inside its walls, as in a SLAM map of a building whose rooms the robot did not
  /// all enter (its door then opens onto unknown space).
  double unexplored_room_probability = 0.25;
  // SLAM-map artefacts (0: none, and no random draw for them, so a plan without them is unchanged).
  /// Per room wall side: a stretch of it (wall_gap_length_min … max metres) was never mapped and is
  /// Outside (unknown): rays stop there as at the wall, but a robot's map shows a hole.
  double wall_gap_probability = 0.0;
  double wall_gap_length_min = 0.5, wall_gap_length_max = 2.5;
  /// Per free cell beside a wall (4-neighbour): it is occupied, a rough wall surface as scan noise draws it.
  double wall_roughness_probability = 0.0;
  /// Per unexplored room's door: this many free laser streaks (one cell wide) into the unknown room,
  /// each ending at its far wall or, with probability 1/2, short of it.
  int door_streaks_max = 0;
  /// Per exterior room side: a window (a stretch of the exterior wall that the laser passed through,
  /// mapped free) with a few streaks into the Outside beyond it, up to window_streak_length metres.
  double window_probability = 0.0;
  double window_streak_length = 4.0;

  void visit(ParamVisitor& v) override {
    v("margin", margin);
    v("building_min_frac", building_min_frac), v("building_max_frac", building_max_frac);
    v("corridor_width_min", corridor_width_min), v("corridor_width_max", corridor_width_max);
    v("room_depth_min", room_depth_min), v("room_depth_max", room_depth_max);
    v("room_width_min", room_width_min), v("room_width_max", room_width_max);
    v("cross_corridors_min", cross_corridors_min), v("cross_corridors_max", cross_corridors_max);
    v("wall_thickness_min", wall_thickness_min), v("wall_thickness_max", wall_thickness_max);
    v("exterior_wall_thickness", exterior_wall_thickness);
    v("door_width_min", door_width_min), v("door_width_max", door_width_max);
    v("connecting_door_probability", connecting_door_probability);
    v("wing_cut_probability", wing_cut_probability);
    v("furniture_min", furniture_min), v("furniture_max", furniture_max);
    v("furniture_depth_min", furniture_depth_min), v("furniture_depth_max", furniture_depth_max);
    v("furniture_length_min", furniture_length_min), v("furniture_length_max", furniture_length_max);
    v("table_probability", table_probability);
    v("door_clearance", door_clearance);
    v("unexplored_room_probability", unexplored_room_probability);
    v("wall_gap_probability", wall_gap_probability);
    v("wall_gap_length_min", wall_gap_length_min), v("wall_gap_length_max", wall_gap_length_max);
    v("wall_roughness_probability", wall_roughness_probability);
    v("door_streaks_max", door_streaks_max);
    v("window_probability", window_probability);
    v("window_streak_length", window_streak_length);
  }

  void validate(const GridGeometry& grid, const std::string& prefix) const override {
    require_non_negative(margin, prefix + "margin");
    require_range(building_min_frac, building_max_frac, prefix, "building");
    require(building_max_frac <= 1, prefix + "building_max_frac", "must be <= 1");
    require_range(corridor_width_min, corridor_width_max, prefix, "corridor_width");
    require_range(room_depth_min, room_depth_max, prefix, "room_depth");
    require_range(room_width_min, room_width_max, prefix, "room_width");
    require_counts(cross_corridors_min, cross_corridors_max, 1, 20, prefix, "cross_corridors");
    require_range(wall_thickness_min, wall_thickness_max, prefix, "wall_thickness");
    require_positive(exterior_wall_thickness, prefix + "exterior_wall_thickness");
    require_range(door_width_min, door_width_max, prefix, "door_width");
    require(door_width_max < room_width_min - wall_thickness_max, prefix + "door_width_max",
            "must be below room_width_min − wall_thickness_max (a door must fit in a room's wall)");
    require_probability(connecting_door_probability, prefix + "connecting_door_probability");
    require_probability(wing_cut_probability, prefix + "wing_cut_probability");
    require_counts(furniture_min, furniture_max, 0, 50, prefix, "furniture");
    require_range(furniture_depth_min, furniture_depth_max, prefix, "furniture_depth");
    require_range(furniture_length_min, furniture_length_max, prefix, "furniture_length");
    require_probability(table_probability, prefix + "table_probability");
    require_non_negative(door_clearance, prefix + "door_clearance");
    require_probability(unexplored_room_probability, prefix + "unexplored_room_probability");
    require_probability(wall_gap_probability, prefix + "wall_gap_probability");
    require_range(wall_gap_length_min, wall_gap_length_max, prefix, "wall_gap_length");
    require_probability(wall_roughness_probability, prefix + "wall_roughness_probability");
    require(door_streaks_max >= 0 && door_streaks_max <= 20, prefix + "door_streaks_max", "must be in [0, 20]");
    require_probability(window_probability, prefix + "window_probability");
    require_non_negative(window_streak_length, prefix + "window_streak_length");
    // The smallest building must hold one row of rooms on each side of a corridor.
    const double shorter = std::min(grid.extent_x(), grid.extent_y()) - 2 * margin;
    const double need = 2 * room_depth_min + corridor_width_max;
    require(shorter * building_min_frac >= need, prefix + "building_min_frac",
            "the grid is too small for a corridor with a row of rooms on each side (" + std::to_string(need) +
                " m across; enlarge world.width/height or lower room_depth_min)");
  }

  void draw(World& world, Rng& rng) const override;

 private:
  void draw_slam_artefacts(const PlanGrid& plan, const std::vector<Room>& rooms, const std::vector<char>& removed,
                           const std::vector<char>& unexplored, const Box& env, double wall, double ext,
                           Rng& rng) const;
};

/// The plan's frame on the world's grid: cells looked up and changed by plan coordinates (u, v).
struct PlanGrid {
  World& world;
  bool along_x;  ///< u is x (else u is y)

  CellState* at(double u, double v) const {
    const GridGeometry& g = world.geometry;
    const double x = along_x ? u : v, y = along_x ? v : u;
    const int cx = static_cast<int>(std::floor(g.to_grid_x(x))), cy = static_cast<int>(std::floor(g.to_grid_y(y)));
    return g.contains(cx, cy) ? &world.cells[g.index(cx, cy)] : nullptr;
  }
  /// Every cell whose centre lies in box b is set to `s`.
  void fill(const Box& b, CellState s) const {
    if (along_x)
      raster2d::fill_box(world, b.u0, b.v0, b.u1, b.v1, s);
    else
      raster2d::fill_box(world, b.v0, b.u0, b.v1, b.u1, s);
  }
  /// The same box: only its cells that hold `from` are set to `to`.
  void replace(const Box& b, CellState from, CellState to) const {
    if (along_x)
      raster2d::replace_in_box(world, b.u0, b.v0, b.u1, b.v1, from, to);
    else
      raster2d::replace_in_box(world, b.v0, b.u0, b.v1, b.u1, from, to);
  }
  /// A laser streak from (u, v) along `angle` (radians in the plan's frame): the Outside cells on its way
  /// become free, as a beam that passed through them maps them; it ends at the first occupied cell (its
  /// hit), at the grid's border or after `length` metres. Drawn two cells wide where it runs diagonally,
  /// so that it is one 4-connected strip.
  void streak(double u, double v, double angle, double length) const {
    const double step = 0.5 * world.geometry.resolution, du = std::cos(angle) * step, dv = std::sin(angle) * step;
    CellState* last = nullptr;
    for (double t = 0; t <= length; t += step, u += du, v += dv) {
      CellState* c = at(u, v);
      if (!c || *c == CellState::Occupied) return;
      if (c != last && last) {  // a diagonal move: also the cell beside it along u
        CellState* side = at(u - du, v);
        if (side && *side == CellState::Outside) *side = CellState::Free;
      }
      if (*c == CellState::Outside) *c = CellState::Free;
      last = c;
    }
  }
};

/// Side k of a box (0: v = v0, 1: v = v1, 2: u = u0, 3: u = u1): the line it lies on, whether it runs
/// along u, and where along it it starts and how long it is.
struct BoxSide {
  double line, start, span;
  bool along_u;
};
BoxSide box_side(const Box& b, int k) {
  const bool along_u = k < 2;
  return {k == 0   ? b.v0
          : k == 1 ? b.v1
          : k == 2 ? b.u0
                   : b.u1,
          along_u ? b.u0 : b.v0, along_u ? b.du() : b.dv(), along_u};
}
/// The box from lo to hi along side s and from a to c across it.
Box side_box(const BoxSide& s, double lo, double hi, double a, double c) {
  return s.along_u ? Box{lo, a, hi, c} : Box{a, lo, c, hi};
}

/// Splits [a, b] (at least lo long) into pieces of width in [lo, hi]; where what is left cannot be cut
/// into two pieces of at least lo, the last piece is longer than hi.
std::vector<double> split(double a, double b, double lo, double hi, Rng& rng) {
  std::vector<double> cuts = {a};
  while (b - cuts.back() > hi && b - cuts.back() >= 2 * lo) {
    const double left = b - cuts.back();
    const double w = rng.uniform(lo, std::min(hi, left - lo));
    cuts.push_back(cuts.back() + w);
  }
  cuts.push_back(b);
  return cuts;
}

void FloorPlanParams::draw(World& world, Rng& rng) const {
  const GridGeometry& g = world.geometry;
  const double res = g.resolution;
  std::fill(world.cells.begin(), world.cells.end(), CellState::Outside);

  // The envelope, and the plan's frame: corridors run along the building's longer side.
  const double room_x = g.extent_x() - 2 * margin, room_y = g.extent_y() - 2 * margin;
  const double bx = rng.uniform(building_min_frac, building_max_frac) * room_x;
  const double by = rng.uniform(building_min_frac, building_max_frac) * room_y;
  const double x0 = g.origin_x + margin + rng.uniform(0.0, room_x - bx);
  const double y0 = g.origin_y + margin + rng.uniform(0.0, room_y - by);
  const bool along_x = bx >= by;
  const Box env = along_x ? Box{x0, y0, x0 + bx, y0 + by} : Box{y0, x0, y0 + by, x0 + bx};
  const PlanGrid plan{world, along_x};
  auto fill = [&plan](const Box& b, CellState s) { plan.fill(b, s); };
  const double ext = std::max(exterior_wall_thickness, res);
  const double wall = std::max(rng.uniform(wall_thickness_min, wall_thickness_max), res);
  fill({env.u0 - ext / 2, env.v0 - ext / 2, env.u1 + ext / 2, env.v1 + ext / 2}, CellState::Occupied);
  fill(env, CellState::Free);

  // Bands across v: a row of rooms, a corridor, a row of rooms.
  const double band_mean =
      2 * 0.5 * (room_depth_min + room_depth_max) + 0.5 * (corridor_width_min + corridor_width_max);
  const double band_need = 2 * room_depth_min + corridor_width_max;  // validate() makes env.dv() at least this
  const int bands = std::max(1, std::min(static_cast<int>(std::lround(env.dv() / band_mean)),
                                         static_cast<int>(std::floor(env.dv() / band_need))));
  const double band = env.dv() / bands;
  std::vector<Box> rows, corridors;
  for (int k = 0; k < bands; ++k) {
    const double v0 = env.v0 + k * band, v1 = v0 + band;
    const double c = std::min(rng.uniform(corridor_width_min, corridor_width_max), band - 2 * room_depth_min);
    const double mid = v0 + 0.5 * band + rng.uniform(-0.15, 0.15) * (band - c - 2 * room_depth_min);
    corridors.push_back({env.u0, mid - c / 2, env.u1, mid + c / 2});
    rows.push_back({env.u0, v0, env.u1, mid - c / 2});
    rows.push_back({env.u0, mid + c / 2, env.u1, v1});
  }
  // Cross corridors through every row, apart along u.
  const int crosses = static_cast<int>(rng.integer(cross_corridors_min, cross_corridors_max));
  std::vector<Box> cross;
  for (int i = 0; i < crosses; ++i) {
    const double c = rng.uniform(corridor_width_min, corridor_width_max);
    const double slot = env.du() / crosses;
    const double lo = env.u0 + i * slot + room_width_min, hi = env.u0 + (i + 1) * slot - room_width_min - c;
    if (hi <= lo) continue;
    const double u = rng.uniform(lo, hi);
    cross.push_back({u, env.v0, u + c, env.v1});
  }
  if (cross.empty()) {  // a short building: one cross corridor in the middle
    const double c = corridor_width_min;
    cross.push_back({env.u0 + 0.5 * (env.du() - c), env.v0, env.u0 + 0.5 * (env.du() + c), env.v1});
  }

  // Rooms: each row between the cross corridors, split along u.
  std::vector<Room> rooms;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Box& row = rows[r];
    const bool corridor_above = r % 2 == 0;  // even rows lie below their band's corridor
    double start = row.u0;
    for (std::size_t i = 0; i <= cross.size(); ++i) {
      const double end = i < cross.size() ? cross[i].u0 : row.u1;
      if (end - start >= room_width_min) {
        const auto cuts = split(start, end, room_width_min, room_width_max, rng);
        for (std::size_t j = 0; j + 1 < cuts.size(); ++j)
          rooms.push_back({{cuts[j], row.v0, cuts[j + 1], row.v1}, corridor_above, {}});
      }
      if (i < cross.size()) start = cross[i].u1;
    }
  }
  // An L-shaped building: the rooms at one end of the first or last row, beyond every cross corridor.
  std::vector<char> removed(rooms.size(), 0);
  Box cut{0, 0, 0, 0};
  if (rng.bernoulli(wing_cut_probability)) {
    const bool first_row = rng.bernoulli(0.5), at_start = rng.bernoulli(0.5);
    const Box& row = first_row ? rows.front() : rows.back();
    const double limit = at_start ? cross.front().u0 : cross.back().u1;
    const double target = at_start ? env.u0 + rng.uniform(0.3, 0.9) * (limit - env.u0)
                                   : env.u1 - rng.uniform(0.3, 0.9) * (env.u1 - limit);
    double edge = at_start ? env.u0 : env.u1;
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      const Box& b = rooms[i].box;
      if (b.v0 != row.v0 || b.v1 != row.v1) continue;
      if (at_start ? b.u1 <= target : b.u0 >= target) {
        removed[i] = 1;
        edge = at_start ? std::max(edge, b.u1) : std::min(edge, b.u0);
      }
    }
    if (edge != (at_start ? env.u0 : env.u1)) {
      // Everything beyond the wall that stays: the row's corridor-side wall and the last room's side wall.
      const bool corridor_above = first_row;
      const double v_in = corridor_above ? row.v1 - wall / 2 : row.v0 + wall / 2;
      cut = at_start ? Box{env.u0 - ext, corridor_above ? env.v0 - ext : v_in, edge - wall / 2,
                           corridor_above ? v_in : env.v1 + ext}
                     : Box{edge + wall / 2, corridor_above ? env.v0 - ext : v_in, env.u1 + ext,
                           corridor_above ? v_in : env.v1 + ext};
    }
  }

  // Walls: every room's outline, then the doors through them.
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const Box& b = rooms[i].box;
    fill({b.u0 - wall / 2, b.v0 - wall / 2, b.u1 + wall / 2, b.v0 + wall / 2}, CellState::Occupied);
    fill({b.u0 - wall / 2, b.v1 - wall / 2, b.u1 + wall / 2, b.v1 + wall / 2}, CellState::Occupied);
    fill({b.u0 - wall / 2, b.v0 - wall / 2, b.u0 + wall / 2, b.v1 + wall / 2}, CellState::Occupied);
    fill({b.u1 - wall / 2, b.v0 - wall / 2, b.u1 + wall / 2, b.v1 + wall / 2}, CellState::Occupied);
  }
  // Where a cross corridor meets a corridor, no wall: the rooms' outlines never cross them.
  auto door_in_u_wall = [&](Room& room, double v, double lo, double hi) {  // a wall along u at v
    const double w = rng.uniform(door_width_min, door_width_max);
    const double u = rng.uniform(lo + wall / 2 + w / 2, hi - wall / 2 - w / 2);
    fill({u - w / 2, v - wall, u + w / 2, v + wall}, CellState::Free);
    room.doors.push_back({u, v});
  };
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (removed[i]) continue;
    Room& room = rooms[i];
    door_in_u_wall(room, room.corridor_above ? room.box.v1 : room.box.v0, room.box.u0, room.box.u1);
  }
  for (std::size_t i = 0; i + 1 < rooms.size(); ++i) {  // neighbours in a row share the wall at u1
    Room& a = rooms[i];
    Room& b = rooms[i + 1];
    if (removed[i] || removed[i + 1] || a.box.u1 != b.box.u0 || a.box.v0 != b.box.v0) continue;
    if (!rng.bernoulli(connecting_door_probability)) continue;
    const double w = rng.uniform(door_width_min, door_width_max);
    const double lo = a.box.v0 + wall / 2 + w / 2, hi = a.box.v1 - wall / 2 - w / 2;
    if (hi <= lo) continue;
    const double v = rng.uniform(lo, hi), u = a.box.u1;
    fill({u - wall, v - w / 2, u + wall, v + w / 2}, CellState::Free);
    a.doors.push_back({u, v});
    b.doors.push_back({u, v});
  }
  if (cut.u1 > cut.u0) fill(cut, CellState::Outside);
  // The walls left standing at the cut are the building's outside now: thickened outward to the exterior's.
  if (cut.u1 > cut.u0) {
    const double extra = std::max(0.0, ext - wall);
    const bool first_row = cut.v0 < env.v0, at_start = cut.u0 < env.u0;
    const double v_in = first_row ? cut.v1 : cut.v0;
    fill(first_row ? Box{cut.u0, v_in - extra, cut.u1, v_in} : Box{cut.u0, v_in, cut.u1, v_in + extra},
         CellState::Occupied);
    const double u_in = at_start ? cut.u1 : cut.u0;
    const double v_lo = first_row ? env.v0 - ext / 2 : v_in, v_hi = first_row ? v_in : env.v1 + ext / 2;
    fill(at_start ? Box{u_in - extra, v_lo, u_in, v_hi} : Box{u_in, v_lo, u_in + extra, v_hi}, CellState::Occupied);
  }

  // Furniture along the walls and a table, clear of the doors and of each other.
  auto clear_of_doors = [&](const Room& room, const Box& f) {
    for (const Door& d : room.doors) {
      const double du = std::max({f.u0 - d.u, 0.0, d.u - f.u1}), dv = std::max({f.v0 - d.v, 0.0, d.v - f.v1});
      if (std::hypot(du, dv) < door_clearance) return false;
    }
    return true;
  };
  auto overlaps = [](const Box& a, const Box& b) { return a.u0 < b.u1 && b.u0 < a.u1 && a.v0 < b.v1 && b.v0 < a.v1; };
  std::vector<char> unexplored(rooms.size(), 0);
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    if (removed[i]) continue;
    const Room& room = rooms[i];
    const Box in{room.box.u0 + wall / 2, room.box.v0 + wall / 2, room.box.u1 - wall / 2, room.box.v1 - wall / 2};
    if (rng.bernoulli(unexplored_room_probability)) {
      fill(in, CellState::Outside);
      unexplored[i] = 1;
      continue;
    }
    std::vector<Box> placed;
    const int pieces = static_cast<int>(rng.integer(furniture_min, furniture_max));
    for (int p = 0; p < pieces; ++p) {
      for (int attempt = 0; attempt < 10; ++attempt) {
        const int side = static_cast<int>(rng.index(4));
        const bool along_u = side < 2;
        const double span = along_u ? in.du() : in.dv();
        const double len = std::min(rng.uniform(furniture_length_min, furniture_length_max), span);
        const double depth =
            std::min(rng.uniform(furniture_depth_min, furniture_depth_max), 0.4 * (along_u ? in.dv() : in.du()));
        const double at = rng.uniform(0.0, span - len);
        Box f = along_u ? Box{in.u0 + at, side == 0 ? in.v0 : in.v1 - depth, in.u0 + at + len,
                              side == 0 ? in.v0 + depth : in.v1}
                        : Box{side == 2 ? in.u0 : in.u1 - depth, in.v0 + at, side == 2 ? in.u0 + depth : in.u1,
                              in.v0 + at + len};
        if (!clear_of_doors(room, f) ||
            std::any_of(placed.begin(), placed.end(), [&](const Box& q) { return overlaps(q, f); }))
          continue;
        placed.push_back(f);
        fill(f, CellState::Occupied);
        break;
      }
    }
    if (rng.bernoulli(table_probability)) {
      const double tu = rng.uniform(0.2, 0.4) * in.du(), tv = rng.uniform(0.2, 0.4) * in.dv();
      const double cu = 0.5 * (in.u0 + in.u1) + rng.uniform(-0.1, 0.1) * in.du();
      const double cv = 0.5 * (in.v0 + in.v1) + rng.uniform(-0.1, 0.1) * in.dv();
      const Box t{cu - tu / 2, cv - tv / 2, cu + tu / 2, cv + tv / 2};
      if (clear_of_doors(room, t) &&
          std::none_of(placed.begin(), placed.end(), [&](const Box& q) { return overlaps(q, t); }))
        fill(t, CellState::Occupied);
    }
  }
  draw_slam_artefacts(plan, rooms, removed, unexplored, env, wall, ext, rng);
}

void FloorPlanParams::draw_slam_artefacts(const PlanGrid& plan, const std::vector<Room>& rooms,
                                          const std::vector<char>& removed, const std::vector<char>& unexplored,
                                          const Box& env, double wall, double ext, Rng& rng) const {
  const double kPi = std::acos(-1.0), spread = kPi / 3;  // streaks fan out ±60° about their direction
  // Laser streaks through the doors of rooms the robot did not enter.
  if (door_streaks_max > 0)
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      if (removed[i] || !unexplored[i]) continue;
      const Box& b = rooms[i].box;
      const double cu = 0.5 * (b.u0 + b.u1), cv = 0.5 * (b.v0 + b.v1), reach = std::hypot(b.du(), b.dv());
      for (const Door& d : rooms[i].doors) {
        const double inward = std::atan2(cv - d.v, cu - d.u);
        const int count = static_cast<int>(rng.integer(1, door_streaks_max));
        for (int k = 0; k < count; ++k) {
          const double angle = inward + rng.uniform(-spread, spread);
          const double length = rng.bernoulli(0.5) ? 2 * reach : rng.uniform(0.2, 1.0) * reach;
          plan.streak(d.u, d.v, angle, length);
        }
      }
    }
  // Windows: a stretch of the exterior wall the laser passed through, and its streaks outside.
  if (window_probability > 0)
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      if (removed[i] || unexplored[i]) continue;
      const Box& b = rooms[i].box;
      for (int side = 0; side < 4; ++side) {
        const BoxSide s = box_side(b, side);
        const double line = s.line;
        if (std::abs(line - box_side(env, side).line) > 1e-6 || !rng.bernoulli(window_probability)) continue;
        if (s.span < 2.0) continue;
        const double len = rng.uniform(1.0, std::min(2.5, s.span - 1.0)), at = rng.uniform(0.5, s.span - 0.5 - len);
        const double lo = s.start + at, mid = lo + len / 2;
        // The pane is the wall's own cells: the room's wall reaches wall / 2 inside the line, the exterior
        // wall ext / 2 outside it; furniture standing against the wall stays.
        const double outward = side == 0 ? -kPi / 2 : side == 1 ? kPi / 2 : side == 2 ? kPi : 0.0;
        const double in = wall / 2, out = std::max(wall, ext) / 2;
        const double a = side % 2 == 0 ? line - out : line - in, c = side % 2 == 0 ? line + in : line + out;
        plan.replace(side_box(s, lo, lo + len, a, c), CellState::Occupied, CellState::Free);
        const int count = static_cast<int>(rng.integer(2, 5));
        for (int k = 0; k < count; ++k)
          plan.streak(s.along_u ? mid : line, s.along_u ? line : mid, outward + rng.uniform(-spread, spread),
                      rng.uniform(0.3, 1.0) * window_streak_length);
      }
    }
  // Walls mapped only in part: a stretch of a room's side never seen, unknown in the map (after the streaks,
  // which a wall stops).
  if (wall_gap_probability > 0)
    for (std::size_t i = 0; i < rooms.size(); ++i) {
      if (removed[i]) continue;
      const Box& b = rooms[i].box;
      const double band = std::max(wall, ext);
      for (int side = 0; side < 4; ++side) {
        if (!rng.bernoulli(wall_gap_probability)) continue;
        const BoxSide s = box_side(b, side);
        const double len = std::min(rng.uniform(wall_gap_length_min, wall_gap_length_max), s.span);
        const double at = rng.uniform(0.0, s.span - len);
        plan.replace(side_box(s, s.start + at, s.start + at + len, s.line - band / 2, s.line + band / 2),
                     CellState::Occupied, CellState::Outside);
      }
    }
  // Rough wall surfaces: free cells beside a wall (as the plan stood before this pass) turned occupied.
  if (wall_roughness_probability > 0) {
    World& w = plan.world;
    const GridGeometry& g = w.geometry;
    const std::vector<CellState> before = w.cells;
    for (int cy = 1; cy + 1 < g.height; ++cy)
      for (int cx = 1; cx + 1 < g.width; ++cx) {
        const std::uint32_t c = g.index(cx, cy);
        if (before[c] != CellState::Free) continue;
        const bool by_wall =
            before[g.index(cx - 1, cy)] == CellState::Occupied || before[g.index(cx + 1, cy)] == CellState::Occupied ||
            before[g.index(cx, cy - 1)] == CellState::Occupied || before[g.index(cx, cy + 1)] == CellState::Occupied;
        if (by_wall && rng.bernoulli(wall_roughness_probability)) w.cells[c] = CellState::Occupied;
      }
  }
}

}  // namespace

std::unique_ptr<GeneratorParams> make_floor_plan_params() { return std::make_unique<FloorPlanParams>(); }

}  // namespace explore
