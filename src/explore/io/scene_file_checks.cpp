#include "explore/io/scene_file_checks.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "explore/error.h"

namespace explore {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return s.str();
}

/// Whitespace-separated words of a header line.
std::vector<std::string> words_of(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

/// A non-negative decimal integer of at most 18 digits (no sign, no spaces), or -1.
long long decimal(const std::string& w) {
  if (w.empty() || w.size() > 18) return -1;
  long long v = 0;
  for (char c : w) {
    if (c < '0' || c > '9') return -1;
    v = v * 10 + (c - '0');
  }
  return v;
}

constexpr long long kMaxPolygon = 1024;  // vertices of one face (PLY, OBJ): ear clipping is quadratic

// ------------------------------------------------------------------------------------------------
// PLY, as rply reads it: a header of words (every line here has exactly the words rply will read, so
// both see the same layout), then the elements in order: binary values of fixed sizes, or ASCII words.

enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

bool ply_type(const std::string& w, PlyType& t) {
  static const struct {
    const char* name;
    PlyType type;
  } names[] = {{"int8", PlyType::Int8},       {"uint8", PlyType::Uint8},     {"int16", PlyType::Int16},
               {"uint16", PlyType::Uint16},   {"int32", PlyType::Int32},     {"uint32", PlyType::Uint32},
               {"float32", PlyType::Float32}, {"float64", PlyType::Float64}, {"char", PlyType::Int8},
               {"uchar", PlyType::Uint8},     {"short", PlyType::Int16},     {"ushort", PlyType::Uint16},
               {"int", PlyType::Int32},       {"uint", PlyType::Uint32},     {"float", PlyType::Float32},
               {"double", PlyType::Float64}};
  for (const auto& n : names)
    if (w == n.name) {
      t = n.type;
      return true;
    }
  return false;
}

int ply_size(PlyType t) {
  switch (t) {
    case PlyType::Int8:
    case PlyType::Uint8:
      return 1;
    case PlyType::Int16:
    case PlyType::Uint16:
      return 2;
    case PlyType::Int32:
    case PlyType::Uint32:
    case PlyType::Float32:
      return 4;
    default:
      return 8;
  }
}

bool ply_integer(PlyType t) { return t != PlyType::Float32 && t != PlyType::Float64; }

struct PlyProperty {
  std::string name;
  bool list = false;
  PlyType type = PlyType::Float32;  ///< scalar type, or the list's value type
  PlyType count_type = PlyType::Uint8;
  bool face_indices = false;  ///< the vertex index list Open3D reads from a face
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

class PlyBody {
 public:
  PlyBody(const std::string& path, const std::string& bytes, std::size_t at, int format)
      : path_(path), bytes_(bytes), at_(at), format_(format) {}

  /// The next value of type t, as a double (what rply passes on); `what` names it in errors.
  template <class What>
  double next(PlyType t, const What& what) {
    if (format_ == 0) return next_ascii(t, what);
    const int n = ply_size(t);
    if (bytes_.size() - at_ < static_cast<std::size_t>(n))
      throw InputError(path_ + ": truncated PLY data (" + what() + ")");
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + at_, n);
    at_ += n;
    if (format_ == 2) std::reverse(b, b + n);  // big endian → little endian
    switch (t) {
      case PlyType::Int8:
        return static_cast<std::int8_t>(b[0]);
      case PlyType::Uint8:
        return b[0];
      case PlyType::Int16: {
        std::int16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::Uint16: {
        std::uint16_t v;
        std::memcpy(&v, b, 2);
        return v;
      }
      case PlyType::Int32: {
        std::int32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::Uint32: {
        std::uint32_t v;
        std::memcpy(&v, b, 4);
        return v;
      }
      case PlyType::Float32: {
        float v;
        std::memcpy(&v, b, 4);
        return v;
      }
      default: {
        double v;
        std::memcpy(&v, b, 8);
        return v;
      }
    }
  }

 private:
  template <class What>
  double next_ascii(PlyType t, const What& what) {
    while (at_ < bytes_.size() && std::strchr(" \n\r\t", bytes_[at_]) && bytes_[at_] != '\0') ++at_;
    const std::size_t start = at_;
    while (at_ < bytes_.size() && !std::strchr(" \n\r\t", bytes_[at_])) ++at_;
    if (at_ == start) throw InputError(path_ + ": truncated PLY data (" + what() + ")");
    if (at_ - start > 255) throw InputError(path_ + ": malformed PLY data (a word of " + what() + " is too long)");
    const std::string word = bytes_.substr(start, at_ - start);
    if (word.find('\0') != std::string::npos) throw InputError(path_ + ": malformed PLY data (NUL byte)");
    char* end = nullptr;
    errno = 0;
    double v;
    if (ply_integer(t)) {
      const long long x = std::strtoll(word.c_str(), &end, 10);
      v = static_cast<double>(x);
      const double lo = t == PlyType::Int8    ? -128.0
                        : t == PlyType::Int16 ? -32768.0
                        : t == PlyType::Int32 ? -2147483648.0
                                              : 0.0;
      const double hi = t == PlyType::Int8     ? 127.0
                        : t == PlyType::Uint8  ? 255.0
                        : t == PlyType::Int16  ? 32767.0
                        : t == PlyType::Uint16 ? 65535.0
                        : t == PlyType::Int32  ? 2147483647.0
                                               : 4294967295.0;
      if (*end != '\0' || errno == ERANGE || v < lo || v > hi)
        throw InputError(path_ + ": malformed PLY data (" + what() + " '" + word.substr(0, 40) + "')");
    } else {
      v = std::strtod(word.c_str(), &end);
      if (*end != '\0') throw InputError(path_ + ": malformed PLY data (" + what() + " '" + word.substr(0, 40) + "')");
    }
    return v;
  }

  const std::string& path_;
  const std::string& bytes_;
  std::size_t at_;
  int format_;  ///< 0 ascii, 1 binary little endian, 2 binary big endian
};

}  // namespace

bool check_ply_file(const std::string& path) {
  const std::string bytes = read_file(path);
  // Header lines: "\n" throughout, or "\r\n" throughout when the first line ends so (rply's rule).
  std::size_t at = 0;
  bool crlf = false;
  auto next_line = [&](std::string& line) {
    const std::size_t nl = bytes.find('\n', at);
    if (nl == std::string::npos || nl - at > 1024) return false;
    line = bytes.substr(at, nl - at);
    at = nl + 1;
    if (crlf) {
      if (line.empty() || line.back() != '\r') return false;
      line.pop_back();
    }
    return line.find_first_of(std::string("\r\n\v\f\0", 5)) == std::string::npos;
  };
  std::string line;
  if (bytes.compare(0, 5, "ply\r\n") == 0) crlf = true;
  if (!next_line(line) || line != "ply") throw InputError(path + ": not a PLY file (no 'ply' magic on the first line)");
  auto malformed = [&](const std::string& why) { return InputError(path + ": malformed PLY header (" + why + ")"); };
  if (!next_line(line)) throw malformed("no format line");
  const auto format_words = words_of(line);
  int format = -1;
  if (format_words.size() == 3 && format_words[0] == "format" && format_words[2] == "1.0") {
    if (format_words[1] == "ascii") format = 0;
    if (format_words[1] == "binary_little_endian") format = 1;
    if (format_words[1] == "binary_big_endian") format = 2;
  }
  if (format < 0) throw malformed("expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
  std::vector<PlyElement> elements;
  bool ended = false;
  for (int n = 0; n < 10000 && !ended; ++n) {
    if (!next_line(line)) throw malformed("no end_header, an overlong line or a stray control character");
    const auto w = words_of(line);
    if (w.empty()) throw malformed("empty line");
    for (const auto& word : w)
      if (word.size() > 255) throw malformed("word too long");
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header" && w.size() == 1) {
      ended = true;
    } else if (w[0] == "element" && w.size() == 3) {
      const long long count = decimal(w[2]);
      if (count < 0 || count > std::numeric_limits<long>::max()) throw malformed("element count '" + w[2] + "'");
      for (const auto& e : elements)
        if (e.name == w[1]) throw malformed("element '" + w[1] + "' declared twice");
      elements.push_back({w[1], count, {}});
    } else if (w[0] == "property" && !elements.empty() && (w.size() == 3 || (w.size() == 5 && w[1] == "list"))) {
      PlyProperty p;
      p.name = w.back();
      p.list = w.size() == 5;
      if (!ply_type(w[w.size() - 2], p.type) || (p.list && !ply_type(w[2], p.count_type)))
        throw malformed("property '" + p.name + "' has an unknown type");
      if (p.list && !ply_integer(p.count_type)) throw malformed("list '" + p.name + "' has a non-integer count type");
      PlyElement& e = elements.back();
      for (const auto& q : e.properties)
        if (q.name == p.name) throw malformed("property '" + p.name + "' of '" + e.name + "' declared twice");
      if (e.name == "vertex" && p.list) throw malformed("vertex property '" + p.name + "' is a list");
      if (e.name == "face" && (p.name == "vertex_indices" || p.name == "vertex_index")) {
        if (!p.list) throw malformed("face property '" + p.name + "' must be a list");
        p.face_indices = true;
      }
      e.properties.push_back(p);
    } else {
      throw malformed("unexpected line '" + line.substr(0, 60) + "'");
    }
  }
  if (!ended) throw malformed("no end_header");
  long long vertices = 0;
  bool faces = false;
  for (const auto& e : elements) {
    if (e.count > 0 && e.properties.empty()) throw malformed("element '" + e.name + "' has no properties");
    if (e.name == "vertex") vertices = e.count;
    if (e.name == "face" && e.count > 0) faces = true;
  }
  // The body: every value of every element, each face index checked against the vertex count.
  PlyBody body(path, bytes, at, format);
  for (const auto& e : elements)
    for (long long i = 0; i < e.count; ++i)
      for (const auto& p : e.properties) {
        auto what = [&] { return "'" + p.name + "' of " + e.name + " " + std::to_string(i); };
        if (!p.list) {
          body.next(p.type, what);
          continue;
        }
        const double length = body.next(p.count_type, what);
        if (length < 0) throw InputError(path + ": negative list length in " + what());
        if (p.face_indices && (length < 3 || length > kMaxPolygon))
          throw InputError(path + ": face " + std::to_string(i) + " has " +
                           std::to_string(static_cast<long long>(length)) + " vertices (3 to " +
                           std::to_string(kMaxPolygon) + " are supported)");
        for (long long k = 0; k < static_cast<long long>(length); ++k) {
          const double v = body.next(p.type, what);
          if (p.face_indices && !(v >= 0 && v < static_cast<double>(vertices) && v == std::floor(v)))
            throw InputError(path + ": face " + std::to_string(i) + " refers to vertex " + std::to_string(v) + " of " +
                             std::to_string(vertices));
        }
      }
  return faces;
}

// ------------------------------------------------------------------------------------------------
// OBJ, as tinyobjloader reads it: lines (split at \n, \r\n or \r; a NUL ends a line), keyword after
// blanks; face / line / point vertices "v", "v/t", "v//n", "v/t/n" with atoi-style integers.

void check_obj_file(const std::string& path) {
  const std::string bytes = read_file(path);
  long long v = 0, vt = 0, vn = 0;
  long long line_number = 0;
  std::size_t at = 0;
  while (at < bytes.size()) {
    std::size_t end = bytes.find_first_of("\r\n", at);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(at, end - at);
    at = end + (end < bytes.size() && bytes[end] == '\r' && end + 1 < bytes.size() && bytes[end + 1] == '\n' ? 2 : 1);
    ++line_number;
    line = line.substr(0, line.find('\0'));
    const char* t = line.c_str();
    t += std::strspn(t, " \t");
    auto blank = [](char c) { return c == ' ' || c == '\t'; };
    if (t[0] == 'v' && blank(t[1])) {
      ++v;
      continue;
    }
    if (t[0] == 'v' && t[1] == 't' && blank(t[2])) {
      ++vt;
      continue;
    }
    if (t[0] == 'v' && t[1] == 'n' && blank(t[2])) {
      ++vn;
      continue;
    }
    if (!((t[0] == 'f' || t[0] == 'l' || t[0] == 'p') && blank(t[1]))) continue;
    const std::string where = path + " line " + std::to_string(line_number);
    t += 2;
    t += std::strspn(t, " \t");
    long long corners = 0;
    // One index as tinyobj's atoi reads it, resolved against the elements defined so far.
    auto index = [&](const char* kind, long long defined) {
      errno = 0;
      const long x = std::strtol(t, nullptr, 10);
      if (errno == ERANGE || x < INT_MIN || x > INT_MAX || x == 0 || (x > 0 && x > defined) || (x < 0 && -x > defined))
        throw InputError(where + ": " + kind + " index " + std::to_string(x) + " does not name one of the " +
                         std::to_string(defined) + " defined so far");
      t += std::strcspn(t, "/ \t\r");
    };
    while (t[0] != '\0' && t[0] != '\r' && t[0] != '\n') {
      if (++corners > kMaxPolygon)
        throw InputError(where + ": more than " + std::to_string(kMaxPolygon) + " vertices in one element");
      index("vertex", v);
      if (t[0] == '/') {
        ++t;
        if (t[0] == '/') {
          ++t;
          index("normal", vn);
        } else {
          index("texture coordinate", vt);
          if (t[0] == '/') {
            ++t;
            index("normal", vn);
          }
        }
      }
      t += std::strspn(t, " \t\r");
    }
  }
}

// ------------------------------------------------------------------------------------------------
// PCD, as Open3D's reader parses it (lines of up to 1023 bytes read with fgets; keyword lines in any
// order; field offsets computed from SIZE and COUNT in the order they come).

void check_pcd_file(const std::string& path) {
  const std::string bytes = read_file(path);
  auto malformed = [&](const std::string& why) { return InputError(path + ": malformed PCD header (" + why + ")"); };
  std::vector<std::string> names;
  std::vector<long long> sizes, counts;
  bool have_size = false, have_type = false, have_count = false;
  long long width = -1, height = -1, points = -1;
  std::string data;
  std::size_t at = 0;
  for (int n = 0; data.empty(); ++n) {
    if (at >= bytes.size() || n > 1000) throw malformed("no DATA line");
    std::size_t nl = bytes.find('\n', at);
    const std::size_t end = nl == std::string::npos ? bytes.size() : nl;
    if (end - at > 1000) throw malformed("a header line is longer than 1000 bytes");
    std::string line = bytes.substr(at, end - at);
    at = nl == std::string::npos ? bytes.size() : nl + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    for (char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) throw malformed("control character");
    const auto w = words_of(line);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string& key = w[0];
    const std::size_t args = w.size() - 1;
    auto number = [&](const std::string& word) {
      const long long v = decimal(word);
      if (v < 0 || v > INT_MAX) throw malformed(key + " value '" + word.substr(0, 20) + "'");
      return v;
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS" || key == "COLUMNS") {
      if (!names.empty() || args == 0 || args > 256) throw malformed(key + ": one line of 1 to 256 field names");
      names.assign(w.begin() + 1, w.end());
      sizes.assign(args, 4);
      counts.assign(args, 1);
    } else if (key == "SIZE" || key == "TYPE" || key == "COUNT") {
      bool& seen = key == "SIZE" ? have_size : key == "TYPE" ? have_type : have_count;
      if (names.empty() || seen || args != names.size())
        throw malformed(key + " must follow FIELDS once, with one entry per field");
      if (key == "SIZE" && have_count) throw malformed("SIZE must come before COUNT");
      seen = true;
      for (std::size_t i = 0; i < args; ++i) {
        const std::string& a = w[i + 1];
        if (key == "TYPE") {
          if (a != "F" && a != "U" && a != "I") throw malformed("TYPE '" + a.substr(0, 20) + "' (F, U or I)");
        } else if (key == "SIZE") {
          const long long s = number(a);
          if (s != 1 && s != 2 && s != 4 && s != 8) throw malformed("SIZE " + a + " (1, 2, 4 or 8)");
          sizes[i] = s;
        } else {
          const long long c = number(a);
          if (c < 1 || c > 65536) throw malformed("COUNT " + a + " (1 to 65536)");
          counts[i] = c;
        }
      }
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      long long& v = key == "WIDTH" ? width : key == "HEIGHT" ? height : points;
      if (args != 1 || v >= 0) throw malformed(key + " must be given once, with one number");
      if (key == "HEIGHT" && width < 0) throw malformed("WIDTH must come before HEIGHT");
      v = number(w[1]);
    } else if (key == "DATA") {
      if (args != 1 || (w[1] != "ascii" && w[1] != "binary" && w[1] != "binary_compressed"))
        throw malformed("DATA must be ascii, binary or binary_compressed");
      data = w[1];
    } else {
      throw malformed("unknown line '" + line.substr(0, 40) + "'");
    }
  }
  if (names.empty()) throw malformed("no FIELDS line");
  // Open3D reads normal_x / normal_y / normal_z into its normals only when all three are there, but
  // writes any one of them regardless (a null-pointer write, found by fuzz/fuzz_pcd.cpp).
  int normals = 0;
  for (const char* n : {"normal_x", "normal_y", "normal_z"})
    normals += std::find(names.begin(), names.end(), n) != names.end();
  if (normals != 0 && normals != 3) throw malformed("normal_x, normal_y and normal_z must come together");
  if (width < 0 || height < 0 || points < 0) throw malformed("WIDTH, HEIGHT and POINTS are required");
  if (width * height != points)
    throw malformed("WIDTH x HEIGHT = " + std::to_string(width * height) + " but POINTS = " + std::to_string(points));
  if (points == 0) throw InputError(path + ": no triangles or points");
  // Open3D indexes the data with int arithmetic.
  long long point_size = 0, values = 0;
  for (std::size_t i = 0; i < names.size(); ++i) point_size += sizes[i] * counts[i], values += counts[i];
  if (points * point_size > INT_MAX)
    throw InputError(path + ": PCD data of " + std::to_string(points * point_size) +
                     " bytes is above the supported 2 GB");
  const auto left = static_cast<long long>(bytes.size() - at);
  if (data == "ascii") {
    if (points > left / values + 1)
      throw InputError(path + ": truncated PCD data (" + std::to_string(points) + " points of " +
                       std::to_string(values) + " values in " + std::to_string(left) + " bytes)");
  } else if (data == "binary") {
    if (points * point_size > left)
      throw InputError(path + ": truncated PCD data (" + std::to_string(points) + " points of " +
                       std::to_string(point_size) + " bytes need " + std::to_string(points * point_size) + ", found " +
                       std::to_string(left) + ")");
  } else {
    std::uint32_t compressed = 0, uncompressed = 0;
    if (left < 8) throw InputError(path + ": truncated PCD data (no compressed sizes)");
    std::memcpy(&compressed, bytes.data() + at, 4);
    std::memcpy(&uncompressed, bytes.data() + at + 4, 4);
    if (static_cast<long long>(compressed) > left - 8)
      throw InputError(path + ": truncated PCD data (compressed size " + std::to_string(compressed) + ", " +
                       std::to_string(left - 8) + " bytes left)");
    // LZF expands at most 264 / 3 = 88 times.
    if (static_cast<long long>(uncompressed) != points * point_size || uncompressed > 88ull * compressed + 64)
      throw InputError(path + ": malformed PCD data (uncompressed size " + std::to_string(uncompressed) +
                       ", expected " + std::to_string(points * point_size) + " from at most " +
                       std::to_string(compressed) + " compressed bytes)");
  }
}

// ------------------------------------------------------------------------------------------------
// OctoMap: the header as AbstractOcTree::readHeader reads it, then the node stream of readBinaryNode
// (.bt: two bytes of 2-bit child codes per inner node) or readNodesRecurs (.ot: the node's data, then a
// byte of child bits), walked with an explicit stack and at most 16 levels (OcTree's depth).

void check_octree_file(const std::string& path, bool binary) {
  const std::string bytes = read_file(path);
  std::istringstream s(bytes);
  std::string line;
  std::getline(s, line);  // the magic line, checked by the caller
  std::string id, token;
  unsigned size = 0;
  double res = 0.0;
  bool header = false;
  auto skip_line = [&] {
    char c;
    do {
      c = static_cast<char>(s.get());
    } while (s.good() && c != '\n');
  };
  while (s.good() && !header) {
    s >> token;
    if (token == "data") {
      header = true;
      skip_line();
    } else if (token.compare(0, 1, "#") == 0) {
      skip_line();
    } else if (token == "id") {
      s >> id;
    } else if (token == "res") {
      s >> res;
    } else if (token == "size") {
      s >> size;
    } else {
      skip_line();
    }
  }
  if (!header) throw InputError(path + ": malformed OctoMap header (no 'data' line)");
  if (id.empty()) throw InputError(path + ": malformed OctoMap header (no id)");
  if (!(res > 0 && std::isfinite(res))) throw InputError(path + ": malformed OctoMap header (res must be positive)");
  if (id == "1") id = "OcTree";  // liboctomap's deprecated id
  std::size_t node_bytes = 4;    // .ot: OcTree and OcTreeStamped nodes store a float (readData is not virtual)
  if (!binary) {
    if (id == "ColorOcTree")
      node_bytes = 7;  // float + 3 colour bytes
    else if (id != "OcTree" && id != "OcTreeStamped")
      throw InputError(path + ": OctoMap tree type '" + id +
                       "' is not supported (OcTree, ColorOcTree, OcTreeStamped are)");
  }
  if (binary && size == 0) return;  // liboctomap reads no nodes
  const std::streamoff start = s.tellg();
  if (start < 0) throw InputError(path + ": truncated OctoMap file (no tree data)");
  std::size_t at = static_cast<std::size_t>(start);
  auto truncated = [&] { return InputError(path + ": truncated or corrupt OctoMap tree data"); };
  std::vector<int> stack = {0};  // depths of the nodes whose own record is still to be read
  std::size_t nodes = 1;
  while (!stack.empty()) {
    const int depth = stack.back();
    stack.pop_back();
    std::vector<int> children;  // pushed in reverse so that child 0 is read first
    if (binary) {
      if (bytes.size() - at < 2) throw truncated();
      const unsigned char b[2] = {static_cast<unsigned char>(bytes[at]), static_cast<unsigned char>(bytes[at + 1])};
      at += 2;
      for (int i = 0; i < 8; ++i) {
        const unsigned code = (b[i / 4] >> (2 * (i % 4))) & 3u;  // bit 2i: low, bit 2i+1: high
        if (code == 0) continue;
        ++nodes;
        if (depth + 1 > 16) throw InputError(path + ": OctoMap tree deeper than 16 levels");
        if (code == 3) {
          if (depth + 1 >= 16) throw InputError(path + ": OctoMap tree deeper than 16 levels");
          children.push_back(depth + 1);
        }
      }
    } else {
      if (bytes.size() - at < node_bytes + 1) throw truncated();
      at += node_bytes;
      const unsigned char bits = static_cast<unsigned char>(bytes[at++]);
      for (int i = 0; i < 8; ++i)
        if (bits & (1u << i)) {
          if (depth + 1 > 16) throw InputError(path + ": OctoMap tree deeper than 16 levels");
          ++nodes;
          children.push_back(depth + 1);
        }
    }
    stack.insert(stack.end(), children.rbegin(), children.rend());
  }
  if (binary && nodes != size)
    throw InputError(path + ": OctoMap header says " + std::to_string(size) + " nodes, the tree data holds " +
                     std::to_string(nodes));
}

namespace {

/// [+-] digits [. digits] [(e|E) [+-] digits], or [+-] . digits [...]: what Assimp's fast_atof reads
/// whole (no hexadecimal, inf or nan, which strtod would also take), at most 64 characters.
bool plain_decimal(const std::string& w) {
  if (w.empty() || w.size() > 64) return false;
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < w.size() && w[i] >= '0' && w[i] <= '9') ++i;
    return i - start;
  };
  if (w[i] == '+' || w[i] == '-') ++i;
  std::size_t n = digits();
  if (i < w.size() && w[i] == '.') ++i, n += digits();
  if (n == 0) return false;
  if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
    ++i;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == w.size();
}

}  // namespace

