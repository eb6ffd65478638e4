#include "explore/io/map_import.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "explore/error.h"
#include "explore/core/files.h"

namespace explore {
namespace {

struct Image {
  int width = 0, height = 0, maxval = 0;
  std::vector<int> pixels;  // row-major, row 0 at the top of the image
};

/// Reads the next header token of a PGM file, skipping whitespace and # comments.
std::string next_token(std::istream& in, const std::string& path) {
  std::string tok;
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
      continue;
    }
    if (std::isspace(c)) {
      if (!tok.empty()) return tok;
      continue;
    }
    tok.push_back(static_cast<char>(c));
    if (tok.size() > 32) throw InputError(path + ": malformed PGM header");
  }
  if (tok.empty()) throw InputError(path + ": truncated PGM header");
  return tok;
}

int parse_header_int(std::istream& in, const std::string& path, const char* what) {
  const std::string tok = next_token(in, path);
  for (char ch : tok)
    if (!std::isdigit(static_cast<unsigned char>(ch)))
      throw InputError(path + ": malformed PGM header (" + what + " '" + tok + "' is not a number)");
  if (tok.size() > 9) throw InputError(path + ": PGM " + what + " too large");
  return std::stoi(tok);
}

Image read_pgm(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open map image");
  char magic[2] = {0, 0};
  in.read(magic, 2);
  if (!in || magic[0] != 'P' || (magic[1] != '5' && magic[1] != '2'))
    throw InputError(path + ": not a PGM file (expected magic P5 or P2)");
  Image img;
  img.width = parse_header_int(in, path, "width");
  img.height = parse_header_int(in, path, "height");
  img.maxval = parse_header_int(in, path, "maxval");
  if (img.width <= 0 || img.height <= 0) throw InputError(path + ": PGM has zero width or height");
  if (img.maxval <= 0 || img.maxval > 65535) throw InputError(path + ": PGM maxval must be in 1..65535");
  // 20000 × 20000 cells is 400 M cells (≈ 5.2 GB of belief per running episode at 13 bytes a cell, docs/ROBUSTNESS.md);
  // beyond that we refuse clearly.
  if (static_cast<long long>(img.width) * img.height > 400'000'000LL)
    throw InputError(path + ": map of " + std::to_string(img.width) + " x " + std::to_string(img.height) +
                     " cells exceeds the supported 400 million cells");
  const std::size_t n = static_cast<std::size_t>(img.width) * img.height;
  // The raster must be in the file before anything is allocated for it: a 20-byte header that promises
  // 20000 x 20000 pixels otherwise cost 2 GB (seen in fuzz/fuzz_pgm.cpp's memory use).
  const std::streampos here = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - here;
  in.seekg(here);
  const std::size_t needed =
      magic[1] == '5' ? n * (img.maxval < 256 ? 1 : 2) : 2 * n - 1;  // P2: a digit and a blank each
  if (!in || left < 0 || static_cast<std::size_t>(left) < needed)
    throw InputError(path + ": truncated PGM data (" + std::to_string(img.width) + " x " + std::to_string(img.height) +
                     " pixels need at least " + std::to_string(needed) + " bytes, the file has " +
                     std::to_string(left < 0 ? 0 : left) + " after the header)");
  img.pixels.resize(n);
  if (magic[1] == '5') {
    // next_token consumed the single whitespace byte after maxval; the raster starts here.
    const int bytes = img.maxval < 256 ? 1 : 2;
    std::vector<unsigned char> raw(n * bytes);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size())
      throw InputError(path + ": truncated PGM data (expected " + std::to_string(raw.size()) + " bytes, got " +
                       std::to_string(in.gcount()) + ")");
    for (std::size_t i = 0; i < n; ++i) img.pixels[i] = bytes == 1 ? raw[i] : (raw[2 * i] << 8) | raw[2 * i + 1];
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      long v;
      if (!(in >> v)) throw InputError(path + ": truncated or malformed ASCII PGM data");
      img.pixels[i] = static_cast<int>(v);
    }
  }
  for (int v : img.pixels)
    if (v > img.maxval) throw InputError(path + ": PGM pixel value exceeds maxval");
  return img;
}

