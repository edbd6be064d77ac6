// The episode picture: a top-down view of the local geometry around p*, the
// target surface, candidates coloured by score and the chosen grasp.
#include "antipodal.hpp"

#include <zlib.h>

#include <cstdlib>

namespace {
// stb's own deflate took about 13 ms per 400x400 picture, inside the grasp stage;
// zlib at its fastest level writes the same pixels in a fraction of that.
// stb frees the buffer with free().
unsigned char* zlib_fast(unsigned char* data, int len, int* out_len, int /*quality*/) {
  uLongf n = compressBound(static_cast<uLong>(len));
  auto* out = static_cast<unsigned char*>(std::malloc(n));
  if (!out || compress2(out, &n, data, static_cast<uLong>(len), Z_BEST_SPEED) != Z_OK) {
    std::free(out);
    return nullptr;
  }
  *out_len = static_cast<int>(n);
  return out;
}
}  // namespace

#define STBIW_ZLIB_COMPRESS zlib_fast
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

namespace bcse::grasp {

namespace {
struct Canvas {
  int size;
  Vec3 centre;
  double metres;
  std::vector<std::uint8_t> rgb;
  Canvas(int n, const Vec3& c, double m) : size(n), centre(c), metres(m), rgb(static_cast<std::size_t>(n) * n * 3, 255) {}
  // x to the right, base-frame y up the image.
  bool pixel(const Vec3& p, int& u, int& v) const {
    u = int(std::floor((p.x() - centre.x()) / metres * size + 0.5 * size));
    v = int(std::floor(0.5 * size - (p.y() - centre.y()) / metres * size));
    return u >= 0 && v >= 0 && u < size && v < size;
  }
  void dot(const Vec3& p, std::array<std::uint8_t, 3> c, int r = 0) {
    int u, v;
    if (!pixel(p, u, v)) return;
    for (int dv = -r; dv <= r; ++dv)
      for (int du = -r; du <= r; ++du) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= size || y >= size) continue;
        std::copy(c.begin(), c.end(), rgb.begin() + (static_cast<std::ptrdiff_t>(y) * size + x) * 3);
      }
  }
  void line(const Vec3& a, const Vec3& b, std::array<std::uint8_t, 3> c, int r = 0) {
    const int n = std::max(2, int((b - a).norm() / metres * size * 2));
    for (int i = 0; i <= n; ++i) dot(a + (b - a) * (double(i) / n), c, r);
  }
};

std::array<std::uint8_t, 3> score_colour(double t) {  // blue (low) to red (high)
  t = std::clamp(t, 0.0, 1.0);
  return {std::uint8_t(255 * t), std::uint8_t(255 * (1 - std::abs(2 * t - 1)) * 0.8), std::uint8_t(255 * (1 - t))};
}
}  // namespace

void Antipodal::picture(const GraspProposal& p, const Vec3& p_star, Context& ctx) const {
  if (!picture_) return;
  const std::filesystem::path dir = ctx.output_dir();
  if (dir.empty()) return;
  Canvas c(400, p_star, 2 * options_.crop_radius);
  for (const Vec3& q : last_.cloud) c.dot(q, {170, 170, 170});
  for (const Vec3& q : last_.object) c.dot(q, {150, 210, 150});
  for (const Vec3& q : last_.target) c.dot(q, {40, 160, 60});
  for (const Vec3& q : last_.neighbours) c.dot(q, {240, 150, 40});  // on top: what blocks grasps
  double lo = 1, hi = 0;
  for (const Grasp& g : p.grasps) lo = std::min(lo, g.score), hi = std::max(hi, g.score);
  for (std::size_t i = std::min<std::size_t>(p.grasps.size(), 60); i-- > 0;) {  // best drawn last, on top
    const Grasp& g = p.grasps[i];
    const Vec3 y = g.T_base_grasp.linear().col(1) * (0.5 * g.width);
    const Vec3 o = g.T_base_grasp.translation();
    c.line(o - y, o + y, score_colour(hi > lo ? (g.score - lo) / (hi - lo) : 1.0));
  }
  if (p.plan) {
    const Vec3 y = p.plan->T_base_grasp.linear().col(1) * (0.5 * p.plan->width);
    const Vec3 o = p.plan->T_base_grasp.translation();
    c.line(o - y, o + y, {0, 0, 0}, 2);
    c.line(o, o - 0.03 * p.plan->T_base_grasp.linear().col(2), {0, 0, 0}, 1);  // approach, projected
  }
  c.line(p_star - Vec3(0.006, 0, 0), p_star + Vec3(0.006, 0, 0), {220, 0, 0}, 1);
  c.line(p_star - Vec3(0, 0.006, 0), p_star + Vec3(0, 0.006, 0), {220, 0, 0}, 1);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (dir / ("grasps_" + std::to_string(calls_) + ".png")).string();
  if (!stbi_write_png(path.c_str(), c.size, c.size, 3, c.rgb.data(), c.size * 3))
    ctx.log(LogLevel::Warn, "grasp_generator.antipodal: could not write " + path);
}

}  // namespace bcse::grasp
