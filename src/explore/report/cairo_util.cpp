#include "explore/report/cairo_util.h"

#include <cstdio>

#include "explore/error.h"

namespace explore {

void save_png(cairo_surface_t* surface, const std::string& path) {
  const std::string tmp = path + ".tmp.png";
  if (cairo_surface_write_to_png(surface, tmp.c_str()) != CAIRO_STATUS_SUCCESS) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write PNG");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot move PNG into place");
  }
}

void draw_text(cairo_t* cr, double x, double y, const std::string& s, double size, double align_x) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, s.c_str(), &ext);
  cairo_move_to(cr, x - align_x * ext.width, y);
  cairo_show_text(cr, s.c_str());
}

}  // namespace explore
