// Fuzz target: the index files of a TUM RGB-D sequence (depth.txt, rgb.txt, groundtruth.txt). The input
// is split at NUL bytes into depth.txt, rgb.txt and groundtruth.txt (missing parts: empty files); the
// sequence directory also holds three tiny depth PNGs (8 x 6; depth/a.png and depth/b.png 16-bit,
// depth/c.png 8-bit), so association, pose interpolation and fusion are reached. Small camera,
// max_voxels and one thread keep an execution fast.
#include <open3d/geometry/Image.h>
#include <open3d/io/ImageIO.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "explore/error.h"
#include "explore/io/tum_sequence.h"
#include "fuzz_util.h"

namespace {

std::string sequence_dir() { return fuzz::scratch_path("tum"); }

void write_png(const std::string& path, int bytes_per_channel, int pattern) {
  open3d::geometry::Image img;
  img.Prepare(8, 6, 1, bytes_per_channel);
  for (int p = 0; p < 8 * 6; ++p) {
    if (bytes_per_channel == 2) {
      const std::uint16_t v =
          (p + pattern) % 7 == 0 ? 0 : static_cast<std::uint16_t>(4000 + 300 * ((p * pattern) % 11));
      reinterpret_cast<std::uint16_t*>(img.data_.data())[p] = v;
    } else {
      img.data_[p] = static_cast<std::uint8_t>(p * 5);
    }
  }
  if (!open3d::io::WriteImage(path, img)) {
    std::fprintf(stderr, "fuzz_tum: cannot write %s\n", path.c_str());
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::filesystem::create_directories(sequence_dir() + "/depth");
  write_png(sequence_dir() + "/depth/a.png", 2, 1);
  write_png(sequence_dir() + "/depth/b.png", 2, 3);
  write_png(sequence_dir() + "/depth/c.png", 1, 0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::string parts[3];
  std::size_t start = 0;
  for (int k = 0; k < 3 && start <= input.size(); ++k) {
    const std::size_t end = k < 2 ? input.find('\0', start) : std::string::npos;
    parts[k] = input.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  fuzz::write_file(sequence_dir() + "/depth.txt", parts[0]);
  fuzz::write_file(sequence_dir() + "/rgb.txt", parts[1]);
  fuzz::write_file(sequence_dir() + "/groundtruth.txt", parts[2]);

  explore::TumConfig config;
  config.camera.width = 8;
  config.camera.height = 6;
  config.camera.fx = config.camera.fy = 8.0;
  config.camera.cx = 3.5;
  config.camera.cy = 2.5;
  config.camera.min_range = 0.1;
  config.camera.max_range = 10.0;
  config.camera.stride = 2;
  config.resolution = 0.1;
  config.margin = 0.2;
  config.max_voxels = 200000;
  config.max_time_difference = 0.02;
  config.threads = 1;
  config.interpolate = size % 2 == 0;
  try {
    explore::load_tum_sequence(sequence_dir(), config);
  } catch (const explore::InputError& e) {
    fuzz::caught(e);
  }
  return 0;
}
