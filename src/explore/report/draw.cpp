#include "explore/report/draw.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <map>
#include <memory>
#include <optional>

#include "explore/error.h"
#include "explore/report/cairo_util.h"
#include "explore/policy/policy.h"
#include "explore/world/geodesic.h"

namespace explore {
namespace {

/// A white image surface with a context and the default font.
struct Canvas {
  SurfacePtr surface;
  ContextPtr context;
  Canvas(int width, int height)
      : surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height), &cairo_surface_destroy),
        context(cairo_create(surface.get()), &cairo_destroy) {
    cairo_set_source_rgb(context.get(), 1, 1, 1);
    cairo_paint(context.get());
    cairo_select_font_face(context.get(), "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  }
};

/// One pixel per cell of a 2D grid, y up: rgb(index) gives each cell's 0xRRGGBB.
template <class Rgb>
void paint_grid(cairo_surface_t* image, const GridGeometry& g, Rgb&& rgb) {
  cairo_surface_flush(image);
  unsigned char* data = cairo_image_surface_get_data(image);
  const int stride = cairo_image_surface_get_stride(image);
  for (int cy = 0; cy < g.height; ++cy) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::size_t>(g.height - 1 - cy) * stride);
    for (int cx = 0; cx < g.width; ++cx) row[cx] = rgb(g.index(cx, cy));
  }
  cairo_surface_mark_dirty(image);
}

}  // namespace

void policy_colour(const std::string& name, double& r, double& g, double& b) {
  struct Colour {
    double r, g, b;
  };
  // The heuristics take these in the registry's order (so a new heuristic gets the next one, and no
  // policy name is typed here twice); the other built-in policies have their own.
  static const Colour heuristic_palette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                                             {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                             {0.89, 0.47, 0.76}, {0.74, 0.74, 0.13}};
  static const std::map<std::string, Colour> colours = [] {
    std::map<std::string, Colour> m{
        {"random", {0.50, 0.50, 0.50}}, {"greedy", {0.09, 0.75, 0.81}}, {"oracle", {0.0, 0.0, 0.0}}};
    std::size_t next = 0;
    for (const PolicyInfo& p : PolicyRegistry().policies())  // the built-in heuristics
      if (p.kind == "heuristic") m[p.name] = heuristic_palette[next++ % std::size(heuristic_palette)];
    return m;
  }();
  if (const auto it = colours.find(name); it != colours.end()) {
    r = it->second.r, g = it->second.g, b = it->second.b;
    return;
  }
  // Learned policies and anything else: magenta family, varied by name so two models differ.
  const double h = static_cast<double>(std::hash<std::string>{}(name) % 7) / 7.0;
  r = 0.85, g = 0.1 + 0.3 * h, b = 0.65;
}

