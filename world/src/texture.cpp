#include "texture.hpp"

#include <cmath>
#include <cstdint>

namespace bcse::world::detail {

namespace {

float hash3(int x, int y, int z) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(z) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xffffff) / static_cast<float>(0xffffff);
}

// Trilinear value noise, two octaves: gives blob features a point tracker can follow.
float value_noise(const Eigen::Vector3f& q) {
  const Eigen::Vector3f f(std::floor(q.x()), std::floor(q.y()), std::floor(q.z()));
  const Eigen::Vector3f t = q - f;
  const Eigen::Vector3f s = t.array() * t.array() * (3.f - 2.f * t.array());
  const int x = static_cast<int>(f.x()), y = static_cast<int>(f.y()), z = static_cast<int>(f.z());
  float c[2][2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) c[i][j][k] = hash3(x + i, y + j, z + k);
  auto lerp = [](float a, float b, float u) { return a + (b - a) * u; };
  const float x00 = lerp(c[0][0][0], c[1][0][0], s.x()), x10 = lerp(c[0][1][0], c[1][1][0], s.x());
  const float x01 = lerp(c[0][0][1], c[1][0][1], s.x()), x11 = lerp(c[0][1][1], c[1][1][1], s.x());
  return lerp(lerp(x00, x10, s.y()), lerp(x01, x11, s.y()), s.z());
}

}  // namespace

Eigen::Vector3f albedo(const Material& m, const Eigen::Vector3f& p) {
  const Eigen::Vector3f a(m.color[0] / 255.f, m.color[1] / 255.f, m.color[2] / 255.f);
  const Eigen::Vector3f b(m.color2[0] / 255.f, m.color2[1] / 255.f, m.color2[2] / 255.f);
  const float s = static_cast<float>(m.scale > 1e-6 ? m.scale : 0.02);
  const Eigen::Vector3f q = p / s;
  float w = 0;
  switch (m.texture) {
    case TextureKind::Solid:
      return a;
    case TextureKind::Checker: {
      const int k = static_cast<int>(std::floor(q.x())) + static_cast<int>(std::floor(q.y())) +
                    static_cast<int>(std::floor(q.z()));
      w = (k & 1) ? 1.f : 0.f;
      break;
    }
    case TextureKind::Stripes:
      w = 0.5f + 0.5f * std::sin(6.2831853f * (q.x() + 0.7f * q.y() + 0.3f * q.z()));
      w = w > 0.5f ? 1.f : 0.f;
      break;
    case TextureKind::Dots: {
      const Eigen::Vector3f r(q.x() - std::round(q.x()), q.y() - std::round(q.y()), q.z() - std::round(q.z()));
      w = r.norm() < 0.3f ? 1.f : 0.f;
      break;
    }
    case TextureKind::Noise:
      w = 0.65f * value_noise(q) + 0.35f * value_noise(q * 2.9f + Eigen::Vector3f::Constant(17.f));
      break;
    case TextureKind::Wood: {
      const float ring = std::sqrt(q.y() * q.y() + q.z() * q.z()) + 1.5f * value_noise(q * 0.5f);
      w = 0.5f + 0.5f * std::sin(6.2831853f * ring);
      break;
    }
  }
  return a + (b - a) * w;
}

}  // namespace bcse::world::detail
