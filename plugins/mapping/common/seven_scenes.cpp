#include "seven_scenes.hpp"

#include <bcse/world/image_io.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace bcse::mapping {
namespace {
std::vector<double> read_numbers(const std::filesystem::path& p, std::size_t count) {
  std::ifstream f(p);
  if (!f) throw std::runtime_error("cannot open " + p.string());
  std::vector<double> v;
  double x;
  while (f >> x) v.push_back(x);
  if (v.size() != count)
    throw std::runtime_error(p.string() + ": expected " + std::to_string(count) + " numbers, found " +
                             std::to_string(v.size()));
  return v;
}
}  // namespace

std::vector<RgbdFrame> load_seven_scenes(const std::filesystem::path& dir, double max_depth) {
  const auto K = read_numbers(dir / "camera-intrinsics.txt", 9);
  std::vector<RgbdFrame> frames;
  for (int id = 150; id < 200; ++id) {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%06d", id);
    RgbdFrame f;
    f.stamp = (id - 150) / 30.0;
    f.depth = world::read_depth_png(dir / (std::string(name) + ".depth.png"));
    f.intrinsics = {f.depth.width, f.depth.height, K[0], K[4], K[2], K[5], 0.0, max_depth};
    const auto T = read_numbers(dir / (std::string(name) + ".pose.txt"), 16);
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) M(r, c) = T[4 * r + c];
    f.T_base_camera.matrix() = M;
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace bcse::mapping
