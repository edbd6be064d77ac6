// Procedural solid textures: albedo from a body-frame point, deterministic, no image files.
#pragma once

#include <bcse/world/scene.hpp>

#include <Eigen/Core>

namespace bcse::world::detail {

/// A material's texture with its per-material constants (colours in [0,1], feature size) worked
/// out once, not at every shaded point.
struct Albedo {
  explicit Albedo(const Material& m);
  /// Albedo in [0,1]^3 at body-frame point p.
  Eigen::Vector3f at(const Eigen::Vector3f& p) const;

  Eigen::Vector3f a, b;  // colour and second colour
  float scale;
  TextureKind texture;
};

/// Albedo in [0,1]^3 at body-frame point p (the same as Albedo(m).at(p)).
Eigen::Vector3f albedo(const Material& m, const Eigen::Vector3f& p);

}  // namespace bcse::world::detail