void check_stl_file(const std::string& path) {
  const std::string data = read_file(path);
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);  // little-endian, as the format says
    if (84 + 50 * static_cast<std::uint64_t>(count) == data.size()) {
      if (count == 0) throw InputError(path + ": binary STL without triangles");
      return;
    }
  }
  // ASCII, one statement per line as Assimp reads it: a line ends at '\n' or '\r', words are separated
  // by spaces and tabs, and no other control byte may appear (Assimp's number and space rules).
  std::size_t line_no = 0;
  auto fail = [&](const std::string& what) {
    throw InputError(path + ": not a valid STL (line " + std::to_string(line_no) + ": " + what + ")");
  };
  auto words_of = [&](const std::string& l) {
    std::vector<std::string> w;
    std::string x;
    for (char c : l) {
      if (c == ' ' || c == '\t') {
        if (!x.empty()) w.push_back(x), x.clear();
      } else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) {
        fail("a byte that is not printable ASCII");
      } else {
        x += c;
      }
    }
    if (!x.empty()) w.push_back(x);
    return w;
  };
  auto numbers = [&](const std::vector<std::string>& w, std::size_t from) {
    if (w.size() != from + 3) fail("expected 3 numbers after '" + w[0] + "'");
    for (std::size_t k = from; k < w.size(); ++k)
      if (!plain_decimal(w[k])) fail("'" + w[k].substr(0, 40) + "' is not a decimal number");
  };
  // States: 0 outside a solid, 1 in a solid, 2 after "facet normal", 3 after "outer loop" (with the
  // vertices seen so far), 4 after "endloop".
  int state = 0, vertices = 0;
  std::size_t facets = 0, solids = 0;
  std::vector<std::string> lines(1);
  for (char c : data) {
    if (c == '\n' || c == '\r')
      lines.emplace_back();
    else
      lines.back() += c;
  }
  for (const std::string& l : lines) {
    ++line_no;
    const std::vector<std::string> w = words_of(l);
    if (w.empty()) continue;
    const std::string& k = w[0];
    if (state == 0 && k == "solid")
      state = 1, ++solids;
    else if (state == 1 && k == "facet" && w.size() > 1 && w[1] == "normal")
      numbers(w, 2), state = 2;
    else if (state == 1 && k == "endsolid")
      state = 0;
    else if (state == 2 && k == "outer" && w.size() == 2 && w[1] == "loop")
      state = 3, vertices = 0;
    else if (state == 3 && k == "vertex" && vertices < 3)
      numbers(w, 1), ++vertices;
    else if (state == 3 && k == "endloop" && w.size() == 1 && vertices == 3)
      state = 4;
    else if (state == 4 && k == "endfacet" && w.size() == 1)
      state = 1, ++facets;
    else
      fail(solids == 0 && line_no == 1 ? "neither binary (84 + 50 bytes per triangle) nor starting with 'solid'"
                                       : "unexpected '" + l.substr(0, 60) + "'");
  }
  if (state != 0) fail("the file ends inside a solid");
  if (solids == 0) fail("empty");
  if (facets == 0) throw InputError(path + ": ASCII STL without facets");
}

}  // namespace explore
