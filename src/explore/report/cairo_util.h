#pragma once
// Small Cairo helpers shared by the 2D pictures (draw.cpp) and the 3D renders (render3d.cpp).
#include <cairo.h>

#include <memory>
#include <string>

namespace explore {

using SurfacePtr = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;
using ContextPtr = std::unique_ptr<cairo_t, decltype(&cairo_destroy)>;

/// Writes the surface to `path` through a temporary file and a rename, so a reader never sees half a
/// PNG; throws InputError naming the path.
void save_png(cairo_surface_t* surface, const std::string& path);

/// Draws `s` with its baseline at y; align_x = 0 left-aligns at x, 0.5 centres, 1 right-aligns.
void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size, double align_x = 0.0);

}  // namespace explore