void draw_curves(const std::vector<Curve>& curves, const std::string& title, const std::string& png_path) {
  const int W = 1000, H = 640;
  const double left = 80, right = 250, top = 50, bottom = 60;
  Canvas canvas(W, H);
  cairo_t* cr = canvas.context.get();

  std::size_t steps = 0;
  double ymax = 0;
  for (const auto& c : curves) {
    steps = std::max(steps, c.per_step.size());
    for (const auto& m : c.per_step) ymax = std::max(ymax, m.high);
  }
  ymax = ymax <= 0 ? 1.0 : std::min(1.0, std::ceil(ymax * 10 + 0.5) / 10);
  const double pw = W - left - right, ph = H - top - bottom;
  auto X = [&](double step) { return left + pw * step / std::max<std::size_t>(1, steps); };
  auto Y = [&](double v) { return top + ph * (1 - v / ymax); };

  // Grid and axes.
  cairo_set_line_width(cr, 1);
  for (int i = 0; i <= 10; ++i) {
    const double v = ymax * i / 10;
    cairo_set_source_rgb(cr, 0.9, 0.9, 0.9);
    cairo_move_to(cr, left, Y(v));
    cairo_line_to(cr, left + pw, Y(v));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    draw_text(cr, left - 8, Y(v) + 4, buf, 12, 1.0);
  }
  const std::size_t tick = steps <= 15 ? 1 : steps <= 40 ? 5 : 10 * ((steps + 99) / 100);
  for (std::size_t s = 0; s <= steps; s += tick) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, X(static_cast<double>(s)), top + ph + 18, std::to_string(s), 12, 0.5);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_stroke(cr);
  draw_text(cr, left + pw / 2, H - 15, "time step", 14, 0.5);
  cairo_save(cr);
  cairo_move_to(cr, 22, top + ph / 2);
  cairo_rotate(cr, -M_PI / 2);
  draw_text(cr, 0, 0, "cumulative reward (mean, 95% CI over instances)", 14, 0.5);
  cairo_restore(cr);
  draw_text(cr, left + pw / 2, 30, title, 16, 0.5);

  // Bands first, then lines on top, then the legend sorted by final mean.
  for (const auto& c : curves) {
    double r, g, b;
    policy_colour(c.name, r, g, b);
    cairo_set_source_rgba(cr, r, g, b, 0.15);
    cairo_move_to(cr, X(0), Y(0));
    for (std::size_t t = 0; t < c.per_step.size(); ++t) cairo_line_to(cr, X(t + 1.0), Y(c.per_step[t].high));
    for (std::size_t t = c.per_step.size(); t-- > 0;) cairo_line_to(cr, X(t + 1.0), Y(c.per_step[t].low));
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  for (const auto& c : curves) {
    double r, g, b;
    policy_colour(c.name, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, 2.2);
    cairo_move_to(cr, X(0), Y(0));
    for (std::size_t t = 0; t < c.per_step.size(); ++t) cairo_line_to(cr, X(t + 1.0), Y(c.per_step[t].mean));
    cairo_stroke(cr);
  }
  std::vector<const Curve*> order;
  for (const auto& c : curves) order.push_back(&c);
  std::sort(order.begin(), order.end(), [](const Curve* a, const Curve* b) {
    return (a->per_step.empty() ? 0 : a->per_step.back().mean) > (b->per_step.empty() ? 0 : b->per_step.back().mean);
  });
  double ly = top + 10;
  for (const Curve* c : order) {
    double r, g, b;
    policy_colour(c->name, r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, 3);
    cairo_move_to(cr, left + pw + 15, ly);
    cairo_line_to(cr, left + pw + 40, ly);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    // Learned policies are named by their model path; keep the end of a long one.
    const std::string label = c->name.size() > 24 ? "..." + c->name.substr(c->name.size() - 21) : c->name;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s  %.3f", label.c_str(), c->per_step.empty() ? 0.0 : c->per_step.back().mean);
    draw_text(cr, left + pw + 46, ly + 4, buf, 12);
    ly += 22;
  }
  save_png(canvas.surface.get(), png_path);
}