World image_to_world(const Image& img, double resolution, double ox, double oy, const MapThresholds& t,
                     const std::string& source) {
  World w;
  w.geometry.width = img.width;
  w.geometry.height = img.height;
  w.geometry.resolution = resolution;
  w.geometry.origin_x = ox;
  w.geometry.origin_y = oy;
  w.source = source;
  w.cells.resize(w.geometry.size());
  for (int row = 0; row < img.height; ++row)
    for (int cx = 0; cx < img.width; ++cx) {
      const double v = static_cast<double>(img.pixels[static_cast<std::size_t>(row) * img.width + cx]) / img.maxval;
      const double p = t.negate ? v : 1.0 - v;
      CellState s = CellState::Outside;
      if (p > t.occupied_thresh)
        s = CellState::Occupied;
      else if (p < t.free_thresh)
        s = CellState::Free;
      const int cy = img.height - 1 - row;  // image row 0 is the top of the map
      w.cells[w.geometry.index(cx, cy)] = s;
    }
  w.validate();
  return w;
}

void check_thresholds(const MapThresholds& t, const std::string& where) {
  if (!(t.free_thresh >= 0 && t.free_thresh <= t.occupied_thresh && t.occupied_thresh <= 1))
    throw InputError(where + ": need 0 <= free_thresh <= occupied_thresh <= 1");
}

}  // namespace

World load_pgm_map(const std::string& pgm_path, double resolution, const MapThresholds& thresholds) {
  if (!(resolution > 0))
    throw InputError(pgm_path + ": a bare PGM map needs a positive world.resolution (metres per cell)");
  check_thresholds(thresholds, pgm_path);
  return image_to_world(read_pgm(pgm_path), resolution, 0.0, 0.0, thresholds, pgm_path);
}

World load_map_yaml(const std::string& yaml_path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    throw InputError(yaml_path + ": cannot open map YAML");
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": malformed YAML (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (!doc.IsMap()) throw InputError(yaml_path + ": map YAML must be a mapping");
  auto field = [&](const char* key) {
    const YAML::Node n = doc[key];
    if (!n) throw InputError(yaml_path + ": missing field '" + key + "'");
    return n;
  };
  try {
    const std::string image = field("image").as<std::string>();
    const double resolution = field("resolution").as<double>();
    if (!(resolution > 0)) throw InputError(yaml_path + ": field 'resolution' must be positive");
    const YAML::Node origin = field("origin");
    if (!origin.IsSequence() || origin.size() != 3)
      throw InputError(yaml_path + ": field 'origin' must be [x, y, yaw]");
    if (origin[2].as<double>() != 0.0)
      throw InputError(yaml_path + ": field 'origin' has a non-zero yaw, which is not supported");
    MapThresholds t;
    t.occupied_thresh = field("occupied_thresh").as<double>();
    t.free_thresh = field("free_thresh").as<double>();
    t.negate = field("negate").as<int>() != 0;
    if (doc["mode"] && doc["mode"].as<std::string>() != "trinary")
      throw InputError(yaml_path + ": field 'mode' must be 'trinary' (scale and raw are not supported)");
    check_thresholds(t, yaml_path);
    std::filesystem::path img_path(image);
    if (img_path.is_relative()) img_path = std::filesystem::path(yaml_path).parent_path() / img_path;
    return image_to_world(read_pgm(img_path.string()), resolution, origin[0].as<double>(), origin[1].as<double>(), t,
                          yaml_path);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": malformed field (line " + std::to_string(e.mark.line + 1) + ")");
  }
}

World load_map(const std::string& path, double resolution) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return load_map_yaml(path);
  return load_pgm_map(path, resolution);
}

void save_map_yaml(const World& world, const std::string& yaml_path) {
  const auto& g = world.geometry;
  std::filesystem::path pgm = std::filesystem::path(yaml_path).replace_extension(".pgm");
  // Both files go through a temporary file and a rename (write_file_atomic, which names the path on
  // failure), the image first, so a YAML never points at half an image.
  std::string image = "P5\n" + std::to_string(g.width) + " " + std::to_string(g.height) + "\n255\n";
  image.reserve(image.size() + g.size());
  for (int row = 0; row < g.height; ++row)
    for (int cx = 0; cx < g.width; ++cx) {
      const CellState s = world.at(cx, g.height - 1 - row);
      image.push_back(static_cast<char>(s == CellState::Occupied ? 0 : s == CellState::Free ? 254 : 205));
    }
  write_file_atomic(pgm.string(), image);
  std::ostringstream out;
  out.precision(17);  // resolution and origin read back exactly, so coverage can be recomputed bit for bit
  out << "image: " << pgm.filename().string() << "\nresolution: " << g.resolution << "\norigin: [" << g.origin_x << ", "
      << g.origin_y << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  write_file_atomic(yaml_path, out.str());
}

}  // namespace explore
