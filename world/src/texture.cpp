#include "texture.hpp"

#include <array>
#include <cmath>
#include <cstdint>

#include <xmmintrin.h>

namespace bcse::world::detail {

namespace {

// floor without a libm call (no SSE4.1 round instruction at the default -march).
inline float ffloor(float x) {
  const float i = static_cast<float>(static_cast<int>(x));
  return i > x ? i - 1.f : i;
}

float hash3(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffff) / static_cast<float>(0xffffff);
}

// Lattice values of the noise, 32^3, periodic: a table lookup is much cheaper than hashing the
// eight corners of every shaded point (texturing dominated the render time).
const std::array<float, 32 * 32 * 32>& lattice() {
  static const std::array<float, 32 * 32 * 32> t = [] {
    std::array<float, 32 * 32 * 32> v{};
    for (int z = 0; z < 32; ++z)
      for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x) v[(z * 32 + y) * 32 + x] = hash3(x, y, z);
    return v;
  }();
  return t;
}

// Trilinear value noise: gives blob features a point tracker can follow.
float value_noise(const Eigen::Vector3f& q) {
  const auto& L = lattice();
  const float fx = ffloor(q.x()), fy = ffloor(q.y()), fz = ffloor(q.z());
  const float tx = q.x() - fx, ty = q.y() - fy, tz = q.z() - fz;
  const float sx = tx * tx * (3.f - 2.f * tx), sy = ty * ty * (3.f - 2.f * ty), sz = tz * tz * (3.f - 2.f * tz);
  const int x0 = static_cast<int>(fx) & 31, y0 = static_cast<int>(fy) & 31, z0 = static_cast<int>(fz) & 31;
  const int x1 = (x0 + 1) & 31, y1 = (y0 + 1) & 31, z1 = (z0 + 1) & 31;
  auto at = [&](int x, int y, int z) { return L[(z * 32 + y) * 32 + x]; };
  auto lerp = [](float a, float b, float u) { return a + (b - a) * u; };
  const float x00 = lerp(at(x0, y0, z0), at(x1, y0, z0), sx), x10 = lerp(at(x0, y1, z0), at(x1, y1, z0), sx);
  const float x01 = lerp(at(x0, y0, z1), at(x1, y0, z1), sx), x11 = lerp(at(x0, y1, z1), at(x1, y1, z1), sx);
  return lerp(lerp(x00, x10, sy), lerp(x01, x11, sy), sz);
}

float fract(float x) { return x - ffloor(x); }

}  // namespace

Albedo::Albedo(const Material& m)
    : a(m.color[0] / 255.f, m.color[1] / 255.f, m.color[2] / 255.f),
      b(m.color2[0] / 255.f, m.color2[1] / 255.f, m.color2[2] / 255.f),
      scale(static_cast<float>(m.scale > 1e-6 ? m.scale : 0.02)),
      texture(m.texture) {}

Eigen::Vector3f albedo(const Material& m, const Eigen::Vector3f& p) { return Albedo(m).at(p); }

Eigen::Vector3f Albedo::at(const Eigen::Vector3f& p) const {
  if (texture == TextureKind::Solid) return a;
  // p / scale, the three divisions in one SSE instruction (IEEE-exact: the same values).
  alignas(16) float qv[4];
  _mm_store_ps(qv, _mm_div_ps(_mm_set_ps(0.f, p.z(), p.y(), p.x()), _mm_set1_ps(scale)));
  const Eigen::Vector3f q(qv[0], qv[1], qv[2]);
  float w = 0;
  switch (texture) {
    case TextureKind::Solid:
      return a;
    case TextureKind::Checker: {
      const int k = static_cast<int>(ffloor(q.x())) + static_cast<int>(ffloor(q.y())) + static_cast<int>(ffloor(q.z()));
      w = (k & 1) ? 1.f : 0.f;
      break;
    }
    case TextureKind::Stripes:
      w = fract(q.x() + 0.7f * q.y() + 0.3f * q.z()) < 0.5f ? 1.f : 0.f;
      break;
    case TextureKind::Dots: {
      const Eigen::Vector3f r(fract(q.x() + 0.5f) - 0.5f, fract(q.y() + 0.5f) - 0.5f, fract(q.z() + 0.5f) - 0.5f);
      w = r.norm() < 0.3f ? 1.f : 0.f;
      break;
    }
    case TextureKind::Noise:
      w = 0.65f * value_noise(q) + 0.35f * value_noise(q * 2.9f + Eigen::Vector3f::Constant(17.f));
      break;
    case TextureKind::Wood: {
      const float ring = std::sqrt(q.y() * q.y() + q.z() * q.z()) + 1.5f * value_noise(q * 0.5f);
      w = 1.f - 2.f * std::abs(fract(ring) - 0.5f);  // triangle wave: rings without a sin per pixel
      break;
    }
  }
  return a + (b - a) * w;
}

}  // namespace bcse::world::detail