void draw_snapshots(const World& world, const std::vector<Pose>& nodes, const std::vector<Snapshot>& snapshots,
                    const std::string& title, const std::string& png_path, TravelCost travel) {
  // The route of each step, searched once per step whatever the number of panels that show it, on the
  // world's cells padded once (GeodesicRouter) when the first route is needed.
  std::map<std::pair<int, int>, std::vector<Pose>> routes;
  std::optional<GeodesicRouter> router;
  auto route = [&](int a, int b) -> const std::vector<Pose>& {
    auto& r = routes[{a, b}];
    if (r.empty()) {
      if (travel == TravelCost::Geodesic && !router) router.emplace(world);
      r = router ? router->path(nodes[a], nodes[b]) : std::vector<Pose>{nodes[a], nodes[b]};
    }
    return r;
  };
  if (snapshots.empty()) return;
  const auto& g = world.geometry;
  const double panel = 420;
  const double scale = panel / std::max(g.width, g.height);
  const double pw = g.width * scale, ph = g.height * scale;
  const double margin = 14, head = 50;
  const int W = static_cast<int>(margin + snapshots.size() * (pw + margin));
  const int H = static_cast<int>(head + ph + margin + 10);
  Canvas canvas(W, H);
  cairo_t* cr = canvas.context.get();
  cairo_set_source_rgb(cr, 0, 0, 0);
  draw_text(cr, W / 2.0, 22, title, 15, 0.5);

  // The evidence grid as an image (one pixel per cell, y up), scaled into each panel.
  SurfacePtr grid(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width, g.height), &cairo_surface_destroy);
  for (std::size_t s = 0; s < snapshots.size(); ++s) {
    const Snapshot& snap = snapshots[s];
    paint_grid(grid.get(), g, [&](std::uint32_t idx) -> std::uint32_t {
      if (world.cells[idx] == CellState::Outside) return 0xC8D2E6;  // not part of the world: pale blue
      if (world.cells[idx] == CellState::Occupied && snap.probability[idx] <= 0.5f) return 0xF5B041;  // unseen object
      const auto v = static_cast<std::uint32_t>(std::lround(255.0 * (1.0 - snap.probability[idx])));
      return (v << 16) | (v << 8) | v;
    });
    const double ox = margin + s * (pw + margin), oy = head;
    cairo_save(cr);
    cairo_translate(cr, ox, oy);
    cairo_scale(cr, scale, scale);
    cairo_set_source_surface(cr, grid.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    auto PX = [&](double x) { return ox + (x - g.origin_x) / g.resolution * scale; };
    auto PY = [&](double y) { return oy + ph - (y - g.origin_y) / g.resolution * scale; };
    cairo_set_source_rgba(cr, 0.2, 0.4, 1.0, 0.6);
    for (const auto& n : nodes) {
      cairo_arc(cr, PX(n.x), PY(n.y), 1.3, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0.85, 0.05, 0.05);
    cairo_set_line_width(cr, 1.8);
    if (!snap.path.empty()) cairo_move_to(cr, PX(nodes[snap.path[0]].x), PY(nodes[snap.path[0]].y));
    if (!snap.routes.empty()) {  // travel.known: belief: the routes as driven, replanning included
      for (const auto& driven : snap.routes)
        for (const Pose& p : driven) cairo_line_to(cr, PX(p.x), PY(p.y));
    } else {
      for (std::size_t i = 1; i < snap.path.size(); ++i)
        for (const Pose& p : route(snap.path[i - 1], snap.path[i])) cairo_line_to(cr, PX(p.x), PY(p.y));
    }
    cairo_stroke(cr);
    for (std::size_t i = 0; i < snap.path.size(); ++i) {
      const auto& n = nodes[snap.path[i]];
      cairo_arc(cr, PX(n.x), PY(n.y), i == 0 ? 4.5 : 3.0, 0, 2 * M_PI);
      cairo_fill(cr);
      // Heading tick.
      cairo_move_to(cr, PX(n.x), PY(n.y));
      cairo_line_to(cr, PX(n.x + std::cos(n.heading) * 8 / scale * g.resolution),
                    PY(n.y + std::sin(n.heading) * 8 / scale * g.resolution));
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1);
    cairo_rectangle(cr, ox, oy, pw, ph);
    cairo_stroke(cr);
    draw_text(cr, ox + pw / 2, oy - 8, "t = " + std::to_string(snap.step), 13, 0.5);
  }
  save_png(canvas.surface.get(), png_path);
}

void draw_worlds(const std::vector<const World*>& worlds, const std::vector<std::string>& titles,
                 const std::string& png_path, double panel) {
  if (worlds.empty()) return;
  double longest = 0;  // metres
  for (const World* w : worlds) {
    if (w->geometry.volumetric()) throw InputError(png_path + ": only 2D worlds are drawn; " + w->source + " is 3D");
    longest = std::max({longest, w->geometry.extent_x(), w->geometry.extent_y()});
  }
  const double px_per_m = panel / longest, margin = 14, head = 40, foot = 30;
  double total_w = margin, max_h = 0;
  for (const World* w : worlds) {
    total_w += w->geometry.extent_x() * px_per_m + margin;
    max_h = std::max(max_h, w->geometry.extent_y() * px_per_m);
  }
  Canvas canvas(static_cast<int>(std::ceil(total_w)), static_cast<int>(std::ceil(head + max_h + foot)));
  cairo_t* cr = canvas.context.get();
  double ox = margin;
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    const World& world = *worlds[k];
    const auto& g = world.geometry;
    SurfacePtr image(cairo_image_surface_create(CAIRO_FORMAT_RGB24, g.width, g.height), &cairo_surface_destroy);
    paint_grid(image.get(), g, [&](std::uint32_t idx) -> std::uint32_t {
      const CellState c = world.cells[idx];
      return c == CellState::Free ? 0xFFFFFF : c == CellState::Occupied ? 0x000000 : 0xC8D2E6;
    });
    const double pw = g.extent_x() * px_per_m, ph = g.extent_y() * px_per_m;
    cairo_save(cr);
    cairo_translate(cr, ox, head);
    cairo_scale(cr, pw / g.width, ph / g.height);
    cairo_set_source_surface(cr, image.get(), 0, 0);
    // Cells far smaller than a pixel are averaged, so thin walls stay visible as grey rather than vanish.
    cairo_pattern_set_filter(cairo_get_source(cr), pw < g.width ? CAIRO_FILTER_GOOD : CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, ox + pw / 2, 24, k < titles.size() ? titles[k] : world.source, 12, 0.5);
    ox += pw + margin;
  }
  // Scale bar: 10 m.
  const double bar = 10 * px_per_m, by = head + max_h + 16;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 3);
  cairo_move_to(cr, margin, by);
  cairo_line_to(cr, margin + bar, by);
  cairo_stroke(cr);
  draw_text(cr, margin + bar + 8, by + 4, "10 m", 11);
  save_png(canvas.surface.get(), png_path);
}

}  // namespace explore
